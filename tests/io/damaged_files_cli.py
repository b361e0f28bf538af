#!/usr/bin/python3
"""Damaged HDF5 files given to the real binaries (standard library only).

usage: damaged_files_cli.py CGCM CGCM_ANALYZE SCENE WORK_DIR

A tiny run of SCENE, then
  (a) one of its snapshots truncated or with a byte flipped, analysed by cgcm-analyze: a
      non-zero exit status (no signal) and one line of output naming the damaged snapshot
      (no HDF5 diagnostics), or, for a flip that lands in unused bytes, tables identical
      to those of the clean run;
  (b) its checkpoint.h5 truncated or with a byte flipped, given to cgcm run --resume:
      exit status 2, one line naming the checkpoint, and every other file of the run
      directory unchanged (names and contents). A flip in unused bytes would resume; none
      of the flips chosen here is in unused bytes, and the test says so if one were.
Finally the clean checkpoint is put back and --resume succeeds: the directory was intact.
"""
import hashlib
import os
import shutil
import subprocess
import sys

failures = []


def check(ok, what):
    print(("ok     " if ok else "FAILED ") + what)
    if not ok:
        failures.append(what)


def run(cmd):
    p = subprocess.run(cmd, capture_output=True, text=True, errors="replace", timeout=600)
    return p.returncode, p.stdout + p.stderr


def one_clear_line(out, path):
    """The whole output is one line that names the file (no HDF5 diagnostics after it)."""
    lines = out.strip().splitlines()
    return len(lines) == 1 and path in lines[0]


def last(out):
    return out.strip().splitlines()[-1][:160] if out.strip() else ""


def tree(d, skip=()):
    """{relative path: sha256} of every file under d, except the paths in skip."""
    out = {}
    for root, _, files in os.walk(d):
        for f in files:
            p = os.path.join(root, f)
            rel = os.path.relpath(p, d)
            if rel not in skip:
                with open(p, "rb") as fh:
                    out[rel] = hashlib.sha256(fh.read()).hexdigest()
    return out


def damages(data):
    """(label, damaged bytes, must_fail) for one file's clean bytes."""
    n = len(data)
    out = [("truncated to 0 bytes", b"", True),
           ("truncated to 100 bytes (inside the superblock)", data[:100], True),
           ("truncated to half", data[: n // 2], True),
           ("last byte cut", data[:-1], True)]

    def flip(at, mask):
        b = bytearray(data)
        b[at] ^= mask
        return bytes(b)

    # The superblock version (byte 8) and checksum (last 4 of its 48), the scene text
    # (an attribute in checksummed metadata), and bytes spread over the file, which in a
    # file of thousands of particles is nearly all chunked, Fletcher-32 checked data.
    out.append(("superblock version byte ^ 0x01", flip(8, 0x01), True))
    out.append(("superblock checksum byte ^ 0xff", flip(47, 0xFF), True))
    # the root group's object header, just after its prefix: HDF5 1.10.8 rejects it and
    # leaks, which made it print diagnostics at exit after cgcm's message
    out.append(("root object header byte ^ 0xff", flip(data.find(b"OHDR") + 6, 0xFF), True))
    at = data.find(b"max_impact_speed")
    if at < 0:
        failures.append("scene text not found in " + str(n) + " bytes")
    else:
        out.append(("scene text byte ^ 0x20", flip(at, 0x20), True))
    for k in range(1, 8):
        out.append((f"byte {k}/8 of the file ^ 0xff", flip(n * k // 8, 0xFF), False))
        out.append((f"byte {k}/8 + 3 of the file ^ 0x10", flip(n * k // 8 + 3, 0x10), False))
    return out


def main():
    cgcm, analyze, scene, work = sys.argv[1:5]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    rundir = os.path.join(work, "run")
    base = ["--set", "run.duration=5e-4", "--set", "run.snapshot_interval=2.5e-4", "--quiet"]
    rc, out = run([cgcm, "run", scene, "--out", rundir] + base)
    check(rc == 0, f"tiny run (exit {rc})")
    if rc != 0:
        print(out)
        return 1

    # (a) cgcm-analyze on a damaged snapshot
    snaps = sorted(os.listdir(os.path.join(rundir, "hdf5")))
    check(len(snaps) >= 2, f"{len(snaps)} snapshots written")
    victim = os.path.join(rundir, "hdf5", snaps[len(snaps) // 2])
    an = os.path.join(work, "analysis")

    def analyse():
        shutil.rmtree(an, ignore_errors=True)
        return run([analyze, rundir, "--out", an, "--no-vti", "--min-count", "1"])

    rc, out = analyse()
    check(rc == 0, f"cgcm-analyze on the clean run (exit {rc})")
    if rc != 0:
        print(out)
        return 1
    clean_tables = tree(an)
    with open(victim, "rb") as fh:
        clean = fh.read()
    for label, bad, must_fail in damages(clean):
        with open(victim, "wb") as fh:
            fh.write(bad)
        rc, out = analyse()
        what = f"cgcm-analyze, snapshot {label}"
        if rc < 0:
            check(False, f"{what}: killed by signal {-rc}")
        elif rc != 0:
            check(one_clear_line(out, victim), f"{what}: exit {rc}, one line naming the file: {last(out)}")
        else:
            check(not must_fail and tree(an) == clean_tables,
                  f"{what}: exit 0{'' if must_fail else ', tables identical to the clean run (unused byte)'}")
    with open(victim, "wb") as fh:
        fh.write(clean)

    # (b) cgcm run --resume on a damaged checkpoint
    ck = os.path.join(rundir, "checkpoint.h5")
    with open(ck, "rb") as fh:
        clean = fh.read()
    before = tree(rundir, skip={"checkpoint.h5"})
    resume = [cgcm, "run", scene, "--out", rundir, "--resume",
              "--set", "run.duration=7.5e-4", "--set", "run.snapshot_interval=2.5e-4", "--quiet"]
    for label, bad, must_fail in damages(clean):
        with open(ck, "wb") as fh:
            fh.write(bad)
        rc, out = run(resume)
        what = f"--resume, checkpoint {label}"
        if rc < 0:
            check(False, f"{what}: killed by signal {-rc}")
            continue
        check(rc == 2 and one_clear_line(out, ck), f"{what}: exit {rc}, one line naming the file: {last(out)}")
        after = tree(rundir, skip={"checkpoint.h5"})
        check(after == before, f"{what}: every other file of the run unchanged")
        if after != before:
            return 1  # the directory no longer holds the clean run
    with open(ck, "wb") as fh:
        fh.write(clean)
    rc, out = run(resume)
    check(rc == 0, f"--resume from the restored clean checkpoint (exit {rc})")
    if rc != 0:
        print(out)

    print(f"{len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
