#!/usr/bin/env python3
"""The coupled CFD-DEM part of the weak-scaling model of issue 15 (bench/mpi/README.md,
"Coupled step"): per coupling interval (one gas step and n_sub DEM steps) and rank,

  T(P) = n_sub t_dem(P)                    DEM compute + DEM halo, per step from dem_model.csv
       + N_rank c_map                      mapping + interpolation compute
       + C_rank c_gas                      gas step compute without the pressure solve
       + t_cells                           CellHalo traffic of the gas step (exact counts below)
       + t_red                             reductions of the gas step (gas, coupling, hypre wrapper)
       + t_p                               the pressure solve: iterations x (C_rank c_it + hypre's
                                           messages / bytes per iteration + 3 allreduces)

with every message costed as in dem_model.model_time (messages x latency + bytes / bandwidth,
an allreduce log2(P) latencies). E(P) = T_serial / (P T(P)); core-hours = T(P) P x intervals.

Exchange pattern (counted from the code, checked against the counters of CellHalo /
GasDistribution through bench/coupled_scene's `cells {json}` line):
  gas::GasSolver (gas_solver.cpp), one ghost layer, 1 component: 11 fill_ghosts (predict_momentum
    uhat x3 + eps_f x3, continuity_source eps_c, p after the solve, correct_velocity u x3) and
    3 sum_into_owners (explicit_terms h x3);
  coupling::TwoWayCoupling (two_way_coupling.cpp through kernel.hpp PaddedLayout), two layers:
    fold<1> x4 (phi on centres + 3 face families), fill<1> x4 (u^n x3, phi_c), fold<2> x3
    (K, S per face family), fill<2> x3 (grad p'', u^{n+1} per face family);
  CellHalo (cell_halo.cpp): per operation and cut axis d one MPI_Sendrecv per direction, the
    slab g layers deep spanning the PADDED block along both other axes, K doubles a cell; an
    uncut axis wraps in place (no message);
  reductions: GasDistribution 5 per gas step (map_solid: max + 2 sums; continuity_residual max;
    CfdDemStep's cfl max); HyprePressureSolver 9 per solve (validate, assemble's change test, 3
    means/norm, 2 true residuals, final mean, timing max) and its assembly 1 Sendrecv of a block
    face per axis (to itself on an uncut axis); hypre's PCG 3 allreduces per iteration + 2;
    the DEM 1 per DEM step (in dem_model).
hypre's own point-to-point traffic is counted through the MPI profiling interface
(bench/mpi/mpi_counter.hpp) in bench_hypre_pressure and modelled from PFMG's structure:
messages per solve = alpha x L x (face directions) x iterations, L = PFMG's levels (one axis
coarsened per level, the finest spacing first, until every axis has one cell), bytes per solve
= beta x iterations x sum over cut face directions of the block face (doubles); alpha and beta
from 1 x 1 x 8 decompositions (two distinct face neighbours), the check at 2 x 2 x 2 printed.

Standard library only.
  bench/mpi/coupled_model.py [--build build] [--measured FILE.json] [--save FILE.json] [--csv PATH]
"""
from __future__ import annotations

import argparse
import csv
import glob
import json
import math
import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import dem_model  # noqa: E402  (one source: run, mpiexec, info, model_time, P_PROFILE)
from dem_model import ROOT, P_PROFILE, info, model_time, mpiexec, run  # noqa: E402

WORKSTATION = os.path.join(ROOT, "reproduce/scenes/workstation/d75_g2.45_phi0.3.toml")
TINY = os.path.join(ROOT, "tests/reproduce/tiny_fluidization.toml")
# (layers, components, operations per gas step): see the docstring
GAS_STEP_OPS = [(1, 1, 11 + 3), (2, 1, 4 + 4), (2, 2, 3 + 3)]
FILLS = {1: 11, 2: 4 + 3}
SUMS = {1: 3, 2: 4 + 3}
GAS_REDUCTIONS = 5
WRAPPER_REDUCTIONS = 9
HYPRE_ALLREDUCES_PER_ITERATION, HYPRE_ALLREDUCES_PER_SOLVE = 3, 2
HYPRE_GRIDS = "8x8x32:5,16x16x64:3,24x24x96:2,40x40x160:2"
HYPRE_PAPER_GRID = "80x80x320:2"


# ---------------------------------------------------------------------------- geometry
def first_cell(k, cells, n):
    return (k * cells) // n  # decomposition.hpp first_cell


def block_sizes(cells, n):
    """Block extents along one axis, one per process coordinate."""
    return [first_cell(k + 1, cells, n) - first_cell(k, cells, n) for k in range(n)]


def pfmg_levels(cells):
    """PFMG's levels: one axis coarsened per level (the smallest spacing, x first on ties)
    by 2 (ceil) until every axis has one cell."""
    n, h, levels = list(cells), [1.0, 1.0, 1.0], 1
    while any(x > 1 for x in n):
        d = min((e for e in range(3) if n[e] > 1), key=lambda e: (h[e], e))
        n[d] = (n[d] + 1) // 2
        h[d] *= 2
        levels += 1
    return levels


def cell_traffic(grid, cells):
    """Messages and bytes per gas step of the CellHalos, mean and max over ranks, per layer
    count, and the local wraps: the exact pattern of cell_halo.cpp."""
    sizes = [block_sizes(cells[d], grid[d]) for d in range(3)]
    out = {}
    for layers in (1, 2):
        r = {"fills": FILLS[layers], "sums": SUMS[layers], "messages": 0, "bytes_mean": 0.0, "bytes_max": 0.0,
             "local_wraps": 0, "local_bytes_mean": 0.0}
        for (g, k, ops) in GAS_STEP_OPS:
            if g != layers:
                continue
            for d in range(3):
                others = [e for e in range(3) if e != d]
                mean_area = math.prod(sum(s + 2 * g for s in sizes[e]) / len(sizes[e]) for e in others)
                max_area = math.prod(max(sizes[e]) + 2 * g for e in others)
                per_op = 2 * g * k * 8  # two directions, g layers, k doubles a cell
                if grid[d] > 1:
                    r["messages"] += 2 * ops
                    r["bytes_mean"] += ops * per_op * mean_area
                    r["bytes_max"] += ops * per_op * max_area
                else:
                    r["local_wraps"] += 2 * ops
                    r["local_bytes_mean"] += ops * per_op * mean_area
        out[layers] = r
    return out


def wrapper_traffic(grid, cells):
    """HyprePressureSolver::assemble's upper_faces: one Sendrecv per axis of the block face
    (to the process itself on an uncut axis), when c changed (every gas step of a run)."""
    sizes = [block_sizes(cells[d], grid[d]) for d in range(3)]
    m, b = 0, 0.0
    for d in range(3):
        if grid[d] > 1:
            m += 1
            b += 8 * math.prod(sum(sizes[e]) / len(sizes[e]) for e in range(3) if e != d)
    return m, b


def face_dirs(grid):
    return sum(2 for n in grid if n > 1)


def face_doubles(grid, cells):
    """Sum over cut face directions of the (largest) block's face, in cells."""
    blk = [max(block_sizes(cells[d], grid[d])) for d in range(3)]
    return sum(2 * math.prod(blk[e] for e in range(3) if e != d) for d in range(3) if grid[d] > 1)


# ---------------------------------------------------------------------------- measurements
def parse_json_line(out, key):
    m = re.findall(rf"^{key} (\{{.*\}})$", out, re.M)
    return [json.loads(x) for x in m]


def hypre_bench(build, ranks, grids, extra=()):
    exe = os.path.join(build, "bench/programs/bench_hypre_pressure")
    out = run(mpiexec(ranks) + [exe, "--no-serial", "--grids", grids] + list(extra))
    return parse_json_line(out, "hypre")


def coupled_scene(build, scene, ranks, advances, warmup, grid=None):
    exe = os.path.join(build, "bench/programs/coupled_scene")
    cmd = mpiexec(ranks) + [exe, scene, str(advances), str(warmup)] + (["--grid", ",".join(map(str, grid))] if grid else [])
    out = run(cmd)
    split = re.search(r"dem (\S+) s, mapping (\S+) s, gas (\S+) s, interpolation (\S+) s", out)
    cells = parse_json_line(out, "cells")[0]
    return {"scene": os.path.splitext(os.path.basename(scene))[0], "ranks": ranks, "forced_grid": grid,
            "split": [float(x) for x in split.groups()], "advances": advances, "cells": cells,
            "particles": float(re.search(r"\((\d+) particles", out).group(1))}


def measure(args):
    m = {"hypre": [], "coupled": [], "loadavg_start": os.getloadavg()}
    print("hypre: iterations and cost per iteration at 1 rank, traffic at 8 ranks", flush=True)
    m["hypre"] += hypre_bench(args.build, 8, HYPRE_GRIDS, ["--proc-grid", "1,1,8"])
    m["hypre"] += hypre_bench(args.build, 8, "16x16x64:2,24x24x96:2", ["--proc-grid", "2,2,2"])
    m["hypre"] += hypre_bench(args.build, 1, HYPRE_PAPER_GRID)
    for scene, adv in ((TINY, args.advances_tiny), (WORKSTATION, args.advances)):
        for p in args.ranks:
            m["coupled"].append(coupled_scene(args.build, scene, p, adv, 1))
            print(f"  {os.path.basename(scene)} {p} ranks: grid {m['coupled'][-1]['cells']['grid']}", flush=True)
        m["coupled"].append(coupled_scene(args.build, scene, 8, adv, 1, [2, 2, 2]))
        print(f"  {os.path.basename(scene)} 8 ranks 2x2x2", flush=True)
    m["loadavg_end"] = os.getloadavg()
    return m


# ---------------------------------------------------------------------------- hypre model
def hypre_terms(m):
    """alpha, beta (1 x 1 x 8 runs, no setup in the counted solve), iterations vs grid,
    cost per cell and iteration vs block size (1-rank rows, best)."""
    rows = [h for h in m["hypre"] if h["grid"] == [1, 1, 8]]
    alpha = {tuple(h["cells"]): h["hypre_messages"] / (pfmg_levels(h["cells"]) * 2 * h["iterations"]) for h in rows}
    beta = {tuple(h["cells"]): h["hypre_bytes"] / (8 * h["iterations"] * face_doubles([1, 1, 8], h["cells"])) for h in rows}
    ones = [h for h in m["hypre"] if h["ranks"] == 1]
    rate = {}
    for h in ones:
        c = math.prod(h["cells"])
        rate[c] = min(rate.get(c, 1e9), h["solve_s"] / (h["iterations"] * c))
    iters = {tuple(h["cells"]): h["iterations"] for h in ones}
    big = max(alpha, key=math.prod)
    return {"alpha": alpha[big], "beta": beta[big], "alpha_all": alpha, "beta_all": beta, "rate": rate,
            "iterations": iters}


def rate_for(rate, cells):
    """Cost per cell and iteration at the measured grid nearest in cell count (log)."""
    c = min(rate, key=lambda x: abs(math.log(x / cells)))
    return rate[c]


# ---------------------------------------------------------------------------- verification
def verify(m, ht):
    rows = []
    for r in m["coupled"]:
        c = r["cells"]
        pg = c["per_gas_step"]
        grid, cells = c["grid"], c["cells"]
        model = cell_traffic(grid, cells)
        n_sub = pg["dem_steps"]["mean"]
        it = pg["pressure_iterations"]["mean"]
        wm, wb = wrapper_traffic(grid, cells)
        row = {"scene": r["scene"], "P": c["ranks"], "grid": "x".join(map(str, grid)), "cells": "x".join(map(str, cells)),
               "block": "x".join(map(str, c["block_rank0"])), "iterations": it, "n_sub": n_sub}
        for g in (1, 2):
            t = model[g]
            row[f"L{g}_fills"] = (pg[f"layers{g}_fills"]["mean"], t["fills"])
            row[f"L{g}_sums"] = (pg[f"layers{g}_sums"]["mean"], t["sums"])
            row[f"L{g}_msg"] = (pg[f"layers{g}_messages"]["max"], t["messages"])
            row[f"L{g}_B_mean"] = (pg[f"layers{g}_bytes"]["mean"], t["bytes_mean"])
            row[f"L{g}_B_max"] = (pg[f"layers{g}_bytes"]["max"], t["bytes_max"])
            row[f"L{g}_wraps"] = (pg[f"layers{g}_local_wraps"]["mean"], t["local_wraps"])
        row["pmpi_cells_msg"] = (pg["pmpi_cell_halo_messages"]["mean"],
                                 pg["layers1_messages"]["mean"] + pg["layers2_messages"]["mean"])
        row["pmpi_cells_B"] = (pg["pmpi_cell_halo_bytes"]["mean"], pg["layers1_bytes"]["mean"] + pg["layers2_bytes"]["mean"])
        row["gas_red"] = (pg["gas_reductions"]["mean"], GAS_REDUCTIONS)
        row["own_allred"] = (pg["pmpi_own_allreduces"]["mean"], n_sub + GAS_REDUCTIONS + WRAPPER_REDUCTIONS)
        row["hypre_allred"] = (pg["pmpi_hypre_allreduces"]["mean"],
                               HYPRE_ALLREDUCES_PER_ITERATION * it + HYPRE_ALLREDUCES_PER_SOLVE)
        row["wrap_msg"] = (pg["pmpi_hypre_wrapper_messages"]["mean"], wm)
        row["wrap_B"] = (pg["pmpi_hypre_wrapper_bytes"]["mean"], wb)
        lv = pfmg_levels(cells)
        row["hypre_msg"] = (pg["pmpi_hypre_messages"]["max"], ht["alpha"] * lv * face_dirs(grid) * it)
        row["hypre_B"] = (pg["pmpi_hypre_bytes"]["max"], ht["beta"] * it * 8 * face_doubles(grid, cells))
        row["dem_msg"] = pg["dem_halo_messages"]["mean"]
        row["dem_B"] = pg["dem_halo_bytes"]["mean"]
        rows.append(row)
    return rows


EXACT = ["L1_fills", "L1_sums", "L1_msg", "L1_B_mean", "L1_B_max", "L1_wraps", "L2_fills", "L2_sums", "L2_msg",
         "L2_B_mean", "L2_B_max", "L2_wraps", "pmpi_cells_msg", "pmpi_cells_B", "gas_red", "own_allred",
         "hypre_allred", "wrap_msg", "wrap_B"]


def print_verification(rows):
    print("\nVerification per gas step (counter / model): exact terms; '=' where equal")
    for r in rows:
        bad = [f"{k} {r[k][0]:.6g}/{r[k][1]:.6g}" for k in EXACT if abs(r[k][0] - r[k][1]) > 1e-9 * max(1, abs(r[k][1]))]
        print(f"  {r['scene']:<18} P {r['P']} grid {r['grid']:<6} cells {r['cells']:<8} block {r['block']:<7} "
              f"it {r['iterations']:.0f}: L1 {r['L1_msg'][0]:.0f} msg {r['L1_B_max'][0]:.0f} B, "
              f"L2 {r['L2_msg'][0]:.0f} msg {r['L2_B_max'][0]:.0f} B, allreduce own {r['own_allred'][0]:.0f} "
              f"hypre {r['hypre_allred'][0]:.0f}; " + ("all exact" if not bad else "DIFFER: " + ", ".join(bad)))
        print(f"  {'':<18} hypre p2p msg {r['hypre_msg'][0]:.0f} (model {r['hypre_msg'][1]:.0f}), "
              f"bytes {r['hypre_B'][0]:.0f} (model {r['hypre_B'][1]:.0f}); DEM halo {r['dem_msg']:.0f} msg "
              f"{r['dem_B']:.0f} B per gas step")


# ---------------------------------------------------------------------------- prediction
def compute_rates(m, ht):
    """c_map (s per particle per gas step) and c_gas (s per cell per gas step, pressure solve
    taken out with hypre's per-iteration cost) from the 1-rank distributed workstation run."""
    r = next(x for x in m["coupled"] if x["scene"] == "d75_g2.45_phi0.3" and x["ranks"] == 1)
    c = r["cells"]
    g = c["gas_steps"]
    cells = math.prod(c["cells"])
    dem, mapping, gas, interp = r["split"]
    it = c["per_gas_step"]["pressure_iterations"]["mean"]
    t_p = it * cells * rate_for(ht["rate"], cells)
    return {"c_map": (mapping + interp) / (r["particles"] * g), "c_gas": max(gas / g - t_p, 0.0) / cells,
            "gas_s_per_step": gas / g, "pressure_s_per_step_model": t_p, "iterations_ws": it}


def dem_rows(label):
    with open(os.path.join(HERE, "dem_model.csv")) as f:
        return {(r["scene"], int(r["P"])): r for r in csv.DictReader(f) if r["interconnect"] == label}


def predict(args, m, ht, rates, lat, bw, label):
    dem = dem_rows(label)
    it = ht["iterations"][(80, 80, 320)] if (80, 80, 320) in ht["iterations"] else 13
    out = []
    for scene in sorted(glob.glob(os.path.join(ROOT, "reproduce/scenes/paper/*.toml"))):
        name = os.path.splitext(os.path.basename(scene))[0]
        full = json.loads(run([os.path.join(args.build, "cgcm"), "info", scene, "--ranks", "1", "--json"]))
        cells = full["gas"]["cells"]
        n_sub = full["gas"]["coupling_interval"]
        intervals = full["run"]["steps"] / n_sub
        n_total = full["decomposition"]["per_rank"]["particles_mean"]
        levels = pfmg_levels(cells)
        d1 = dem.get((name, 64))
        if d1 is None:
            continue
        t1_dem = n_sub * float(d1["t_serial_s"])
        c_all = math.prod(cells)
        t1 = t1_dem + n_total * rates["c_map"] + c_all * rates["c_gas"] + it * c_all * rate_for(ht["rate"], c_all)
        for p in P_PROFILE:
            d = dem.get((name, p))
            if d is None:
                continue
            grid = [int(x) for x in d["grid"].split("x")]
            blk = [max(block_sizes(cells[e], grid[e])) for e in range(3)]
            c_rank = math.prod(blk)
            t_dem_c = n_sub * float(d["t_compute_s"])
            t_dem_h = n_sub * float(d["t_halo_s"])
            t_map = float(d["particles_max"]) * rates["c_map"]
            t_gas = c_rank * rates["c_gas"]
            ct = cell_traffic(grid, cells)
            msgs = ct[1]["messages"] + ct[2]["messages"]
            byts = ct[1]["bytes_max"] + ct[2]["bytes_max"]
            t_cells = model_time(0, 1, msgs, byts, 1, lat, bw)[1]
            t_allred = model_time(0, 1, 0, 0, p, lat, bw)[1]  # one allreduce: log2(P) latencies
            wm, wb = wrapper_traffic(grid, cells)
            t_red = (GAS_REDUCTIONS + WRAPPER_REDUCTIONS + HYPRE_ALLREDUCES_PER_SOLVE) * t_allred
            t_red += model_time(0, 1, wm, wb, 1, lat, bw)[1]
            h_msgs = ht["alpha"] * levels * face_dirs(grid)  # per iteration
            h_bytes = ht["beta"] * 8 * face_doubles(grid, cells)
            c_it = rate_for(ht["rate"], c_rank)
            t_p_comp = it * c_rank * c_it
            t_p_comm = it * (model_time(0, 1, h_msgs, h_bytes, 1, lat, bw)[1] + HYPRE_ALLREDUCES_PER_ITERATION * t_allred)
            t = t_dem_c + t_dem_h + t_map + t_gas + t_cells + t_red + t_p_comp + t_p_comm
            e = t1 / (p * t)
            out.append({
                "scene": name, "P": p, "grid": d["grid"], "gas_block": "x".join(map(str, blk)), "n_sub": n_sub,
                "particles_max": d["particles_max"], "cells_rank": c_rank, "pfmg_levels": levels, "iterations": it,
                "cell_msgs_per_gas_step": msgs, "cell_bytes_per_gas_step": round(byts),
                "allreduces_per_gas_step": GAS_REDUCTIONS + WRAPPER_REDUCTIONS + HYPRE_ALLREDUCES_PER_SOLVE +
                HYPRE_ALLREDUCES_PER_ITERATION * it + n_sub,
                "hypre_msgs_per_gas_step": round(it * h_msgs), "hypre_bytes_per_gas_step": round(it * h_bytes),
                "t_dem_compute_s": f"{t_dem_c:.4g}", "t_dem_halo_s": f"{t_dem_h:.4g}", "t_map_interp_s": f"{t_map:.4g}",
                "t_gas_compute_s": f"{t_gas:.4g}", "t_cell_halo_s": f"{t_cells:.4g}", "t_reductions_s": f"{t_red:.4g}",
                "t_pressure_compute_s": f"{t_p_comp:.4g}", "t_pressure_comm_s": f"{t_p_comm:.4g}",
                "t_interval_s": f"{t:.4g}", "t_serial_interval_s": f"{t1:.4g}", "efficiency": round(e, 3),
                "intervals": round(intervals), "wall_h": round(t * intervals / 3600, 1),
                "core_hours": round(t * intervals * p / 3600), "latency_s": f"{lat:.3g}", "bandwidth_Bps": f"{bw:.3g}",
                "interconnect": label,
            })
    return out


def print_prediction(pred, title):
    print(f"\n{title}\n(ms per coupling interval; scenes with the same DEM geometry and grid shown once)")
    print(f"{'scene':<20} {'P':>5} {'grid':>7} {'dem':>8} {'dem halo':>8} {'map+int':>7} {'gas':>6} {'cells':>6} "
          f"{'reduce':>6} {'p comp':>6} {'p comm':>6} {'total':>8} {'E':>5} {'core-h':>7}")
    seen = set()
    for r in pred:
        key = (r["particles_max"], r["t_dem_halo_s"], r["cells_rank"], r["P"])
        if key in seen:
            continue
        seen.add(key)
        ms = lambda k: float(r[k]) * 1e3  # noqa: E731
        print(f"{r['scene']:<20} {r['P']:>5} {r['grid']:>7} {ms('t_dem_compute_s'):>8.1f} {ms('t_dem_halo_s'):>8.2f} "
              f"{ms('t_map_interp_s'):>7.2f} {ms('t_gas_compute_s'):>6.2f} {ms('t_cell_halo_s'):>6.2f} "
              f"{ms('t_reductions_s'):>6.3f} {ms('t_pressure_compute_s'):>6.2f} {ms('t_pressure_comm_s'):>6.2f} "
              f"{ms('t_interval_s'):>8.1f} {r['efficiency']:>5.3f} {r['core_hours']:>7}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--ranks", type=int, nargs="+", default=[1, 2, 4, 8])
    ap.add_argument("--advances", type=int, default=2, help="timed advances of the workstation scene")
    ap.add_argument("--advances-tiny", type=int, default=3, help="timed advances of the tiny scene")
    dem_model.add_cluster_and_io_args(ap, os.path.join(HERE, "coupled_model.csv"))
    args = ap.parse_args()
    m = dem_model.measurements(args, measure)
    ht = hypre_terms(m)
    print(f"load average at the start {m['loadavg_start']}, at the end {m['loadavg_end']} (2 cores)")
    print("\nhypre PCG+PFMG (bench_hypre_pressure, rtol 1e-8, counted through the profiling interface):")
    for h in m["hypre"]:
        c = math.prod(h["cells"])
        print(f"  {'x'.join(map(str, h['cells'])):>10} P {h['ranks']} grid {'x'.join(map(str, h['grid']))}: "
              f"{h['iterations']} iterations, L {pfmg_levels(h['cells'])}, solve {h['solve_s']:.4f} s "
              f"({h['solve_s'] / (h['iterations'] * c):.3g} s/cell/it), hypre p2p {h['hypre_messages']:.0f} msg "
              f"{h['hypre_bytes']:.0f} B (+{h['hypre_self_messages']:.0f} to itself), allreduces hypre "
              f"{h['hypre_allreduces']:.0f} wrapper {h['own_allreduces']:.0f}")
    for h in m["hypre"]:
        if h["grid"] == [2, 2, 2]:
            lv = pfmg_levels(h["cells"])
            print(f"  2x2x2 check {'x'.join(map(str, h['cells']))}: measured {h['hypre_messages']:.0f} msg, face model "
                  f"{ht['alpha'] * lv * 6 * h['iterations']:.0f}; {h['hypre_bytes']:.0f} B, model "
                  f"{ht['beta'] * h['iterations'] * 8 * face_doubles([2, 2, 2], h['cells']):.0f}")
    print(f"  alpha (messages per level, face direction and iteration) by grid: "
          + ", ".join(f"{'x'.join(map(str, k))} {v:.3f}" for k, v in ht["alpha_all"].items()))
    print(f"  beta (face-plane doubles per face direction and iteration) by grid: "
          + ", ".join(f"{'x'.join(map(str, k))} {v:.3f}" for k, v in ht["beta_all"].items()))
    rows = verify(m, ht)
    print_verification(rows)
    rates = compute_rates(m, ht)
    print(f"\ncompute rates (workstation scene, 1 rank distributed): mapping + interpolation "
          f"{rates['c_map']:.3g} s per particle per gas step; gas without the solve {rates['c_gas']:.3g} s per cell "
          f"per gas step (gas {rates['gas_s_per_step']:.4f} s/step, of it the solve {rates['pressure_s_per_step_model']:.4f} "
          f"s modelled at {rates['iterations_ws']:.0f} iterations)")
    pred = predict(args, m, ht, rates, args.latency, args.bandwidth, "assumed cluster (InfiniBand)")
    print_prediction(pred, f"Paper profile, coupled step, assumed cluster interconnect {args.latency * 1e6:.2g} us, "
                           f"{args.bandwidth / 1e9:.3g} GB/s")
    with open(args.csv, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(pred[0].keys()))
        w.writeheader()
        w.writerows(pred)
    print(f"\nwrote {os.path.relpath(args.csv, ROOT)} ({len(pred)} rows)")
    _ = dem_model  # imported for its functions above


if __name__ == "__main__":
    main()
