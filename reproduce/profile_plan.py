"""reproduce/profile.py, the profile and its scenes: reading and checking a profile file
(reproduce/profiles/<name>.toml), the runs it selects, what `cgcm info --json` says of each
scene, and the path rule of the output folder. Python standard library only.
"""
from __future__ import annotations

import json
import os
import subprocess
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


def select_runs(runs: list[dict], only: str | None, path: Path) -> list[dict]:
    """The runs of --only (comma-separated names), all of them without it."""
    if not only:
        return runs
    wanted = set(only.split(","))
    unknown = wanted - {r["name"] for r in runs}
    if unknown:
        raise ProfileError(f"--only: no run named {', '.join(sorted(unknown))} in {path}")
    return [r for r in runs if r["name"] in wanted]


def set_args(run: dict) -> list[str]:
    out = []
    for s in run.get("set", []):
        out += ["--set", s]
    return out


def scene_info(cgcm: Path, run: dict, ranks: int = 1) -> dict:
    """`cgcm info SCENE --set ... --json`: the scene, its cost estimate and, with ranks > 1,
    its decomposition on that many processes (`--ranks`: "decomposition" in the object)."""
    r = subprocess.run([str(cgcm), "info", str(run["scene_path"]), *set_args(run), "--json",
                        *(["--ranks", str(ranks)] if ranks > 1 else [])], capture_output=True, text=True)
    if r.returncode != 0:
        if ranks > 1:
            raise ProfileError(f"run '{run['name']}': `cgcm info --ranks {ranks}` refused {run['scene_path']}:\n"
                               f"{r.stderr.strip()}")
        raise ProfileError(f"run '{run['name']}': cgcm info failed:\n{r.stderr.strip()}")
    return json.loads(r.stdout)


def decomposition_error(info: dict) -> str | None:
    """Why `cgcm info --ranks N` cannot split the scene that way (its decomposition's "error":
    too many processes for the gas grid along an axis, or subdomains thinner than the ghost
    range, naming the axis and the largest usable count), None when it can."""
    return info.get("decomposition", {}).get("error")


def scene_infos(cgcm: Path, runs: list[dict], ranks: int = 1) -> dict:
    """scene_info of every run; with ranks > 1, every run whose scene that many processes
    cannot split is refused together, before anything runs."""
    infos, refused = {}, []
    for r in runs:
        try:
            infos[r["name"]] = scene_info(cgcm, r, ranks)
        except ProfileError as e:
            if ranks == 1:
                raise
            refused.append(str(e))
            continue
        if ranks > 1 and (why := decomposition_error(infos[r["name"]])) is not None:
            refused.append(f"run '{r['name']}' ({r['scene_path']}): {why}")
    if refused:
        raise ProfileError(f"--ranks {ranks}: the decomposition refuses {len(refused)} of {len(runs)} runs "
                           "(cgcm info SCENE --ranks N); nothing was run:\n  " + "\n  ".join(refused))
    return infos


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
