#!/usr/bin/env python3
"""reproduce/snapshot_autocorrelation.py: on built series of known lag-1 autocorrelation
(independent values, and an AR(1) series with r1 = 0.7) it finds them; on the committed quick
reference it finds the snapshots uncorrelated (the statement of reproduce/accuracy/README.md
section 1c: median r1 within 0.2 of zero).
    snapshot_autocorrelation_test.py SOURCE_DIR WORK_DIR"""
import json
import random
import re
import shutil
import subprocess
import sys
from pathlib import Path

src, work = Path(sys.argv[1]), Path(sys.argv[2])
tool = src / "reproduce" / "snapshot_autocorrelation.py"
shutil.rmtree(work, ignore_errors=True)
failures = []


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what)
    if not cond:
        failures.append(what)


def median_of(out):
    m = re.search(r"all runs: (\d+) bins, median ([-+0-9.]+)", out)
    return (int(m.group(1)), float(m.group(2))) if m else (0, float("nan"))


def fake_profile(name, rho, n_bins=40, n=200):
    """A profile output of one run whose bins hold AR(1) series p/(rho_s T) = 1 + e_t."""
    d = work / name
    (d / "analysis" / "r" / "mesh3").mkdir(parents=True)
    (d / "index.json").write_text(json.dumps({"runs": [{"name": "r", "snapshots_analysed": n,
                                                         "analysis": [{"mesh_d": 3.0, "dir": "analysis/r/mesh3"}]}]}))
    rng = random.Random(7)
    lines = ["# built by the test", "snapshot,run,time,i_phi,i_T,count,p,rho_s_T"]
    for b in range(n_bins):
        e = 0.0
        for t in range(n):
            e = rho * e + rng.gauss(0.0, 0.1)
            lines.append(f"{t},0,{t * 0.1:.3f},{b},0,50,{1.0 + e:.9f},1.0")
    (d / "analysis" / "r" / "mesh3" / "pressure_per_snapshot.csv").write_text("\n".join(lines) + "\n")
    return d


def run(d):
    r = subprocess.run([sys.executable, str(tool), str(d)], capture_output=True, text=True)
    print(r.stdout + r.stderr)
    return r


bins, med = median_of(run(fake_profile("independent", 0.0)).stdout)
check(bins == 40 and abs(med) < 0.05, f"independent snapshots: r1 near zero ({med:+.3f})")
bins, med = median_of(run(fake_profile("ar1", 0.7)).stdout)
check(bins == 40 and abs(med - 0.7) < 0.06, f"AR(1) snapshots with r1 = 0.7 found ({med:+.3f})")
r = run(src / "figures" / "reference" / "quick")
bins, med = median_of(r.stdout)
check(r.returncode == 0 and bins >= 10 and abs(med) < 0.2,
      f"quick reference: {bins} bins, median r1 {med:+.3f}, within 0.2 of zero")
r = run(work / "missing")
check(r.returncode == 2 and "index.json" in r.stderr, "a folder without index.json is refused naming the file")
print(f"{len(failures)} failures")
sys.exit(1 if failures else 0)
