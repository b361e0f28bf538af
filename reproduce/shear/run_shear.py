#!/usr/bin/env python3
"""Homogeneous simple shear (Lees-Edwards, no gas) against Table 2: runs the scenes of
reproduce/scenes/shear with `cgcm run`, averages the whole-box T, p and tau of the second
half of each run's snapshots (summary.json "shear" series) and writes, per scene, the
measured values next to eqs. (3.5), (3.10), (3.13), (3.31) and (3.29) at the measured T
(`cgcm closures`). Usage: run_shear.py BUILD OUT [SCENE ...]. Resumable: a run whose
summary says finished for the same scene hash is not run again."""
import csv
import json
import math
import pathlib
import subprocess
import sys
import tomllib

ROOT = pathlib.Path(__file__).resolve().parents[2]


def run(cgcm, scene, out):
    summary = out / "summary.json"
    info = json.loads(subprocess.run([cgcm, "info", "--json", str(scene)], check=True,
                                     capture_output=True, text=True).stdout)
    if summary.exists():
        s = json.loads(summary.read_text())
        if s.get("status") == "finished" and s["scene"]["hash"] == info["scene"]["hash"]:
            return s, info
    subprocess.run([cgcm, "run", str(scene), "--out", str(out), "--force"], check=True,
                   stdout=subprocess.DEVNULL)
    return json.loads(summary.read_text()), info


def closures(cgcm, **kw):
    args = [f"{k}={v!r}" for k, v in kw.items()]
    q = json.loads(subprocess.run([cgcm, "closures", *args], check=True, capture_output=True,
                                  text=True).stdout)["quantities"]
    return {k: (math.nan if v is None else v) for k, v in q.items()}


def mean(xs):
    return sum(xs) / len(xs)


def row(cgcm, scene, out):
    s, info = run(cgcm, scene, out)
    series = s["shear"]["series"]
    steady = series[len(series) // 2:]  # the first half is the approach to the sheared steady state
    T = mean([e["temperature"] for e in steady])
    p = mean([e["pressure_Pa"] for e in steady])
    tau = mean([e["shear_stress_Pa"] for e in steady])
    face = abs(s["shear"]["rate_1_s"]) * info["domain"]["size_m"][2] / 2.0
    if "temperature_local" in steady[0]:
        T_local = mean([e["temperature_local"] for e in steady])
        # the flow is the imposed one when every layer's mean c_x is small against the face speed
        banding = mean([max(abs(c) for c in e["layer_mean_cx_m_s"]) for e in steady]) / face
    else:  # a run of a version before the layer profile
        T_local = banding = math.nan
    rate = s["shear"]["rate_1_s"]
    part = info["particles"]
    d, rho = part["d"], part["rho_p"]
    box = info["domain"]["size_m"]
    phi = part["count"] * math.pi * d**3 / 6.0 / (box[0] * box[1] * box[2])
    mat = tomllib.loads(scene.read_text())["material"]
    A = mat.get("A_real", 0.0) if info["effects"]["cohesion"] != "off" else 0.0
    q = closures(cgcm, phi=phi, T=T, gammadot=abs(rate), d=d, rho_s=rho, A=A, s_min=mat.get("s_min_real", 1e-9),
                 e_p=mat.get("e_p", 0.9), mu_p=mat.get("mu_p", 0.5))
    return {
        "scene": scene.stem, "phi": phi, "Bo": info["characteristic"]["Bo"] if A > 0 else 0.0,
        "rate_1_s": rate, "T": T, "T_local": T_local, "banding": banding,
        "rate_d_over_sqrtT": abs(rate) * d / math.sqrt(T),
        "p_Pa": p, "p_eq3_5_Pa": q["p"], "p_ratio": p / q["p"],
        "p_coh_eq3_28_Pa": q["p_coh"],
        "mu_s_Pa_s": tau / abs(rate), "mu_s_c_eq3_10": q["mu_s_c"], "mu_ratio_3_10": tau / abs(rate) / q["mu_s_c"],
        "mu_s_eq3_13_g9.81": q["mu_s"],
        "tau_Pa": tau, "tau_y_eq3_31_Pa": q["tau_y"], "tau_coh_eq3_29_Pa": q["shear_stress_coh"],
        "tau_ratio_3_29": tau / q["shear_stress_coh"] if q["shear_stress_coh"] > 0 else math.nan,
        "snapshots_averaged": len(steady),
    }


def main():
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
                "# T_local: T relative to the layer means (eq. 2.16 with the local u_s).\n")
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        for r in rows:
            w.writerow({k: (f"{v:.6g}" if isinstance(v, float) else v) for k, v in r.items()})
    print("table:", out / "shear_table.csv")


if __name__ == "__main__":
    main()
