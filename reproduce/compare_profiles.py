#!/usr/bin/env python3
"""What a knob changes in a profile's results, in units of their statistical error.

    reproduce/compare_profiles.py BASE OTHER [--control CONTROL] [--csv OUT.csv]

BASE, OTHER (and CONTROL) are profile output folders or committed references (each holds
index.json, analysis/ and figures/): the same profile run twice, e.g. at two time steps
(`set = ["time_step.safety=1.0"]`). These flows are chaotic, so OTHER is another
realisation and the difference is only meaningful against the statistical error; CONTROL,
when given, is BASE's settings with another seed (`set = ["seed=2"]`): what the same
comparison gives when nothing but the realisation changed.

Two levels are compared:
- runs: per run, the means over the analysed snapshots of snapshot_series.csv (T, slip, Z,
  phi spread, densest layer phi), with the snapshot-to-snapshot standard error;
- figures: per figure CSV whose value has a model column (the value / model ratio) or is
  already scaled (fig18's sigma_ii/(tr sigma/3), fig19a's and fig20's p/(rho_s T)), per group
  (series, component or mesh, phi bin of the analysis), the mean ratio over the T bins
  (count-weighted where the CSV has counts) with its standard error.

For each paired quantity or group, z = (OTHER - BASE)/sqrt(se_B^2 + se_O^2) and the relative
change OTHER/BASE - 1. Per figure it prints the number of groups, rms z (about 1 when the
knob changes nothing beyond the statistics and the standard errors are right; the control
shows what it is with snapshot correlations) and the pooled relative change with its
standard error: the inverse-variance weighted mean of ln(OTHER/BASE) over the groups where
both are positive, as exp(mean) - 1 (weighting the relative changes themselves would favour
the groups where OTHER happens to be low, whose standard error is smaller). Python standard
library only."""
import argparse
import csv
import json
import math
import sys
from pathlib import Path

# snapshot_series.csv columns compared per run
SERIES = ["T_mean", "u_slip_mean", "Z_mean", "phi_std", "phi_layer_max"]
# figure CSVs whose value is compared without a model column: it is already scaled, and the
# column that keys a group besides series and phi
SCALED = {"fig18": "component", "fig19a": None, "fig20": "mesh_d"}
# columns that are neither the value nor its model
COORDINATES = {"series", "phi", "T_over_vt2", "count", "n_snapshots", "branch", "component", "T_bins", "mesh_d", "x"}


def read_csv(path: Path) -> list[dict]:
    return list(csv.DictReader(ln for ln in path.read_text().splitlines() if not ln.startswith("#")))


def number(s: str) -> float:
    try:
        return float(s)
    except (TypeError, ValueError):
        return math.nan


def mean_se(values: list[float]) -> tuple[float, float]:
    v = [x for x in values if math.isfinite(x)]
    if len(v) < 2:
        return math.nan, math.nan
    m = sum(v) / len(v)
    s2 = sum((x - m) ** 2 for x in v) / (len(v) - 1)
    return m, math.sqrt(s2 / len(v))


def run_means(folder: Path) -> dict:
    """(run, column) -> (mean, se) over the analysed snapshots of the run's first mesh."""
    index = json.loads((folder / "index.json").read_text())
    out = {}
    for run in index["runs"]:
        adirs = sorted((folder / "analysis" / run["name"]).glob("mesh*"))
        if not adirs or not (adirs[0] / "snapshot_series.csv").exists():
            continue
        rows = [r for r in read_csv(adirs[0] / "snapshot_series.csv") if r.get("analysed") == "1"]
        for col in SERIES:
            if rows and col in rows[0]:
                out[(run["name"], col)] = mean_se([number(r[col]) for r in rows])
    return out


def phi_bin_width(folder: Path) -> float:
    for t in sorted((folder / "analysis").rglob("bins_phi_T.csv")):
        rows = read_csv(t)
        if rows:
            return number(rows[0]["phi_hi"]) - number(rows[0]["phi_lo"])
    raise SystemExit(f"{folder}: no analysis/*/mesh*/bins_phi_T.csv to read the phi bins from")


def figure_groups(path: Path, width: float) -> dict:
    """group key -> (mean ratio, se) of one figure CSV; {} when it has no comparable value."""
    rows = read_csv(path)
    if not rows:
        return {}
    cols = list(rows[0])
    value = next((c for c in cols if c + "_se" in cols and c not in COORDINATES), None)
    if value is None:
        return {}
    fig = path.stem
    models = [c for c in cols if c not in COORDINATES and c != value and c != value + "_se"]
    if not models and fig not in SCALED:
        return {}
    model = models[0] if models else None
    extra = SCALED.get(fig) or ("branch" if "branch" in cols else None)
    groups: dict = {}
    for r in rows:
        v, se = number(r[value]), number(r[value + "_se"])
        m = number(r[model]) if model else 1.0
        if not (math.isfinite(v) and math.isfinite(se) and math.isfinite(m) and m != 0.0):
            continue
        w = number(r["count"]) if "count" in r else 1.0
        key = (r["series"], r[extra] if extra else "", math.floor(number(r["phi"]) / width))
        groups.setdefault(key, []).append((w, v / m, se / abs(m)))
    out = {}
    for key, items in groups.items():
        sw = sum(w for w, _, _ in items)
        mean = sum(w * x for w, x, _ in items) / sw
        se = math.sqrt(sum((w * s) ** 2 for w, _, s in items)) / sw
        out[key] = (mean, se)
    return out


def compare(base: dict, other: dict) -> dict:
    """Paired z and the pooled relative change of two key -> (mean, se) maps."""
    z, logs = [], []
    for key in sorted(set(base) & set(other)):
        (a, sa), (b, sb) = base[key], other[key]
        if not all(math.isfinite(x) for x in (a, sa, b, sb)) or sa + sb == 0.0:
            continue
        z.append((b - a) / math.hypot(sa, sb))
        if a > 0.0 and b > 0.0:  # the change as ln(b/a): its se does not shrink when b happens to be low
            logs.append((math.log(b / a), math.hypot(sa / a, sb / b)))
    n = len(z)
    out = {"n": n, "rms_z": math.sqrt(sum(x * x for x in z) / n) if n else math.nan,
           "max_abs_z": max((abs(x) for x in z), default=math.nan)}
    w = [(1.0 / (s * s), d) for d, s in logs if s > 0.0]
    sw = sum(x for x, _ in w)
    mean = sum(x * d for x, d in w) / sw if sw else math.nan
    out["rel"] = math.expm1(mean) if sw else math.nan
    out["rel_se"] = math.exp(mean) / math.sqrt(sw) if sw else math.nan
    return out


def figure_comparisons(base: Path, other: Path) -> dict:
    """figure name -> compare() of its groups, for every comparable figure CSV of both."""
    width = phi_bin_width(base)
    out = {}
    for fig in sorted((base / "figures").glob("fig*.csv")):
        groups = figure_groups(fig, width) if not fig.stem.endswith("_curves") else {}
        if groups and (other / "figures" / fig.name).exists():
            out[fig.stem] = compare(groups, figure_groups(other / "figures" / fig.name, width))
    return out


def fmt(c: dict) -> str:
    return (f"{c['n']:4d} {c['rms_z']:7.2f} {c['max_abs_z']:7.2f} {100 * c['rel']:+8.2f} % +- {100 * c['rel_se']:5.2f} %"
            if c["n"] else f"{0:4d}  (no pairs)")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("base", type=Path)
    ap.add_argument("other", type=Path)
    ap.add_argument("--control", type=Path)
    ap.add_argument("--csv", type=Path, help="write the rows printed as CSV")
    args = ap.parse_args()
    pairs = [("other", args.other)] + ([("control", args.control)] if args.control else [])
    for _, f in [("base", args.base)] + pairs:
        if not (f / "index.json").exists():
            sys.exit(f"compare_profiles: {f}: no index.json (a profile output folder or a reference)")
    rows = []
    base_runs = run_means(args.base)
    for label, folder in pairs:
        runs = run_means(folder)
        for col in SERIES:
            for run in sorted({r for r, c in base_runs if c == col}):
                key = (run, col)
                if key in runs:
                    rows.append((label, "runs", f"{run} {col}", compare({key: base_runs[key]}, {key: runs[key]})))
    for label, folder in pairs:
        rows += [(label, "figure", fig, c) for fig, c in figure_comparisons(args.base, folder).items()]
    print(f"{'against':8s} {'what':40s} {'n':>4s} {'rms z':>7s} {'max|z|':>7s} {'change (pooled)':>22s}")
    for label, _, what, c in rows:
        print(f"{label:8s} {what:40s} {fmt(c)}")
    if args.csv:
        with args.csv.open("w", newline="") as f:
            f.write(f"# compare_profiles.py: base {args.base.name}, " +
                    ", ".join(f"{label} {folder.name}" for label, folder in pairs) + "\n")
            w = csv.writer(f, lineterminator="\n")
            w.writerow(["against", "level", "what", "n", "rms_z", "max_abs_z", "rel_change", "rel_change_se"])
            for label, level, what, c in rows:
                w.writerow([label, level, what, c["n"], f"{c['rms_z']:.4g}", f"{c['max_abs_z']:.4g}",
                            f"{c['rel']:.4g}", f"{c['rel_se']:.4g}"])
    return 0


if __name__ == "__main__":
    sys.exit(main())
