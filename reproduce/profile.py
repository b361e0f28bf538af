#!/usr/bin/env python3
"""Run a reproduce profile: fluidization runs -> cgcm-analyze tables -> index.json -> fit, figures.

    reproduce/profile.py PROFILE [--build build] [--out DIR] [--jobs N] [--dry-run] [--only a,b]

PROFILE is quick, workstation or paper (reproduce/profiles/<name>.toml) or a path to such a
file. Before anything runs, the plan is printed: every run with its particles, steps and the
estimated core-hours (`cgcm info --json`), and the wall time at the profile's parallelism.
Resumable: a run whose summary.json says "finished" for the same scene hash and duration is
kept; a run with a checkpoint but no finished summary (interrupted or killed) continues with
`cgcm run --resume`; an analysis whose stamp names the same run id, snapshots and options
is kept. Layout and index.json: reproduce/profiles/README.md. Every path written into the
output folder (index.json, the tables' "# runs:" headers, what cgcm fit and cgcm figures echo)
is relative to the folder holding index.json, so the folder can be copied or committed.
Python standard library only.
"""
from __future__ import annotations

import argparse
import concurrent.futures as cf
import csv
import hashlib
import json
import math
import os
import shutil
import statistics
import subprocess
import sys
import time
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
PROFILES = ROOT / "reproduce" / "profiles"
ANALYSIS_KEYS = {"min_count", "T_bins_per_decade", "div_bins", "phi_bins", "div_max"}
RUN_KEYS = {"name", "scene", "set", "warmup_tau_st", "mesh_d", "start_from", "start_at_tau_st"}


class ProfileError(Exception):
    pass


def load_profile(arg: str) -> tuple[Path, dict]:
    path = Path(arg)
    if not path.suffix:
        path = PROFILES / f"{arg}.toml"
    if not path.is_file():
        known = ", ".join(sorted(p.stem for p in PROFILES.glob("*.toml")))
        raise ProfileError(f"no profile '{arg}' ({path}); known: {known}")
    with open(path, "rb") as f:
        prof = tomllib.load(f)
    for key in prof:
        if key not in ("profile", "analysis", "run"):
            raise ProfileError(f"{path}: unknown table [{key}] (allowed: profile, analysis, run)")
    for key in prof.get("analysis", {}):
        if key not in ANALYSIS_KEYS:
            raise ProfileError(f"{path}: [analysis] {key} is not a known key (allowed: {', '.join(sorted(ANALYSIS_KEYS))})")
    names = set()
    for k, run in enumerate(prof.get("run", [])):
        for key in run:
            if key not in RUN_KEYS:
                raise ProfileError(f"{path}: [[run]] #{k + 1} key '{key}' is not known (allowed: {', '.join(sorted(RUN_KEYS))})")
        for key in ("name", "scene"):
            if key not in run:
                raise ProfileError(f"{path}: [[run]] #{k + 1} has no '{key}'")
        if run["name"] in names:
            raise ProfileError(f"{path}: run name '{run['name']}' appears twice")
        names.add(run["name"])
        run["scene_path"] = (path.parent / run["scene"]).resolve()
        if not run["scene_path"].is_file():
            raise ProfileError(f"{path}: run '{run['name']}': scene {run['scene_path']} does not exist")
        if float(run.get("warmup_tau_st", 0.0)) < 0:
            raise ProfileError(f"{path}: run '{run['name']}': warmup_tau_st must be >= 0")
    if not prof.get("run"):
        raise ProfileError(f"{path}: no [[run]]")
    check_start_from(path, prof["run"])
    return path, prof


def check_start_from(path: Path, runs: list[dict]) -> None:
    """start_from names another run of the profile, whose final checkpoint the run starts from
    (cgcm run --start-from): e.g. a cohesive run from the non-cohesive run of its case at its
    statistical steady state. The chain must end in a run that starts from its scene."""
    by_name = {r["name"]: r for r in runs}
    for run in runs:
        if "start_at_tau_st" in run and ("start_from" not in run or not float(run["start_at_tau_st"]) >= 0):
            raise ProfileError(f"{path}: run '{run['name']}': start_at_tau_st needs start_from and must be >= 0")
        if "start_from" not in run:
            continue
        parent = run["start_from"]
        if not isinstance(parent, str) or parent not in by_name or parent == run["name"]:
            raise ProfileError(f"{path}: run '{run['name']}': start_from = {parent!r} must name another run of "
                               f"this profile (one of {', '.join(sorted(set(by_name) - {run['name']}))})")
        seen = {run["name"]}
        while parent is not None:
            if parent in seen:
                raise ProfileError(f"{path}: run '{run['name']}': start_from forms a cycle through '{parent}'")
            seen.add(parent)
            parent = by_name[parent].get("start_from")


def set_args(run: dict) -> list[str]:
    out = []
    for s in run.get("set", []):
        out += ["--set", s]
    return out


def scene_info(cgcm: Path, run: dict) -> dict:
    r = subprocess.run([str(cgcm), "info", str(run["scene_path"]), *set_args(run), "--json"],
                       capture_output=True, text=True)
    if r.returncode != 0:
        raise ProfileError(f"run '{run['name']}': cgcm info failed:\n{r.stderr.strip()}")
    return json.loads(r.stdout)


def case_of(info: dict, scene_text: str) -> dict:
    with_scene = tomllib.loads(scene_text)
    mat, gas = with_scene.get("material", {}), with_scene.get("gas", {})
    ch = info["characteristic"]
    return {
        "Fr_p": ch["Fr_p"], "phi_mean": info["particles"]["phi"], "Bo": ch.get("Bo", 0.0),
        "drag": info.get("gas", {}).get("drag", "none"),
        "cohesion": info["effects"]["cohesion"],
        "d": info["particles"]["d"], "rho_p": info["particles"]["rho_p"], "g": ch["g_used"],
        "v_t": ch["v_t"], "tau_st": ch["tau_st"], "A_real": float(mat.get("A_real", 0.0)),
        "e_p": float(mat.get("e_p", 0.9)), "mu_p": float(mat.get("mu_p", 0.5)),
        "mu_g": float(gas.get("mu_g", 1.8e-5)), "rho_g": float(gas.get("rho_g", 1.3)),
    }


def relative_to(path, base: Path) -> str:
    """path (absolute, or relative to base) relative to base, lexically: the rule for every path
    written into a profile's output folder, base being the folder of index.json."""
    return os.path.relpath(os.path.join(base, path), base)


def read_json(path: Path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, json.JSONDecodeError):
        return None


class StartPoint:
    """Where a staged run starts: the final checkpoint of run `dir` or, with start_at_tau_st,
    its first snapshot at or after that time (a fluidized window of a run that later slugs;
    `cgcm run --start-from` a snapshot: the particles, springs from zero, fresh gas)."""

    def __init__(self, run_dir: Path, at_s: float | None):
        self.dir, self.at_s = run_dir, at_s

    def _snapshot(self, summary: dict) -> tuple[Path, int] | None:
        dt = summary.get("dt", 0.0)
        for f in snapshot_files(self.dir):
            step = int(f.stem.split("_")[1])
            if step * dt >= self.at_s * (1 - 1e-9):
                return f, step
        return None

    def record(self) -> dict | None:
        """The parent's id and the state's time (checkpoint) or step (snapshot); None while the
        parent has not finished or has no such snapshot."""
        summary = read_json(self.dir / "summary.json")
        if summary is None or summary.get("status") != "finished" or "checkpoint" not in summary:
            return None
        if self.at_s is None:
            return {"run_id": summary.get("run_id"), "time_s": summary["checkpoint"]["time_s"]}
        snap = self._snapshot(summary)
        return None if snap is None else {"run_id": summary.get("run_id"), "step": snap[1], "file": snap[0]}

    def file(self) -> Path:
        return self.dir / "checkpoint.h5" if self.at_s is None else self.record()["file"]

    def matches(self, was: dict) -> bool:
        now = self.record()
        return now is not None and all(was.get(k) == now[k] for k in now if k != "file")


def started_from_stale(run_dir: Path, start: StartPoint | None) -> bool:
    """True when the run in run_dir began from another state than the parent's current one
    (the parent was rerun or extended since), so it must be run again."""
    if start is None:
        return False
    summary = read_json(run_dir / "summary.json")
    if summary is None:
        return False  # a killed run: its checkpoint carries started_from, --resume keeps it
    return not start.matches(summary.get("started_from") or {})


def run_state(run_dir: Path, info: dict, parent_dir: "StartPoint | None" = None) -> str:
    """'done', 'resume', 'new' or 'replace' (the directory holds a run of another scene, or one
    started from another state of its parent run)."""
    if started_from_stale(run_dir, parent_dir) and run_dir.exists() and any(run_dir.iterdir()):
        return "replace"
    summary = read_json(run_dir / "summary.json")
    if summary is not None:
        same = summary.get("scene", {}).get("hash") == info["scene"]["hash"]
        # "finished" is written only when the run reached its duration (the same hash: the same
        # duration); its last time may sit up to one coupling interval below the nominal end
        if same and summary.get("status") == "finished":
            return "done"
        if not same and summary.get("status") == "finished":
            return "replace"
    if (run_dir / "checkpoint.h5").is_file():
        return "resume"
    return "replace" if run_dir.exists() and any(run_dir.iterdir()) else "new"


def fraction_left(run_dir: Path, info: dict, state: str) -> float:
    """The part of a run still to compute: 0 when done, the part after its checkpoint when it
    resumes (from the summary an interrupted run leaves; all of it when there is none)."""
    if state == "done":
        return 0.0
    if state != "resume":
        return 1.0
    ck = (read_json(run_dir / "summary.json") or {}).get("checkpoint", {})
    duration = info["run"]["duration_s"]
    return max(0.0, 1.0 - ck.get("time_s", 0.0) / duration) if duration > 0 else 1.0


def log_line(log: Path, text: str) -> None:
    with open(log, "a") as f:
        f.write(text + "\n")


def execute_run(cgcm: Path, run: dict, run_dir: Path, info: dict, parent_dir: StartPoint | None = None) -> dict:
    state = run_state(run_dir, info, parent_dir)
    book = run_dir.parent / f"{run['name']}.wall.json"  # wall time of every invocation
    walls = read_json(book) or {"invocations": []}
    if state == "done":
        wall = sum(i["wall_s"] for i in walls["invocations"] if i.get("rc", 0) == 0)
        if wall == 0.0:  # finished outside this driver (by hand, or its driver was stopped): the run's own record
            wall = float((read_json(run_dir / "summary.json") or {}).get("wall_s", 0.0))
        return {"state": "kept", "wall_s": wall}
    if state in ("new", "replace"):  # a fresh run: the wall time of an earlier one does not count
        walls = {"invocations": []}
    run_dir.parent.mkdir(parents=True, exist_ok=True)
    log = run_dir.parent / f"{run['name']}.log"
    base = [str(cgcm), "run", str(run["scene_path"]), *set_args(run), "--out", str(run_dir), "--quiet"]
    fresh = base + ["--force"]
    if parent_dir is not None:
        if parent_dir.record() is None:
            raise ProfileError(f"run '{run['name']}' starts from run '{run['start_from']}', which has not finished "
                               f"or has no snapshot at start_at_tau_st ({parent_dir.dir})")
        fresh += ["--start-from", str(parent_dir.file())]
    attempts = [base + ["--resume"], fresh] if state == "resume" else [fresh]
    for k, cmd in enumerate(attempts):
        t0 = time.monotonic()
        with open(log, "a") as out:
            out.write("$ " + " ".join(cmd) + "\n")
            out.flush()
            rc, cpu = run_with_cpu_time(cmd, out)
        wall = time.monotonic() - t0
        walls["invocations"].append({"cmd": "--resume" if "--resume" in cmd else "--force", "wall_s": wall,
                                     "cpu_s": cpu, "rc": rc})
        book.write_text(json.dumps(walls, indent=1))
        if rc == 0:
            return {"state": "resumed" if "--resume" in cmd else "ran",
                    "wall_s": sum(i["wall_s"] for i in walls["invocations"] if i["rc"] == 0)}
        if k + 1 < len(attempts):
            log_line(log, "resume refused (see above): starting the run again with --force")
    raise ProfileError(f"run '{run['name']}' failed (exit {rc}); log: {log}")


def run_with_cpu_time(cmd: list[str], out) -> tuple[int, float]:
    """Runs cmd with its output to `out`; its exit status and the CPU seconds (user + system)
    it used. On a shared machine the CPU time is what a run costs, the wall time also
    measures the other work beside it (the cost model is calibrated on both)."""
    proc = subprocess.Popen(cmd, stdout=out, stderr=subprocess.STDOUT)
    _, status, usage = os.wait4(proc.pid, 0)
    proc.returncode = os.waitstatus_to_exitcode(status)
    return proc.returncode, usage.ru_utime + usage.ru_stime


def out_parent(run: dict, out: Path, tau_st: float) -> StartPoint | None:
    """Where a run starts (start_from, start_at_tau_st), None for a run from its scene."""
    if "start_from" not in run:
        return None
    at = float(run["start_at_tau_st"]) * tau_st if "start_at_tau_st" in run else None
    return StartPoint(out / "runs" / run["start_from"], at)


def critical_path(runs: list[dict], infos: dict) -> dict:
    """Estimated core-hours of each run plus the longest chain of runs that start from it."""
    children = {}
    for r in runs:
        children.setdefault(r.get("start_from"), []).append(r["name"])
    memo = {}

    def length(name: str) -> float:
        if name not in memo:
            memo[name] = infos[name]["run"]["estimated_core_hours"] + max(
                (length(c) for c in children.get(name, [])), default=0.0)
        return memo[name]
    return {r["name"]: length(r["name"]) for r in runs}


def run_all(cgcm: Path, runs: list[dict], infos: dict, parents: dict, out: Path, jobs: int) -> dict:
    """Every run, `jobs` at a time, each started once the run it starts from has finished; of
    the runs that may start, the one heading the longest chain first (runs whose parent failed
    are not started; the failure is raised after the others finish)."""
    results, failed = {}, {}
    path = critical_path(runs, infos)
    waiting = sorted(runs, key=lambda r: -path[r["name"]])  # stable: profile order among equals
    in_list = {r["name"] for r in runs}
    with cf.ThreadPoolExecutor(max_workers=jobs) as ex:
        running = {}
        while waiting or running:
            for r in list(waiting):
                parent = r.get("start_from")
                if parent in failed:
                    failed[r["name"]] = ProfileError(f"run '{r['name']}' not started: run '{parent}' failed")
                    waiting.remove(r)
                elif len(running) < jobs and (parent is None or parent in results or parent not in in_list):
                    running[ex.submit(execute_run, cgcm, r, out / "runs" / r["name"], infos[r["name"]],
                                      parents[r["name"]])] = r
                    waiting.remove(r)
            if not running:
                break
            done, _ = cf.wait(running, return_when=cf.FIRST_COMPLETED)
            for fut in done:
                r = running.pop(fut)
                try:
                    res = fut.result()
                except ProfileError as e:
                    failed[r["name"]] = e
                    print(f"  run {r['name']:<22} failed: {e}", flush=True)
                    continue
                results[r["name"]] = res
                print(f"  run {r['name']:<22} {res['state']:<8} {res['wall_s']:8.1f} s of wall time", flush=True)
    if failed:
        raise next(iter(failed.values()))
    return results


def cost_entry(run_dir: Path) -> dict:
    """What the run cost, from its summary.json: the calibration data of the cost model
    (solver/app/cost_model.hpp, bench/cost_model/calibrate.py). wall_s, cost_s and steps_run are
    those of the last invocation (a resumed run's earlier ones are in runs/<run>.wall.json)."""
    s = read_json(run_dir / "summary.json") or {}
    book = read_json(run_dir.parent / f"{run_dir.name}.wall.json") or {"invocations": []}
    last = book["invocations"][-1] if book["invocations"] else {}
    gas = s.get("gas", {})
    steps = s.get("steps")
    run = steps - s["resumed_at"]["step"] if steps is not None and "resumed_at" in s else steps
    return {"wall_s": s.get("wall_s"), "cpu_s": last.get("cpu_s") if last.get("rc") == 0 else None,
            "steps_run": run, "particles": s.get("particles"),
            "particle_steps_per_s": s.get("particle_steps_per_s"), "neighbour_rebuilds": s.get("neighbour_rebuilds"),
            "cost_s": gas.get("cost_s"), "gas_cells": gas.get("cells"),
            "dem_steps_per_gas_step": gas.get("dem_steps_per_gas_step"),
            "pressure_iterations_per_step": gas.get("pressure_iterations_per_step")}


def start_entry(run: dict, run_dir: Path, out: Path) -> dict:
    """index.json's start_from of a staged run: the run it started from, that run's id and the
    time of its state, and every key this run changed (summary.json started_from)."""
    if "start_from" not in run:
        return {}
    rec = (read_json(run_dir / "summary.json") or {}).get("started_from", {})
    return {"start_from": {"run": run["start_from"], "state": "snapshot" if "snapshot" in rec else "checkpoint",
                           "run_id": rec.get("run_id"), "time_s": rec.get("time_s"),
                           "step": rec.get("step"), "changes": rec.get("changes", [])}}


def meshes_of(run: dict, meta: dict) -> list:
    """The mapping meshes a run is analysed on: its own mesh_d, else the profile's."""
    return run.get("mesh_d", meta.get("mesh_d", [3]))


def snapshots_analysed(adir: Path) -> int:
    """Snapshots after the warm-up in an analysis (rows of snapshot_series.csv with analysed = 1)."""
    return sum(1 for row in read_table(adir / "snapshot_series.csv") if row["analysed"] == 1.0)


def snapshot_files(run_dir: Path) -> list[Path]:
    return sorted((run_dir / "hdf5").glob("snapshot_*.h5"))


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


def accuracy_cost(analyze: Path, prof: dict, index: dict, out: Path, jobs: int) -> None:
    """Wall time against the statistical error of p/(rho_s T), mu_s and J_0, over box size and
    mapping mesh (as run) and snapshot count (the first k snapshots after the warm-up)."""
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
    def one(item):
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
    with cf.ThreadPoolExecutor(max_workers=jobs) as ex:
        rows += list(ex.map(one, work))
    rows.sort(key=lambda r: (r["run"], r["mesh_d"], r["snapshots"]))
    dest = out / "accuracy_cost.csv"
    cols = list(rows[0].keys()) if rows else []
    with open(dest, "w") as f:
        f.write(f"# What statistical accuracy costs in time, profile {index['profile']}: per run, mapping mesh and\n"
                "# snapshot count, the wall time (run up to the last snapshot used + analysis) and the median over\n"
                "# bins of the relative snapshot-to-snapshot standard error of p/(rho_s T) (pressure.csv),\n"
                "# mu_s (shear_viscosity.csv) and J_0 (pte_balance.csv), with the number of bins behind each.\n")
        f.write("# units: " + ",".join({"wall_s": "s"}.get(c, "1") for c in cols) + "\n")
        w = csv.DictWriter(f, fieldnames=cols)
        w.writeheader()
        for r in rows:
            w.writerow({k: (f"{v:.6g}" if isinstance(v, float) else v) for k, v in r.items()})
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


def export_reference(out: Path, dest: Path) -> None:
    """Copy what figure checks and readers need without the snapshots: index.json, every
    analysis table (CSV, no .vti), the accuracy-cost table, the fit and the figure tables and
    plots. The copy is a self-contained index: the analysis tables keep their paths relative to
    the index, run_dir keeps naming the (not copied) run folder of that layout, and the paths
    that point outside the output folder (profile file, scene files, where it was exported
    from) are rewritten relative to the copy's folder."""
    if not (out / "index.json").is_file():
        raise ProfileError(f"--export-reference: {out / 'index.json'} does not exist: run the profile first")
    keep = {"expected_deviations.csv", "README.md"}  # written by hand beside the tables
    if dest.exists():
        for f in dest.iterdir():
            if f.name in keep:
                continue
            shutil.rmtree(f) if f.is_dir() else f.unlink()
    dest.mkdir(parents=True, exist_ok=True)
    index = json.loads((out / "index.json").read_text())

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


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("profile")
    ap.add_argument("--build", default=str(ROOT / "build"))
    ap.add_argument("--out", help="output directory (default reproduce/output/<profile>)")
    ap.add_argument("--jobs", type=int, help="runs at a time (default: the profile's 'parallel')")
    ap.add_argument("--dry-run", action="store_true", help="print the plan and its cost, run nothing")
    ap.add_argument("--only", help="comma-separated run names")
    ap.add_argument("--export-reference", metavar="DIR",
                    help="after the run, copy index.json and every table (no snapshots) to DIR, e.g. figures/reference/quick")
    ap.add_argument("--no-fit-figures", action="store_true", help="stop after index.json and the accuracy-cost table")
    args = ap.parse_args()
    try:
        path, prof = load_profile(args.profile)
        meta = prof.get("profile", {})
        name = meta.get("name", path.stem)
        build = Path(args.build).resolve()
        cgcm, analyze = build / "cgcm", build / "cgcm-analyze"
        for exe in (cgcm, analyze):
            if not exe.is_file():
                raise ProfileError(f"{exe} not found: build first (make build)")
        out = Path(args.out).resolve() if args.out else ROOT / "reproduce" / "output" / name
        jobs = args.jobs or int(meta.get("parallel", 1))
        runs = prof["run"]
        if args.only:
            wanted = set(args.only.split(","))
            unknown = wanted - {r["name"] for r in runs}
            if unknown:
                raise ProfileError(f"--only: no run named {', '.join(sorted(unknown))} in {path}")
            runs = [r for r in runs if r["name"] in wanted]
        infos = {r["name"]: scene_info(cgcm, r) for r in runs}
        parents = {r["name"]: out_parent(r, out, infos[r["name"]]["characteristic"]["tau_st"]) for r in runs}
        for r in runs:  # a parent left out by --only must have finished already
            if "start_from" in r and r["start_from"] not in {x["name"] for x in runs} \
                    and parents[r["name"]].record() is None:
                raise ProfileError(f"--only: run '{r['name']}' starts from run '{r['start_from']}', which has not "
                                   f"finished: add it to --only")

        # 1. the plan and its cost, before anything runs
        print(f"== profile {name} ({path.relative_to(ROOT) if path.is_relative_to(ROOT) else path}): {len(runs)} runs, "
              f"{jobs} at a time, output {out}")
        total = 0.0
        for r in runs:
            i = infos[r["name"]]
            state = run_state(out / "runs" / r["name"], i, parents[r["name"]])
            left = fraction_left(out / "runs" / r["name"], i, state)
            if state == "resume":
                state += f" at {100 * (1 - left):.0f} %"
            if "start_from" in r:
                state += f", from {r['start_from']}"
            ch = i["characteristic"]
            hours = i["run"]["estimated_core_hours"]
            total += left * hours
            print(f"  {r['name']:<22} {i['particles']['count_estimate']:>10.3g} particles  {i['run']['steps']:>9.3g} steps  "
                  f"Fr_p {ch['Fr_p']:6.1f}  Bo* {ch.get('Bo', 0.0):6.0f}  ~{hours:8.3g} core-h  [{state}]")
        print(f"  estimated cost of what is left: {total:.3g} core-hours, ~{total / max(1, jobs):.3g} h of wall time "
              f"(basis: cgcm info's {infos[runs[0]['name']]['run']['estimate']['basis']}; measured rates of "
              "finished runs are in their summary.json)")
        if args.dry_run:
            return 0
        if meta.get("requires_confirmation") and os.environ.get("CGCM_PAPER_PROFILE") != "run":
            print(f"profile {name} is a cluster-sized job: set CGCM_PAPER_PROFILE=run to start it anyway "
                  "(the MPI domain decomposition is not in this version: one process per run)")
            return 3

        # 2. the runs
        (out / "runs").mkdir(parents=True, exist_ok=True)
        results = run_all(cgcm, runs, infos, parents, out, jobs)

        # 3. analysis of the snapshots after the warm-up, every mesh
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

        # 4. index.json
        index = {"profile": name, "profile_file": relative_to(os.path.abspath(path), out), "runs": []}
        for r in runs:
            i = dict(infos[r["name"]])
            i["scene"] = {**i["scene"], "file": relative_to(i["scene"]["file"], out)}
            run_dir = out / "runs" / r["name"]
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
        (out / "index.json").write_text(json.dumps(index, indent=1))
        print(f"  index: {out / 'index.json'}")

        # 5. what accuracy costs in time, this profile
        accuracy_cost(analyze, prof, index, out, jobs)

        # 6. fit and figures (when this build has them)
        rc = 0
        deviations = ROOT / "figures" / "reference" / name / "expected_deviations.csv"
        fig_args = ["--check"] + (["--expect-deviations", str(deviations)] if deviations.is_file() else [])
        for sub, extra in [] if args.no_fit_figures else (("fit", []), ("figures", fig_args)):
            if not has_subcommand(cgcm, sub):
                print(f"  cgcm {sub}: not in this build")
                continue
            cmd = [str(cgcm), sub, str(out / "index.json"), "--out", str(out / sub), *extra]
            print("  $ " + " ".join(cmd), flush=True)
            r = subprocess.run(cmd)
            if r.returncode != 0:
                print(f"  cgcm {sub} exited with {r.returncode}")
                rc = rc or r.returncode
        if args.export_reference:
            export_reference(out, Path(args.export_reference).resolve())
        return rc
    except ProfileError as e:
        print(f"profile: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
