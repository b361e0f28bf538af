#!/usr/bin/env python3
"""reproduce/profile.py on N ranks and its Slurm batch scripts, without real MPI runs (a
fake `mpirun` on the launcher's place runs cgcm as one process; fake `srun` and `sbatch` record
their arguments and write the summary.json a run would leave):
- `--ranks N --dry-run` prints the ranks of every run and the wall time divided by N (the
  ideal-scaling estimate); a rank count the decomposition refuses (`cgcm info --ranks`) is
  refused before anything runs, naming the run;
- `--ranks 2` starts each run as `<launcher> -np 2 [--allow-run-as-root] cgcm run ... --force`
  (`--resume` for a killed run), the command in the run log; the launcher's flags follow
  euid and the core count;
- `--slurm DIR` writes one batch script per run: --ntasks so that the estimated wall time
  fits --slurm-time with ideal scaling (a count cgcm info accepts), --time, job name, log; the
  body starts fresh (--force) or with --resume when the checkpoint exists, resubmits itself
  (after its job) when the run ends "stopped" or "interrupted", not when a stop marker exists,
  the checkpoint did not advance, the summary is stale or the run diverged; a staged run is
  submitted by its parent's job once that has finished, and starts from its checkpoint;
- the paper profile writes its scripts and refuses to run here.
    profile_ranks_test.py BUILD_DIR WORK_DIR"""
import importlib.util
import json
import math
import os
import re
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

here = Path(__file__).resolve().parent
root = here.parent.parent
build, work = Path(sys.argv[1]).resolve(), Path(sys.argv[2]).resolve()
shutil.rmtree(work, ignore_errors=True)
work.mkdir(parents=True)
sys.path.insert(0, str(root / "reproduce"))  # profile_runs imports its siblings
_spec = importlib.util.spec_from_file_location("profile_runs", root / "reproduce" / "profile_runs.py")
profile_runs = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(profile_runs)
launch_prefix = profile_runs.launch_prefix

failures = []


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what)
    if not cond:
        failures.append(what)


def profile(*extra, profile_file=here / "tiny_profile.toml", out=work / "out", env=None):
    r = subprocess.run([sys.executable, str(root / "reproduce" / "profile.py"), str(profile_file), "--build", str(build),
                        "--out", str(out), "--no-fit-figures", *extra], capture_output=True, text=True,
                       env={**os.environ, **(env or {})})
    print(r.stdout + r.stderr)
    return r


def cost_line(text):
    m = re.search(r"estimated cost of what is left: (\S+) core-hours, ~(\S+) h of wall time", text)
    return float(m.group(1)), float(m.group(2))


# 1. the plan on N ranks: each run's ranks, the wall time divided by N
walls = {}
for n in (1, 2, 4):
    r = profile("--dry-run", "--jobs", "1", *(["--ranks", str(n)] if n > 1 else []))
    check(r.returncode == 0, f"--ranks {n} --dry-run succeeds")
    core_h, walls[n] = cost_line(r.stdout)
    if n > 1:
        check(f"1 at a time on {n} ranks each" in r.stdout and "ideal-scaling estimate" in r.stdout,
              f"--ranks {n}: the plan says the ranks and that the wall time is the ideal-scaling estimate")
        lines = [ln for ln in r.stdout.splitlines() if re.match(r"  [abcd] ", ln)]
        check(len(lines) == 4 and all(f"x {n} ranks (" in ln for ln in lines), f"--ranks {n}: every run's line names its ranks")
        check(f"each run as: mpirun -np {n}" in r.stdout, f"--ranks {n}: the plan shows the launch command")
check(abs(walls[2] - walls[1] / 2) <= 0.02 * walls[1] and abs(walls[4] - walls[1] / 4) <= 0.02 * walls[1],
      f"the wall estimate is core-hours / ranks ({walls})")
r = profile("--dry-run", "--ranks", "2")
check("1 at a time on 2 ranks each" in r.stdout, "--ranks 2 without --jobs: the profile's 2 processes hold one run at a time")

# 2. a rank count the decomposition refuses: refused up front, naming the run, nothing run
refused_out = work / "refused"
r = profile("--ranks", "500", out=refused_out)
check(r.returncode == 2 and "--ranks 500" in r.stderr and "run 'a'" in r.stderr and "tiny_fluidization.toml" in r.stderr
      and "nothing was run" in r.stderr, "--ranks 500 refused naming the run and its scene")
check("estimated cost" not in r.stdout and not (refused_out / "runs").exists(), "... before the plan, nothing written")
r = profile("--ranks", "500", "--dry-run", out=refused_out)
check(r.returncode == 2 and "run 'a'" in r.stderr, "--ranks 500 --dry-run refused too")

# 3. the launcher's words and flags
check(launch_prefix(1) == [], "one rank: cgcm run as one process, no launcher")
check(launch_prefix(2, "srun", slurm=True) == ["srun", "-n", "2"], "srun -n N")
check(launch_prefix(3, "mpiexec -n {ranks} --bind-to core") == ["mpiexec", "-n", "3", "--bind-to", "core"],
      "a launcher with {ranks} is taken as it is")
if shutil.which("mpirun"):
    check(launch_prefix(2, "mpirun", euid=1000, cores=8) == ["mpirun", "-np", "2"], "mpirun as a user within the cores")
    check(launch_prefix(3, "mpirun", euid=0, cores=2) == ["mpirun", "-np", "3", "--allow-run-as-root", "--oversubscribe"],
          "Open MPI's mpirun as root beyond the cores: --allow-run-as-root --oversubscribe")
check(launch_prefix(8, "mpirun", slurm=True) == ["mpirun", "-np", "8"], "in a batch script: no local flags")

# 4. the runs on 2 ranks through a fake Open MPI mpirun (runs cgcm as one process, records its arguments)
fake = work / "fakebin"
fake.mkdir()
rec = work / "rec"
rec.mkdir()
(fake / "mpirun").write_text('#!/bin/sh\nif [ "$1" = --version ]; then echo "mpirun (Open MPI) 4.1.4"; exit 0; fi\n'
                             'echo "$*" >> "$FAKE_REC/mpirun.log"\n'
                             'while [ $# -gt 0 ] && [ "${1#/}" = "$1" ]; do shift; done  # to the cgcm path\nexec "$@"\n')
(fake / "mpirun").chmod(0o755)
mpi_env = {"CGCM_MPIRUN": str(fake / "mpirun"), "FAKE_REC": str(rec)}
ranks_out = work / "ranks"
r = profile("--ranks", "2", "--only", "a", out=ranks_out, env=mpi_env)
root_flag = " --allow-run-as-root" if os.geteuid() == 0 else ""
want = f"$ {fake / 'mpirun'} -np 2{root_flag} {build / 'cgcm'} run "
log = (ranks_out / "runs" / "a.log").read_text() if (ranks_out / "runs" / "a.log").is_file() else ""
check(r.returncode == 0 and "run a                      ran" in r.stdout, "--ranks 2: run a ran through the launcher")
check(log.startswith(want) and log.splitlines()[0].endswith("--force"), f"the run log shows the launch command ({log.splitlines()[:1]})")
launched = (rec / "mpirun.log").read_text().splitlines() if (rec / "mpirun.log").is_file() else []
check(len(launched) == 1 and launched[0].startswith(f"-np 2{root_flag} {build / 'cgcm'} run"), f"the launcher got -np 2 ({launched})")
(ranks_out / "runs" / "a" / "summary.json").unlink()  # killed: only the checkpoint is left
r = profile("--ranks", "2", "--only", "a", out=ranks_out, env=mpi_env)
last = [ln for ln in (ranks_out / "runs" / "a.log").read_text().splitlines() if ln.startswith("$ ")][-1]
check(r.returncode == 0 and "run a                      resumed" in r.stdout and last.startswith(want)
      and last.endswith("--resume"), f"a killed run resumes through the launcher ({last})")

# 5. Slurm scripts of a small profile: a long run a and a cohesive run c staged from it
slurm_prof = work / "slurm_profile.toml"
slurm_prof.write_text(f"""[profile]
name = "tinyslurm"
parallel = 2
mesh_d = [2]

[[run]]
name = "a"
scene = "{here / 'tiny_fluidization.toml'}"
set = ["run.duration=150"]

[[run]]
name = "c"
scene = "{here / 'tiny_fluidization.toml'}"
set = ["run.duration=150", "material.A_real=1e-18", "effects.cohesion=\\"modified\\""]
start_from = "a"
""")
sout = work / "slurm_out"
sdir = work / "slurm_scripts"
r = profile("--dry-run", "--slurm", str(sdir), "--slurm-time", "1:00", profile_file=slurm_prof, out=sout)
check(r.returncode == 0 and "not written: --dry-run" in r.stdout and not sdir.exists(), "--slurm --dry-run writes nothing")
r = profile("--slurm", str(sdir), "--slurm-time", "1:00", "--sbatch=--account=test", profile_file=slurm_prof, out=sout)
check(r.returncode == 0 and str(sdir) in r.stdout and "total estimated cost" in r.stdout
      and not (sout / "runs" / "a").exists(), "--slurm: the scripts' folder and the total printed, nothing run")
infos = {}
for name, extra in (("a", []), ("c", ["--set", "material.A_real=1e-18", "--set", 'effects.cohesion="modified"'])):
    infos[name] = json.loads(subprocess.run([str(build / "cgcm"), "info", str(here / "tiny_fluidization.toml"),
                                             "--set", "run.duration=150", *extra, "--json"],
                                            capture_output=True, text=True, check=True).stdout)
usable_s = 60 - 6  # one minute, less the TERM sent a tenth of it before the limit
total_h = 0.0
for name in ("a", "c"):
    text = (sdir / f"{name}.sbatch").read_text() if (sdir / f"{name}.sbatch").is_file() else ""
    hours = infos[name]["run"]["estimated_core_hours"]
    total_h += hours
    m = re.search(r"^#SBATCH --ntasks=(\d+)$", text, re.M)
    n = int(m.group(1)) if m else 0
    need = math.ceil(hours * 3600 / usable_s)
    accepted = n > 0 and "error" not in json.loads(subprocess.run(
        [str(build / "cgcm"), "info", str(here / "tiny_fluidization.toml"), "--set", "run.duration=150", "--json",
         "--ranks", str(n)], capture_output=True, text=True).stdout).get("decomposition", {"error": "none"})
    check(need > 1 and need <= n <= 1.25 * need + 1 and accepted,
          f"{name}: --ntasks {n} fits {hours:.3g} core-h into one minute with ideal scaling (need {need}), a count cgcm info accepts")
    check(re.search(r"^#SBATCH --time=1:00$", text, re.M) and f"#SBATCH --job-name=cgcm-tinyslurm-{name}\n" in text
          and f"#SBATCH --output={sout / 'runs' / name}.slurm-%j.log\n" in text and "#SBATCH --account=test\n" in text
          and "#SBATCH --signal=B:TERM@6\n" in text, f"{name}: --time, job name, log, signal and the extra option")
    check(f"cmd=(srun -n {n} {build / 'cgcm'} run {here / 'tiny_fluidization.toml'} --set run.duration=150" in text,
          f"{name}: the body srun's cgcm run on its ranks")
    check(subprocess.run(["bash", "-n", str(sdir / f"{name}.sbatch")]).returncode == 0, f"{name}: bash syntax")
m = re.search(r"total estimated cost: (\S+) core-hours", r.stdout)
check(m and abs(float(m.group(1)) - total_h) <= 0.01 * total_h, f"the total core-hours printed ({m and m.group(1)} vs {total_h:.3g})")
submit = (sdir / "submit_all.sh").read_text() if (sdir / "submit_all.sh").is_file() else ""
check(f"sbatch {sdir / 'a.sbatch'}\n" in submit and f"sbatch {sdir / 'c.sbatch'}\n" not in submit
      and f"sbatch {sdir / 'c.sbatch'}\n" in (sdir / "a.sbatch").read_text(),
      "submit_all.sh submits a; a's job submits c, which starts from it, once a has finished")
r2 = profile("--slurm", str(work / "fixed"), "--slurm-time", "1:00", "--ranks", "2", profile_file=slurm_prof, out=sout)
check(r2.returncode == 0 and "#SBATCH --ntasks=2\n" in (work / "fixed" / "a.sbatch").read_text()
      and "resubmits itself from its checkpoint" in r2.stdout, "--slurm --ranks 2: two ranks, several allocations")

# the script bodies with fake srun and sbatch on PATH
sbin = work / "slurmbin"
sbin.mkdir()
(sbin / "srun").write_text(f"""#!{sys.executable}
import json, os, signal, sys, pathlib, time
rec = pathlib.Path(os.environ["FAKE_REC"])
status = os.environ.get("FAKE_STATUS", "finished")
out = pathlib.Path(sys.argv[sys.argv.index("--out") + 1])
t = float(os.environ.get("FAKE_T", "0.01"))


def end(status):
    out.mkdir(parents=True, exist_ok=True)
    (out / "checkpoint.h5").write_text("fake")
    (out / "summary.json").write_text(json.dumps({{"status": status, "run_id": "fake", "dt": float(os.environ["FAKE_DT"]),
        "gas": {{"dem_steps_per_gas_step": int(os.environ["FAKE_INTERVAL"])}},
        "scene": {{"hash": os.environ.get("FAKE_HASH", "-")}}, "checkpoint": {{"time_s": t, "step": 1}}}}))
    sys.exit({{"finished": 0, "stopped": 0, "interrupted": 130, "diverged": 3}}.get(status, 4))


signal.signal(signal.SIGTERM, lambda *_: end("interrupted"))  # as cgcm run: a checkpoint, then "interrupted"
with open(rec / "srun.log", "a") as f:
    f.write(json.dumps(sys.argv[1:]) + "\\n")
if status == "none":  # killed: no summary written
    sys.exit(137)
if status == "wait":  # runs until the time limit's TERM
    time.sleep(60)
    sys.exit(5)
end(status)
""")
(sbin / "sbatch").write_text('#!/bin/sh\necho "$*" >> "$FAKE_REC/sbatch.log"\necho "Submitted batch job 43"\n')
for f in sbin.iterdir():
    f.chmod(0o755)
srec = work / "srec"


def job(name, status, t, job_id="42", hash_=None, term=False):
    shutil.rmtree(srec, ignore_errors=True)
    srec.mkdir()
    env = {**os.environ, "PATH": f"{sbin}:{os.environ['PATH']}", "FAKE_REC": str(srec), "FAKE_STATUS": status,
           "FAKE_T": str(t), "FAKE_HASH": hash_ or infos[name]["scene"]["hash"],
           "FAKE_DT": repr(infos[name]["time_step"]["dt"]),  # the step and interval this build resolves
           "FAKE_INTERVAL": str(infos[name]["gas"]["coupling_interval"])}
    if job_id:
        env["SLURM_JOB_ID"] = job_id
    p = subprocess.Popen(["bash", str(sdir / f"{name}.sbatch")], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                         text=True, env=env)
    if term:  # Slurm's --signal=B:TERM@L: to the batch shell, once the run is under way
        for _ in range(300):
            if (srec / "srun.log").is_file():
                break
            time.sleep(0.05)
        time.sleep(0.3)
        p.send_signal(signal.SIGTERM)
    text = p.communicate(timeout=120)[0]
    print(text)
    sruns = [json.loads(ln) for ln in (srec / "srun.log").read_text().splitlines()] if (srec / "srun.log").is_file() else []
    sb = (srec / "sbatch.log").read_text().splitlines() if (srec / "sbatch.log").is_file() else []
    return p.returncode, sruns, sb, text


a_script = str(sdir / "a.sbatch")
rc, sruns, sb, _ = job("a", "interrupted", 0.01)
check(len(sruns) == 1 and "--force" in sruns[0] and "--resume" not in sruns[0] and sruns[0][:2] == ["-n", sruns[0][1]],
      f"a, no checkpoint: a fresh run ({sruns})")
check(rc == 0 and sb == [f"--dependency=afterany:42 {a_script}"], f"a interrupted: resubmitted after its job ({sb})")
rc, sruns, sb, _ = job("a", "stopped", 0.02, job_id=None)
check(len(sruns) == 1 and "--resume" in sruns[0] and "--force" not in sruns[0], "a, checkpoint there: --resume")
check(rc == 0 and sb == [a_script], f"a stopped: resubmitted ({sb})")
check((sdir / "a.sbatch.submits").read_text().strip() == "2", "the resubmissions are counted")
os.environ["CGCM_SLURM_MAX_SUBMITS"] = "3"
rc, sruns, sb, _ = job("a", "interrupted", 0.021)
check(rc == 0 and len(sb) == 1, "a third resubmission")
rc, sruns, sb, _ = job("a", "interrupted", 0.022)
check(rc == 1 and sb == [], "CGCM_SLURM_MAX_SUBMITS=3: no fourth")
del os.environ["CGCM_SLURM_MAX_SUBMITS"]
(sdir / "a.sbatch.submits").write_text("2\n")
rc, sruns, sb, text = job("a", "wait", 0.025, term=True)
check(rc == 0 and "passed on to the run" in text and "status interrupted" in text
      and sb == [f"--dependency=afterany:42 {a_script}"], f"TERM before the time limit: passed to the run, which ends "
      f"interrupted; resubmitted ({sb})")
rc, sruns, sb, _ = job("a", "interrupted", 0.025)
check(rc == 1 and sb == [], "a interrupted without progress of its checkpoint: not resubmitted")
(sdir / "a.sbatch.stop").write_text("")
rc, sruns, sb, _ = job("a", "interrupted", 0.03)
check(rc == 0 and sb == [], "a stop marker: not resubmitted")
(sdir / "a.sbatch.stop").unlink()
rc, sruns, sb, _ = job("a", "none", 0.04)
check(rc != 0 and len(sruns) == 1 and sb == [], "the run left no new summary (killed): not resubmitted on the stale one")
rc, sruns, sb, _ = job("a", "diverged", 0.05)
check(rc == 3 and sb == [], "a diverged: not resubmitted, the run's exit status")
# c before a has finished: nothing starts
rc, sruns, sb, _ = job("c", "finished", 0.01)
check(rc == 1 and sruns == [] and sb == [], "c while a has not finished: nothing started")
rc, sruns, sb, _ = job("a", "finished", 0.06)
check(rc == 0 and sb == [str(sdir / "c.sbatch")], f"a finished: its job submits c ({sb})")
rc, sruns, sb, _ = job("a", "finished", 0.06)
check(rc == 0 and sruns == [] and sb == [str(sdir / "c.sbatch")], "a again: finished already, nothing run, c submitted")
summary_a = sout / "runs" / "a" / "summary.json"  # a finished run of another step
summary_a.write_text(json.dumps({**json.loads(summary_a.read_text()), "dt": 0.5 * infos["a"]["time_step"]["dt"]}))
rc, sruns, sb, _ = job("a", "finished", 0.06)
check(len(sruns) == 1 and "--resume" in sruns[0],
      f"a finished with another DEM step (a default changed): not kept as finished; the job runs it, and "
      f"cgcm run --resume refuses the other step by name ({sruns})")
rc, sruns, sb, _ = job("c", "finished", 0.01)
check(rc == 0 and len(sruns) == 1 and "--force" in sruns[0]
      and sruns[0][sruns[0].index("--start-from") + 1] == str(sout / "runs" / "a" / "checkpoint.h5") and sb == [],
      f"c starts fresh from a's final checkpoint ({sruns})")
r3 = profile("--slurm", str(sdir), "--slurm-time", "1:00", profile_file=slurm_prof, out=sout)
submit = (sdir / "submit_all.sh").read_text()
check(r3.returncode == 0 and "# a: finished already" in submit, "regenerated: submit_all.sh leaves out the finished run")

# 6. the paper profile: its scripts, and a refusal to run here
paper_out = work / "paper"
r = profile("--dry-run", profile_file=root / "reproduce" / "profiles" / "paper.toml", out=paper_out)
check(r.returncode == 0 and not paper_out.exists(), "paper --dry-run: the plan only")
r = profile(profile_file=root / "reproduce" / "profiles" / "paper.toml", out=paper_out)
scripts = sorted(p.name for p in (paper_out / "slurm").glob("*.sbatch")) if (paper_out / "slurm").is_dir() else []
check(r.returncode == 3 and "cluster-sized job" in r.stdout and "CGCM_PAPER_PROFILE=run" in r.stdout
      and len(scripts) == 12 and (paper_out / "slurm" / "submit_all.sh").is_file() and not (paper_out / "runs").exists(),
      f"paper: 12 batch scripts in <out>/slurm, not run here ({len(scripts)})")
nt = [int(re.search(r"--ntasks=(\d+)", (paper_out / "slurm" / s).read_text()).group(1)) for s in scripts]
check(all(n > 1 for n in nt), f"paper: every case on several ranks ({nt})")

print(f"{len(failures)} failures")
sys.exit(1 if failures else 0)
