#!/usr/bin/env python3
"""Measure the cost of each run of a profile in its statistically steady state: a short
segment of every run, started from its final checkpoint (`cgcm run --start-from`), timed by
the CPU time of its process (robust to other work on a shared machine), one at a time.

    bench/cost_model/measure.py INDEX_JSON --cgcm BUILD/cgcm --out DIR [--tau 0.5] [--only a,b]

Writes DIR/index.json: the source index's runs (case, info) with the segment's `cost` entry
(reproduce/profile.py's format, cpu_s included), every path relative to DIR, so that
bench/cost_model/calibrate.py DIR/index.json fits the cost model on it. A run that starts
from rest spends its first τ_p^St in a transient that costs otherwise (a dilute lattice, or
a cohesive clump forming): the segments measure what the sampling part of a run costs.
Python standard library only.
"""
from __future__ import annotations

import argparse
import importlib.util
import json
import os
import sys
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent.parent
_spec = importlib.util.spec_from_file_location("cgcm_profile", ROOT / "reproduce" / "profile.py")
profile = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(profile)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("index")
    ap.add_argument("--cgcm", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--tau", type=float, default=0.5, help="segment length in tau_p^St (default 0.5)")
    ap.add_argument("--only", help="comma-separated run names")
    a = ap.parse_args()
    index_file = Path(a.index).resolve()
    base, out = index_file.parent, Path(a.out).resolve()
    index = json.loads(index_file.read_text())
    with open(base / index["profile_file"], "rb") as f:
        prof = tomllib.load(f)
    sets = {r["name"]: r.get("set", []) for r in prof["run"]}
    wanted = set(a.only.split(",")) if a.only else None
    result = {"profile": f"{index['profile']}-segments",
              "profile_file": os.path.relpath(base / index["profile_file"], out),
              "note": f"segments of {a.tau} tau_p^St from each run's final checkpoint (bench/cost_model/measure.py)",
              "runs": []}
    (out / "runs").mkdir(parents=True, exist_ok=True)
    for r in index["runs"]:
        if wanted is not None and r["name"] not in wanted:
            continue
        ck = base / r["run_dir"] / "checkpoint.h5"
        if not ck.is_file():
            print(f"  {r['name']}: no {ck}, left out")
            continue
        scene = base / r["info"]["scene"]["file"]
        run_dir = out / "runs" / r["name"]
        cmd = [a.cgcm, "run", str(scene)]
        for x in sets.get(r["name"], []):
            cmd += ["--set", x]
        cmd += ["--set", f"run.duration={a.tau}", "--set", f"run.snapshot_interval={a.tau}",
                "--out", str(run_dir), "--force", "--quiet", "--start-from", str(ck)]
        with open(out / "runs" / f"{r['name']}.log", "w") as log:
            rc, cpu = profile.run_with_cpu_time(cmd, log)
        if rc != 0:
            print(f"  {r['name']}: cgcm run exited {rc} (log {out / 'runs' / (r['name'] + '.log')})", file=sys.stderr)
            return 1
        (out / "runs" / f"{r['name']}.wall.json").write_text(json.dumps({"invocations": [
            {"cmd": "--force", "wall_s": 0.0, "cpu_s": cpu, "rc": 0}]}))
        cost = profile.cost_entry(run_dir)
        info = dict(r["info"])
        info["scene"] = {**info["scene"], "file": os.path.relpath(scene, out)}
        result["runs"].append({"name": r["name"], "case": r["case"], "info": info, "cost": cost})
        print(f"  {r['name']:<24} {cost['steps_run']:>7} steps  cpu {cpu:7.1f} s  wall {cost['wall_s']:7.1f} s  "
              f"{cost['particles'] * cost['steps_run'] / cpu:.3g} particle-steps per CPU-s", flush=True)
    (out / "index.json").write_text(json.dumps(result, indent=1))
    print(f"  {out / 'index.json'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
