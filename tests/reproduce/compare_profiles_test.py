#!/usr/bin/env python3
"""compare_profiles.py and compare_realisations.py on copies of the committed quick reference
whose Fig. 3(b) values are scaled by known factors: a copy against itself changes nothing, a
scaled copy changes by its factor (the pooled ln-ratio is exact for a common factor), and the
realisation comparison gives the mean of the across factors and the scatter of the within ones.

    compare_profiles_test.py SOURCE_DIR WORK_DIR

Python standard library only."""
import csv
import math
import shutil
import subprocess
import sys
from pathlib import Path

failures = []


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what)
    if not cond:
        failures.append(what)


def scaled_copy(ref: Path, dest: Path, factor: float) -> Path:
    shutil.rmtree(dest, ignore_errors=True)
    shutil.copytree(ref, dest, ignore=shutil.ignore_patterns("*.png", "*.gp"))
    f = dest / "figures" / "fig03b.csv"
    lines = f.read_text().splitlines(keepends=True)
    meta = [ln for ln in lines if ln.startswith("#")]
    rows = list(csv.reader(ln for ln in lines if not ln.startswith("#")))
    i, j = rows[0].index("p_over_rho_s_T"), rows[0].index("p_over_rho_s_T_se")
    for r in rows[1:]:
        r[i], r[j] = repr(float(r[i]) * factor), repr(float(r[j]) * factor)
    with f.open("w", newline="") as out:
        out.writelines(meta)
        csv.writer(out, lineterminator="\n").writerows(rows)
    return dest


def rows_of(csv_path: Path) -> dict:
    return {r["what"]: r for r in csv.DictReader(ln for ln in csv_path.read_text().splitlines() if not ln.startswith("#"))}


def main(source: Path, work: Path) -> None:
    ref = source / "figures" / "reference" / "quick"
    tools = source / "reproduce"
    work.mkdir(parents=True, exist_ok=True)
    copies = {k: scaled_copy(ref, work / f"x{k}", k) for k in (1.0, 1.02, 1.1, 1.12)}
    out = work / "self.csv"
    subprocess.run([sys.executable, tools / "compare_profiles.py", ref, copies[1.0], "--csv", out], check=True,
                   capture_output=True)
    self_rows = rows_of(out)
    check(all(float(r["rel_change"]) == 0.0 and float(r["rms_z"]) == 0.0 for r in self_rows.values()),
          f"a copy against itself: no change in any of {len(self_rows)} rows")
    check(any(w.startswith("fig") for w in self_rows) and any(" T_mean" in w for w in self_rows),
          "figures and run means are compared")
    subprocess.run([sys.executable, tools / "compare_profiles.py", ref, copies[1.1], "--csv", out], check=True,
                   capture_output=True)
    r = rows_of(out)
    check(abs(float(r["fig03b"]["rel_change"]) - 0.1) < 1e-3, f"fig03b x 1.1 pools to +10 % ({r['fig03b']['rel_change']})")
    check(float(r["fig03b"]["rms_z"]) > 0.5, f"and its groups move by {r['fig03b']['rms_z']} se rms")
    check(all(float(x["rel_change"]) == 0.0 for w, x in r.items() if w != "fig03b"), "no other figure or run changes")
    res = subprocess.run([sys.executable, tools / "compare_realisations.py", "--a", copies[1.0], copies[1.02],
                          "--b", copies[1.1], copies[1.12]], check=True, capture_output=True, text=True).stdout
    line = next(ln for ln in res.splitlines() if ln.startswith("fig03b"))
    mean, scatter = (float(x.rstrip("%")) / 100 for x in line.split()[1:3])
    want = sum(b / a for a in (1.0, 1.02) for b in (1.1, 1.12)) / 4 - 1
    check(abs(mean - want) < 1e-3, f"realisations: mean change {mean:.4f} (the across factors' mean {want:.4f})")
    check(abs(scatter - math.sqrt((0.02 ** 2 + (1.12 / 1.1 - 1) ** 2) / 2 / 2)) < 1e-3,
          f"realisations: scatter {scatter:.4f} of one realisation from the within pairs")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(Path(sys.argv[1]).resolve(), Path(sys.argv[2]).resolve())
    print(f"{len(failures)} failures")
    sys.exit(1 if failures else 0)
