#!/usr/bin/env python3
"""What one accuracy knob saves on the states of a finished profile, two settings alternated.

    bench/knob_cost.py INDEX_JSON --cgcm BUILD/cgcm --a KEY=VALUE[,KEY=VALUE] --b KEY=VALUE[,...]
                       [--tau 0.5] [--reps 3] [--only a,b] [--out DIR]

Each run of the profile (INDEX_JSON, e.g. reproduce/output/quick/index.json) continues from
its final checkpoint (`cgcm run --start-from`: its particles, springs from zero, fresh gas)
for TAU tau_p^St of simulated time, with the run's own `set` overrides plus setting A, then
plus setting B, REPS times in turn. Each segment is timed by the CPU time of its process (what
other work on a shared machine inflates least). Prints per run the median CPU seconds of each
setting, the median ratio B/A of the alternated pairs, and the steps each took: the same
simulated time, so a knob that changes the step (time_step.safety) is priced per tau_p^St,
not per step. Its accuracy is a separate measurement (reproduce/compare_profiles.py on two
whole profiles): this script prices it. Python standard library only."""
from __future__ import annotations

import argparse
import importlib.util
import json
import statistics
import sys
import tempfile
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
_spec = importlib.util.spec_from_file_location("cgcm_profile", ROOT / "reproduce" / "profile.py")
profile = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(profile)


def segment(cgcm: str, scene: Path, sets: list[str], tau: float, ck: Path, out: Path) -> tuple[float, int]:
    """CPU seconds and DEM steps of one segment."""
    cmd = [cgcm, "run", str(scene)]
    for x in sets:
        cmd += ["--set", x]
    cmd += ["--set", f"run.duration={tau}", "--set", f"run.snapshot_interval={tau}", "--set", "run.vtk=false",
            "--out", str(out), "--force", "--quiet", "--start-from", str(ck)]
    with open(out.with_suffix(".log"), "w") as log:
        rc, cpu = profile.run_with_cpu_time(cmd, log)
    if rc != 0:
        sys.exit(f"knob_cost: cgcm run exited {rc} (log {out.with_suffix('.log')})")
    return cpu, json.loads((out / "summary.json").read_text())["steps"]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("index")
    ap.add_argument("--cgcm", required=True)
    ap.add_argument("--a", required=True, help="setting A: comma-separated KEY=VALUE overrides (cgcm run --set)")
    ap.add_argument("--b", required=True, help="setting B: the same for the other setting")
    ap.add_argument("--tau", type=float, default=0.5, help="segment length in tau_p^St (default 0.5)")
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--only", help="comma-separated run names")
    ap.add_argument("--out", help="folder for the segments (default: a temporary one)")
    a = ap.parse_args()
    index_file = Path(a.index).resolve()
    base = index_file.parent
    index = json.loads(index_file.read_text())
    with open(base / index["profile_file"], "rb") as f:
        prof = tomllib.load(f)
    own = {r["name"]: r.get("set", []) for r in prof["run"]}
    settings = {"A": a.a.split(","), "B": a.b.split(",")}
    wanted = set(a.only.split(",")) if a.only else None
    out = Path(a.out or tempfile.mkdtemp(prefix="knob_cost."))
    out.mkdir(parents=True, exist_ok=True)
    print(f"A: {a.a}   B: {a.b}   segments of {a.tau} tau_p^St, {a.reps} alternated repetitions, CPU time")
    print(f"{'run':<24} {'A [CPU-s]':>10} {'B [CPU-s]':>10} {'B/A':>7} {'steps A':>9} {'steps B':>9}")
    for r in index["runs"]:
        if wanted is not None and r["name"] not in wanted:
            continue
        ck = base / r["run_dir"] / "checkpoint.h5"
        if not ck.is_file():
            print(f"{r['name']:<24} no {ck}, left out")
            continue
        scene = base / r["info"]["scene"]["file"]
        cpu, steps = {"A": [], "B": []}, {}
        for rep in range(a.reps):
            for label in ("A", "B"):
                c, n = segment(a.cgcm, scene, own.get(r["name"], []) + settings[label], a.tau, ck,
                               out / f"{r['name']}.{label}.{rep}")
                cpu[label].append(c)
                steps[label] = n
        ratio = statistics.median(b / x for b, x in zip(cpu["B"], cpu["A"]))
        print(f"{r['name']:<24} {statistics.median(cpu['A']):10.2f} {statistics.median(cpu['B']):10.2f} {ratio:7.3f} "
              f"{steps['A']:9d} {steps['B']:9d}", flush=True)
    print(f"(medians; folders: {out})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
