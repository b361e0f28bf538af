#!/usr/bin/python3
"""Every module a Python file of the project imports is provided on a fresh machine.

Usage: python_imports_test.py PROJECT_ROOT

Allowed: Python's standard library (sys.stdlib_module_names of the interpreter running
this test, Debian's /usr/bin/python3), files of the project itself (a module of the project,
next to the importer or put on sys.path by it, e.g. a test importing reproduce/profile_runs.py),
and the modules listed in scripts/python-modules.txt, which
scripts/install-deps.sh installs. Two checks:
  1. static: each top-level module imported anywhere (also inside functions) is allowed;
  2. dynamic: each listed module, and every dotted module the project imports from a listed
     one (e.g. vtk.util.numpy_support, which needs numpy), imports in this interpreter, so a
     package the list names but install-deps.sh failed to install is found too.
"""

import ast
import os
import subprocess
import sys
from pathlib import Path

SKIP_DIRS = {".git", "output", "__pycache__"}  # reproduce/output: generated


def project_python_files(root: Path):
    for dirpath, dirnames, filenames in os.walk(root):
        dirnames[:] = [d for d in dirnames if d not in SKIP_DIRS and not d.startswith("build")]
        for f in filenames:
            if f.endswith(".py"):
                yield Path(dirpath) / f


def imports_of(path: Path):
    """(top-level name, full dotted name, line) of every absolute import in the file."""
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for a in node.names:
                yield a.name.split(".")[0], a.name, node.lineno
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            yield node.module.split(".")[0], node.module, node.lineno


def listed_modules(root: Path):
    listed = {}
    for line in (root / "scripts" / "python-modules.txt").read_text(encoding="utf-8").splitlines():
        fields = line.split()
        if fields and not fields[0].startswith("#"):
            if len(fields) < 2:
                sys.exit(f"scripts/python-modules.txt: '{line}': expected 'module package what-for'")
            listed[fields[0]] = fields[1]
    return listed


def main():
    root = Path(sys.argv[1]).resolve()
    listed = listed_modules(root)
    stdlib = set(sys.stdlib_module_names) | {"__future__"}
    problems, third_party = [], set()
    files = sorted(project_python_files(root))
    local = {p.stem for p in files}  # the project's own modules need no install
    for path in files:
        for top, full, line in imports_of(path):
            if top in stdlib or top in local:
                continue
            if top in listed:
                third_party.add(full)
                continue
            problems.append(f"{path.relative_to(root)}:{line}: imports '{full}', which is not in Python's "
                            f"standard library nor in scripts/python-modules.txt (add it there with its "
                            f"Debian package, or do without it)")
    for module in sorted(set(listed) | third_party):
        r = subprocess.run([sys.executable, "-c", f"import {module}"], capture_output=True, text=True)
        if r.returncode != 0:
            last = (r.stderr.strip().splitlines() or ["(no message)"])[-1]
            problems.append(f"'import {module}' fails in {sys.executable}: {last} (scripts/python-modules.txt "
                            f"names package {listed.get(module.split('.')[0])}; run scripts/install-deps.sh)")
    print(f"python imports: {len(files)} files, {len(third_party)} third-party imports "
          f"({', '.join(sorted(third_party))}), {len(listed)} listed modules")
    if problems:
        print("\n".join(problems))
        sys.exit(1)


if __name__ == "__main__":
    main()
