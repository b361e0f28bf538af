#!/usr/bin/env python3
"""Side-by-side throughput of cgcm's DEM and LIGGGHTS 3.8 on the same periodic granular gas.

Runs bench/liggghts/gas.in with `liggghts` and the same scene with build/bench/programs/dem_gas_scene,
alternating the two codes run by run (the machine is shared and noisy), and reports the
median particle-steps/s of each, their ratio, and the peak resident memory (/usr/bin/time).
LIGGGHTS is installed by `apt-get install -y liggghts`; on Debian 12 that removes
libvtk9-dev and python3-vtk9 (a python3-paraview conflict): reinstall them afterwards with
`apt-get install -y libvtk9-dev python3-vtk9` or cgcm no longer configures.

usage: compare.py BUILD_DIR [--phi 0.1 0.3 0.5] [--nside 22 34 46] [--reps 3] [--blocks 4]
                  [--liggghts-chroot ROOT] [--ranks 1 2]

Chroot mode and rank scaling. With --liggghts-chroot ROOT, LIGGGHTS runs through
bench/liggghts/chroot.sh inside a Debian 12 chroot that has it (build it once, as root, with
`FRESH_ROOT=/tmp/cgcm-liggghts-root FRESH_EXTRA_PKGS="liggghts" ../shared/tools/fresh-machine/fresh-chroot.sh`),
so the host keeps libvtk9-dev; the work folder and this folder are bound in at their own paths.
With --ranks R..., each code runs at each rank count: LIGGGHTS as
`mpirun --allow-run-as-root -np R --bind-to core liggghts ...` (in the chroot when one is given),
cgcm as `mpiexec -n R --bind-to core dem_gas_scene ...` with OMPI_ALLOW_RUN_AS_ROOT=1,
OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 and OMPI_MCA_rmaps_base_oversubscribe=1, as bench/mpi_scaling.sh
runs it (at R = 1 that is the serial System, no halo). The codes alternate run by run and the
order flips every repetition. Noted with every run: the 1-minute load average before it and the
share of the cores that other processes kept busy during it ("others": /proc/stat less the
run's own CPU; pause long background jobs first, and distrust runs with others above ~0.1).
It prints, per rank count, the medians, the cgcm / LIGGGHTS ratio and peak RSS (the largest
single process), then each code's speedup median(R) / median(first R), and the per-run values.
Without --ranks the runs and the table are as before (serial cgcm, `liggghts` with no mpirun).
"""
import argparse
import os
import re
import resource
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
D = 75e-6


MPI_ENV = {"OMPI_ALLOW_RUN_AS_ROOT": "1", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM": "1",
           "OMPI_MCA_rmaps_base_oversubscribe": "1"}  # as bench/mpi_scaling.sh


def cpu_busy():
    """Busy CPU seconds of the whole machine so far (/proc/stat), and the CPU count."""
    with open("/proc/stat") as f:
        v = [int(x) for x in f.readline().split()[1:]]
    return (sum(v) - v[3] - v[4]) / os.sysconf("SC_CLK_TCK"), os.cpu_count()


def timed(cmd, cwd, procs=1, env=None, others=None):
    """Run cmd under /usr/bin/time; its 'Loop time' values and peak RSS (kB). With a list as others,
    append the share of the machine's cores that other processes kept busy during the run."""
    b0, c0, t0 = cpu_busy()[0], resource.getrusage(resource.RUSAGE_CHILDREN), time.monotonic()
    out = subprocess.run(["/usr/bin/time", "-f", "MAXRSS %M"] + cmd, cwd=cwd, capture_output=True, text=True,
                         env=None if env is None else {**os.environ, **env})
    text = out.stdout + out.stderr
    if out.returncode != 0:
        sys.exit(f"failed: {' '.join(cmd)}\n{text[-2000:]}")
    loops = [float(x) for x in re.findall(rf"Loop time of ([0-9.eE+-]+) on {procs} procs", text)]
    if not loops:
        sys.exit(f"no 'Loop time of ... on {procs} procs' in the output of {' '.join(cmd)}\n{text[-2000:]}")
    rss = int(re.search(r"MAXRSS (\d+)", text).group(1))
    if others is not None:
        b1, ncpu = cpu_busy()
        c1, wall = resource.getrusage(resource.RUSAGE_CHILDREN), time.monotonic() - t0
        own = (c1.ru_utime + c1.ru_stime) - (c0.ru_utime + c0.ru_stime)
        others.append(max(0.0, (b1 - b0) - own) / (wall * ncpu))
    return loops, rss


def load1():
    with open("/proc/loadavg") as f:
        return float(f.read().split()[0])


def scaling(a, cgcm, work):
    """--ranks: both codes at each rank count, alternated run by run; medians, ratios, speedups."""
    gas = os.path.join(HERE, "gas.in")
    prefix = []
    if a.liggghts_chroot:
        prefix = [os.path.join(HERE, "chroot.sh"), "-C", a.liggghts_chroot, "-b", work, "-b", HERE, "--"]
    med = statistics.median
    for phi in a.phi:
        for ns in a.nside:
            steps = 250 * a.blocks
            n = ns ** 3
            rate = {(c, r): [] for c in ("cgcm", "LIGGGHTS") for r in a.ranks}
            rss = {(c, r): 0 for c in ("cgcm", "LIGGGHTS") for r in a.ranks}
            log = []
            for rep in range(a.reps):
                runs = [(c, r) for r in a.ranks for c in ("cgcm", "LIGGGHTS")]
                for c, r in (runs if rep % 2 == 0 else runs[::-1]):
                    ld, oth = load1(), []
                    if c == "cgcm":
                        cmd = ["mpiexec", "-n", str(r), "--bind-to", "core", cgcm,
                               str(ns), str(phi), str(a.dt), str(a.skin), str(a.blocks)]
                        loops, m = timed(cmd, work, r, MPI_ENV, oth)
                        x = n * steps / sum(loops)
                    else:
                        cmd = prefix + ["mpirun", "--allow-run-as-root", "-np", str(r), "--bind-to", "core",
                                        "liggghts", "-in", gas, "-echo", "none", "-log", "none",
                                        "-var", "ns", str(ns), "-var", "phi", str(phi), "-var", "dt", str(a.dt),
                                        "-var", "skin", str(a.skin), "-var", "nblocks", str(a.blocks)]
                        loops, m = timed(cmd, work, r, MPI_ENV, oth)
                        x = n * steps / sum(loops[1:])  # loops[0] is the untimed warm-up run
                    rate[c, r].append(x)
                    rss[c, r] = max(rss[c, r], m)
                    log.append(f"{c} {r}r {x:.3e} (load {ld:.2f}, others {oth[0]:.2f})")
                    print(f"      rep {rep + 1} {c:8s} {r} rank{'s' if r > 1 else ' '}: {x:.3e} particle-steps/s"
                          f"  (load before {ld:.2f}; others kept {oth[0]:.2f} of the cores busy)", flush=True)
            print(f"phi {phi:.1f}  N {n}  ({a.reps} reps, {steps} timed steps; LIGGGHTS "
                  f"{'in chroot ' + a.liggghts_chroot if a.liggghts_chroot else 'on the host'})")
            print(f"{'ranks':>5} {'cgcm p-steps/s':>15} {'LIGGGHTS':>12} {'ratio':>6} {'RSS cgcm MB':>11} "
                  f"{'RSS LIGGGHTS MB':>15}")
            for r in a.ranks:
                mo, mt = med(rate["cgcm", r]), med(rate["LIGGGHTS", r])
                print(f"{r:5d} {mo:15.3e} {mt:12.3e} {mo / mt:6.2f} {rss['cgcm', r] / 1024:11.1f} "
                      f"{rss['LIGGGHTS', r] / 1024:15.1f}")
            r0 = a.ranks[0]
            for r in a.ranks[1:]:
                for c in ("cgcm", "LIGGGHTS"):
                    per = " ".join(f"{y / x:.2f}" for x, y in zip(rate[c, r0], rate[c, r]))
                    print(f"speedup {c:8s} {r} / {r0} ranks: {med(rate[c, r]) / med(rate[c, r0]):.2f} "
                          f"(medians; per repetition {per})")
            for c in ("cgcm", "LIGGGHTS"):
                for r in a.ranks:
                    print(f"      runs {c} {r} rank(s), in order: " + ", ".join(f"{x:.3e}" for x in rate[c, r]))
            print("      sequence: " + "; ".join(log), flush=True)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("build")
    ap.add_argument("--phi", type=float, nargs="+", default=[0.1, 0.3, 0.5])
    ap.add_argument("--nside", type=int, nargs="+", default=[22, 34, 46])
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--blocks", type=int, default=4)
    ap.add_argument("--dt", type=float, default=7.52e-7)  # cgcm's recommended step at 1 m/s
    ap.add_argument("--skin", type=float, default=0.3 * D)
    ap.add_argument("--liggghts-chroot", metavar="ROOT",
                    help="run LIGGGHTS through bench/liggghts/chroot.sh in this chroot")
    ap.add_argument("--ranks", type=int, nargs="+",
                    help="run both codes under MPI at these rank counts (see the docstring)")
    a = ap.parse_args()
    cgcm = os.path.join(os.path.abspath(a.build), "bench", "programs", "dem_gas_scene")
    work = tempfile.mkdtemp(prefix="dem-vs-liggghts-")
    if a.liggghts_chroot:
        a.liggghts_chroot = os.path.abspath(a.liggghts_chroot)
    if a.ranks:
        return scaling(a, cgcm, work)
    prefix = []
    if a.liggghts_chroot:
        prefix = [os.path.join(HERE, "chroot.sh"), "-C", a.liggghts_chroot, "-b", work, "-b", HERE, "--"]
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
                loops, rss = timed(prefix + ["liggghts", "-in", os.path.join(HERE, "gas.in"),
                                    "-echo", "none", "-log", "none",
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
