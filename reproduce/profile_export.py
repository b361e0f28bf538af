"""reproduce/profile.py, what a profile leaves: index.json (the cases, runs and analyses, every
path relative to its folder), cgcm fit and cgcm figures on it, and the reference copy without
the snapshots (--export-reference). Python standard library only.
"""
from __future__ import annotations

import json
import math
import os
import shutil
import subprocess
from pathlib import Path

from profile_analysis import meshes_of, snapshots_analysed
from profile_plan import ROOT, ProfileError, case_of, relative_to
from profile_runs import cost_entry, start_entry


def with_step_run(info: dict, run_dir: Path) -> dict:
    """cgcm info of this build, with the DEM step and step count the run was made with
    (summary.json) where they differ: a scene that leaves [time_step] to the default keeps
    its text, and so its hash, when the default step changes (2026-12-18: safety 0.5 -> 1), so
    a run made before is still this scene's run, at its own step."""
    summary = run_dir / "summary.json"
    ran = json.loads(summary.read_text()).get("dt") if summary.is_file() else None
    if ran is None or ran == info["time_step"]["dt"]:
        return info
    return {**info, "time_step": {**info["time_step"], "dt": ran, "dt_of_this_build": info["time_step"]["dt"]},
            "run": {**info["run"], "steps": math.ceil(info["run"]["duration_s"] / ran)}}


def write_index(name: str, path: Path, runs: list[dict], infos: dict, meta: dict, results: dict, done: dict,
                out: Path) -> dict:
    """index.json: per run its case, cgcm info, run folder, warm-up, snapshots analysed, wall
    time, start and cost, and its analyses; returned as written."""
    index = {"profile": name, "profile_file": relative_to(os.path.abspath(path), out), "runs": []}
    for r in runs:
        i = dict(infos[r["name"]])
        i["scene"] = {**i["scene"], "file": relative_to(i["scene"]["file"], out)}
        run_dir = out / "runs" / r["name"]
        i = with_step_run(i, run_dir)
        scene_text = (run_dir / "scene.toml").read_text()
        n_after = snapshots_analysed(out / "analysis" / r["name"] / f"mesh{meshes_of(r, meta)[0]:g}")
        index["runs"].append({
            "name": r["name"], "case": case_of(i, scene_text), "info": i,
            "run_dir": relative_to(run_dir, out), "warmup_tau_st": float(r.get("warmup_tau_st", 0.0)),
            "snapshots_analysed": n_after, "wall_s": results[r["name"]]["wall_s"],
            **start_entry(r, run_dir, out), "cost": cost_entry(run_dir),
            "analysis": [{"mesh_d": float(m), "dir": relative_to(out / "analysis" / r["name"] / f"mesh{m:g}", out),
                          "analysis_wall_s": done[(r["name"], m)].get("analysis_wall_s", 0.0)}
                         for m in meshes_of(r, meta)],
        })
    index["cost"] = profile_cost(index["runs"])
    (out / "index.json").write_text(json.dumps(index, indent=1))
    print(f"  index: {out / 'index.json'}")
    print(f"  measured: {index['cost']['cpu_core_hours']:.3g} core-hours of CPU time in the runs, against "
          f"{index['cost']['estimated_core_hours']:.3g} estimated")
    return index


def profile_cost(runs: list[dict]) -> dict:
    """What the profile's runs cost, measured (CPU time of every invocation) and estimated;
    runs whose entry predates the per-invocation sum (an older export, merged) are named."""
    without = [r["name"] for r in runs if "cpu_s_all_invocations" not in r.get("cost", {})]
    return {"cpu_core_hours": sum(r["cost"].get("cpu_s_all_invocations", 0.0) for r in runs) / 3600.0,
            "estimated_core_hours": sum(r["info"]["run"]["estimated_core_hours"] for r in runs),
            "basis": "CPU time (user + system) of every cgcm run invocation of each run (runs/<run>.wall.json), "
                     "against cgcm info's estimate",
            **({"runs_not_counted": without} if without else {})}


def fit_and_figures(cgcm: Path, out: Path, name: str) -> int:
    """cgcm fit, then cgcm figures --check (with the reference's expected deviations when there
    are any) on index.json, each when this build has it; the first nonzero exit status."""
    rc = 0
    deviations = ROOT / "figures" / "reference" / name / "expected_deviations.csv"
    fig_args = ["--check"] + (["--expect-deviations", str(deviations)] if deviations.is_file() else [])
    for sub, extra in (("fit", []), ("figures", fig_args)):
        if not has_subcommand(cgcm, sub):
            print(f"  cgcm {sub}: not in this build")
            continue
        cmd = [str(cgcm), sub, str(out / "index.json"), "--out", str(out / sub), *extra]
        print("  $ " + " ".join(cmd), flush=True)
        r = subprocess.run(cmd)
        if r.returncode != 0:
            print(f"  cgcm {sub} exited with {r.returncode}")
            rc = rc or r.returncode
    return rc


def kept_runs(out_index: dict, dest: Path) -> tuple[list[dict], list[str]]:
    """For a merge: the reference's runs (index entries, paths already relative to dest) that
    the output's index lacks, and the reference's accuracy-cost rows of those runs."""
    old_file = dest / "index.json"
    if not old_file.is_file():
        raise ProfileError(f"--merge-reference: {old_file} does not exist: nothing to merge into")
    new_names = {r["name"] for r in out_index["runs"]}
    kept = [r for r in json.loads(old_file.read_text())["runs"] if r["name"] not in new_names]
    names = {r["name"] for r in kept}
    acc = dest / "accuracy_cost.csv"
    rows = [line for line in acc.read_text().splitlines(keepends=True)
            if not line.startswith("#") and line.split(",", 1)[0] in names] if acc.is_file() else []
    return kept, rows


def export_reference(out: Path, dest: Path, merge: bool = False) -> None:
    """Copy what figure checks and readers need without the snapshots: index.json, every
    analysis table (CSV, no .vti), the accuracy-cost table, the fit and the figure tables and
    plots. The copy is a self-contained index: the analysis tables keep their paths relative to
    the index, run_dir keeps naming the (not copied) run folder of that layout, and the paths
    that point outside the output folder (profile file, scene files, where it was exported
    from) are rewritten relative to the copy's folder. With `merge`, the reference's runs that
    this output lacks stay (their index entries, tables and accuracy-cost rows), after this
    output's: a profile redone case by case keeps the cases it did not redo. The fit and the
    figures are then the caller's to redo on the merged copy (fit_and_figures)."""
    if not (out / "index.json").is_file():
        raise ProfileError(f"--export-reference: {out / 'index.json'} does not exist: run the profile first")
    index = json.loads((out / "index.json").read_text())
    kept, kept_rows = kept_runs(index, dest) if merge else ([], [])
    keep = {"expected_deviations.csv", "README.md"}  # written by hand beside the tables
    if merge:  # the kept runs' tables stay where their index entries name them
        keep |= {"analysis"}
    if dest.exists():
        for f in dest.iterdir():
            if f.name in keep:
                continue
            shutil.rmtree(f) if f.is_dir() else f.unlink()
    if merge:  # the redone runs' old tables go (a run's meshes may differ)
        for r in index["runs"]:
            shutil.rmtree(dest / "analysis" / r["name"], ignore_errors=True)
    dest.mkdir(parents=True, exist_ok=True)

    def rebase(p: str) -> str:
        return os.path.relpath(os.path.join(out, p), dest)
    if "profile_file" in index:
        index["profile_file"] = rebase(index["profile_file"])
    for run in index["runs"]:
        scene = run.get("info", {}).get("scene", {})
        if "file" in scene:
            scene["file"] = rebase(scene["file"])
    index["exported_from"] = rebase(".")
    index["note"] = "analysis tables of a profile run, without the snapshots (run_dir is not included)"
    if kept:
        index["runs"] += kept
        index["note"] += f"; merged: {', '.join(r['name'] for r in kept)} kept from an earlier export"
        index["cost"] = profile_cost(index["runs"])
    (dest / "index.json").write_text(json.dumps(index, indent=1))
    n = 0
    for run in index["runs"]:
        for a in run["analysis"]:
            for f in sorted((out / a["dir"]).glob("*.csv")):
                target = dest / a["dir"] / f.name
                target.parent.mkdir(parents=True, exist_ok=True)
                shutil.copy2(f, target)
                n += 1
    for extra in ("accuracy_cost.csv",):
        if (out / extra).is_file():
            shutil.copy2(out / extra, dest / extra)
            n += 1
    if kept_rows:
        with open(dest / "accuracy_cost.csv", "a") as f:
            f.writelines(kept_rows)
    for sub in ("fit", "figures"):
        for f in sorted((out / sub).glob("*")) if (out / sub).is_dir() else []:
            if f.suffix in (".csv", ".png", ".json", ".txt", ".gp") and f.is_file():
                (dest / sub).mkdir(exist_ok=True)
                shutil.copy2(f, dest / sub / f.name)
                n += 1
    print(f"  reference: {n} files copied to {dest}")


def has_subcommand(cgcm: Path, name: str) -> bool:
    r = subprocess.run([str(cgcm), "--help"], capture_output=True, text=True)
    return any(line.strip().startswith(name + " ") or line.strip() == name for line in r.stdout.splitlines())
