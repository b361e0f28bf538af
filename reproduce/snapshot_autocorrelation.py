#!/usr/bin/env python3
"""Are a run's snapshots independent? The lag-1 autocorrelation of the per-snapshot pressure
ratio p/(rho_s T) of each (phi, T) bin, over the snapshots of each run in time order, from the
pressure_per_snapshot.csv tables of a profile output or reference (cgcm-analyze writes them;
figures/analysis/README.md).

    reproduce/snapshot_autocorrelation.py DIR [--mesh 3] [--min-snapshots 12] [--min-count 500]

DIR holds index.json (a profile's output, or figures/reference/<profile>). Prints per run the
bins used and the median and mean of their lag-1 autocorrelation r1, then the median over every
bin. With n snapshots, r1 of independent values is biased by about -1/n (-0.05 at n = 20) and
scatters by about 1/sqrt(n). A bin enters with at least --min-snapshots snapshots and
--min-count samples in all.

Why: the figures' standard errors are snapshot-to-snapshot (s/sqrt(n)); they are right when
the snapshots are independent, and too small by sqrt((1 + r1)/(1 - r1)) for AR(1)-correlated
snapshots. Scatter between realisations beyond those errors, with r1 near zero, lies between
runs, not between snapshots (reproduce/accuracy/README.md, section 1c). Python standard library.
"""
from __future__ import annotations

import argparse
import csv
import json
import statistics
import sys
from collections import defaultdict
from pathlib import Path


def lag1(values: list[float]) -> float | None:
    """The lag-1 autocorrelation c1/c0 of a series (None when it is constant)."""
    m = sum(values) / len(values)
    d = [v - m for v in values]
    c0 = sum(a * a for a in d)
    if c0 == 0.0:
        return None
    return sum(d[i] * d[i + 1] for i in range(len(d) - 1)) / c0


def run_autocorrelations(table: Path, min_snapshots: int, min_count: int) -> list[float]:
    """r1 of every (run, phi bin, T bin) series of one pressure_per_snapshot.csv."""
    series = defaultdict(list)
    with open(table) as f:
        for r in csv.DictReader(line for line in f if not line.startswith("#")):
            rho_s_t = float(r["rho_s_T"])
            if rho_s_t > 0.0:
                series[(r["run"], r["i_phi"], r["i_T"])].append((float(r["time"]), float(r["p"]) / rho_s_t, int(r["count"])))
    out = []
    for s in series.values():
        s.sort()
        if len(s) >= min_snapshots and sum(c for *_, c in s) >= min_count:
            r1 = lag1([v for _, v, _ in s])
            if r1 is not None:
                out.append(r1)
    return out


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("dir", type=Path)
    ap.add_argument("--mesh", type=float, default=3.0)
    ap.add_argument("--min-snapshots", type=int, default=12)
    ap.add_argument("--min-count", type=int, default=500)
    a = ap.parse_args()
    index_file = a.dir / "index.json"
    if not index_file.is_file():
        print(f"snapshot_autocorrelation: {index_file} does not exist (give a profile output or reference)", file=sys.stderr)
        return 2
    index = json.loads(index_file.read_text())
    every = []
    for run in index["runs"]:
        tables = [a.dir / m["dir"] / "pressure_per_snapshot.csv" for m in run["analysis"] if m["mesh_d"] == a.mesh]
        if not tables or not tables[0].is_file():
            continue
        r1 = run_autocorrelations(tables[0], a.min_snapshots, a.min_count)
        if r1:
            n = run.get("snapshots_analysed", 0)
            print(f"{run['name']:<24} {len(r1):3d} bins  lag-1 autocorrelation median {statistics.median(r1):+.2f}  "
                  f"mean {statistics.fmean(r1):+.2f}  ({n} snapshots: -1/n = {-1.0 / n if n else float('nan'):+.2f})")
            every += r1
    if not every:
        print(f"snapshot_autocorrelation: no bin with >= {a.min_snapshots} snapshots and >= {a.min_count} samples "
              f"on the {a.mesh:g} d mesh", file=sys.stderr)
        return 1
    q1, _, q3 = statistics.quantiles(every, n=4)
    print(f"all runs: {len(every)} bins, median {statistics.median(every):+.3f}, mean {statistics.fmean(every):+.3f}, "
          f"quartiles {q1:+.2f} {q3:+.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
