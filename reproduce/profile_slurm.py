"""reproduce/profile.py, the Slurm batch scripts (`--slurm DIR`, and the `paper` profile): one
script per run, its process count chosen from `cgcm info`'s cost estimate so that the run fits
one allocation of --slurm-time with ideal scaling (a count `cgcm info --ranks` accepts), the
body starting the run fresh or with --resume from its checkpoint and submitting itself again
when the run ended "stopped" or "interrupted"; and submit_all.sh. Python standard library only.

    python3 reproduce/profile_slurm.py start-file PARENT_RUN_DIR [AT_S]

prints the state a staged run starts from (the parent's final checkpoint, or its first snapshot
at or after AT_S seconds: StartPoint, as profile.py itself chooses it); a generated script of a
staged run calls it. Exit 1 while the parent has not finished.
"""
from __future__ import annotations

import math
import re
import shlex
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from profile_plan import ROOT, ProfileError, decomposition_error, scene_info, set_args  # noqa: E402
from profile_runs import StartPoint, launch_prefix, run_state  # noqa: E402

# Slurm sends SIGTERM to the batch shell this long before the time limit (--signal=B:TERM@...),
# which passes it to the run: cgcm writes a checkpoint and ends "interrupted"; at most a tenth
# of the allocation. The rank count leaves it out of the allocation's usable time.
SIGNAL_LEAD_S = 600


def parse_slurm_time(text: str) -> int:
    """Seconds of a Slurm time limit: MM, MM:SS, HH:MM:SS, D-HH, D-HH:MM or D-HH:MM:SS."""
    m = re.fullmatch(r"(?:(\d+)-)?(\d+)(?::(\d+))?(?::(\d+))?", text.strip())
    if not m:
        raise ProfileError(f"--slurm-time {text!r}: not a Slurm time (MM, MM:SS, HH:MM:SS, D-HH, D-HH:MM, D-HH:MM:SS)")
    days, a, b, c = m.group(1), int(m.group(2)), m.group(3), m.group(4)
    if days is not None:  # D-HH[:MM[:SS]]
        s = int(days) * 86400 + a * 3600 + int(b or 0) * 60 + int(c or 0)
    elif c is not None:  # HH:MM:SS
        s = a * 3600 + int(b) * 60 + int(c)
    elif b is not None:  # MM:SS
        s = a * 60 + int(b)
    else:  # MM
        s = a * 60
    if s <= 0:
        raise ProfileError(f"--slurm-time {text!r}: must be positive")
    return s


def signal_lead(limit_s: int) -> int:
    return max(1, min(SIGNAL_LEAD_S, limit_s // 10))


def smooth_counts(lo: int, hi: int) -> list[int]:
    """The counts 2^a 3^b 5^c in [lo, hi), ascending: they split a box into blocks of similar
    sides (a prime count cuts one axis only, into thin slabs with much surface per volume)."""
    out = set()
    p2 = 1
    while p2 < hi:
        p3 = p2
        while p3 < hi:
            p5 = p3
            while p5 < hi:
                if p5 >= lo:
                    out.add(p5)
                p5 *= 5
            p3 *= 3
        p2 *= 2
    return sorted(out)


def choose_ranks(cgcm: Path, run: dict, info: dict, limit_s: int, fixed: int | None = None) -> tuple[int, dict]:
    """The process count of a run's batch job and `cgcm info --ranks` of it: `fixed` (--ranks),
    or, from need = core-hours / usable hours of one job (ideal scaling) up, the smallest
    count `cgcm info --ranks` accepts, trying the next eight 2^a 3^b 5^c counts first and then
    need .. need + 15; when none of those splits the box (too many processes for it), the
    largest 2^a 3^b 5^c count below need that does, and the run takes several allocations,
    resubmitting itself from its checkpoint."""
    if fixed is not None:
        return fixed, info  # scene_infos checked it with --ranks already
    usable_h = (limit_s - signal_lead(limit_s)) / 3600.0
    need = max(1, math.ceil(info["run"]["estimated_core_hours"] / usable_h - 1e-9))
    if need == 1:
        return 1, info
    tries = [*smooth_counts(need, 4 * need + 8)[:8], *range(need, need + 16), *reversed(smooth_counts(1, need))]
    for n in dict.fromkeys(tries):  # in that order, each once
        if n == 1:
            return 1, info
        i = scene_info(cgcm, run, n)
        if decomposition_error(i) is None:
            return n, i
    return 1, info


SCRIPT = r"""#!/bin/bash
# Run @@NAME@@ of the @@PROFILE@@ profile, written by reproduce/profile.py (regenerate it rather than edit):
#   @@REGEN@@
# cost estimate (cgcm info): @@HOURS@@ core-hours; on @@RANKS@@ ranks ~@@WALL@@ h of wall time (the
# ideal-scaling estimate, core-hours / ranks): @@ALLOCS@@ allocation(s) of @@TIME@@.
# Starts the run fresh, or with --resume when its checkpoint.h5 exists. Slurm signals TERM
# @@LEAD@@ s before the time limit; the run writes a checkpoint and ends "interrupted". When it
# ends "stopped" or "interrupted" this script submits itself again (after this job), unless
# @@STOP@@ exists, the checkpoint did not advance, or it was resubmitted
# CGCM_SLURM_MAX_SUBMITS (default @@MAXSUB@@) times (the count is in @@COUNT@@).
#SBATCH --job-name=@@JOBNAME@@
#SBATCH --ntasks=@@RANKS@@
#SBATCH --time=@@TIME@@
#SBATCH --output=@@LOG@@
#SBATCH --open-mode=append
#SBATCH --signal=B:TERM@@@LEAD@@
@@EXTRA@@set -u
script=@@SCRIPT@@  # this file: inside a job "$0" is Slurm's copy of it
run_dir=@@RUN_DIR@@
stop_marker=@@STOP@@
count_file=@@COUNT@@
max_submits=${CGCM_SLURM_MAX_SUBMITS:-@@MAXSUB@@}
scene_hash=@@HASH@@
resolved=@@RESOLVED@@  # the DEM step and coupling interval this build resolves (profile_runs.resolved_as_this_build)

summary() {  # "status checkpoint-time scene-hash dt/interval" of a summary.json ("none 0 - -/-" without one)
  python3 -c 'import json, sys
try:
    s = json.load(open(sys.argv[1]))
except (OSError, ValueError):
    s = {}
print(s.get("status", "none"), s.get("checkpoint", {}).get("time_s", 0), s.get("scene", {}).get("hash", "-"),
      repr(s.get("dt", "-")) + "/" + str((s.get("gas") or {}).get("dem_steps_per_gas_step", "-")))' "$1"
}
checksum() { { cksum < "$1"; stat -c %y "$1"; } 2>/dev/null | tr '\n' ' '; }  # content and mtime
submit_next() {  # the runs that start from this one's final state
@@CHILDREN@@  :
}
stamp() { echo "$(date -u +%FT%TZ) job ${SLURM_JOB_ID:-none}: $*"; }

mkdir -p "$(dirname "$run_dir")"
read -r status_before t_before hash_before resolved_before < <(summary "$run_dir/summary.json")
if [ "$status_before" = finished ] && [ "$hash_before" = "$scene_hash" ] && [ "$resolved_before" = "$resolved" ]; then
  stamp "$run_dir has finished already"
  submit_next
  exit 0
fi
if [ -f "$run_dir/checkpoint.h5" ]; then
  mode=(--resume)
else
@@FRESH@@  t_before=0
fi
summary_before=$(checksum "$run_dir/summary.json")
cmd=(@@LAUNCH@@ @@CGCM@@ run @@SCENE@@@@SETS@@ --out "$run_dir" --quiet "${mode[@]}")
stamp "\$ ${cmd[*]}"
"${cmd[@]}" &
pid=$!
trapped=0
trap 'trapped=1; stamp "TERM (the time limit is near): passed on to the run"; kill -TERM "$pid" 2>/dev/null' TERM
wait "$pid"
rc=$?
if [ "$trapped" = 1 ]; then wait "$pid"; rc=$?; fi
trap - TERM
status=none
t_after=0
if [ "$(checksum "$run_dir/summary.json")" != "$summary_before" ]; then  # written by this run
  read -r status t_after _ _ < <(summary "$run_dir/summary.json")
fi
stamp "cgcm run exit $rc, status $status, checkpoint at t = $t_after s"
case "$status" in
  finished)
    submit_next
    exit 0 ;;
  stopped|interrupted)
    n=$(cat "$count_file" 2>/dev/null || echo 0)
    if [ -e "$stop_marker" ]; then stamp "not resubmitted: $stop_marker exists"; exit 0; fi
    if [ "$n" -ge "$max_submits" ]; then stamp "not resubmitted: resubmitted $n times (CGCM_SLURM_MAX_SUBMITS)"; exit 1; fi
    if ! python3 -c 'import sys; sys.exit(0 if float(sys.argv[1]) > float(sys.argv[2]) else 1)' "$t_after" "$t_before"; then
      stamp "not resubmitted: the checkpoint did not advance (t = $t_before -> $t_after s)"
      exit 1
    fi
    echo $((n + 1)) > "$count_file"
    stamp "resubmitting $script ($((n + 1)) of at most $max_submits)"
    sbatch ${SLURM_JOB_ID:+--dependency=afterany:$SLURM_JOB_ID} "$script"
    exit $? ;;
  *)
    stamp "not resubmitted: the run ended with status $status (exit $rc; the output above and summary.json say why)"
    exit $((rc == 0 ? 1 : rc)) ;;
esac
"""

SUBMIT_ALL = r"""#!/bin/sh
# Submit the @@PROFILE@@ profile's runs to Slurm (written by reproduce/profile.py). A run that
# starts from another run's state is submitted by that run's job once it has finished; each job
# resubmits itself from its checkpoint until its run has finished.
#   total estimated cost: @@TOTAL@@ core-hours (cgcm info)
set -e
mkdir -p @@RUNS@@
@@LINES@@"""


def q(x) -> str:
    return shlex.quote(str(x))


def write_slurm(cgcm: Path, name: str, path: Path, runs: list[dict], infos: dict, parents: dict, out: Path,
                slurm_dir: Path, limit: str, launcher: str | None, fixed_ranks: int | None,
                extra: list[str], dry_run: bool = False) -> dict:
    """One batch script per run into slurm_dir and submit_all.sh; prints each run's process
    count, wall time per job and allocations, where the scripts went and the total core-hours.
    Returns {run: ranks}."""
    limit_s = parse_slurm_time(limit)
    lead = signal_lead(limit_s)
    slurm_dir = slurm_dir.resolve()
    helper = Path(__file__).resolve()
    in_list = {r["name"] for r in runs}
    chosen, total, lines = {}, 0.0, []
    regen = (f"python3 {q(ROOT / 'reproduce' / 'profile.py')} {q(path)} --build {q(cgcm.parent)} --out {q(out)} "
             f"--slurm {q(slurm_dir)} --slurm-time {limit}" + (f" --ranks {fixed_ranks}" if fixed_ranks else "")
             + (f" --launcher {q(launcher)}" if launcher else "") + "".join(f" --sbatch={q(e)}" for e in extra))
    print(f"== Slurm batch scripts ({limit} per job, {'not written: --dry-run' if dry_run else slurm_dir})")
    for r in runs:
        n, info = choose_ranks(cgcm, r, infos[r["name"]], limit_s, fixed_ranks)
        chosen[r["name"]] = n
        hours = info["run"]["estimated_core_hours"]
        total += hours
        wall_h = hours / n
        allocs = max(1, math.ceil(wall_h * 3600 / (limit_s - lead) - 1e-9))
        grid = info.get("decomposition", {}).get("grid")
        print(f"  {r['name']:<22} ~{hours:8.3g} core-h  {n:>6} ranks" + (f" ({' x '.join(map(str, grid))})" if grid else "")
              + f"  ~{wall_h:8.3g} h per job (ideal scaling)  {allocs} allocation(s)"
              + ("" if allocs == 1 else ": resubmits itself from its checkpoint"))
        run_dir = out / "runs" / r["name"]
        script = slurm_dir / f"{r['name']}.sbatch"
        parent = parents[r["name"]]
        if parent is None:
            fresh = "  mode=(--force)\n"
        else:
            at = "" if parent.at_s is None else f" {parent.at_s!r}"
            fresh = (f"  if ! start=$(python3 {q(helper)} start-file {q(parent.dir)}{at}); then\n"
                     f"    stamp \"run {r['start_from']} has not finished: nothing started\"\n    exit 1\n  fi\n"
                     "  mode=(--force --start-from \"$start\")\n")
        children = "".join(f"  sbatch {q(slurm_dir / (c['name'] + '.sbatch'))}\n" for c in runs
                           if c.get("start_from") == r["name"])
        sets = "".join(" " + q(a) for a in set_args(r))
        max_sub = max(10, 3 * allocs)
        text = SCRIPT
        for key, value in {
            "@@NAME@@": r["name"], "@@PROFILE@@": name, "@@REGEN@@": regen, "@@HOURS@@": f"{hours:.3g}",
            "@@RANKS@@": str(n), "@@WALL@@": f"{wall_h:.3g}", "@@ALLOCS@@": str(allocs), "@@TIME@@": limit.strip(),
            "@@LEAD@@": str(lead), "@@MAXSUB@@": str(max_sub), "@@JOBNAME@@": f"cgcm-{name}-{r['name']}",
            "@@LOG@@": str(out / "runs" / f"{r['name']}.slurm-%j.log"),
            "@@EXTRA@@": "".join(f"#SBATCH {e}\n" for e in extra),
            "@@SCRIPT@@": q(script), "@@RUN_DIR@@": q(run_dir), "@@STOP@@": q(f"{script}.stop"),
            "@@COUNT@@": q(f"{script}.submits"), "@@HASH@@": q(info["scene"]["hash"]),
            "@@RESOLVED@@": q(f"{info['time_step']['dt']!r}/{(info.get('gas') or {}).get('coupling_interval', '-')}"),
            "@@CHILDREN@@": children, "@@FRESH@@": fresh,
            "@@LAUNCH@@": " ".join(q(w) for w in launch_prefix(n, launcher, slurm=True)),
            "@@CGCM@@": q(cgcm), "@@SCENE@@": q(r["scene_path"]), "@@SETS@@": sets,
        }.items():
            text = text.replace(key, value)
        if "start_from" in r and r["start_from"] in in_list:
            lines.append(f"# {r['name']}: submitted by the job of {r['start_from']} when that has finished\n")
        elif run_state(run_dir, infos[r["name"]], parent) == "done":
            lines.append(f"# {r['name']}: finished already\n")
        else:
            lines.append(f"sbatch {q(script)}\n")
        if not dry_run:
            slurm_dir.mkdir(parents=True, exist_ok=True)
            script.write_text(text)
            script.chmod(0o755)
    if not dry_run:
        sub = slurm_dir / "submit_all.sh"
        sub.write_text(SUBMIT_ALL.replace("@@PROFILE@@", name).replace("@@TOTAL@@", f"{total:.3g}")
                       .replace("@@RUNS@@", q(out / "runs")).replace("@@LINES@@", "".join(lines)))
        sub.chmod(0o755)
        print(f"  {len(runs)} batch scripts and submit_all.sh in {slurm_dir}: on the cluster, sh {q(sub)}")
    print(f"  total estimated cost: {total:.3g} core-hours (cgcm info; ~{sum(chosen.values())} ranks if all run at once)")
    return chosen


def main(argv: list[str]) -> int:
    if len(argv) in (2, 3) and argv[0] == "start-file":
        start = StartPoint(Path(argv[1]), float(argv[2]) if len(argv) == 3 else None)
        if start.record() is None:
            print(f"profile_slurm: {argv[1]} has not finished (or has no snapshot at {argv[2]} s)" if len(argv) == 3
                  else f"profile_slurm: {argv[1]} has not finished", file=sys.stderr)
            return 1
        print(start.file())
        return 0
    print(__doc__, file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
