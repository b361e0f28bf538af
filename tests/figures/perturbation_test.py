#!/usr/bin/env python3
"""The figure checks guard every Table 2 quantity on the committed quick reference data.

    perturbation_test.py CGCM SOURCE_DIR WORK_DIR

For each quantity the checks read (pressure p with the stresses it is made of, shear
viscosity mu_s, bulk viscosity mu_b, PTE production J, granular temperature T, the vertical
normal stress sigma_zz alone) and each factor (1.5, 0.67), copies figures/reference/quick to
WORK_DIR, multiplies that quantity's columns (values and standard errors) in every analysis
table of the copy, and runs `cgcm figures INDEX --check --expect-deviations
expected_deviations.csv`: it must fail (exit 1) with an UNEXPECTED FAIL, a check or group
the deviation list does not cover (a listed group that merely starts to pass is not enough).
A wrong closure that is off by a constant factor everywhere must not hide behind the
documented deviations (issue 16 section 2).

mu_b is not detectable with the quick data, and the test asserts why rather than
loosening anything: the quick runs give mu_b only through fig05b, whose eq. (3.8) checks have
at most one (run, phi) group each, a listed deviation far off the model (a dilute run's cells
at phi 0.10-0.14, where div u_s nearly vanishes), which a common factor keeps failing as
listed; fig05a needs the Fr_p = 799 run, which the quick profile does not have; the remaining
mu_b claim, compaction above dilation, is a sign and unchanged by a common factor. If the data
ever decide a mu_b collapse check otherwise (a passing group), the assertion fails and the
perturbation must be moved to the detectable list.

sigma_zz is not detectable with the quick data either, since slugs are outside the checks'
domain: the quick runs' only phi >= 0.3 bins, which fig18's "within 20 %" check tests, are the
slug Fr65_phi0.3's, and fig18's anisotropy claim is a sign over the dilute runs (a listed
deviation: undecided at 2.1 se), unchanged by a common factor. The workstation data decide it.

Not perturbed: the coordination number Z (fig13) has no Table 2 closure and the paper's
claims on it are signs (Z falls with T, rises with phi), which a common factor leaves
unchanged whatever the data; counts and bin coordinates (phi) are not model quantities.

Python standard library only."""
import csv
import shutil
import subprocess
import sys
from pathlib import Path

# quantity -> the columns it scales (each with its _se twin when present); every analysis table
QUANTITIES = {
    # p = (1/3) tr sigma and everything derived from the same stress: a pressure closure off by a
    # constant factor (the stresses, their kinetic part and the scaled pressures)
    "p": ["p", "p_kin", "p_over_rho_s_T", "p_over_rho_s_phi_T", "sigma_xx", "sigma_yy", "sigma_zz"],
    # mu_s and the shear stress it is measured from (tau:2S = mu_s 2S:2S)
    "mu_s": ["mu_s", "mu_s_cell", "tau_2S"],
    # mu_b: the slopes of (1/3) tr sigma against div u_s on each branch
    "mu_b": ["compaction_slope", "dilation_slope"],
    # J: the PTE production -sigma:grad u_s and the fitted balance J(div u_s) = J_0 + J_u div u_s
    "J": ["production", "J_intercept", "J_slope"],
    # T: the granular temperature (bins, bin edges, the per-snapshot series)
    "T": ["T", "T_lo", "T_hi", "T_mean"],
    # the normal-stress anisotropy of appendix A: sigma_zz alone
    "sigma_zz": ["sigma_zz"],
}
FACTORS = [1.5, 0.67]
# perturbation -> why the quick data cannot tell (asserted below)
NOT_DETECTABLE = {
    "mu_b": ("the quick data decide no mu_b collapse check beyond the listed fig05b deviations, fig05a needs the "
             "Fr_p = 799 run, and compaction > dilation is a sign",
             [("fig05b", "compaction_eq3.8"), ("fig05b", "dilation_eq3.8")]),
    "sigma_zz": ("the quick runs' phi >= 0.3 bins are the slug's, outside the domain, and the anisotropy claim is a "
                 "sign over the dilute runs",
                 [("fig18", "high_phi_within_20pct"), ("fig18", "anisotropy_grows_as_phi_falls")]),
}


failures = []


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what)
    if not cond:
        failures.append(what)


def scale_table(path: Path, cols, factor: float) -> int:
    lines = path.read_text().splitlines(keepends=True)
    meta = [ln for ln in lines if ln.startswith("#")]
    body = [ln for ln in lines if not ln.startswith("#")]
    if not body:
        return 0
    rows = list(csv.reader(body))
    header = rows[0]
    idx = [i for i, h in enumerate(header) if h in cols or (h.endswith("_se") and h[:-3] in cols)]
    if not idx:
        return 0
    for r in rows[1:]:
        for i in idx:
            try:
                v = float(r[i])
            except ValueError:
                continue
            r[i] = repr(v * factor)
    with path.open("w", newline="") as f:
        f.writelines(meta)
        csv.writer(f, lineterminator="\n").writerows(rows)
    return len(idx)


def checks_csv(path: Path):
    return list(csv.DictReader(ln for ln in path.read_text().splitlines() if not ln.startswith("#")))


def main(cgcm: Path, source: Path, work: Path) -> None:
    ref = source / "figures" / "reference" / "quick"
    for q, cols in QUANTITIES.items():
        for factor in FACTORS:
            name = f"{q}_x{factor:g}"
            copy = work / name
            shutil.rmtree(copy, ignore_errors=True)
            shutil.copytree(ref, copy, ignore=shutil.ignore_patterns("figures", "fit"))
            n = sum(scale_table(t, cols, factor) for t in sorted((copy / "analysis").rglob("*.csv")))
            check(n > 0, f"{name}: {n} columns scaled")
            out = copy / "out"
            r = subprocess.run([str(cgcm), "figures", str(copy / "index.json"), "--out", str(out), "--check", "--no-png",
                                "--expect-deviations", str(copy / "expected_deviations.csv")],
                               capture_output=True, text=True)
            if q in NOT_DETECTABLE:
                why, keys = NOT_DETECTABLE[q]
                check(r.returncode == 0, f"{name}: not detectable with quick data (exit {r.returncode}): {why}")
                rows = {(c["figure"], c["name"]): c["status"] for c in checks_csv(out / "checks.csv")}
                listed = {(d["figure"], d["name"]) for d in checks_csv(copy / "expected_deviations.csv")}
                for key in keys:
                    check(rows.get(key) in ("not enough data", "not applicable") or (rows.get(key) == "fail" and key in listed),
                          f"{name}: {key[0]}/{key[1]} undecided or a listed deviation on the quick data ({rows.get(key)})")
                if q == "mu_b":
                    check(not any(f == "fig05a" for f, _ in rows), f"{name}: no fig05a checks (no Fr_p = 799 run)")
            else:
                unexpected = "\n".join(r.stdout.split("UNEXPECTED", 1)[1:])[:600] if "UNEXPECTED" in r.stdout else ""
                # caught by a guarded check or group that fails, not only by a listed one going stale
                check(r.returncode == 1 and "UNEXPECTED FAIL" in r.stdout,
                      f"{name}: cgcm figures --check --expect-deviations fails (exit {r.returncode}) with an unlisted "
                      "failure" + (f"; caught by: UNEXPECTED{unexpected}" if unexpected else ""))


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    main(Path(sys.argv[1]).resolve(), Path(sys.argv[2]).resolve(), Path(sys.argv[3]).resolve())
    print(f"{len(failures)} failures")
    sys.exit(1 if failures else 0)
