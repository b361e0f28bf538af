#!/usr/bin/env python3
"""The committed reference data do not depend on where the clone sits.

    reference_relocated_test.py scan SOURCE_DIR BUILD_DIR
        no text file under SOURCE_DIR/figures/reference holds an absolute path (a '/' at the
        start of a path token, e.g. /work/, /root/, /home/, /tmp/, /usr/) nor the source or
        build directory's path.
    reference_relocated_test.py relocated CGCM SOURCE_DIR WORK_DIR
        copies figures/reference/quick to WORK_DIR/copy and, from the unrelated working
        directory WORK_DIR/elsewhere, runs `cgcm figures ../copy/index.json --check
        --expect-deviations ...` and `cgcm fit ../copy/index.json`: both succeed, checks.csv
        and every figure CSV equal the committed ones byte for byte (the same pass / fail /
        not-enough-data set as figures.reference_quick_check in place), and coefficients.csv
        equals the committed fit output; so does `cgcm fit` on an index elsewhere whose paths
        are absolute (as older indexes hold them).

Python standard library only."""
import json
import re
import shutil
import subprocess
import sys
from pathlib import Path

# A path token that starts with '/': after the start of a line or a character that cannot be
# part of a relative path or a ratio ("1/s", "p/(rho_s T)" have a name character before '/').
ABSOLUTE = re.compile(r"""(?:^|[\s'"(=:,;\[{])(/[A-Za-z0-9_.~+-]+/)""", re.M)

failures = []


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what)
    if not cond:
        failures.append(what)


def text_files(root: Path):
    for f in sorted(root.rglob("*")):
        if not f.is_file():
            continue
        data = f.read_bytes()
        if b"\0" in data:
            continue
        try:
            yield f, data.decode("utf-8")
        except UnicodeDecodeError:
            continue


def scan(source: Path, build: Path) -> None:
    ref = source / "figures" / "reference"
    own = {str(source.resolve()), str(source.absolute()), str(build.resolve()), str(build.absolute())}
    n = 0
    for f, text in text_files(ref):
        n += 1
        hits = [m.group(1) for m in ABSOLUTE.finditer(text)] + [p for p in own if p in text]
        where = ""
        if hits:
            line = next(k for k, ln in enumerate(text.splitlines(), 1) if any(h in ln for h in hits))
            where = f": line {line}, {hits[0]!r}"
        check(not hits, f"{f.relative_to(source)}: no absolute path{where}")
    check(n >= 100, f"{n} text files scanned under figures/reference")


def relocated(cgcm: Path, source: Path, work: Path) -> None:
    ref = source / "figures" / "reference" / "quick"
    shutil.rmtree(work, ignore_errors=True)
    copy, elsewhere = work / "copy", work / "elsewhere"
    shutil.copytree(ref, copy)
    elsewhere.mkdir(parents=True)
    index = "../copy/index.json"  # relative to the working directory; the paths inside, to the index

    fig_out = work / "figures"
    r = subprocess.run([str(cgcm), "figures", index, "--out", str(fig_out), "--check", "--no-png",
                        "--expect-deviations", "../copy/expected_deviations.csv"],
                       cwd=elsewhere, capture_output=True, text=True)
    print(r.stdout[-3000:] + r.stderr[-3000:])
    check(r.returncode == 0, f"cgcm figures --check on the copy, from another directory: exit {r.returncode} "
                             "(every check passes except the expected deviations, which still fail)")
    committed = {f.name for f in (ref / "figures").glob("*.csv")}
    written = {f.name for f in fig_out.glob("*.csv")} if fig_out.is_dir() else set()
    check(written == committed, f"the same figure CSVs as committed ({len(written)} written, {len(committed)} "
                                f"committed; only written: {sorted(written - committed)}, "
                                f"only committed: {sorted(committed - written)})")
    for name in sorted(written & committed):
        same = (fig_out / name).read_bytes() == (ref / "figures" / name).read_bytes()
        check(same, f"figures/{name} identical to the committed one")
    # a panel without data rows gets no gnuplot script or PNG (gnuplot refuses an empty plot;
    # an earlier run's PNG would be stale), and no committed PNG is empty
    for f in sorted((ref / "figures").glob("fig*.csv")):
        if f.stem.endswith("_curves"):
            continue
        def data_rows(t: Path) -> int:  # lines after the column header
            return max(0, len([ln for ln in t.read_text().splitlines()[1:] if not ln.startswith("#")]) - 1) \
                if t.exists() else 0
        if data_rows(f) + data_rows(f.with_name(f.stem + "_curves.csv")) == 0:
            check(not (ref / "figures" / (f.stem + ".gp")).exists() and not (ref / "figures" / (f.stem + ".png")).exists(),
                  f"figures/{f.stem}: no data rows, so no .gp or .png committed")
    empty = [p.name for p in (ref / "figures").glob("*.png") if p.stat().st_size == 0]
    check(not empty, f"no empty PNG under figures/reference/quick/figures ({empty})")
    checks = [ln.split(",")[:3] for ln in (ref / "figures" / "checks.csv").read_text().splitlines()[2:]]
    check(len(checks) >= 40 and any(c[2] == "pass" for c in checks) and any(c[2] == "fail" for c in checks),
          f"checks.csv holds passing and failing checks ({len(checks)})")

    fit_out = work / "fit"
    r = subprocess.run([str(cgcm), "fit", index, "--out", str(fit_out)], cwd=elsewhere, capture_output=True, text=True)
    print(r.stdout[-2000:] + r.stderr[-2000:])
    check(r.returncode == 0, f"cgcm fit on the copy, from another directory: exit {r.returncode}")
    got = (fit_out / "coefficients.csv").read_bytes() if (fit_out / "coefficients.csv").is_file() else b""
    check(got == (ref / "fit" / "coefficients.csv").read_bytes(), "fit/coefficients.csv identical to the committed one")
    check(got.count(b",fitted,") >= 10, "coefficients fitted")

    old = json.loads((copy / "index.json").read_text())
    for run in old["runs"]:
        for a in run["analysis"]:
            a["dir"] = str(copy / a["dir"])
    (work / "absolute").mkdir()
    (work / "absolute" / "index.json").write_text(json.dumps(old, indent=1))
    r = subprocess.run([str(cgcm), "fit", "../absolute/index.json", "--out", str(work / "fit_absolute")], cwd=elsewhere,
                       capture_output=True, text=True)
    got = (work / "fit_absolute" / "coefficients.csv").read_bytes() if r.returncode == 0 else r.stderr.encode()
    check(got == (ref / "fit" / "coefficients.csv").read_bytes(),
          "an index with absolute analysis paths (older indexes) still reads: the same coefficients.csv")


if __name__ == "__main__":
    mode = sys.argv[1] if len(sys.argv) > 1 else ""
    if mode == "scan" and len(sys.argv) == 4:
        scan(Path(sys.argv[2]), Path(sys.argv[3]))
    elif mode == "relocated" and len(sys.argv) == 5:
        relocated(Path(sys.argv[2]).resolve(), Path(sys.argv[3]).resolve(), Path(sys.argv[4]).resolve())
    else:
        sys.exit(__doc__)
    print(f"{len(failures)} failures")
    sys.exit(1 if failures else 0)
