#!/usr/bin/env python3
"""Homogeneous simple shear (Lees-Edwards, no gas) against Table 2: runs the scenes of
reproduce/scenes/shear with `cgcm run`, averages the whole-box T, p and tau of the second
half of each run's snapshots (summary.json "shear" series) and writes, per scene, the
measured values next to eqs. (3.5), (3.10), (3.13), (3.31) and (3.29) at the measured T
relative to the local mean flow (`cgcm closures`), with block standard errors; then the checks of what Table 2 claims for
these flows (beyond the paper: its data are fluidized beds, not sheared boxes) and a plot.

    run_shear.py BUILD OUT [SCENE ...]            runs, OUT/shear_table.csv, checks, OUT/shear.png
    run_shear.py --check TABLE [--expect-deviations FILE] [--out DIR]    checks of a written table

Stress-controlled scenes ([shear] stress = tau_a): the rate is the mean of the second half's
rates; the box is "arrested" when it slides less than ARREST_STRAIN over that half. The
<group>_stress<tau> boxes start at 30 1/s (does a flow stop: the dynamic yield stress), the
<group>_loaded_stress<tau> boxes from the final state of an arrested box of the group
(LOADED_FROM; does a packing at rest start to flow: the static yield stress).

Checks (one per scene; "not applicable" when the box shear-bands, banding > 0.2, so that the
flow is not the imposed homogeneous one, or when a stress-controlled box is arrested):
  non-cohesive, phi <= 0.5:  p / eq. (3.5) within 0.10 + 2 se of 1, mu_s / eq. (3.10) within
                             0.15 + 2 se (the scatter of the paper's data about these curves,
                             g0 of eq. 3.6 above Carnahan-Starling, soft contacts);
  non-cohesive, phi > 0.5:   the same (the model's phi_c = 0.61);
  cohesive:                  tau / eq. (3.29) within 0.15 + 2 se of 1;
  stress-controlled, flowing: the mean tau is tau_a within 0.05 + 2 se (the controller holds
                             the applied stress: M dU/dt averages to zero);
  yield stress, per cohesive stress series (scene name up to "_stress": the started and the
                             loaded series apart): eq. (3.31)'s tau_y
                             lies in [largest tau_a that arrests, smallest that flows] widened
                             by 15 % (not applicable without both an arrested and a flowing box).
A check listed in the deviations file (CSV scene,check,reason) must fail and the others must
pass (exit 1 otherwise), as `cgcm figures --expect-deviations`. Resumable: a run whose
summary says finished for the same scene hash is not run again."""
import csv
import json
import math
import pathlib
import subprocess
import sys
import tomllib

ROOT = pathlib.Path(__file__).resolve().parents[2]


# Loaded boxes (<group>_loaded_stress<tau>) start from the final state of an arrested box of
# their group (`cgcm run --start-from`, at a start rate of 0.01 1/s): they test the static yield
# stress, whether a quiescent bonded packing starts to flow, where the boxes started at 30 1/s
# test the dynamic one, whether a flow stops.
LOADED_FROM = {"shear_phi0.4_Bo960": "shear_phi0.4_Bo960_stress0.3", "shear_phi0.4_Bo96": "shear_phi0.4_Bo96_stress0.02"}


def parent_of(scene):
    if "_loaded_stress" not in scene.stem:
        return None
    group = scene.stem.split("_loaded_stress")[0]
    if group not in LOADED_FROM:
        sys.exit(f"{scene}: a loaded box needs its arrested parent in LOADED_FROM (run_shear.py)")
    return scene.with_name(LOADED_FROM[group] + ".toml")


def run(cgcm, scene, out):
    summary = out / "summary.json"
    info = json.loads(subprocess.run([cgcm, "info", "--json", str(scene)], check=True,
                                     capture_output=True, text=True).stdout)
    parent = parent_of(scene)
    start = []
    if parent is not None:
        p, _ = run(cgcm, parent, out.parent / parent.stem)  # the parent first (cached like any run)
        start = ["--start-from", str(out.parent / parent.stem)]
    if summary.exists():
        s = json.loads(summary.read_text())
        same_parent = parent is None or s.get("started_from", {}).get("run_id") == p["run_id"]
        if s.get("status") == "finished" and s["scene"]["hash"] == info["scene"]["hash"] and same_parent:
            return s, info
    subprocess.run([cgcm, "run", str(scene), "--out", str(out), "--force", *start], check=True,
                   stdout=subprocess.DEVNULL)
    return json.loads(summary.read_text()), info


def closures(cgcm, **kw):
    args = [f"{k}={v!r}" for k, v in kw.items()]
    q = json.loads(subprocess.run([cgcm, "closures", *args], check=True, capture_output=True,
                                  text=True).stdout)["quantities"]
    return {k: (math.nan if v is None else v) for k, v in q.items()}


def mean(xs):
    return sum(xs) / len(xs)


def block_se(xs, blocks=4):
    """Standard error of the mean of a correlated series: the spread of `blocks` block means."""
    n = len(xs) // blocks
    if n < 1:
        return math.nan
    means = [mean(xs[k * n:(k + 1) * n]) for k in range(blocks)]
    m = mean(means)
    return math.sqrt(sum((b - m) ** 2 for b in means) / (blocks - 1) / blocks)


ARREST_STRAIN = 0.2


def row(cgcm, scene, out):
    s, info = run(cgcm, scene, out)
    series = s["shear"]["series"]
    steady = series[len(series) // 2:]  # the first half is the approach to the sheared steady state
    T = mean([e["temperature"] for e in steady])
    p = mean([e["pressure_Pa"] for e in steady])
    tau = mean([e["shear_stress_Pa"] for e in steady])
    p_se = block_se([e["pressure_Pa"] for e in steady])
    tau_se = block_se([e["shear_stress_Pa"] for e in steady])
    applied = s["shear"].get("stress_applied_Pa", math.nan)
    if math.isfinite(applied):  # stress-controlled: the rate is the material's answer
        rate = mean([e["rate_1_s"] for e in steady])
        rate_se = block_se([e["rate_1_s"] for e in steady])
        strain = abs(rate) * (steady[-1]["time_s"] - steady[0]["time_s"])
    else:
        rate, rate_se, strain = s["shear"]["rate_1_s"], 0.0, math.nan
    arrested = 1.0 if strain < ARREST_STRAIN else 0.0  # an imposed rate's strain is nan: never arrested
    face = max(abs(rate), 1e-300) * info["domain"]["size_m"][2] / 2.0
    if "temperature_local" in steady[0]:
        T_local = mean([e["temperature_local"] for e in steady])
        # the flow is the imposed one when every layer's mean c_x is small against the face speed
        banding = mean([max(abs(c) for c in e["layer_mean_cx_m_s"]) for e in steady]) / face
    else:  # a run of a version before the layer profile
        T_local = banding = math.nan
    part = info["particles"]
    d, rho = part["d"], part["rho_p"]
    box = info["domain"]["size_m"]
    phi = part["count"] * math.pi * d**3 / 6.0 / (box[0] * box[1] * box[2])
    mat = tomllib.loads(scene.read_text())["material"]
    A = mat.get("A_real", 0.0) if info["effects"]["cohesion"] != "off" else 0.0
    # the closures at T relative to the local mean flow (eq. 2.16 takes u_s of the cell, here of
    # ~2 d layers): the whole-box T also counts a profile that departs from the linear one
    T_model = T_local if math.isfinite(T_local) else T
    q = closures(cgcm, phi=phi, T=T_model, gammadot=abs(rate), d=d, rho_s=rho, A=A, s_min=mat.get("s_min_real", 1e-9),
                 e_p=mat.get("e_p", 0.9), mu_p=mat.get("mu_p", 0.5))
    return {
        "scene": scene.stem, "phi": phi, "Bo": info["characteristic"]["Bo"] if A > 0 else 0.0,
        "rate_1_s": rate, "rate_se_1_s": rate_se, "controlled": 1.0 if math.isfinite(applied) else 0.0,
        "loaded": 1.0 if parent_of(scene) is not None else 0.0,
        "stress_applied_Pa": applied, "strain_averaged": strain,
        "arrested": arrested, "T": T, "T_local": T_local, "banding": banding,
        "rate_d_over_sqrtT": abs(rate) * d / math.sqrt(T_model) if T_model > 0 else math.nan,
        "p_Pa": p, "p_se_Pa": p_se, "p_eq3_5_Pa": q["p"], "p_ratio": p / q["p"], "p_ratio_se": p_se / q["p"],
        "p_coh_eq3_28_Pa": q["p_coh"],
        "mu_s_Pa_s": tau / abs(rate) if rate else math.nan, "mu_s_c_eq3_10": q["mu_s_c"],
        "mu_ratio_3_10": tau / abs(rate) / q["mu_s_c"] if rate else math.nan,
        "mu_ratio_se": tau_se / abs(rate) / q["mu_s_c"] if rate else math.nan,
        "mu_s_eq3_13_g9.81": q["mu_s"],
        "tau_Pa": tau, "tau_se_Pa": tau_se, "tau_y_eq3_31_Pa": q["tau_y"], "tau_coh_eq3_29_Pa": q["shear_stress_coh"],
        "tau_ratio_3_29": tau / q["shear_stress_coh"] if q["shear_stress_coh"] > 0 else math.nan,
        "tau_ratio_se": tau_se / q["shear_stress_coh"] if q["shear_stress_coh"] > 0 else math.nan,
        "snapshots_averaged": len(steady),
    }


def read_table(path):
    with open(path) as f:
        rows = list(csv.DictReader(ln for ln in f if not ln.startswith("#")))
    return [{k: (v if k == "scene" else float(v)) for k, v in r.items()} for r in rows]


BANDING_LIMIT = 0.2


def checks(rows):
    """(scene, check, status, statistic, detail) per scene; status pass / fail / not applicable."""
    out = []

    def within(r, key, se_key, tol, what):
        x, se = r[key], r[se_key]
        dev = abs(x - 1) - 2 * (se if math.isfinite(se) else 0.0)
        return ("pass" if dev <= tol else "fail", x, f"{what} = {x:.3f} +- {se:.3f} (within {tol} + 2 se of 1)")

    for r in rows:
        cohesive = r["Bo"] > 0
        controlled = math.isfinite(r.get("stress_applied_Pa", math.nan))
        names = [("tau_eq3.29", "tau_ratio_3_29", "tau_ratio_se", 0.15, "tau / eq. (3.29)")] if cohesive else [
            ("p_eq3.5", "p_ratio", "p_ratio_se", 0.10, "p / eq. (3.5)"),
            ("mu_s_eq3.10", "mu_ratio_3_10", "mu_ratio_se", 0.15, "mu_s / eq. (3.10)")]
        if controlled and r["arrested"] > 0:
            for name, *_ in names:
                out.append((r["scene"], name, "not applicable", r["strain_averaged"],
                            f"arrested under tau_a = {r['stress_applied_Pa']:g} Pa: {r['strain_averaged']:.3f} strain over "
                            f"the averaged half (< {ARREST_STRAIN}), mean rate {r['rate_1_s']:.3g} 1/s: no flow to compare"))
            continue
        if controlled:
            ratio, se = r["tau_Pa"] / r["stress_applied_Pa"], r["tau_se_Pa"] / r["stress_applied_Pa"]
            r2 = dict(r, tau_applied_ratio=ratio, tau_applied_ratio_se=se)
            status, x, detail = within(r2, "tau_applied_ratio", "tau_applied_ratio_se", 0.05, "mean tau / tau_a")
            out.append((r["scene"], "tau_equals_applied", status, x,
                        detail + f" at a mean rate of {r['rate_1_s']:.4g} +- {r['rate_se_1_s']:.2g} 1/s"))
        for name, key, se_key, tol, what in names:
            if math.isfinite(r["banding"]) and r["banding"] > BANDING_LIMIT:
                out.append((r["scene"], name, "not applicable", r["banding"],
                            f"the box shear-bands: layers lag the imposed profile by {r['banding']:.2f} of the face speed "
                            f"(> {BANDING_LIMIT}): not homogeneous shear"))
                continue
            status, x, detail = within(r, key, se_key, tol, what)
            out.append((r["scene"], name, status, x, detail))
    out += yield_checks(rows)
    return out


YIELD_TOLERANCE = 0.15


def yield_checks(rows):
    """Per cohesive stress series (scenes named <group>_stress<tau>): eq. (3.31)'s tau_y against the
    bracket [largest applied stress that arrests the box, smallest that lets it flow]."""
    groups = {}
    for r in rows:
        if r["Bo"] > 0 and math.isfinite(r.get("stress_applied_Pa", math.nan)) and "_stress" in r["scene"]:
            groups.setdefault(r["scene"].rsplit("_stress", 1)[0] + "_stress", []).append(r)
    out = []
    for group, rs in sorted(groups.items()):
        tau_y = rs[0]["tau_y_eq3_31_Pa"]
        stopped = [r["stress_applied_Pa"] for r in rs if r["arrested"] > 0]
        flowing = [r["stress_applied_Pa"] for r in rs if r["arrested"] == 0]
        if not stopped or not flowing:
            out.append((group, "yield_eq3.31", "not applicable", tau_y,
                        f"needs an arrested and a flowing box: {len(stopped)} arrested, {len(flowing)} flowing"))
            continue
        lo, hi = max(stopped), min(flowing)
        inside = lo / (1 + YIELD_TOLERANCE) <= tau_y <= hi * (1 + YIELD_TOLERANCE) and lo < hi
        out.append((group, "yield_eq3.31", "pass" if inside else "fail", tau_y / (0.5 * (lo + hi)),
                    f"eq. (3.31) tau_y = {tau_y:.3g} Pa; the box arrests up to {lo:g} Pa and flows from {hi:g} Pa "
                    f"(bracket widened by {YIELD_TOLERANCE:.0%}; tau_y / bracket middle = {tau_y / (0.5 * (lo + hi)):.2f})"))
    return out


def judge(results, deviations_file):
    listed = {}
    if deviations_file:
        with open(deviations_file) as f:
            for d in csv.DictReader(ln for ln in f if not ln.startswith("#")):
                listed[(d["scene"], d["check"])] = d["reason"]
    bad = []
    for scene, name, status, _, detail in results:
        key = (scene, name)
        if key in listed and status != "fail":
            bad.append(f"{scene}/{name} is listed as a deviation but is '{status}' ({detail})")
        elif key not in listed and status == "fail":
            bad.append(f"{scene}/{name} fails: {detail}")
    known = {(s, n) for s, n, *_ in results}
    bad += [f"{s}/{n}: listed as a deviation, but no such check" for s, n in listed if (s, n) not in known]
    return bad, listed


def write_checks(results, out):
    with open(out / "shear_checks.csv", "w", newline="") as f:
        f.write("# run_shear.py --check: Table 2 in homogeneous simple shear (beyond the paper)\n")
        w = csv.writer(f)
        w.writerow(["scene", "check", "status", "statistic", "detail"])
        for s, n, st, x, d in results:
            w.writerow([s, n, st, f"{x:.6g}", d])


def plot(table, out):
    """shear.png: p / eq. (3.5) and mu_s / eq. (3.10) against phi (non-cohesive), tau / eq. (3.29)
    against the rate (cohesive), and the flow curves of the stress-controlled boxes (applied tau
    against the mean rate; arrested boxes drawn at 1/s, those loaded from rest at 1.4/s) beside eq. (3.29) at the measured rate and
    T and eq. (3.31)'s tau_y; gnuplot pngcairo, skipped when absent."""
    gp = out / "shear.gp"
    t = table.name
    ctl = "column('controlled')"
    at = "(column('arrested')>0?1.0:column('rate_1_s'))"
    gp.write_text(f"""set datafile separator ','
set datafile columnheaders
set datafile missing 'nan'
set terminal pngcairo size 1800,520 noenhanced font ',11'
set output 'shear.png'
set multiplot layout 1,3 title 'Homogeneous simple shear (Lees-Edwards, no gas) against Table 2 - beyond the paper'
set grid; set key top left; set xlabel 'phi'; set ylabel 'measured / model at the measured T'
set yrange [0:1.6]
plot '{t}' using (column('Bo')==0?column('phi')+0.004*{ctl}:NaN):(column('p_ratio')):(column('p_ratio_se')) with yerrorbars pt 7 title 'p / eq. (3.5)', '' using (column('Bo')==0?column('phi')+0.004+0.004*{ctl}:NaN):(column('mu_ratio_3_10')):(column('mu_ratio_se')) with yerrorbars pt 5 title 'mu_s / eq. (3.10)', 1 dt 2 lc 0 notitle
set xlabel 'imposed shear rate [1/s]  (Bo* = 960 at 100/s: shear-banded)'; set logscale x; set xrange [50:2000]
plot '{t}' using ({ctl}==0 && column('Bo')>0 && column('Bo')<500?column('rate_1_s')*0.97:NaN):(column('tau_ratio_3_29')):(column('tau_ratio_se')) with yerrorbars pt 7 title 'tau / eq. (3.29), Bo* = 96', '' using ({ctl}==0 && column('Bo')>500?column('rate_1_s')*1.03:NaN):(column('tau_ratio_3_29')):(column('tau_ratio_se')) with yerrorbars pt 5 title 'tau / eq. (3.29), Bo* = 960', 1 dt 2 lc 0 notitle
set xlabel 'stress-controlled: mean rate [1/s] (arrested: at 1/s)'; set ylabel 'shear stress [Pa]'
set logscale xy; set xrange [0.5:3000]; set yrange [0.005:300]; set key top left font ',9' spacing 0.9
plot '{t}' using ({ctl}>0 && column('loaded')==0 && column('Bo')>500?{at}:NaN):(column('stress_applied_Pa')) with points pt 5 lc 1 title 'applied tau, Bo* = 960, from 30/s', '' using ({ctl}>0 && column('loaded')>0 && column('Bo')>500?{at}*1.4:NaN):(column('stress_applied_Pa')) with points pt 13 ps 1.3 lc 1 title 'applied tau, Bo* = 960, loaded from rest', '' using ({ctl}>0 && column('Bo')>500 && column('arrested')==0?column('rate_1_s'):NaN):(column('tau_coh_eq3_29_Pa')) with points pt 4 lc 1 title 'eq. (3.29) at the measured rate and T', '' using ({ctl}>0 && column('Bo')>500?{at}:NaN):(column('tau_y_eq3_31_Pa')) with lines dt 2 lc 1 title 'eq. (3.31) tau_y, Bo* = 960', '' using ({ctl}>0 && column('loaded')==0 && column('Bo')>0 && column('Bo')<500?{at}:NaN):(column('stress_applied_Pa')) with points pt 7 lc 2 title 'applied tau, Bo* = 96, from 30/s', '' using ({ctl}>0 && column('loaded')>0 && column('Bo')>0 && column('Bo')<500?{at}*1.4:NaN):(column('stress_applied_Pa')) with points pt 11 ps 1.3 lc 2 title 'applied tau, Bo* = 96, loaded from rest', '' using ({ctl}>0 && column('Bo')>0 && column('Bo')<500 && column('arrested')==0?column('rate_1_s'):NaN):(column('tau_coh_eq3_29_Pa')) with points pt 6 lc 2 title 'eq. (3.29), Bo* = 96', '' using ({ctl}>0 && column('Bo')>0 && column('Bo')<500?{at}:NaN):(column('tau_y_eq3_31_Pa')) with lines dt 2 lc 2 title 'eq. (3.31) tau_y, Bo* = 96', '' using ({ctl}>0 && column('Bo')==0?column('rate_1_s'):NaN):(column('stress_applied_Pa')) with points pt 9 lc 3 title 'applied tau, non-cohesive', '' using ({ctl}>0 && column('Bo')==0?column('rate_1_s'):NaN):(column('tau_coh_eq3_29_Pa')) with points pt 8 lc 3 title 'mu_s gamma_dot, eq. (3.10)'
unset multiplot
""")
    if subprocess.run(["sh", "-c", "command -v gnuplot"], capture_output=True).returncode == 0:
        subprocess.run(["gnuplot", gp.name], cwd=out, check=False)


def check_main(argv):
    table = pathlib.Path(argv[0])
    dev = argv[argv.index("--expect-deviations") + 1] if "--expect-deviations" in argv else None
    out = pathlib.Path(argv[argv.index("--out") + 1]) if "--out" in argv else None
    results = checks(read_table(table))
    bad, listed = judge(results, dev)
    for s, n, st, _, d in results:
        note = f"  [deviation: {listed[(s, n)]}]" if (s, n) in listed else ""
        print(f"  {st:<15} {s:<28} {n:<12} {d}{note}")
    counts = {k: sum(1 for r in results if r[2] == k) for k in ("pass", "fail", "not applicable")}
    print(f"shear checks: {counts['pass']} pass, {counts['fail']} fail ({len(listed)} documented deviations), "
          f"{counts['not applicable']} not applicable")
    if out:
        out.mkdir(parents=True, exist_ok=True)
        write_checks(results, out)
    for b in bad:
        print("  UNEXPECTED: " + b)
    return 1 if bad else 0


def main():
    if len(sys.argv) >= 3 and sys.argv[1] == "--check":
        sys.exit(check_main(sys.argv[2:]))
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    cgcm = str(pathlib.Path(sys.argv[1]) / "cgcm")
    out = pathlib.Path(sys.argv[2])
    scenes = [pathlib.Path(a) for a in sys.argv[3:]] or sorted((ROOT / "reproduce/scenes/shear").glob("*.toml"))
    rows = []
    for sc in scenes:
        print("==", sc.stem, flush=True)
        rows.append(row(cgcm, sc, out / "runs" / sc.stem))
    out.mkdir(parents=True, exist_ok=True)
    with open(out / "shear_table.csv", "w", newline="") as f:
        f.write("# Homogeneous shear (Lees-Edwards, no gas) vs Table 2 at the measured T: second-half means of the\n"
                "# whole-box T, p = tr(sigma)/3 and tau = -sigma_xz (eqs. 2.15-2.16); mu_s = tau / gamma_dot.\n"
                "# eq. 3.13 with g = 9.81 (its low-T branch needs a g); eq. 3.29 = mu_s gammadot + tau_y W(x)/x.\n"
                "# banding = max over z layers (~2 d) of |mean c_x| / (gamma_dot L_z / 2): ~0 for homogeneous shear;\n"
                "# T_local: T relative to the layer means (eq. 2.16 with the local u_s), at which the closures are\n"
                "# evaluated (T: relative to the imposed linear profile; the two agree in homogeneous shear).\n"
                "# Stress-controlled: rate = mean of the second half's rates, stress_applied_Pa = tau_a, arrested = 1\n"
                "# when the box slid less than ARREST_STRAIN over that half.\n")
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        for r in rows:
            w.writerow({k: (f"{v:.6g}" if isinstance(v, float) else v) for k, v in r.items()})
    print("table:", out / "shear_table.csv")
    plot(out / "shear_table.csv", out)
    dev = ROOT / "figures" / "reference" / "shear" / "expected_deviations.csv"
    sys.exit(check_main([str(out / "shear_table.csv"), "--out", str(out)]
                        + (["--expect-deviations", str(dev)] if dev.is_file() else [])))


if __name__ == "__main__":
    main()
