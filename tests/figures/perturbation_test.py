#!/usr/bin/env python3
"""The figure checks guard every Table 2 quantity on a committed reference's data.

    perturbation_test.py CGCM SOURCE_DIR WORK_DIR [REFERENCE]

REFERENCE is quick (the default) or workstation: figures/reference/REFERENCE. For each
quantity the checks read (pressure p with the stresses it is made of, shear viscosity mu_s,
bulk viscosity mu_b, PTE production J, granular temperature T, the vertical normal stress
sigma_zz alone) and each factor (1.5, 0.67), the test copies the reference to WORK_DIR,
multiplies that quantity's columns (values and standard errors) in every analysis table of
the copy, and runs `cgcm figures INDEX --check --expect-deviations expected_deviations.csv`:
it must fail (exit 1) with an UNEXPECTED FAIL, a check or group the deviation list does not
cover (a listed group that merely starts to pass is not enough). A wrong closure that is off
by a constant factor everywhere must not hide behind the documented deviations (issue 16
section 2).

A quantity the reference's data cannot decide is not loosened: the test asserts why
(NOT_DETECTABLE, per reference), i.e. that every check of that quantity is undecided there
(not enough data, not applicable) or a listed deviation that a common factor keeps failing.
When the data come to decide one (a passing group), the assertion fails and the quantity
moves to the detectable ones.

Quick data:
- mu_b: the quick runs give mu_b only through fig05b, whose eq. (3.8) checks have at most one
  (run, phi) group each, a listed deviation far off the model (a dilute run's cells at phi
  0.10-0.14, where div u_s nearly vanishes), which a common factor keeps failing as listed;
  fig05a needs the Fr_p = 799 run, which the quick profile does not have; the remaining mu_b
  claim, compaction above dilation, is a sign and unchanged by a common factor.
- sigma_zz: slugs are outside the checks' domain, and the quick runs' only phi >= 0.3 bins,
  which fig18's "within 20 %" check tests, are the slug Fr65_phi0.3's; fig18's anisotropy
  claim is a sign over the dilute runs (a listed deviation: undecided at 2.1 se), unchanged
  by a common factor.

Workstation data (the cases committed so far):
- mu_b: fig05b's eq. (3.8) checks have no informative group (the <phi> = 0.1 cases reach
  mu_b only near phi 0.1, with se above the tolerance) and fig05a has no bins at phi 0.315 or
  0.435 (the <phi> = 0.3 cases: Fr799_phi0.3 is not in yet, Fr65's slugs); compaction above
  dilation is a sign (listed: undecided near phi 0.1).
- sigma_zz: fig18 takes the Fr_p = 65 runs, whose <phi> = 0.3 case slugs in the 24 d box too,
  so "within 20 % at phi >= 0.3" has no group in the domain; the anisotropy claim, which passes
  since Fr65_phi0.1 was run again (3.5 se), is the sign of a trend with phi, which a constant
  factor keeps. A Fr_p = 65 suspension at <phi> = 0.3 (a wider box) would guard sigma_zz.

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
# reference -> perturbation -> (why the data cannot tell, the checks asserted undecided or listed)
NOT_DETECTABLE = {
    "quick": {
        "mu_b": ("the quick data decide no mu_b collapse check beyond the listed fig05b deviations, fig05a needs the "
                 "Fr_p = 799 run, and compaction > dilation is a sign",
                 [("fig05b", "compaction_eq3.8"), ("fig05b", "dilation_eq3.8")]),
        "sigma_zz": ("the quick runs' phi >= 0.3 bins are the slug's, outside the domain, and the anisotropy claim is a "
                     "sign over the dilute runs",
                     [("fig18", "high_phi_within_20pct"), ("fig18", "anisotropy_grows_as_phi_falls")]),
    },
    "workstation": {
        "mu_b": ("fig05b's eq. (3.8) checks have no informative group (the <phi> = 0.1 cases reach mu_b only near "
                 "phi 0.1), fig05a has no bins at phi 0.315 or 0.435, and compaction > dilation is a sign",
                 [("fig05b", "compaction_eq3.8"), ("fig05b", "dilation_eq3.8"), ("fig05b", "compaction_above_dilation"),
                  ("fig05a", "slope_half_phi0.315_compaction"), ("fig05a", "slope_half_phi0.315_dilation"),
                  ("fig05a", "slope_half_phi0.435_compaction"), ("fig05a", "slope_half_phi0.435_dilation")]),
        "sigma_zz": ("fig18's Fr_p = 65 case at <phi> = 0.3 slugs, so 'within 20 % at phi >= 0.3' has no group in the "
                     "domain, and the anisotropy claim (decided: it passes) is the sign of a trend with phi, which a "
                     "constant factor on sigma_zz keeps",
                     [("fig18", "high_phi_within_20pct")]),
    },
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


def main(cgcm: Path, source: Path, work: Path, reference: str) -> None:
    ref = source / "figures" / "reference" / reference
    not_detectable = NOT_DETECTABLE[reference]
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
            if q in not_detectable:
                why, keys = not_detectable[q]
                check(r.returncode == 0, f"{name}: not detectable with {reference} data (exit {r.returncode}): {why}")
                rows = {(c["figure"], c["name"]): c["status"] for c in checks_csv(out / "checks.csv")}
                listed = {(d["figure"], d["name"]) for d in checks_csv(copy / "expected_deviations.csv")}
                for key in keys:
                    check(rows.get(key) in ("not enough data", "not applicable") or (rows.get(key) == "fail" and key in listed),
                          f"{name}: {key[0]}/{key[1]} undecided or a listed deviation on the {reference} data "
                          f"({rows.get(key)})")
                if q == "mu_b" and reference == "quick":
                    check(not any(f == "fig05a" for f, _ in rows), f"{name}: no fig05a checks (no Fr_p = 799 run)")
            else:
                unexpected = "\n".join(r.stdout.split("UNEXPECTED", 1)[1:])[:600] if "UNEXPECTED" in r.stdout else ""
                # caught by a guarded check or group that fails, not only by a listed one going stale
                check(r.returncode == 1 and "UNEXPECTED FAIL" in r.stdout,
                      f"{name}: cgcm figures --check --expect-deviations fails (exit {r.returncode}) with an unlisted "
                      "failure" + (f"; caught by: UNEXPECTED{unexpected}" if unexpected else ""))


if __name__ == "__main__":
    if len(sys.argv) not in (4, 5) or (len(sys.argv) == 5 and sys.argv[4] not in NOT_DETECTABLE):
        sys.exit(__doc__)
    main(Path(sys.argv[1]).resolve(), Path(sys.argv[2]).resolve(), Path(sys.argv[3]).resolve(),
         sys.argv[4] if len(sys.argv) == 5 else "quick")
    print(f"{len(failures)} failures")
    sys.exit(1 if failures else 0)
