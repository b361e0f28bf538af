"""reproduce/profile.py, the analysis: cgcm-analyze of every run on every mapping mesh (kept
while its stamp matches), and what statistical accuracy costs in time (accuracy_cost.csv/.png).
Python standard library only.
"""
from __future__ import annotations

import concurrent.futures as cf
import csv
import hashlib
import json
import math
import shutil
import statistics
import subprocess
import time
from pathlib import Path

from profile_plan import ProfileError, read_json
from profile_runs import snapshot_files


def meshes_of(run: dict, meta: dict) -> list:
    """The mapping meshes a run is analysed on: its own mesh_d, else the profile's."""
    return run.get("mesh_d", meta.get("mesh_d", [3]))


def snapshots_analysed(adir: Path) -> int:
    """Snapshots after the warm-up in an analysis (rows of snapshot_series.csv with analysed = 1)."""
    return sum(1 for row in read_table(adir / "snapshot_series.csv") if row["analysed"] == 1.0)


def analysis_args(prof: dict) -> list[str]:
    a = prof.get("analysis", {})
    flag = {"min_count": "--min-count", "T_bins_per_decade": "--T-bins-per-decade", "div_bins": "--div-bins",
            "phi_bins": "--phi-bins", "div_max": "--div-max"}
    out = []
    for key, value in sorted(a.items()):
        out += [flag[key], str(value)]
    return out


# cgcm-analyze writes the run paths of its "# runs:" header relative to the index folder; the
# stamps say so, so that tables written with absolute paths by an older driver are redone.
HEADER_PATHS = "relative to the index folder"


def analyzer_id(analyze: Path) -> str:
    """The cgcm-analyze build (a digest of the executable): another build may write other or
    more tables, so an analysis stamped by another build is redone (the runs are kept)."""
    return hashlib.sha256(analyze.read_bytes()).hexdigest()[:16]


def analyse(analyze: Path, prof: dict, run: dict, run_dir: Path, out_dir: Path, mesh: float,
            t_min: float, vti: bool, base: Path) -> dict:
    summary = read_json(run_dir / "summary.json") or {}
    snaps = [p.name for p in snapshot_files(run_dir)]
    stamp = {"run_id": summary.get("run_id"), "snapshots": snaps, "mesh_d": mesh, "t_min": t_min,
             "options": analysis_args(prof), "vti": vti, "header_paths": HEADER_PATHS,
             "analyzer": analyzer_id(analyze)}
    old = read_json(out_dir / "stamp.json")
    if old == stamp and (out_dir / "pressure.csv").is_file():
        return {"state": "kept", **(read_json(out_dir / "timing.json") or {})}
    cmd = [str(analyze), str(run_dir), "--mesh", str(mesh), "--out", str(out_dir), "--t-min", repr(t_min),
           "--overwrite", "--relative-to", str(base), *analysis_args(prof)]
    if not vti:
        cmd.append("--no-vti")
    if out_dir.exists():
        shutil.rmtree(out_dir)
    out_dir.mkdir(parents=True)
    t0 = time.monotonic()
    r = subprocess.run(cmd, capture_output=True, text=True)
    wall = time.monotonic() - t0
    (out_dir / "cgcm-analyze.log").write_text("$ " + " ".join(cmd) + "\n" + r.stdout + r.stderr)
    if r.returncode != 0:
        raise ProfileError(f"cgcm-analyze failed for run '{run['name']}', mesh {mesh} d:\n{r.stderr.strip()}")
    timing = {"analysis_wall_s": wall}
    (out_dir / "timing.json").write_text(json.dumps(timing))
    (out_dir / "stamp.json").write_text(json.dumps(stamp, indent=1))
    return {"state": "ran", **timing}


def analyse_all(analyze: Path, prof: dict, runs: list[dict], infos: dict, out: Path, jobs: int) -> dict:
    """Every run's snapshots after its warm-up on every mesh, `jobs` at a time; the result of
    analyse() by (run name, mesh)."""
    meta = prof.get("profile", {})
    tasks = []
    for r in runs:
        i = infos[r["name"]]
        t_min = float(r.get("warmup_tau_st", 0.0)) * i["characteristic"]["tau_st"]
        for m in meshes_of(r, meta):
            adir = out / "analysis" / r["name"] / f"mesh{m:g}"
            tasks.append((r, m, adir, t_min))
    done = {}
    with cf.ThreadPoolExecutor(max_workers=jobs) as ex:
        futs = {ex.submit(analyse, analyze, prof, r, out / "runs" / r["name"], adir, float(m), t_min,
                          float(m) == 3.0, out): (r["name"], m, adir) for r, m, adir, t_min in tasks}
        for fut in cf.as_completed(futs):
            rn, m, adir = futs[fut]
            done[(rn, m)] = fut.result()
            print(f"  analysis {rn:<22} mesh {m:g} d  {done[(rn, m)]['state']}", flush=True)
    return done


def read_table(path: Path) -> list[dict]:
    with open(path) as f:
        lines = [ln for ln in f if not ln.startswith("#")]
    return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(lines)]


def median_relative_se(rows: list[dict], value: str, se: str) -> tuple[float, int]:
    rel = [abs(r[se] / r[value]) for r in rows
           if math.isfinite(r.get(value, math.nan)) and math.isfinite(r.get(se, math.nan)) and r[value] != 0]
    return (statistics.median(rel) if rel else math.nan), len(rel)


def headline_errors(adir: Path) -> dict:
    """The statistical error of the headline quantities of one analysis (median over bins of
    the relative snapshot-to-snapshot standard error) and the number of bins behind each."""
    out = {}
    for key, table, value, se in (("p_over_rho_s_T", "pressure.csv", "p_over_rho_s_T", "p_over_rho_s_T_se"),
                                  ("mu_s", "shear_viscosity.csv", "mu_s", "mu_s_se"),
                                  ("J_0", "pte_balance.csv", "J_intercept", "J_intercept_se")):
        f = adir / table
        rows = read_table(f) if f.is_file() else []
        e, n = median_relative_se(rows, value, se)
        out[key] = {"median_relative_se": e, "bins": n}
    return out


def cost_row(run: dict, mesh_d: float, snapshots: int, wall_s: float, adir: Path) -> dict:
    """One row of accuracy_cost.csv: the run, its box, the mesh and snapshot count, the wall
    time and the headline errors of the analysis in adir."""
    info = run["info"]
    return {"run": run["name"], "box_d": "x".join(f"{v:g}" for v in info["domain"]["size_d"]),
            "particles": info["particles"]["count_estimate"], "mesh_d": mesh_d, "snapshots": snapshots,
            "wall_s": wall_s,
            **{f"{q}_{m}": v for q, e in headline_errors(adir).items()
               for m, v in (("rel_se", e["median_relative_se"]), ("bins", e["bins"]))}}


def cost_rows_as_run(index: dict, out: Path) -> tuple[list[dict], list[tuple]]:
    """The rows of every analysis as run (all snapshots after the warm-up, every mesh), and the
    snapshot-count subsets still to cost: the first quarter and half of them, on the 3 d mesh."""
    rows = []
    work = []
    for run in index["runs"]:
        run_dir = out / run["run_dir"]
        t_min = run["warmup_tau_st"] * run["case"]["tau_st"]
        duration = run["info"]["run"]["duration_s"]
        for a in run["analysis"]:
            rows.append(cost_row(run, a["mesh_d"], run["snapshots_analysed"],
                                 run["wall_s"] + a.get("analysis_wall_s", 0.0), out / a["dir"]))
        # snapshot-count subsets on the 3 d mesh
        n_after = run["snapshots_analysed"]
        for k in sorted({max(2, n_after // 4), max(2, n_after // 2)}):
            if k >= n_after:
                continue
            sub = out / "accuracy" / run["name"] / f"snapshots{k}"
            work.append((run, run_dir, sub, k, t_min, duration))
    return rows, work


def subset_cost_row(analyze: Path, prof: dict, out: Path, item: tuple) -> dict:
    """The row of one snapshot-count subset: cgcm-analyze of the first k snapshots after the
    warm-up (kept while its stamp matches); its wall time is the run's up to the last snapshot
    used plus the analysis."""
    run, run_dir, sub, k, t_min, duration = item
    after = [p for p in snapshot_files(run_dir)][-run["snapshots_analysed"]:][:k]
    run_id = (read_json(run_dir / "summary.json") or {}).get("run_id")
    stamp = {"run_id": run_id, "files": [p.name for p in after], "options": analysis_args(prof),
             "header_paths": HEADER_PATHS, "analyzer": analyzer_id(analyze)}
    if read_json(sub / "stamp.json") != stamp:
        if sub.exists():
            shutil.rmtree(sub)
        sub.mkdir(parents=True)
        t0 = time.monotonic()
        cmd = [str(analyze), *map(str, after), "--mesh", "3", "--out", str(sub), "--no-vti",
               "--relative-to", str(out), *analysis_args(prof)]
        r = subprocess.run(cmd, capture_output=True, text=True)
        if r.returncode != 0:
            raise ProfileError(f"cgcm-analyze (subset) failed: {r.stderr.strip()}")
        (sub / "timing.json").write_text(json.dumps({"analysis_wall_s": time.monotonic() - t0}))
        (sub / "stamp.json").write_text(json.dumps(stamp))
    t_needed = t_min + k * (duration - t_min) / run["snapshots_analysed"]
    wall = run["wall_s"] * t_needed / duration + (read_json(sub / "timing.json") or {}).get("analysis_wall_s", 0.0)
    return cost_row(run, 3, k, wall, sub)


def write_accuracy_cost(dest: Path, rows: list[dict], cols: list[str], profile: str) -> None:
    with open(dest, "w") as f:
        f.write(f"# What statistical accuracy costs in time, profile {profile}: per run, mapping mesh and\n"
                "# snapshot count, the wall time (run up to the last snapshot used + analysis) and the median over\n"
                "# bins of the relative snapshot-to-snapshot standard error of p/(rho_s T) (pressure.csv),\n"
                "# mu_s (shear_viscosity.csv) and J_0 (pte_balance.csv), with the number of bins behind each.\n")
        f.write("# units: " + ",".join({"wall_s": "s"}.get(c, "1") for c in cols) + "\n")
        w = csv.DictWriter(f, fieldnames=cols)
        w.writeheader()
        for r in rows:
            w.writerow({k: (f"{v:.6g}" if isinstance(v, float) else v) for k, v in r.items()})


def accuracy_cost(analyze: Path, prof: dict, index: dict, out: Path, jobs: int) -> None:
    """Wall time against the statistical error of p/(rho_s T), mu_s and J_0, over box size and
    mapping mesh (as run) and snapshot count (the first k snapshots after the warm-up)."""
    rows, work = cost_rows_as_run(index, out)
    with cf.ThreadPoolExecutor(max_workers=jobs) as ex:
        rows += list(ex.map(lambda item: subset_cost_row(analyze, prof, out, item), work))
    rows.sort(key=lambda r: (r["run"], r["mesh_d"], r["snapshots"]))
    dest = out / "accuracy_cost.csv"
    cols = list(rows[0].keys()) if rows else []
    write_accuracy_cost(dest, rows, cols, index["profile"])
    print(f"  accuracy-cost table: {dest}")
    plot_accuracy_cost(dest, cols, index["profile"])
    for r in rows:
        print(f"    {r['run']:<22} box {r['box_d']:<9} mesh {r['mesh_d']:g} d  {r['snapshots']:>3} snapshots  "
              f"{r['wall_s']:7.0f} s   rel. se: p/(rho_s T) {r['p_over_rho_s_T_rel_se']:.3f} ({r['p_over_rho_s_T_bins']} bins), "
              f"mu_s {r['mu_s_rel_se']:.3f} ({r['mu_s_bins']}), J_0 {r['J_0_rel_se']:.3f} ({r['J_0_bins']})")


def plot_accuracy_cost(table: Path, cols: list[str], profile: str) -> None:
    """accuracy_cost.png: relative standard error against wall time, one panel per headline
    quantity, one point per row of the table (gnuplot, when installed)."""
    if not shutil.which("gnuplot") or not cols:
        return
    c = {name: k + 1 for k, name in enumerate(cols)}
    panels = []
    for q, label in (("p_over_rho_s_T", "p/(rho_s T)"), ("mu_s", "mu_s"), ("J_0", "J_0")):
        panels.append(f"""set title '{label}'
plot '{table.name}' every ::0 using (column({c['wall_s']})):(column({c[q + '_rel_se']})):(column({c['snapshots']})) \\
     with points pt 7 ps 1.2 lc palette notitle, \\
     '' using (column({c['wall_s']})):(column({c[q + '_rel_se']})):(sprintf('%s %gd', strcol({c['run']}), column({c['mesh_d']}))) \\
     with labels font ',7' offset 0,0.8 notitle""")
    script = f"""set datafile separator ','
set datafile commentschars '#'
set key autotitle columnhead
set terminal pngcairo size 1500,500 noenhanced
set output '{table.with_suffix(".png").name}'
set multiplot layout 1,3 title 'profile {profile}: median relative standard error of the bins vs wall time (colour: snapshots)'
set logscale xy
set xlabel 'wall time [s] (run to the last snapshot used + analysis)'
set ylabel 'median relative se'
set grid
set cbrange [0:*]
""" + "\n".join(panels) + "\nunset multiplot\n"
    gp = table.with_suffix(".gp")
    gp.write_text(script)
    subprocess.run(["gnuplot", gp.name], capture_output=True, cwd=table.parent)  # the script names files, not paths
