#!/usr/bin/env python3
"""The DEM part of the weak-scaling model of issue 15: verification at 1-8 ranks here, and
the prediction of the paper profile at 64-1024 ranks (bench/mpi/README.md).

1. Verification. Runs build/bench/programs/dem_gas_scene (the LIGGGHTS comparison scene: a
   simple-cubic lattice of 75 um spheres at phi, n_side^3 of them, velocities re-drawn per
   timed block) at 1, 2, 4, 6, 8 ranks, oversubscribed on this machine (counts, not speed),
   and compares the halo terms its `halo {json}` line measures (MpiHalo::traffic()) with
   the geometric model of `cgcm info SCENE --ranks P` on the same box and phi
   (reproduce/scenes/dem/granular_gas_phi0.3.toml with --set domain.size / initial.phi).
2. Inputs of the cost model, measured here: R_dem, the serial particle-steps/s (1 rank, no
   halo, the same program); latency and bandwidth from build/bench/programs/bench_pingpong
   between 2 ranks (shared memory on this machine; cluster values must be substituted:
   --latency / --bandwidth, default 1.5 us and 10 GB/s, a typical InfiniBand link).
3. Prediction. Per DEM step and rank
       t(P) = N_rank,max / R_dem + t_halo,
       t_halo = messages * latency + bytes / bandwidth + log2(P) * latency   (the allreduce)
   with N_rank,max, the grid, the remote ghosts and the messages of `cgcm info SCENE --ranks
   P --json` for each reproduce/scenes/paper/*.toml, the plain-step bytes 15 doubles per
   remote ghost, and the rebuild traffic amortised over the measured rebuild interval.
   Parallel efficiency E(P) = (N / R_dem) / (P t(P)). Writes the table to
   bench/mpi/dem_model.csv.

Standard library only.
  bench/mpi/dem_model.py [--build build] [--nside 34 46] [--ranks 1 2 4 6 8] [--blocks 2]
                         [--reps 3] [--measured FILE.json] [--save FILE.json] [--csv PATH]
"""
from __future__ import annotations

import argparse
import csv
import glob
import json
import math
import os
import re
import statistics
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
D = 75e-6                      # bench scene: particle diameter [m]
DT = 7.52e-7                   # bench scene: time step [s] (compare.py, mpi_scaling.sh)
SKIN = 0.3 * D                 # bench scene: Verlet skin [m]
DEM_SCENE = os.path.join(ROOT, "reproduce/scenes/dem/granular_gas_phi0.3.toml")
PLAIN_DOUBLES_PER_GHOST = 9 + 6  # forward x, v, omega; reverse force, torque (mpi_halo.cpp)
P_PROFILE = [64, 128, 256, 512, 1024]

MPI_ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
               OMPI_MCA_rmaps_base_oversubscribe="1", OMPI_MCA_mpi_yield_when_idle="1")


def run(cmd: list[str]) -> str:
    r = subprocess.run(cmd, env=MPI_ENV, capture_output=True, text=True, timeout=600)
    if r.returncode != 0:
        sys.exit(f"failed ({r.returncode}): {' '.join(cmd)}\n{r.stdout}\n{r.stderr}")
    return r.stdout


def mpiexec(n: int) -> list[str]:
    return ["mpiexec", "-n", str(n), "--bind-to", "core" if n <= 2 else "none"]


def dem_gas_scene(build: str, ranks: int, ns: int, phi: float, blocks: int, halo: bool) -> dict:
    exe = os.path.join(build, "bench/programs/dem_gas_scene")
    cmd = [exe, str(ns), str(phi), str(DT), str(SKIN), str(blocks)] + (["halo"] if halo else [])
    out = run(mpiexec(ranks) + cmd if ranks > 1 or halo else cmd)
    res = {"rate": float(re.search(r"^particle-steps/s (\S+)", out, re.M).group(1)),
           "loop_s": float(re.search(r"^Loop time of (\S+) on", out, re.M).group(1)),
           "atoms": int(re.search(r"steps with (\d+) atoms", out).group(1)),
           "rebuild_every": float(re.search(r"rebuild every (\S+) steps", out).group(1))}
    m = re.search(r"^halo (\{.*\})$", out, re.M)
    if m:
        res["halo"] = json.loads(m.group(1))
    return res


def pingpong(build: str) -> dict:
    out = run(mpiexec(2) + [os.path.join(build, "bench/programs/bench_pingpong"), "7"])
    j = json.loads(re.search(r"^pingpong (\{.*\})$", out, re.M).group(1))
    b, t = j["bytes"], j["half_round_trip_s"]
    j["latency_s"] = t[0]  # 8-byte messages
    j["bandwidth_Bps"] = (b[-1] - b[-2]) / (t[-1] - t[-2])  # slope over the two largest sizes
    return j


def info(build: str, scene: str, ranks: int, sets: list[str] = ()) -> dict:
    cmd = [os.path.join(build, "cgcm"), "info", scene, "--ranks", str(ranks), "--json"]
    for s in sets:
        cmd += ["--set", s]
    return json.loads(run(cmd))["decomposition"]


def lattice_cube(phi: float) -> float:
    """Spacing of the bench's simple-cubic lattice in diameters."""
    return (math.pi / (6 * phi)) ** (1 / 3)


def relay_remote_ghosts(grid, sub, ghost, density):
    """Remote ghosts of MpiHalo's swap order (x, y, z): the entries received along a cut
    axis d fill a slab 2 g thick, padded by 2 g along every axis before d (the ghosts of the
    earlier swaps, periodic images of an uncut axis included, are relayed) and not along
    the later ones. `cgcm info` pads only the cut axes, which undercounts when an uncut
    axis comes first (grids 1 x n x m)."""
    total = 0.0
    for d in range(3):
        if grid[d] == 1:
            continue
        v = 2 * ghost
        for e in range(3):
            if e != d:
                v *= sub[e] + 2 * ghost if e < d else sub[e]
        total += v
    return density * total


def lattice_remote_ghosts(grid, ns, a, ghost, every_axis=False):
    """Remote ghosts of the lattice start (before any motion), mean over ranks: the relay
    formula with lengths replaced by counts of lattice planes (i + 1/2) a, cut planes at
    k L / n, periodic images included; every_axis: all ghosts (periodic images too)."""
    L = ns * a
    def planes(lo, hi):
        return sum(1 for i in range(-ns, 2 * ns) if lo <= (i + 0.5) * a < hi)
    per_axis = []  # per axis: list over coordinates of (owned planes, padded planes)
    for d in range(3):
        n = grid[d]
        per_axis.append([(planes(k * L / n, (k + 1) * L / n), planes(k * L / n - ghost, (k + 1) * L / n + ghost))
                         for k in range(n)])
    tot, cnt = 0.0, 0
    for cx in range(grid[0]):
        for cy in range(grid[1]):
            for cz in range(grid[2]):
                c = (cx, cy, cz)
                r = 0.0
                for d in range(3):
                    if grid[d] == 1 and not every_axis:
                        continue
                    own, pad = per_axis[d][c[d]]
                    v = pad - own
                    for e in range(3):
                        if e != d:
                            o, p = per_axis[e][c[e]]
                            v *= p if e < d else o
                    r += v
                tot += r
                cnt += 1
    return tot / cnt


def rebuild_messages(grid):
    """Messages of a rebuild step per rank (mpi_halo.cpp): per cut axis, migration and the
    history sweep one exchange (count + data = 2 messages) per distinct neighbour, the ghost
    build 2 swaps of 2 messages, and the step's reverse sum 2 swaps (no forward copy)."""
    m = 0
    for n in grid:
        if n > 1:
            ex = 1 if n == 2 else 2
            m += 2 * ex + 2 * ex + 4 + 2
    return m


# ----------------------------------------------------------------------------------------
def measure(args) -> dict:
    m = {"pingpong": pingpong(args.build), "runs": [], "serial": [], "loadavg_start": os.getloadavg()}
    for ns in args.nside_rate:
        for phi in args.phi_rate:
            rates = [dem_gas_scene(args.build, 1, ns, phi, args.blocks_rate, False) for _ in range(args.reps)]
            m["serial"].append({"n_side": ns, "phi": phi, "rates": [r["rate"] for r in rates],
                                "atoms": rates[0]["atoms"]})
            shown = " ".join(f"{r['rate']:.3e}" for r in rates)
            print(f"serial n_side {ns} phi {phi}: particle-steps/s {shown}", flush=True)
    for ns in args.nside:
        for p in args.ranks:
            # the counts are deterministic; 2 ranks (the one real parallel speed here) is repeated, best kept
            reps = [dem_gas_scene(args.build, p, ns, args.phi, args.blocks, True)
                    for _ in range(args.reps if p == 2 else 1)]
            r = min(reps, key=lambda x: x["loop_s"])
            r.update({"n_side": ns, "phi": args.phi, "ranks": p, "loop_s_all": [x["loop_s"] for x in reps]})
            m["runs"].append(r)
            print(f"{p} ranks n_side {ns}: grid {r['halo']['grid']}, rate {r['rate']:.3e}", flush=True)
    m["loadavg_end"] = os.getloadavg()
    return m


def verify(args, m: dict) -> list[dict]:
    rows = []
    for r in m["runs"]:
        ns, phi, p, h = r["n_side"], r["phi"], r["ranks"], r["halo"]
        a = lattice_cube(phi)
        L = ns * a
        dec = info(args.build, DEM_SCENE, p, [f"domain.size=[{L!r},{L!r},{L!r}]", f"initial.phi={phi!r}"])
        assert dec["grid"] == h["grid"], (dec["grid"], h["grid"])
        assert abs(dec["ghost_range_m"] - h["ghost_cut_m"]) < 1e-6 * h["ghost_cut_m"]
        g = dec["ghost_range_m"] / D
        pr = dec["per_rank"]
        density = phi / (math.pi / 6)  # per d^3
        relay = relay_remote_ghosts(h["grid"], dec["subdomain_d"], g, density)
        lat = lattice_remote_ghosts(h["grid"], ns, a, g)
        lat_all = lattice_remote_ghosts(h["grid"], ns, a, g, every_axis=True)
        mean = h["mean"]
        remote = mean["remote_ghosts"]
        plain_bytes_pred = relay * PLAIN_DOUBLES_PER_GHOST * 8
        rows.append({
            "n_side": ns, "ranks": p, "grid": "x".join(map(str, h["grid"])),
            "owned": mean["owned"], "owned_pred": pr["particles_mean"],
            "ghosts": mean["ghosts"], "ghosts_pred": pr["ghosts"],
            "remote": remote, "remote_info": pr["ghosts_from_other_ranks"], "remote_relay": relay,
            "remote_lattice0": lat, "ghosts_lattice0": lat_all, "remote_last": mean["remote_ghosts_last"], "ghosts_last": mean["ghosts_last"],
            "msg_plain": mean["messages_per_plain_step"], "msg_pred": pr["messages_per_step"],
            "msg_rebuild": mean["messages_per_rebuild_step"], "msg_rebuild_pred": rebuild_messages(h["grid"]),
            "bytes_plain": mean["bytes_per_plain_step"], "bytes_info": pr["bytes_per_step"],
            "bytes_relay": plain_bytes_pred,
            "bytes_step": mean["bytes_per_step"], "msg_step": mean["messages_per_step"],
            "bytes_rebuild": mean["bytes_per_rebuild_step"],
            "rebuild_every": h["steps"] / max(h["rebuilds"], 1),
            "migrated_per_rebuild": mean["migrated_per_rebuild"],
            "history_per_rebuild": mean["history_sent_per_rebuild"],
            "remote_max_over_mean": h["max"]["remote_ghosts"] / remote if remote else float("nan"),
            "rate": r["rate"], "loop_s": r["loop_s"], "steps": h["steps"], "phi": phi,
        })
    return rows


def ratio(a, b):
    return a / b if b else float("nan")


def print_verification(rows):
    print("\nVerification, halo particles (mean over ranks, measured / predicted). 'info': `cgcm info --ranks`\n"
          "(uniform phi); 'relay': the same with MpiHalo's swap order (relayed periodic images of an uncut\n"
          "axis); 'last': the last build of the run, the others the mean over its builds; 'lat0': the lattice\n"
          "start (before any motion) / relay, what the lattice alone explains")
    print(f"{'n_side':>6} {'P':>2} {'grid':>6} {'owned':>6} {'ghosts':>6} {'last':>6} {'lat0':>6} {'remote':>7} {'/info':>6} "
          f"{'/relay':>6} {'last':>6} {'lat0':>6} {'max/mean':>8}")
    for r in rows:
        print(f"{r['n_side']:>6} {r['ranks']:>2} {r['grid']:>6} {ratio(r['owned'], r['owned_pred']):>6.3f} "
              f"{ratio(r['ghosts'], r['ghosts_pred']):>6.3f} {ratio(r['ghosts_last'], r['ghosts_pred']):>6.3f} "
              f"{ratio(r['ghosts_lattice0'], r['ghosts_pred']):>6.3f} "
              f"{r['remote']:>7.0f} {ratio(r['remote'], r['remote_info']):>6.3f} "
              f"{ratio(r['remote'], r['remote_relay']):>6.3f} {ratio(r['remote_last'], r['remote_relay']):>6.3f} "
              f"{ratio(r['remote_lattice0'], r['remote_relay']):>6.3f} {r['remote_max_over_mean']:>8.3f}")
    print("\nVerification, traffic per rank (measured, and measured / predicted). Plain step: no rebuild;\n"
          "rebuild step: migration + history sweep + ghost build + reverse sum; B/step: all traffic / steps")
    print(f"{'n_side':>6} {'P':>2} {'grid':>6} {'msg/plain':>9} {'/pred':>5} {'msg/rbld':>8} {'/pred':>5} "
          f"{'B/plain':>9} {'/info':>6} {'/relay':>6} {'B/rbld':>9} {'msg/step':>8} {'B/step':>9} "
          f"{'migr/rb':>7} {'hist/rb':>7} {'rb every':>8}")
    for r in rows:
        print(f"{r['n_side']:>6} {r['ranks']:>2} {r['grid']:>6} {r['msg_plain']:>9.2f} "
              f"{ratio(r['msg_plain'], r['msg_pred']):>5.2f} {r['msg_rebuild']:>8.1f} "
              f"{ratio(r['msg_rebuild'], r['msg_rebuild_pred']):>5.2f} {r['bytes_plain']:>9.0f} "
              f"{ratio(r['bytes_plain'], r['bytes_info']):>6.3f} {ratio(r['bytes_plain'], r['bytes_relay']):>6.3f} "
              f"{r['bytes_rebuild']:>9.0f} {r['msg_step']:>8.2f} {r['bytes_step']:>9.0f} "
              f"{r['migrated_per_rebuild']:>7.1f} {r['history_per_rebuild']:>7.0f} {r['rebuild_every']:>8.1f}")


def rebuild_terms(rows):
    """Rebuild traffic beyond a plain step, per rebuild: bytes per remote ghost (from the
    runs with remote ghosts), and the rebuild interval (steps)."""
    extra = [(r["bytes_rebuild"] - r["bytes_plain"]) / r["remote"] for r in rows if r["remote"] > 0]
    every = [r["rebuild_every"] for r in rows]
    return statistics.median(extra), statistics.median(every)


def serial_rate(m, phi):
    """R_dem [particle-steps/s]: the best serial run (the machine is shared: contention only
    slows a run down) of the largest measured N at the nearest measured phi. One rate for
    every N: the cache gain of small per-rank N (the serial rate at smaller N is printed)
    is left out, so the model shows the halo's cost alone and no superlinear speed-up."""
    near = min(abs(s["phi"] - phi) for s in m["serial"])
    s = max((s for s in m["serial"] if abs(abs(s["phi"] - phi) - near) < 1e-12), key=lambda s: s["atoms"])
    return max(s["rates"])


def model_time(n_rank, rate, messages, bytes_, p, lat, bw):
    t_comp = n_rank / rate
    t_halo = messages * lat + bytes_ / bw + (math.log2(p) * lat if p > 1 else 0.0)
    return t_comp, t_halo


def check_two_ranks(m, rows, lat_shm, bw_shm, allreduce_shm):
    """The cost model against the one real parallel run here (2 ranks on 2 cores)."""
    print("\nCost model at 2 ranks (2 cores, shared memory; the only rank count with real parallel speed here):")
    for r in rows:
        if r["ranks"] != 2:
            continue
        rate = max(next(s["rates"] for s in m["serial"]
                        if s["n_side"] == r["n_side"] and abs(s["phi"] - r["phi"]) < 1e-12))
        t_serial = 2 * r["owned"] / rate
        t_comp = r["owned"] / rate
        t_halo = r["msg_step"] * lat_shm + r["bytes_step"] / bw_shm + allreduce_shm
        t_meas = r["loop_s"] / r["steps"]
        print(f"  n_side {r['n_side']}: measured {t_meas * 1e3:.3f} ms/step, model {1e3 * (t_comp + t_halo):.3f} "
              f"(compute {1e3 * t_comp:.3f} + halo {1e3 * t_halo:.3f}); serial {1e3 * t_serial:.3f} ms/step; "
              f"speed-up measured {t_serial / t_meas:.2f}, model {t_serial / (t_comp + t_halo):.2f}")


def predict(args, m, rows, lat, bw, label):
    extra_per_ghost, every = rebuild_terms(rows)
    out = []
    for scene in sorted(glob.glob(os.path.join(ROOT, "reproduce/scenes/paper/*.toml"))):
        name = os.path.splitext(os.path.basename(scene))[0]
        d1 = info(args.build, scene, 1)
        n_total = d1["per_rank"]["particles_mean"]
        phi = float(re.search(r"^phi\s*=\s*(\S+)", open(scene).read(), re.M).group(1))
        cohesive = d1["ghost_range_d"] > 1.3 + 1e-9
        rate = serial_rate(m, phi)
        t1 = n_total / rate
        for p in P_PROFILE:
            dec = info(args.build, scene, p)
            if "error" in dec:
                out.append({"scene": name, "P": p, "grid": "", "error": dec["error"]})
                continue
            pr = dec["per_rank"]
            remote = relay_remote_ghosts(dec["grid"], dec["subdomain_d"], dec["ghost_range_d"],
                                         phi / (math.pi / 6))
            msgs = pr["messages_per_step"] + (rebuild_messages(dec["grid"]) - pr["messages_per_step"]) / every
            bytes_ = remote * (PLAIN_DOUBLES_PER_GHOST * 8 + extra_per_ghost / every)
            t_comp, t_halo = model_time(pr["particles_max"], rate, msgs, bytes_, p, lat, bw)
            t = t_comp + t_halo
            out.append({
                "scene": name, "P": p, "grid": "x".join(map(str, dec["grid"])), "phi": phi,
                "ghost_range_d": round(dec["ghost_range_d"], 4),
                "particles_total": round(n_total), "particles_max": round(pr["particles_max"]),
                "particles_mean": round(pr["particles_mean"]), "remote_ghosts": round(remote),
                "remote_ghosts_info": round(pr["ghosts_from_other_ranks"]),
                "messages_per_step": round(msgs, 3), "bytes_per_step": round(bytes_),
                "R_dem": f"{rate:.4g}", "R_dem_note": "serial, no cohesion (cohesive rate not measured)"
                if cohesive else "serial",
                "latency_s": f"{lat:.3g}", "bandwidth_Bps": f"{bw:.3g}", "interconnect": label,
                "t_compute_s": f"{t_comp:.4g}", "t_halo_s": f"{t_halo:.4g}", "t_step_s": f"{t:.4g}",
                "t_serial_s": f"{t1:.4g}", "speedup": round(t1 / t, 1), "efficiency": round(t1 / (p * t), 3),
                "halo_fraction": round(t_halo / t, 3),
            })
    return out


def print_prediction(pred, title):
    print(f"\n{title}")
    print(f"{'scene':<24} {'P':>5} {'grid':>8} {'N/rank max':>10} {'max/mean':>8} {'remote':>7} {'msg/st':>6} {'kB/st':>7} "
          f"{'t_comp ms':>9} {'t_halo ms':>9} {'t/step ms':>9} {'E':>6}")
    seen = set()
    for r in pred:
        key = (r.get("particles_total"), r.get("ghost_range_d"), r["P"])
        if "error" in r:
            print(f"{r['scene']:<24} {r['P']:>5} not possible: {r['error']}")
            continue
        if key in seen:  # the same DEM geometry as a scene above
            continue
        seen.add(key)
        print(f"{r['scene']:<24} {r['P']:>5} {r['grid']:>8} {r['particles_max']:>10} "
              f"{r['particles_max'] / r['particles_mean']:>8.3f} {r['remote_ghosts']:>7} "
              f"{r['messages_per_step']:>6.2f} {r['bytes_per_step'] / 1e3:>7.1f} {float(r['t_compute_s']) * 1e3:>9.3f} "
              f"{float(r['t_halo_s']) * 1e3:>9.3f} {float(r['t_step_s']) * 1e3:>9.3f} {r['efficiency']:>6.3f}")


def add_cluster_and_io_args(ap: argparse.ArgumentParser, csv_default: str) -> None:
    """The options every model of bench/mpi shares: the cluster's link, and where the
    measurements and the predictions go."""
    ap.add_argument("--latency", type=float, default=1.5e-6, help="cluster latency [s] (InfiniBand ~1-2 us)")
    ap.add_argument("--bandwidth", type=float, default=10e9, help="cluster bandwidth [B/s] (InfiniBand ~10 GB/s)")
    ap.add_argument("--measured", help="reuse the measurements of --save instead of running")
    ap.add_argument("--save", help="write the measurements (JSON)")
    ap.add_argument("--csv", default=csv_default)


def measurements(args, measure) -> dict:
    """The measurements of --measured, or measure(args) (written to --save when given)."""
    if args.measured:
        with open(args.measured) as f:
            return json.load(f)
    m = measure(args)
    if args.save:
        with open(args.save, "w") as f:
            json.dump(m, f, indent=1)
    return m


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--nside", type=int, nargs="+", default=[34, 46], help="n_side of the halo runs")
    ap.add_argument("--nside-rate", type=int, nargs="+", default=[22, 34, 46], help="n_side of the serial R_dem runs")
    ap.add_argument("--ranks", type=int, nargs="+", default=[1, 2, 4, 6, 8])
    ap.add_argument("--phi", type=float, default=0.3, help="phi of the halo runs")
    ap.add_argument("--phi-rate", type=float, nargs="+", default=[0.3, 0.1], help="phi of the serial R_dem runs")
    ap.add_argument("--blocks", type=int, default=4, help="timed blocks of 250 steps per halo run")
    ap.add_argument("--blocks-rate", type=int, default=2, help="timed blocks of 250 steps per serial run")
    ap.add_argument("--reps", type=int, default=3,
                    help="serial runs per (n_side, phi) for R_dem, and 2-rank runs (the best kept)")
    add_cluster_and_io_args(ap, os.path.join(HERE, "dem_model.csv"))
    args = ap.parse_args()
    m = measurements(args, measure)
    pp = m["pingpong"]
    lat_shm, bw_shm, ar_shm = pp["latency_s"], pp["bandwidth_Bps"], pp["allreduce_s"]
    print(f"\nping-pong here (shared memory, 2 ranks): latency {lat_shm * 1e6:.2f} us, bandwidth "
          f"{bw_shm / 1e9:.2f} GB/s, 1-double allreduce {ar_shm * 1e6:.2f} us")
    print("  half round trip per size:", ", ".join(f"{b} B {t * 1e6:.1f} us" for b, t in
                                               zip(pp["bytes"], pp["half_round_trip_s"])))
    print(f"load average (1, 5, 15 min) at the start {m['loadavg_start']}, at the end {m['loadavg_end']} (2 cores)")
    for s in m["serial"]:
        print(f"R_dem n_side {s['n_side']} ({s['atoms']} particles) phi {s['phi']}: best "
              f"{max(s['rates']):.3e} particle-steps/s of " + " ".join(f"{x:.3e}" for x in s["rates"]))
    rows = verify(args, m)
    print_verification(rows)
    extra, every = rebuild_terms(rows)
    print(f"\nrebuild traffic beyond a plain step: {extra:.0f} B per remote ghost per rebuild, "
          f"a rebuild every {every:.1f} steps (median over the runs)")
    check_two_ranks(m, rows, lat_shm, bw_shm, ar_shm)
    pred = predict(args, m, rows, args.latency, args.bandwidth, "assumed cluster (InfiniBand)")
    pred_shm = predict(args, m, rows, lat_shm, bw_shm, "measured here (shared memory)")
    print_prediction(pred, f"Paper profile, DEM part, assumed cluster interconnect: latency "
                           f"{args.latency * 1e6:.2g} us, {args.bandwidth / 1e9:.3g} GB/s, allreduce log2(P) latency "
                           f"(scenes with the same DEM geometry shown once)")
    print_prediction(pred_shm, "The same with the shared-memory latency / bandwidth measured here")
    fields = list(pred[0].keys())
    with open(args.csv, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields, extrasaction="ignore")
        w.writeheader()
        for r in pred + pred_shm:
            w.writerow(r)
    print(f"\nwrote {os.path.relpath(args.csv, ROOT)} ({len(pred) + len(pred_shm)} rows)")


if __name__ == "__main__":
    main()
