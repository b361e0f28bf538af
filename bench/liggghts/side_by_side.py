#!/usr/bin/env python3
"""cgcm and LIGGGHTS 3.8 stepping the same start state, through `cgcm run`, the way a user runs it.

The scene's start is built once by cgcm (`cgcm run` for a few steps) and written out by
BUILD/bench/programs/checkpoint_particles as a cgcm particle list (CSV, 17 digits) and a
LIGGGHTS data file: positions and velocities, no spins, no history. From that one state run,
alternated run by run (the order flips every repetition):
  cgcm        the scene started from the particle list ([initial] kind = "file");
  VARIANT     the same with extra --set assignments (--variant NAME KEY=VALUE ...), e.g. cohesion;
  LIGGGHTS    bench/liggghts/from_data.in (pair gran hertz tangential history, nve/sphere, the
              same dt, skin 0.3 d and number of steps), when a LIGGGHTS is at hand: `liggghts` on
              PATH, or --liggghts-chroot ROOT (bench/liggghts/chroot.sh).
Per run: the stepping rate (cgcm: summary.json's particle_steps_per_s; LIGGGHTS: the "Loop time"
of its timed steps), the whole-process CPU rate (N steps / (user + sys), which sharing the cores
does not change, while sharing the caches does), peak RSS (/usr/bin/time), and the translational
kinetic energy at the end (the codes step the same physics: it agrees to within a per cent over
a thousand steps of a chaotic packing). Medians and ratios at the end. Pause long background
jobs first. The scene must be frictional and rotating Hertz-Mindlin without gas or gravity with
the material of from_data.in (d = 75 um, rho 1500, Y 1e6, nu 0.42, e 0.9, mu 0.5).

usage: side_by_side.py BUILD SCENE [--set KEY=VALUE ...] [--variant NAME KEY=VALUE ...]
                       [--reps 3] [--duration 1e-3] [--liggghts-chroot ROOT] [--label TEXT]
"""
import argparse
import json
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))


def run(cmd, **kw):
    out = subprocess.run(["/usr/bin/time", "-f", "TIME %U %S %M"] + cmd, capture_output=True, text=True, **kw)
    text = out.stdout + out.stderr
    if out.returncode != 0:
        sys.exit(f"failed: {' '.join(cmd)}\n{text[-2000:]}")
    u, s, m = re.search(r"TIME ([0-9.]+) ([0-9.]+) (\d+)", text).groups()
    return text, float(u) + float(s), int(m)


def file_scene(scene, out):
    """The scene with its [initial] table replaced by a start from start.csv."""
    text = open(scene).read()
    text, n = re.subn(r"\[initial\]\n(?:[^\[\n][^\n]*\n|\n)*", '[initial]\nkind = "file"\nfile = "start.csv"\n\n', text)
    if n != 1:
        sys.exit(f"{scene}: no [initial] table")
    path = os.path.join(out, "file.toml")
    open(path, "w").write(text)
    return path


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("build")
    ap.add_argument("scene")
    ap.add_argument("--set", action="append", default=[], dest="sets", help="cgcm --set for every cgcm run")
    ap.add_argument("--variant", action="append", nargs="+", default=[], metavar=("NAME", "KEY=VALUE"))
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--duration", default="1e-3", help="simulated time of each run [s]")
    ap.add_argument("--liggghts-chroot", metavar="ROOT")
    ap.add_argument("--label", default="")
    a = ap.parse_args()
    cgcm = os.path.join(os.path.abspath(a.build), "cgcm")
    export = os.path.join(os.path.abspath(a.build), "bench", "programs", "checkpoint_particles")
    if not os.access(export, os.X_OK):
        sys.exit(f"build {export} first (cmake --build {a.build} --target checkpoint_particles)")
    liggghts = None
    if a.liggghts_chroot:
        liggghts = [os.path.join(HERE, "chroot.sh"), "-C", os.path.abspath(a.liggghts_chroot)]
    elif shutil.which("liggghts"):
        liggghts = []
    out = tempfile.mkdtemp(prefix="cgcm-side-by-side-")
    try:
        sets = [x for kv in a.sets for x in ("--set", kv)]
        run([cgcm, "run", a.scene, "--out", f"{out}/start", "--quiet", "--set", "run.duration=1e-5"] + sets)
        run([export, f"{out}/start/checkpoint.h5", f"{out}/start.csv", f"{out}/start.data"])
        scene = file_scene(a.scene, out)
        n = sum(1 for line in open(f"{out}/start.csv") if line[:1].isdigit() or line[:1] == "-")
        # dt, skin and the number of steps from one short run; LIGGGHTS takes the same
        run([cgcm, "run", scene, "--out", f"{out}/probe", "--quiet", "--set", f"run.duration={a.duration}"] + sets)
        probe = json.load(open(f"{out}/probe/summary.json"))
        dt, steps, skin = probe["dt"], probe["steps"], probe["skin_m"]
        variants = [("cgcm", [])] + [(v[0], [x for kv in v[1:] for x in ("--set", kv)]) for v in a.variant]
        names = [v[0] for v in variants] + (["LIGGGHTS"] if liggghts is not None else [])
        print(f"{a.label or os.path.basename(a.scene)}: {n} particles, {steps} steps of dt = {dt!r} s, skin {skin:.3g} m; "
              f"runs: {' '.join(names)}", flush=True)
        rows = {v: [] for v in names}
        for rep in range(a.reps):
            for v in (names if rep % 2 == 0 else names[::-1]):
                if v == "LIGGGHTS":
                    text, cpu, rss = run(liggghts + (["-b", out, "-b", HERE, "--"] if a.liggghts_chroot else []) +
                                         ["liggghts", "-in", os.path.join(HERE, "from_data.in"), "-echo", "none",
                                          "-log", "none", "-var", "data", f"{out}/start.data", "-var", "dt", repr(dt),
                                          "-var", "skin", repr(skin), "-var", "steps", str(steps - 1)])
                    loop = float(re.findall(r"Loop time of ([0-9.eE+-]+) on 1 procs", text)[-1])
                    ke = float(re.findall(rf"^\s+{steps}\s+{n}\s+(\S+)", text, re.M)[-1])
                    rows[v].append((n * (steps - 1) / loop, n * steps / cpu, rss, ke))
                else:
                    extra = dict(variants)[v]
                    _, cpu, rss = run([cgcm, "run", scene, "--out", f"{out}/{v}", "--force", "--quiet",
                                       "--set", f"run.duration={a.duration}"] + sets + extra)
                    s = json.load(open(f"{out}/{v}/summary.json"))
                    rows[v].append((s["particle_steps_per_s"], s["particles"] * s["steps"] / cpu, rss,
                                    s["budget_final"]["kinetic_translational_J"]))
                r = rows[v][-1]
                print(f"  rep {rep + 1} {v:9s}: {r[0]:.3e} particle-steps/s stepping, {r[1]:.3e} per CPU-s, "
                      f"peak RSS {r[2] / 1024:.1f} MB, KE {r[3]:.6e} J", flush=True)
        med = {v: [statistics.median(r[k] for r in rows[v]) for k in range(4)] for v in names}
        for v in names:
            m = med[v]
            print(f"median {v:9s}: {m[0]:.3e} particle-steps/s stepping, {m[1]:.3e} per CPU-s, "
                  f"peak RSS {m[2] / 1024:.1f} MB, final KE {m[3]:.6e} J")
        for v in names[1:]:
            if v == "LIGGGHTS":
                continue
            per = " ".join(f"{x[0] / y[0]:.2f}" for x, y in zip(rows["cgcm"], rows[v]))
            print(f"{v} costs {med['cgcm'][0] / med[v][0]:.2f}x the plain cgcm run (per repetition: {per})")
        if "LIGGGHTS" in rows:
            c, t = med["cgcm"], med["LIGGGHTS"]
            per = " ".join(f"{x[0] / y[0]:.2f}" for x, y in zip(rows["cgcm"], rows["LIGGGHTS"]))
            print(f"cgcm / LIGGGHTS: {c[0] / t[0]:.2f} stepping (per repetition: {per}), {c[1] / t[1]:.2f} per CPU-s, "
                  f"peak RSS {c[2] / t[2]:.2f}x; final KE differs by {c[3] / t[3] - 1:+.2%}")
    finally:
        shutil.rmtree(out, ignore_errors=True)


if __name__ == "__main__":
    main()
