#!/usr/bin/env python3
"""reproduce/profile.py end to end on a tiny profile (two gas-fluidized runs, seconds):
index.json has the fields of the reproduce/profiles/README.md contract (every path in it and
in the tables' "# runs:" headers relative to the index's folder), a second call keeps
every run and analysis, a killed run (no summary, a checkpoint) is resumed, a refused resume
stops without replacing anything, a run of another resolved DEM step or a changed scene is
rerun, a malformed profile is refused naming the file and key, and after an interrupted run
the scheduler starts no further run.
    profile_test.py BUILD_DIR WORK_DIR"""
import json
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

here = Path(__file__).resolve().parent
root = here.parent.parent
build, work = Path(sys.argv[1]), Path(sys.argv[2])
shutil.rmtree(work, ignore_errors=True)
work.mkdir(parents=True)
out = work / "out"
failures = []


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what)
    if not cond:
        failures.append(what)


def profile(*extra, profile_file=here / "tiny_profile.toml"):
    r = subprocess.run([sys.executable, str(root / "reproduce" / "profile.py"), str(profile_file), "--build", str(build),
                        "--out", str(out), "--no-fit-figures", *extra], capture_output=True, text=True)
    print(r.stdout + r.stderr)
    return r


r = profile()
check(r.returncode == 0, "first call succeeds")
check("estimated cost of what is left" in r.stdout and r.stdout.index("estimated cost") < r.stdout.index("run a"),
      "the cost is printed before the runs start")
index = json.loads((out / "index.json").read_text())
check(index["profile"] == "tiny" and [x["name"] for x in index["runs"]] == ["a", "b", "c", "d"], "index lists the four runs")
a = index["runs"][0]
for key in ("Fr_p", "phi_mean", "Bo", "drag", "cohesion", "d", "rho_p", "g", "v_t", "tau_st", "A_real", "e_p", "mu_p",
            "mu_g", "rho_g"):
    check(key in a["case"], f"case.{key} present")
check(abs(a["case"]["phi_mean"] - 0.2) < 1e-12 and a["case"]["drag"] == "wen_yu", "case values from the scene")
check([m["mesh_d"] for m in a["analysis"]] == [2.0, 3.0], "run a analysed on its two meshes")
for m in a["analysis"]:
    check((out / m["dir"] / "pressure.csv").is_file(), f"tables of {m['dir']}")
# snapshots at 0.015, 0.03, 0.045, 0.06 tau_st; a warm-up of 0.02 tau_st leaves out the first
check(a["snapshots_analysed"] == 3 and index["runs"][1]["snapshots_analysed"] == 4, f"snapshots after the warm-up counted ({a['snapshots_analysed']})")
check(a["wall_s"] > 0 and (out / a["run_dir"] / "summary.json").is_file(), "wall time and run directory recorded")
check((out / "accuracy_cost.csv").is_file(), "accuracy-cost table written")
cost = a.get("cost", {})
check(cost.get("steps_run", 0) > 0 and cost.get("particles", 0) > 0 and cost.get("wall_s", 0) > 0
      and set(cost.get("cost_s", {})) == {"dem", "mapping", "interpolation", "gas"}
      and cost.get("dem_steps_per_gas_step", 0) > 0 and len(cost.get("gas_cells", [])) == 3,
      f"index.json carries the run's cost split, the cost model's calibration data ({cost})")
check(cost.get("cpu_s_all_invocations", 0) >= (cost.get("cpu_s") or 0) > 0
      and abs(index["cost"]["cpu_core_hours"] * 3600 - sum(x["cost"]["cpu_s_all_invocations"] for x in index["runs"])) < 1e-9
      and "measured: " in r.stdout, f"index.json sums the CPU time of every run ({index.get('cost')})")
# the staged run c: cgcm run --start-from a's final checkpoint, once a has finished
c = index["runs"][2]
summary_a = json.loads((out / "runs" / "a" / "summary.json").read_text())
summary_c = json.loads((out / "runs" / "c" / "summary.json").read_text())
started = summary_c.get("started_from", {})
check(started.get("run_id") == summary_a["run_id"] and started.get("time_s") == summary_a["checkpoint"]["time_s"],
      f"run c started from run a's final state ({started.get('run_id')}, {started.get('time_s')})")
check(any(ch.startswith("effects.cohesion") for ch in started.get("changes", [])), "run c records the cohesion switch")
check(c.get("start_from", {}).get("run") == "a" and c["start_from"].get("run_id") == summary_a["run_id"]
      and "run_id" not in index["runs"][0].get("start_from", {}), "index.json records c's start_from")
check("--start-from" in (out / "runs" / "c.log").read_text(), "run c's log shows --start-from")
check(r.stdout.index("run a ") < r.stdout.index("run c "), "run c runs after run a")
check("[new, from a]" in r.stdout, "the plan names c's start")
# the staged run d: from a's first snapshot at or after 0.03 tau_st (springs from zero, fresh gas)
started_d = json.loads((out / "runs" / "d" / "summary.json").read_text()).get("started_from", {})
want = next(f for f in sorted((out / "runs" / "a" / "hdf5").glob("snapshot_*.h5"))
            if int(f.stem.split("_")[1]) * summary_a["dt"] >= 0.03 * a["case"]["tau_st"] * (1 - 1e-9))
check(started_d.get("snapshot", "").endswith(want.name) and started_d.get("contact_history") == "reset"
      and started_d.get("run_id") == summary_a["run_id"], f"run d started from a's snapshot {want.name} ({started_d})")
check(index["runs"][3].get("start_from", {}).get("state") == "snapshot"
      and index["runs"][2]["start_from"]["state"] == "checkpoint", "index.json says which state each stage began from")
# every path relative to the index's folder, pointing where it should
paths = [index["profile_file"], a["run_dir"], a["info"]["scene"]["file"]] + [m["dir"] for m in a["analysis"]]
check(not any(os.path.isabs(p) for p in paths), f"index.json paths are relative ({paths})")
check((out / index["profile_file"]).resolve() == (here / "tiny_profile.toml").resolve(),
      "profile_file resolves against the index's folder")
check((out / a["info"]["scene"]["file"]).resolve() == (here / "tiny_fluidization.toml").resolve(),
      "info.scene.file resolves against the index's folder")
runs_lines = {(out / m["dir"] / "pressure.csv").read_text().splitlines()[1] for m in a["analysis"]}
check(all(re.fullmatch(r"# runs: runs/a \(\d+ snapshots, mesh \d+x\d+x\d+\);", ln) for ln in runs_lines),
      f"tables name their run relative to the index's folder ({sorted(runs_lines)})")
sub_lines = [f.read_text().splitlines()[1] for f in sorted((out / "accuracy" / "a").rglob("pressure.csv"))]
check(sub_lines and all(ln.startswith("# runs: runs/a/hdf5/snapshot_") for ln in sub_lines),
      f"snapshot-subset tables name their snapshots relative to the index's folder ({sub_lines[:1]})")
rows = [ln for ln in (out / "accuracy_cost.csv").read_text().splitlines() if not ln.startswith("#")]
check(len(rows) >= 1 + 3 + 2, f"accuracy-cost rows: a mesh 2, a mesh 3, b mesh 2, and snapshot subsets ({len(rows) - 1})")

r = profile()
check(r.returncode == 0 and all(f"run {n}                      kept" in r.stdout for n in "abcd"),
      "second call keeps every run")
check(r.stdout.count(" kept") >= 4 + 5, "second call keeps every analysis")

ref = work / "reference"
r = profile("--export-reference", str(ref))
exported = json.loads((ref / "index.json").read_text())
check(r.returncode == 0 and [x["name"] for x in exported["runs"]] == ["a", "b", "c", "d"], "reference export: index.json")
check(all((ref / m["dir"] / "pressure.csv").is_file() for x in exported["runs"] for m in x["analysis"]),
      "reference export: every analysis table, at the index's relative paths")
check(not list(ref.rglob("*.h5")) and not list(ref.rglob("*.vti")), "reference export: no snapshots, no .vti")
check((ref / exported["profile_file"]).resolve() == (here / "tiny_profile.toml").resolve()
      and (ref / exported["runs"][0]["info"]["scene"]["file"]).resolve() == (here / "tiny_fluidization.toml").resolve()
      and (ref / exported["exported_from"]).resolve() == out.resolve(),
      "reference export: paths outside the copy rewritten relative to it")
absolute = [str(f.relative_to(ref)) for f in ref.rglob("*")
            if f.is_file() and f.suffix in (".csv", ".json", ".txt", ".gp") and re.search(r"""(?:^|[\s'"(=:,;\[{])/[A-Za-z0-9_.~+-]+/""", f.read_text(), re.M)]
check(not absolute, f"reference export: no absolute path in any text file ({absolute[:3]})")

# a profile redone case by case after its run folders were lost: run b alone in another
# output folder, merged into the reference, which keeps a, c and d (entries, tables, rows)
out2 = work / "out_b"
r = subprocess.run([sys.executable, str(root / "reproduce" / "profile.py"), str(here / "tiny_profile.toml"), "--build",
                    str(build), "--out", str(out2), "--no-fit-figures", "--only", "b", "--export-reference", str(ref),
                    "--merge-reference"], capture_output=True, text=True)
print(r.stdout + r.stderr)
merged = json.loads((ref / "index.json").read_text())
check(r.returncode == 0 and [x["name"] for x in merged["runs"]] == ["b", "a", "c", "d"] and "merged: a, c, d" in merged["note"],
      "merged reference: the redone run first, the others kept")
check(next(x for x in merged["runs"] if x["name"] == "b")["cost"] == json.loads((out2 / "index.json").read_text())["runs"][0]["cost"]
      and next(x for x in merged["runs"] if x["name"] == "a") == exported["runs"][0],
      "merged reference: b's entry from the new output, a's as exported before")
check(all((ref / m["dir"] / "pressure.csv").is_file() for x in merged["runs"] for m in x["analysis"]),
      "merged reference: every run's tables at its index's paths")
def accuracy_runs(f):
    return [line.split(",", 1)[0] for line in f.read_text().splitlines()
            if line and not line.startswith("#") and not line.startswith("run,")]


rows, rows_b = accuracy_runs(ref / "accuracy_cost.csv"), accuracy_runs(out2 / "accuracy_cost.csv")
check("a" in rows and rows.count("b") == rows_b.count("b") > 0,
      f"merged reference: the accuracy-cost rows of b once, from the new output, and those of a kept ({rows})")
r = subprocess.run([sys.executable, str(root / "reproduce" / "profile.py"), str(here / "tiny_profile.toml"), "--build",
                    str(build), "--out", str(out2), "--merge-reference"], capture_output=True, text=True)
check(r.returncode == 2 and "--merge-reference needs --export-reference" in r.stderr, "--merge-reference alone is refused")

# an interrupted run (its summary says so, its checkpoint at half its duration): the plan
# counts only the half left
sb = json.loads((out / "runs" / "b" / "summary.json").read_text())
duration = next(x for x in index["runs"] if x["name"] == "b")["info"]["run"]["duration_s"]
(out / "runs" / "b" / "summary.json").write_text(json.dumps(
    {**sb, "status": "interrupted", "checkpoint": {"time_s": 0.5 * duration, "step": sb["steps"] // 2}}))
r = profile("--dry-run")
check(r.returncode == 0 and "[resume at 50 %]" in r.stdout, "an interrupted run is planned as 'resume at 50 %'")
hours = {x["name"]: x["info"]["run"]["estimated_core_hours"] for x in index["runs"]}
left = float(re.search(r"estimated cost of what is left: (\S+) core-hours", r.stdout).group(1))
check(abs(left - 0.5 * hours["b"]) <= 0.01 * hours["b"] + 5e-4 * max(hours.values()),
      f"the plan counts only the half of b that is left ({left:.3g} core-h of {hours['b']:.3g})")

(out / "runs" / "b" / "summary.json").unlink()  # as after a kill -9: only the checkpoint is left
r = profile()
check(r.returncode == 0 and "run b                      resumed" in r.stdout, "a killed run is resumed")

# a checkpoint --resume refuses (here: run c's, cohesion on, in b's folder without its
# summary): the profile stops naming the run, and nothing in the folder is replaced
kept = {f: (out / "runs" / "b" / f).read_bytes() for f in ("summary.json", "checkpoint.h5")}
(out / "runs" / "b" / "summary.json").unlink()
shutil.copyfile(out / "runs" / "c" / "checkpoint.h5", out / "runs" / "b" / "checkpoint.h5")
r = profile()
check(r.returncode != 0 and "run 'b': cgcm run --resume failed" in r.stdout + r.stderr
      and "move or delete it" in r.stdout + r.stderr, "a refused resume stops the profile, naming the run")
check((out / "runs" / "b" / "checkpoint.h5").read_bytes() == (out / "runs" / "c" / "checkpoint.h5").read_bytes()
      and not (out / "runs" / "b" / "summary.json").exists()
      and "--force" not in (out / "runs" / "b.log").read_text().rsplit("--resume", 1)[1],
      "a refused resume leaves the run folder as it was (no --force)")
for f, data in kept.items():
    (out / "runs" / "b" / f).write_bytes(data)

# a finished run made with another DEM step than this build resolves (a default changed;
# the scene text and its hash did not): planned as 'replace', not kept
sb = json.loads((out / "runs" / "b" / "summary.json").read_text())
(out / "runs" / "b" / "summary.json").write_text(json.dumps({**sb, "dt": 0.5 * sb["dt"]}))
r = profile("--dry-run")
check(r.returncode == 0 and re.search(r"^  b .*\[replace: made with dt \S+ s, \d+ steps per gas step; this build \S+ s, \d+\]",
                                       r.stdout, re.M) is not None
      and re.search(r"^  a .*\[done\]", r.stdout, re.M) is not None,
      "a finished run of another DEM step is planned as 'replace', saying why; the others as 'done'")
(out / "runs" / "b" / "summary.json").write_text(json.dumps(sb))

changed = work / "changed.toml"
changed.write_text((here / "tiny_profile.toml").read_text().replace('set = ["seed=5"]', 'set = ["seed=6"]')
                   .replace('"tiny_fluidization.toml"', f'"{here / "tiny_fluidization.toml"}"'))
r = profile(profile_file=changed)
check(r.returncode == 0 and "run b                      ran" in r.stdout and "run a                      kept" in r.stdout,
      "a changed scene is rerun, the unchanged one kept")

sb = json.loads((out / "runs" / "b" / "summary.json").read_text())  # a diverged run of another scene
(out / "runs" / "b" / "summary.json").write_text(json.dumps({**sb, "status": "diverged", "scene": {**sb["scene"], "hash": "0"}}))
r = profile("--dry-run", profile_file=changed)
check(r.returncode == 0 and re.search(r"^  b .*\[replace\]", r.stdout, re.M) is not None,
      "a diverged run of another scene is planned as 'replace' (its checkpoint cannot resume the new scene)")

bad = work / "bad.toml"
bad.write_text(changed.read_text().replace("warmup_tau_st = 0.02\nmesh_d", "warmup_tau = 0.02\nmesh_d"))
r = profile("--dry-run", profile_file=bad)
check(r.returncode == 2 and "bad.toml" in r.stderr and "warmup_tau" in r.stderr, "unknown key refused naming file and key")

bad.write_text(changed.read_text().replace('start_from = "a"', 'start_from = "zzz"'))
r = profile("--dry-run", profile_file=bad)
check(r.returncode == 2 and "bad.toml" in r.stderr and "start_from" in r.stderr and "'zzz'" in r.stderr,
      "start_from naming no run refused naming file and key")

shutil.rmtree(out / "runs" / "a")  # run a again: c began from a state that is gone
r = profile("--only", "c", "--dry-run")
check(r.returncode == 2 and "add it to --only" in r.stderr, "--only c refused while its parent a has not finished")
r = profile()
check(r.returncode == 0 and "run a                      ran" in r.stdout and "run c                      ran" in r.stdout
      and "run d                      ran" in r.stdout and "[replace, from a]" in r.stdout,
      "rerunning a reruns c and d, which started from it")
summary_c = json.loads((out / "runs" / "c" / "summary.json").read_text())
check(summary_c["started_from"]["run_id"] == json.loads((out / "runs" / "a" / "summary.json").read_text())["run_id"],
      "c started from the new run a")

# after an interrupted run (a signal, exit 130) the scheduler starts no further run
sys.path.insert(0, str(root / "reproduce"))
import profile_runs  # noqa: E402

started = []


def fake_execute(cgcm, run, run_dir, info, parent, launch):
    started.append(run["name"])
    if run["name"] == "x":
        raise profile_runs.RunInterrupted("run 'x' was interrupted")
    return {"state": "ran", "wall_s": 1.0}


profile_runs.execute_run = fake_execute
fake_runs = [{"name": n} for n in ("x", "y", "z")]
fake_infos = {n: {"run": {"estimated_core_hours": h}} for n, h in (("x", 3.0), ("y", 2.0), ("z", 1.0))}
try:
    profile_runs.run_all(Path("cgcm"), fake_runs, fake_infos, {n: None for n in "xyz"}, work, 1)
    raised = None
except profile_runs.ProfileError as e:
    raised = e
check(started == ["x"] and isinstance(raised, profile_runs.RunInterrupted),
      f"after an interrupted run no further run starts ({started})")

print(f"{len(failures)} failures")
sys.exit(1 if failures else 0)
