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
loosening anything: the quick runs give mu_b only through fig05b, where no (run, phi) group
has se below the 0.25 tolerance (every mu_b collapse check is "not enough data"), and
fig05a needs the Fr_p = 799 run, which the quick profile does not have; the remaining mu_b
claim, compaction above dilation, is a sign and unchanged by a common factor. If the data
ever decide a mu_b collapse check, the assertion fails and the perturbation must be moved to
the detectable list.

sigma_zz x 0.67 alone is not detectable either since collapse groups are count-weighted over
their T bins (issue 16 section 2), and the test asserts that too, by recomputing the one group
that could catch it: sigma_zz/(tr sigma/3) of Fr65_phi0.3's phi bin at 0.587 (fig18
high_phi_within_20pct; the other informative sigma_zz groups at phi >= 0.3 are the slug's,
listed deviations). Its count-weighted mean moves from 1.05 to 0.71, beyond the 0.2 tolerance,
but with se 0.055 (0.038 under the 1/se^2 weights that caught it by 0.01) the shift lies within
0.2 + 2 se; fig18 anisotropy_grows_as_phi_falls is a sign (still negative) and xx_equals_yy
does not read sigma_zz. sigma_zz x 1.5 is caught.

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
NOT_DETECTABLE = {"mu_b": "no mu_b collapse check is decided by the quick data (se above tolerance), fig05a needs "
                          "the Fr_p = 799 run, and compaction > dilation is a sign"}


def ratio_se(a, sa, b, sb):
    return abs(a / b) * ((sa / a) ** 2 + (sb / b) ** 2) ** 0.5


def sigma_zz_group(copy: Path, phi_lo: float, phi_hi: float):
    """Count-weighted mean and se of sigma_zz/p over the T bins of Fr65_phi0.3's phi bin whose
    mean phi lies in [phi_lo, phi_hi] (figures/panels/helpers.cpp count_weighted_mean)."""
    t = copy / "analysis" / "Fr65_phi0.3" / "mesh3" / "bins_phi_T.csv"
    rows = [{k: float(v) for k, v in r.items()} for r in checks_csv(t)]
    by_phi = {}
    for r in rows:
        by_phi.setdefault(int(r["i_phi"]), []).append(r)
    for bins in by_phi.values():
        if not phi_lo <= sum(b["phi"] for b in bins) / len(bins) <= phi_hi:
            continue
        w = [b["count"] for b in bins]
        v = [b["sigma_zz"] / b["p"] for b in bins]
        se = [ratio_se(b["sigma_zz"], b["sigma_zz_se"], b["p"], b["p_se"]) for b in bins]
        sw = sum(w)
        return (sum(wi * vi for wi, vi in zip(w, v)) / sw,
                sum((wi * si) ** 2 for wi, si in zip(w, se)) ** 0.5 / sw)
    return None


def sigma_zz_067_undetectable(name: str, copy: Path, rows) -> None:
    g = sigma_zz_group(copy, 0.58, 0.6)
    check(g is not None, f"{name}: Fr65_phi0.3 has a phi bin at 0.58-0.60 in bins_phi_T.csv")
    if g is None:
        return
    m, se = g
    check(abs(m - 1) > 0.2 and abs(m - 1) - 2 * se <= 0.2,
          f"{name}: fig18 group Fr65_phi0.3 phi 0.587 sigma_zz {m:.3f} +- {se:.3f}: shifted beyond the 0.2 tolerance "
          "but within 0.2 + 2 se (count-weighted se)")
    check(rows.get(("fig18", "anisotropy_grows_as_phi_falls")) == "pass",
          f"{name}: fig18/anisotropy_grows_as_phi_falls still negative (a sign)")


# perturbation name -> (why the quick data cannot tell, the assertion of it)
NOT_DETECTABLE_FACTOR = {
    "sigma_zz_x0.67": ("the one non-slug sigma_zz group at phi >= 0.3 (Fr65_phi0.3 phi 0.587) moves by 0.3, within "
                       "0.2 + 2 se of its count-weighted mean", sigma_zz_067_undetectable),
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
                check(r.returncode == 0, f"{name}: not detectable with quick data (exit {r.returncode}): "
                                         f"{NOT_DETECTABLE[q]}")
                rows = {(c["figure"], c["name"]): c["status"] for c in checks_csv(out / "checks.csv")}
                for key in [("fig05b", "compaction_eq3.8"), ("fig05b", "dilation_eq3.8")]:
                    check(rows.get(key) in ("not enough data", "not applicable"),
                          f"{name}: {key[0]}/{key[1]} undecided on the quick data ({rows.get(key)})")
                check(not any(f == "fig05a" for f, _ in rows), f"{name}: no fig05a checks (no Fr_p = 799 run)")
            elif name in NOT_DETECTABLE_FACTOR:
                why, assertion = NOT_DETECTABLE_FACTOR[name]
                check(r.returncode == 0, f"{name}: not detectable with quick data (exit {r.returncode}): {why}")
                assertion(name, copy, {(c["figure"], c["name"]): c["status"] for c in checks_csv(out / "checks.csv")})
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
