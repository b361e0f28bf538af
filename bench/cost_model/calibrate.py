#!/usr/bin/env python3
"""Calibrate the run-cost model of `cgcm info` (solver/app/cost_model.hpp) on measured runs.

    bench/cost_model/calibrate.py INDEX_JSON [INDEX_JSON ...] [--check HEADER]

Reads every run's `cost` entry of a profile's index.json (reproduce/profile.py copies it from
the run's summary.json: wall time, steps, particles, the split of the wall time into DEM,
mapping, interpolation and gas, and the CPU time of the run's process where recorded, which
then replaces the wall time: the split is scaled by CPU / wall) and fits the model

    wall = overhead * (steps N t_dem(phi, cohesion) + (steps / n_c) (N t_couple + cells t_gas))

  t_dem     seconds per particle-step of the DEM, at the knots phi = 0.1 and 0.3 (the median
            over the non-cohesive runs at that <phi>; linear in phi between and beyond the
            knots, never below the lower knot's value), times `cohesion_factor` (the median of
            cohesive / non-cohesive at the same <phi>) when cohesion is on;
  t_couple  seconds per particle per gas step of mapping + interpolation (sum over runs of
            their time over the sum of N * gas steps);
  t_gas     seconds per gas cell per gas step of the gas solve (likewise);
  overhead  median ratio of the wall time to the summed split (snapshots, checkpoints, set-up).

It prints the coefficients as the C++ block of solver/app/cost_model.hpp. With --cgcm CGCM it
also prints, per run, `cgcm info`'s estimate against the measured wall time (the formula is
solver/app/cost_model.cpp's only) and exits 1 if one is off by more than --max-error. With
--check HEADER it exits 1 unless the header holds these coefficients (to the 3 significant
digits written there), so the header and the data it names cannot drift apart (ctest
reproduce.cost_model_calibration). Python standard library only.
"""
from __future__ import annotations

import argparse
import json
import re
import statistics
import subprocess
import sys
import tomllib
from pathlib import Path

KNOTS = (0.1, 0.3)


def runs_of(index_files: list[str]) -> list[dict]:
    out = []
    for f in index_files:
        index = json.loads(Path(f).read_text())
        for r in index["runs"]:
            c = r.get("cost") or {}
            if not c.get("cost_s") or not c.get("steps_run"):
                continue
            # the CPU time where recorded (a shared machine's wall time also counts the work
            # beside the run): the split's stopwatch times scaled by CPU / wall
            scale = c["cpu_s"] / c["wall_s"] if c.get("cpu_s") else 1.0
            out.append({"name": f"{index['profile']}/{r['name']}", "phi": r["case"]["phi_mean"],
                        "cohesive": r["case"]["cohesion"] != "off", "N": c["particles"], "steps": c["steps_run"],
                        "n_c": c["dem_steps_per_gas_step"], "cells": c["gas_cells"][0] * c["gas_cells"][1] * c["gas_cells"][2],
                        "wall": c["wall_s"] * scale, "clock": "cpu" if c.get("cpu_s") else "wall",
                        **{k: v * scale for k, v in c["cost_s"].items()},
                        "index_file": Path(f), "index": index, "entry": r})
    return out


def knot_of(phi: float) -> float | None:
    near = min(KNOTS, key=lambda k: abs(k - phi))
    return near if abs(near - phi) <= 0.02 else None


def fit(runs: list[dict]) -> dict:
    per_step = lambda r: r["dem"] / (r["steps"] * r["N"])
    t_dem = {}
    for k in KNOTS:
        vals = [per_step(r) for r in runs if not r["cohesive"] and knot_of(r["phi"]) == k]
        if not vals:
            raise SystemExit(f"no non-cohesive run at <phi> = {k}: cannot calibrate")
        t_dem[k] = statistics.median(vals)
    coh = [per_step(r) / t_dem[knot_of(r["phi"])] for r in runs if r["cohesive"] and knot_of(r["phi"]) is not None]
    gas_steps = lambda r: r["steps"] / r["n_c"]
    model = {
        "t_dem_phi_lo": t_dem[KNOTS[0]], "t_dem_phi_hi": t_dem[KNOTS[1]],
        "cohesion_factor": statistics.median(coh) if coh else 1.0,
        "t_couple": sum(r["mapping"] + r["interpolation"] for r in runs) / sum(r["N"] * gas_steps(r) for r in runs),
        "t_gas": sum(r["gas"] for r in runs) / sum(r["cells"] * gas_steps(r) for r in runs),
    }
    model["overhead"] = statistics.median(r["wall"] / (r["dem"] + r["mapping"] + r["interpolation"] + r["gas"])
                                          for r in runs)
    return model


def cgcm_estimate(cgcm: str, index_file: Path, index: dict, run: dict) -> float:
    """cgcm info's estimated wall time per step [s] of a run of the index: its scene, the
    --set overrides of its profile and the coupling interval it ran with (recorded in its cost
    entry: the default interval is a count of DEM steps and has changed with the default DEM
    step), so that the estimate prices the steps that were measured (the formula lives in
    solver/app/cost_model.cpp only)."""
    base = index_file.parent
    with open(base / index["profile_file"], "rb") as f:
        prof = tomllib.load(f)
    sets = next(r.get("set", []) for r in prof["run"] if r["name"] == run["name"])
    cmd = [cgcm, "info", str(base / run["info"]["scene"]["file"]), "--json"]
    for x in sets:
        cmd += ["--set", x]
    if run.get("cost", {}).get("dem_steps_per_gas_step", 0) > 0:
        cmd += ["--set", f"gas.coupling_interval={run['cost']['dem_steps_per_gas_step']}"]
    r = subprocess.run(cmd, capture_output=True, text=True, check=True)
    j = json.loads(r.stdout)["run"]
    return j["estimate"]["wall_s"] / j["steps"]


KEYS = ("t_dem_phi_lo", "t_dem_phi_hi", "cohesion_factor", "t_couple", "t_gas", "overhead")


def header_block(model: dict) -> str:
    return "\n".join(f"  double {k} = {model[k]:.3g};" for k in KEYS)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("index", nargs="+")
    ap.add_argument("--check", metavar="HEADER", help="exit 1 unless HEADER holds these coefficients")
    ap.add_argument("--cgcm", help="also compare this cgcm's estimate (cgcm info) with each run's wall time")
    ap.add_argument("--max-error", type=float, default=0.3,
                    help="with --cgcm: exit 1 if an estimate is off by more than this fraction (default 0.3)")
    ap.add_argument("--deviation", action="append", default=[], metavar="RUN",
                    help="with --cgcm: a run known to lie beyond --max-error (documented deviation); exit 1 "
                         "if it no longer does, so the list stays current")
    a = ap.parse_args()
    runs = runs_of(a.index)
    model = fit(runs)
    print(header_block(model))
    rc = 0
    if a.cgcm:
        print(f"\n{'run':<36} {'phi':>5} {'coh':>4} {'measured s':>11} {'clock':>5} {'cgcm info s':>12} {'ratio':>6}")
        worst, bad = 0.0, []
        for r in runs:
            p = cgcm_estimate(a.cgcm, r["index_file"], r["index"], r["entry"]) * r["steps"]
            err = abs(p / r["wall"] - 1)
            listed = r["name"] in a.deviation
            if listed != (err > a.max_error):
                bad.append(f"{r['name']}: {err:.2f} {'(listed as a deviation, now within)' if listed else ''}")
            if not listed:
                worst = max(worst, err)
            print(f"{r['name']:<36} {r['phi']:5.2f} {'yes' if r['cohesive'] else 'no':>4} {r['wall']:11.1f} {r['clock']:>5} {p:12.1f} "
                  f"{p / r['wall']:6.2f}{'  (documented deviation)' if listed else ''}")
        print(f"largest |estimate/measured - 1| of the runs not listed: {worst:.2f} (allowed {a.max_error})")
        unknown = set(a.deviation) - {r["name"] for r in runs}
        if bad or unknown:
            print("estimate check failed:\n  " + "\n  ".join(bad + [f"{u}: no such run" for u in unknown]), file=sys.stderr)
            rc = 1
    if a.check:
        text = Path(a.check).read_text()
        bad = []
        for k in KEYS:
            m = re.search(rf"double {k} = ([0-9.eE+-]+);", text)
            if not m or f"{float(m.group(1)):.3g}" != f"{model[k]:.3g}":
                bad.append(f"{k}: header {m.group(1) if m else 'missing'}, data {model[k]:.3g}")
        if bad:
            print(f"{a.check} does not hold the coefficients of these data:\n  " + "\n  ".join(bad), file=sys.stderr)
            return 1
        print(f"{a.check} holds these coefficients")
    return rc


if __name__ == "__main__":
    sys.exit(main())
