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
Python standard library only. The steps live beside this file: profile_plan.py (the profile
and its scenes), profile_runs.py (run states, cgcm run, scheduling), profile_analysis.py
(cgcm-analyze, accuracy-cost table), profile_export.py (index.json, fit and figures, the
reference copy); their names are importable from here too (bench/cost_model/measure.py).
"""
from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))  # the profile_*.py modules, also when loaded by path

from profile_plan import (ANALYSIS_KEYS, PROFILES, ROOT, RUN_KEYS, ProfileError,  # noqa: E402
                          case_of, check_start_from, load_profile, read_json, relative_to, scene_info,
                          select_runs, set_args)
from profile_runs import (StartPoint, check_parents_finished, cost_entry, critical_path,  # noqa: E402
                          execute_run, fraction_left, log_line, out_parent, print_plan, run_all, run_state,
                          run_with_cpu_time, snapshot_files, start_entry, started_from_stale)
from profile_analysis import (HEADER_PATHS, accuracy_cost, analyse, analyse_all, analysis_args,  # noqa: E402
                              analyzer_id, cost_row, cost_rows_as_run, headline_errors, median_relative_se,
                              meshes_of, plot_accuracy_cost, read_table, snapshots_analysed, subset_cost_row,
                              write_accuracy_cost)
from profile_export import export_reference, fit_and_figures, has_subcommand, write_index  # noqa: E402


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
    ap.add_argument("--no-fit-figures", action="store_true", help="stop after index.json and the accuracy-cost table")
    return ap.parse_args(argv)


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
    jobs = args.jobs or int(meta.get("parallel", 1))
    runs = select_runs(prof["run"], args.only, path)
    infos = {r["name"]: scene_info(cgcm, r) for r in runs}
    parents = {r["name"]: out_parent(r, out, infos[r["name"]]["characteristic"]["tau_st"]) for r in runs}
    check_parents_finished(runs, parents)  # a parent left out by --only must have finished already

    # 1. the plan and its cost, before anything runs
    print_plan(name, path, runs, infos, parents, out, jobs)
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
    done = analyse_all(analyze, prof, runs, infos, out, jobs)

    # 4. index.json
    index = write_index(name, path, runs, infos, meta, results, done, out)

    # 5. what accuracy costs in time, this profile
    accuracy_cost(analyze, prof, index, out, jobs)

    # 6. fit and figures (when this build has them)
    rc = 0 if args.no_fit_figures else fit_and_figures(cgcm, out, name)
    if args.export_reference:
        export_reference(out, Path(args.export_reference).resolve())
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
