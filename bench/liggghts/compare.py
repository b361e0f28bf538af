#!/usr/bin/env python3
"""Side-by-side throughput of cgcm's DEM and LIGGGHTS 3.8 on the same periodic granular gas.

Runs bench/liggghts/gas.in with `liggghts` and the same scene with build/bench/programs/dem_gas_scene,
alternating the two codes run by run (the machine is shared and noisy), and reports the
median particle-steps/s of each, their ratio, and the peak resident memory (/usr/bin/time).
LIGGGHTS is installed by `apt-get install -y liggghts`; on Debian 12 that removes
libvtk9-dev and python3-vtk9 (a python3-paraview conflict): reinstall them afterwards with
`apt-get install -y libvtk9-dev python3-vtk9` or cgcm no longer configures.

usage: compare.py BUILD_DIR [--phi 0.1 0.3 0.5] [--nside 22 34 46] [--reps 3] [--blocks 4]
"""
import argparse
import os
import re
import statistics
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
D = 75e-6


def timed(cmd, cwd):
    out = subprocess.run(["/usr/bin/time", "-f", "MAXRSS %M"] + cmd, cwd=cwd, capture_output=True, text=True)
    text = out.stdout + out.stderr
    if out.returncode != 0:
        sys.exit(f"failed: {' '.join(cmd)}\n{text[-2000:]}")
    loops = [float(x) for x in re.findall(r"Loop time of ([0-9.eE+-]+) on 1 procs", text)]
    rss = int(re.search(r"MAXRSS (\d+)", text).group(1))
    return loops, rss


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("build")
    ap.add_argument("--phi", type=float, nargs="+", default=[0.1, 0.3, 0.5])
    ap.add_argument("--nside", type=int, nargs="+", default=[22, 34, 46])
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--blocks", type=int, default=4)
    ap.add_argument("--dt", type=float, default=7.52e-7)  # cgcm's recommended step at 1 m/s
    ap.add_argument("--skin", type=float, default=0.3 * D)
    a = ap.parse_args()
    cgcm = os.path.join(os.path.abspath(a.build), "bench", "programs", "dem_gas_scene")
    work = tempfile.mkdtemp(prefix="dem-vs-liggghts-")
    print(f"{'phi':>4} {'N':>7} {'cgcm p-steps/s':>15} {'LIGGGHTS':>12} {'ratio':>6} {'RSS cgcm MB':>11} {'RSS LIGGGHTS MB':>15}")
    for phi in a.phi:
        for ns in a.nside:
            steps = 250 * a.blocks
            n = ns ** 3
            ours, theirs, rss_ours, rss_theirs = [], [], 0, 0
            for _ in range(a.reps):
                loops, rss = timed([cgcm, str(ns), str(phi), str(a.dt), str(a.skin), str(a.blocks)], work)
                ours.append(n * steps / sum(loops))
                rss_ours = max(rss_ours, rss)
                loops, rss = timed(["liggghts", "-in", os.path.join(HERE, "gas.in"), "-echo", "none", "-log", "none",
                                    "-var", "ns", str(ns), "-var", "phi", str(phi), "-var", "dt", str(a.dt),
                                    "-var", "skin", str(a.skin), "-var", "nblocks", str(a.blocks)], work)
                theirs.append(n * steps / sum(loops[1:]))  # loops[0] is the untimed warm-up run
                rss_theirs = max(rss_theirs, rss)
            mo, mt = statistics.median(ours), statistics.median(theirs)
            print(f"{phi:4.1f} {n:7d} {mo:15.3e} {mt:12.3e} {mo / mt:6.2f} {rss_ours / 1024:11.1f} {rss_theirs / 1024:15.1f}",
                  flush=True)
            pairs = ", ".join(f"{o:.2e}/{t:.2e}" for o, t in zip(ours, theirs))
            print(f"      runs (cgcm/LIGGGHTS, in order): {pairs}", flush=True)


if __name__ == "__main__":
    main()
