"""reproduce/profile.py, the runs: where each starts (its scene, or a state of the run it
starts from), its state in the output folder (done, resume, new, replace), the plan printed
before anything runs, `cgcm run` with its wall and CPU time, the scheduling of all runs, and
what each cost. Python standard library only.
"""
from __future__ import annotations

import concurrent.futures as cf
import functools
import json
import os
import shlex
import shutil
import subprocess
import time
from pathlib import Path

from profile_plan import ROOT, ProfileError, read_json, set_args

EXIT_INTERRUPTED = 130  # cgcm run's exit status after Ctrl-C or SIGTERM (solver/app/run_command.hpp)


class RunInterrupted(ProfileError):
    """A run ended `interrupted` (a signal): the profile starts no further run."""


def snapshot_files(run_dir: Path) -> list[Path]:
    return sorted((run_dir / "hdf5").glob("snapshot_*.h5"))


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


def resolved_as_this_build(summary: dict, info: dict) -> bool:
    """Whether the run used the DEM step and coupling interval this build resolves for its
    scene. The scene hash covers the scene's text only, so a scene that leaves them to the
    defaults keeps its hash when a default changes; the run's own values tell."""
    # exact: one build computes both from the same scene, and JSON keeps a double's bits
    # (the Slurm scripts compare the same two values: profile_slurm.py)
    dt = summary.get("dt")
    if dt is not None and dt != info["time_step"]["dt"]:
        return False
    interval = (summary.get("gas") or {}).get("dem_steps_per_gas_step")
    want = (info.get("gas") or {}).get("coupling_interval")
    return interval is None or want is None or interval == want


def replace_reason(run_dir: Path, info: dict) -> str:
    """Why a run of this scene is replaced when its resolved step or interval differ (for the
    plan), '' otherwise."""
    s = read_json(run_dir / "summary.json") or {}
    if s.get("scene", {}).get("hash") != info["scene"]["hash"] or resolved_as_this_build(s, info):
        return ""
    was = (s.get("dt"), (s.get("gas") or {}).get("dem_steps_per_gas_step"))
    now = (info["time_step"]["dt"], (info.get("gas") or {}).get("coupling_interval"))
    return f": made with dt {was[0]:.4g} s, {was[1]} steps per gas step; this build {now[0]:.4g} s, {now[1]}" \
        if was[1] is not None and now[1] is not None else f": made with dt {was[0]:.4g} s; this build {now[0]:.4g} s"


def run_state(run_dir: Path, info: dict, parent_dir: "StartPoint | None" = None) -> str:
    """'done', 'resume', 'new' or 'replace' (the directory holds a run of another scene, one
    made with other resolved defaults (DEM step, coupling interval), or one started from
    another state of its parent run)."""
    if started_from_stale(run_dir, parent_dir) and run_dir.exists() and any(run_dir.iterdir()):
        return "replace"
    summary = read_json(run_dir / "summary.json")
    if summary is not None:
        same = summary.get("scene", {}).get("hash") == info["scene"]["hash"] and resolved_as_this_build(summary, info)
        # "finished" is written only when the run reached its duration (the same hash: the same
        # duration); its last time may sit up to one coupling interval below the nominal end
        if same and summary.get("status") == "finished":
            return "done"
        if not same:  # another scene or step ran here (finished, diverged or stopped): --resume would refuse it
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
    if "time_s" in ck:
        return max(0.0, 1.0 - ck["time_s"] / duration) if duration > 0 else 1.0
    # killed outright (no summary): a checkpoint is written with every snapshot, so the last
    # snapshot's step (in its zero-padded name) is where the run resumes
    steps = [int(f.stem.split("_")[-1]) for f in (run_dir / "hdf5").glob("snapshot_*.h5") if f.stem.split("_")[-1].isdigit()]
    total = info["run"].get("steps") or 0
    return max(0.0, 1.0 - max(steps) / total) if steps and total > 0 else 1.0


def launcher_words(launcher: str | None, slurm: bool = False) -> list[str]:
    """The MPI launcher as words: --launcher, else $CGCM_MPIRUN, else `mpirun` (`srun` in a
    Slurm batch script)."""
    text = launcher or ("srun" if slurm else os.environ.get("CGCM_MPIRUN") or "mpirun")
    words = shlex.split(text)
    if not words:
        raise ProfileError(f"launcher {text!r} is empty")
    return words


@functools.lru_cache(maxsize=None)
def is_open_mpi(exe: str) -> bool:
    """Whether the launcher is Open MPI's (`--version` says so): only its mpirun knows
    --allow-run-as-root and --oversubscribe."""
    try:
        r = subprocess.run([exe, "--version"], capture_output=True, text=True, timeout=30)
    except (OSError, subprocess.TimeoutExpired):
        return False
    return "Open MPI" in r.stdout + r.stderr or "OpenRTE" in r.stdout + r.stderr


def usable_cores() -> int:
    """The cores this process may run on (its affinity mask; os.cpu_count() where there is none)."""
    try:
        return len(os.sched_getaffinity(0))
    except (AttributeError, OSError):
        return os.cpu_count() or 1


def launch_prefix(ranks: int, launcher: str | None = None, *, slurm: bool = False,
                  euid: int | None = None, cores: int | None = None) -> list[str]:
    """What goes before `cgcm run` to start it as `ranks` processes: nothing for one (the
    serial run, as without --ranks); `srun -n N`; `mpirun -np N` with, for Open MPI here,
    --allow-run-as-root when this runs as root and --oversubscribe when N exceeds the cores
    (not in a Slurm script: the allocation has the cores). A launcher holding "{ranks}" is
    taken as it is, with N put in its place (e.g. CGCM_MPIRUN="mpiexec -n {ranks} --bind-to core")."""
    if ranks <= 1 and launcher is None and not slurm:
        return []
    words = launcher_words(launcher, slurm)
    if any("{ranks}" in w for w in words):
        return [w.replace("{ranks}", str(ranks)) for w in words]
    exe = shutil.which(words[0]) if not slurm else words[0]
    if exe is None:
        raise ProfileError(f"--ranks {ranks}: the launcher {words[0]!r} is not on PATH (set --launcher or CGCM_MPIRUN)")
    if Path(words[0]).name == "srun":
        return [*words, "-n", str(ranks)]
    out = [*words, "-np", str(ranks)]
    if not slurm and is_open_mpi(exe):
        if (os.geteuid() if euid is None else euid) == 0:
            out.append("--allow-run-as-root")
        if ranks > (usable_cores() if cores is None else cores):
            out.append("--oversubscribe")
    return out


def execute_run(cgcm: Path, run: dict, run_dir: Path, info: dict, parent_dir: StartPoint | None = None,
                launch: list[str] | tuple = ()) -> dict:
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
    base = [*launch, str(cgcm), "run", str(run["scene_path"]), *set_args(run), "--out", str(run_dir), "--quiet"]
    fresh = base + ["--force"]
    if parent_dir is not None:
        if parent_dir.record() is None:
            raise ProfileError(f"run '{run['name']}' starts from run '{run['start_from']}', which has not finished "
                               f"or has no snapshot at start_at_tau_st ({parent_dir.dir})")
        fresh += ["--start-from", str(parent_dir.file())]
    resuming = state == "resume"
    cmd = base + ["--resume"] if resuming else fresh
    t0 = time.monotonic()
    with open(log, "a") as out:
        out.write("$ " + " ".join(cmd) + "\n")
        out.flush()
        rc, cpu = run_with_cpu_time(cmd, out)
    walls["invocations"].append({"cmd": "--resume" if resuming else "--force", "wall_s": time.monotonic() - t0,
                                 "cpu_s": cpu, "rc": rc})
    book.write_text(json.dumps(walls, indent=1))
    if rc == 0:
        return {"state": "resumed" if resuming else "ran",
                "wall_s": sum(i["wall_s"] for i in walls["invocations"] if i["rc"] == 0)}
    # Never replaced after a failed --resume: an interrupted run (130) continues with the
    # same command, and a refused resume (another scene or build, log) needs a person's
    # decision; starting it again would discard hours of simulated time.
    if rc == EXIT_INTERRUPTED:
        raise RunInterrupted(f"run '{run['name']}' was interrupted; its checkpoint in {run_dir} resumes it when the "
                           f"same command runs again")
    if resuming:
        raise ProfileError(f"run '{run['name']}': cgcm run --resume failed (exit {rc}, reason in {log}); {run_dir} is "
                           f"kept as it is: move or delete it to start the run again")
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


def check_parents_finished(runs: list[dict], parents: dict) -> None:
    """A run whose parent --only left out needs that parent finished already."""
    for r in runs:
        if "start_from" in r and r["start_from"] not in {x["name"] for x in runs} \
                and parents[r["name"]].record() is None:
            raise ProfileError(f"--only: run '{r['name']}' starts from run '{r['start_from']}', which has not "
                               f"finished: add it to --only")


def print_plan(name: str, path: Path, runs: list[dict], infos: dict, parents: dict, out: Path, jobs: int,
               ranks: int = 1) -> float:
    """Every run with its particles, steps, estimated core-hours and state, and the cost of what
    is left (returned, in core-hours). With ranks > 1 each run is on that many processes: its
    line gives the decomposition, and the wall time is the ideal-scaling estimate, core-hours /
    ranks (cgcm info's core-hours are those of one process)."""
    on = f" on {ranks} ranks each" if ranks > 1 else ""
    print(f"== profile {name} ({path.relative_to(ROOT) if path.is_relative_to(ROOT) else path}): {len(runs)} runs, "
          f"{jobs} at a time{on}, output {out}")
    total = 0.0
    for r in runs:
        i = infos[r["name"]]
        state = run_state(out / "runs" / r["name"], i, parents[r["name"]])
        left = fraction_left(out / "runs" / r["name"], i, state)
        if state == "resume":
            state += f" at {100 * (1 - left):.0f} %"
        elif state == "replace":
            state += replace_reason(out / "runs" / r["name"], i)
        if "start_from" in r:
            state += f", from {r['start_from']}"
        ch = i["characteristic"]
        hours = i["run"]["estimated_core_hours"]
        total += left * hours
        split = ""
        if ranks > 1:
            g = i.get("decomposition", {}).get("grid", [])
            split = f"  x {ranks} ranks ({' x '.join(map(str, g))}) ~{hours / ranks:.3g} h"
        print(f"  {r['name']:<22} {i['particles']['count_estimate']:>10.3g} particles  {i['run']['steps']:>9.3g} steps  "
              f"Fr_p {ch['Fr_p']:6.1f}  Bo* {ch.get('Bo', 0.0):6.0f}  ~{hours:8.3g} core-h{split}  [{state}]")
    scaling = f" on {ranks} ranks per run, the ideal-scaling estimate: core-hours / ranks" if ranks > 1 else ""
    print(f"  estimated cost of what is left: {total:.3g} core-hours, ~{total / max(1, jobs) / ranks:.3g} h of wall time"
          f"{scaling} (basis: cgcm info's {infos[runs[0]['name']]['run']['estimate']['basis']}; measured rates of "
          "finished runs are in their summary.json)")
    return total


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


def run_all(cgcm: Path, runs: list[dict], infos: dict, parents: dict, out: Path, jobs: int,
            launch: list[str] | tuple = ()) -> dict:
    """Every run, `jobs` at a time, each started once the run it starts from has finished; of
    the runs that may start, the one heading the longest chain first (runs whose parent failed
    are not started; the failure is raised after the others finish; after an interrupted run
    no further run starts)."""
    results, failed, interrupted = {}, {}, False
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
                elif interrupted:  # a signal stopped a run: start nothing more
                    failed[r["name"]] = ProfileError(f"run '{r['name']}' not started: the profile was interrupted")
                    waiting.remove(r)
                elif len(running) < jobs and (parent is None or parent in results or parent not in in_list):
                    running[ex.submit(execute_run, cgcm, r, out / "runs" / r["name"], infos[r["name"]],
                                      parents[r["name"]], launch)] = r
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
                    interrupted = interrupted or isinstance(e, RunInterrupted)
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
    those of the last invocation (a resumed run's earlier ones are in runs/<run>.wall.json);
    the *_all_invocations sums are the run's whole cost."""
    s = read_json(run_dir / "summary.json") or {}
    book = read_json(run_dir.parent / f"{run_dir.name}.wall.json") or {"invocations": []}
    last = book["invocations"][-1] if book["invocations"] else {}
    gas = s.get("gas", {})
    steps = s.get("steps")
    run = steps - s["resumed_at"]["step"] if steps is not None and "resumed_at" in s else steps
    return {"wall_s": s.get("wall_s"), "cpu_s": last.get("cpu_s") if last.get("rc") == 0 else None,
            # the whole run since it started (every invocation: an interrupted one's work is resumed)
            "cpu_s_all_invocations": sum(i.get("cpu_s", 0.0) for i in book["invocations"]),
            "wall_s_all_invocations": sum(i.get("wall_s", 0.0) for i in book["invocations"]),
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
