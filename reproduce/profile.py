#!/usr/bin/env python3
"""Run a reproduce profile: fluidization runs -> cgcm-analyze tables -> index.json -> fit, figures.

    reproduce/profile.py PROFILE [--build build] [--out DIR] [--jobs N] [--dry-run] [--only a,b]
                         [--ranks N [--launcher CMD]] [--slurm [DIR] [--slurm-time T] [--sbatch=OPTION]]

PROFILE is quick, workstation or paper (reproduce/profiles/<name>.toml) or a path to such a
file. Before anything runs, the plan is printed: every run with its particles, steps and the
estimated core-hours (`cgcm info --json`), and the wall time at the profile's parallelism.
Resumable: a run whose summary.json says "finished" for the same scene hash and duration,
made with the DEM step and coupling interval this build resolves, is kept; a run with a
checkpoint but no finished summary (interrupted or killed) continues with `cgcm run --resume`
(refused, or interrupted again, the profile stops and the folder stays as it is); an analysis whose stamp names the same run id, snapshots and options
is kept. Layout and index.json: reproduce/profiles/README.md. Every path written into the
output folder (index.json, the tables' "# runs:" headers, what cgcm fit and cgcm figures echo)
is relative to the folder holding index.json, so the folder can be copied or committed.
Python standard library only. The steps live beside this file: profile_plan.py (the profile
and its scenes), profile_runs.py (run states, cgcm run, scheduling), profile_analysis.py
(cgcm-analyze, accuracy-cost table), profile_export.py (index.json, fit and figures, the
reference copy), profile_slurm.py (the Slurm batch scripts); their names are importable from
here too (bench/cost_model/measure.py).

--export-reference DIR copies index.json and the tables (no snapshots) to DIR; with
--merge-reference the runs of DIR's index that this output lacks stay in it (a profile redone
case by case, --only, after its earlier run folders were lost), and cgcm fit and cgcm figures
--check run again on the merged copy.

--ranks N runs every run as N processes (`mpirun -np N cgcm run ...`, or the launcher of
--launcher / $CGCM_MPIRUN), after `cgcm info SCENE --ranks N` has accepted the decomposition
of every run (one refused: the whole profile is refused, nothing run). --slurm DIR writes one
Slurm batch script per run instead of running anything (the paper profile does so by default,
into <out>/slurm, and refuses to run here without CGCM_PAPER_PROFILE=run).
"""
from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))  # the profile_*.py modules, also when loaded by path

from profile_plan import (ANALYSIS_KEYS, PROFILES, ROOT, RUN_KEYS, ProfileError,  # noqa: E402
                          case_of, check_start_from, decomposition_error, load_profile, read_json, relative_to,
                          scene_info, scene_infos, select_runs, set_args)
from profile_runs import (StartPoint, check_parents_finished, cost_entry, critical_path,  # noqa: E402
                          execute_run, fraction_left, launch_prefix, out_parent, print_plan, run_all,
                          run_state, run_with_cpu_time, snapshot_files, start_entry, started_from_stale)
from profile_analysis import (HEADER_PATHS, accuracy_cost, analyse, analyse_all, analysis_args,  # noqa: E402
                              analyzer_id, cost_row, cost_rows_as_run, headline_errors, median_relative_se,
                              meshes_of, plot_accuracy_cost, read_table, snapshots_analysed, subset_cost_row,
                              write_accuracy_cost)
from profile_export import export_reference, fit_and_figures, has_subcommand, write_index  # noqa: E402
from profile_slurm import choose_ranks, parse_slurm_time, write_slurm  # noqa: E402


def parse_args(argv: list[str] | None = None) -> argparse.Namespace:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("profile")
    ap.add_argument("--build", default=str(ROOT / "build"))
    ap.add_argument("--out", help="output directory (default reproduce/output/<profile>)")
    ap.add_argument("--jobs", type=int, help="runs at a time (default: the profile's 'parallel')")
    ap.add_argument("--dry-run", action="store_true", help="print the plan and its cost, run nothing")
    ap.add_argument("--only", help="comma-separated run names")
    ap.add_argument("--export-reference", metavar="DIR",
                    help="after the run, copy index.json and every table (no snapshots) to DIR, e.g. figures/reference/quick")
    ap.add_argument("--merge-reference", action="store_true",
                    help="with --export-reference: keep the reference's runs this output lacks (a profile redone case "
                         "by case), then cgcm fit and cgcm figures --check again on the merged copy")
    ap.add_argument("--no-fit-figures", action="store_true", help="stop after index.json and the accuracy-cost table")
    ap.add_argument("--ranks", type=int, default=None, metavar="N",
                    help="run every run as N MPI processes (checked first with `cgcm info SCENE --ranks N`); "
                         "with --slurm: N processes per batch job instead of the count chosen from the cost")
    ap.add_argument("--launcher", metavar="CMD",
                    help="the MPI launcher (default $CGCM_MPIRUN or mpirun; srun in --slurm scripts), e.g. 'srun' "
                         "or 'mpiexec -n {ranks} --bind-to core' ({ranks}: where N goes)")
    ap.add_argument("--slurm", nargs="?", const="", metavar="DIR",
                    help="write one Slurm batch script per run and submit_all.sh into DIR (default <out>/slurm) "
                         "instead of running; the paper profile does this by default")
    ap.add_argument("--slurm-time", default="24:00:00", metavar="T",
                    help="the wall-time limit of one batch job (default 24:00:00): each run gets the processes "
                         "that fit it in one job with ideal scaling")
    ap.add_argument("--sbatch", action="append", default=[], metavar="OPTION",
                    help="an extra #SBATCH line of every script, e.g. --sbatch=--account=abc (repeatable)")
    args = ap.parse_args(argv)
    if args.merge_reference and not args.export_reference:
        ap.error("--merge-reference needs --export-reference DIR")
    return args


def executables(build_dir: str) -> tuple[Path, Path]:
    """cgcm and cgcm-analyze of the build folder."""
    build = Path(build_dir).resolve()
    cgcm, analyze = build / "cgcm", build / "cgcm-analyze"
    for exe in (cgcm, analyze):
        if not exe.is_file():
            raise ProfileError(f"{exe} not found: build first (make build)")
    return cgcm, analyze


def run_profile(args: argparse.Namespace) -> int:
    path, prof = load_profile(args.profile)
    meta = prof.get("profile", {})
    name = meta.get("name", path.stem)
    cgcm, analyze = executables(args.build)
    out = Path(args.out).resolve() if args.out else ROOT / "reproduce" / "output" / name
    ranks = 1 if args.ranks is None else args.ranks
    if ranks < 1:
        raise ProfileError(f"--ranks {args.ranks}: must be at least 1")
    # a cluster-sized profile writes batch scripts unless asked to run here
    confirmed = os.environ.get("CGCM_PAPER_PROFILE") == "run"
    slurm = args.slurm is not None or (bool(meta.get("requires_confirmation")) and not confirmed)
    if slurm:
        parse_slurm_time(args.slurm_time)  # a bad limit is refused before anything else
    # N processes per run: as many runs at a time as the profile's processes allow (the
    # analyses, one process each, keep the profile's parallelism)
    analysis_jobs = args.jobs or int(meta.get("parallel", 1))
    jobs = args.jobs or max(1, analysis_jobs // (1 if slurm else ranks))
    runs = select_runs(prof["run"], args.only, path)
    infos = scene_infos(cgcm, runs, ranks)  # with --ranks: every decomposition accepted, or nothing runs
    parents = {r["name"]: out_parent(r, out, infos[r["name"]]["characteristic"]["tau_st"]) for r in runs}
    check_parents_finished(runs, parents)  # a parent left out by --only must have finished already
    launch = [] if slurm else launch_prefix(ranks, args.launcher)

    # 1. the plan and its cost, before anything runs
    print_plan(name, path, runs, infos, parents, out, jobs, ranks)
    if launch:
        print(f"  each run as: {' '.join(launch)} {cgcm} run ...")
    if slurm:
        slurm_dir = Path(args.slurm).resolve() if args.slurm else out / "slurm"
        write_slurm(cgcm, name, path, runs, infos, parents, out, slurm_dir, args.slurm_time, args.launcher,
                    args.ranks, args.sbatch, dry_run=args.dry_run)
        if args.slurm is None and not args.dry_run:
            print(f"profile {name} is a cluster-sized job: submit the batch scripts above on a Slurm cluster "
                  f"(sh {slurm_dir / 'submit_all.sh'}), or set CGCM_PAPER_PROFILE=run to run it here anyway, "
                  f"{jobs} run(s) at a time (with --ranks N on N processes each)")
            return 3
        return 0
    if args.dry_run:
        return 0

    # 2. the runs
    (out / "runs").mkdir(parents=True, exist_ok=True)
    results = run_all(cgcm, runs, infos, parents, out, jobs, launch)

    # 3. analysis of the snapshots after the warm-up, every mesh
    done = analyse_all(analyze, prof, runs, infos, out, analysis_jobs)

    # 4. index.json
    index = write_index(name, path, runs, infos, meta, results, done, out)

    # 5. what accuracy costs in time, this profile
    accuracy_cost(analyze, prof, index, out, analysis_jobs)

    # 6. fit and figures (when this build has them)
    rc = 0 if args.no_fit_figures else fit_and_figures(cgcm, out, name)
    if args.export_reference:
        dest = Path(args.export_reference).resolve()
        export_reference(out, dest, merge=args.merge_reference)
        if args.merge_reference and not args.no_fit_figures:
            rc = fit_and_figures(cgcm, dest, name)
    return rc


def main() -> int:
    args = parse_args()
    try:
        return run_profile(args)
    except ProfileError as e:
        print(f"profile: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
