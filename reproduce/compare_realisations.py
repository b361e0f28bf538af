#!/usr/bin/env python3
"""A knob's effect on a profile's figures, measured against the scatter between realisations.

    reproduce/compare_realisations.py --a DIR DIR [...] --b DIR DIR [...]

Each DIR is a profile output (or reference) made with setting A or B, the realisations of one
setting differing only by their seed. Every pair is compared with compare_profiles.py (the
pooled change ln(OTHER/BASE) of each figure's groups). Per figure it prints the mean change
from A to B over the across pairs, the scatter of one realisation estimated from the within
pairs (a difference of two realisations has twice its variance), and the standard error of the
mean difference of the two sets (scatter x sqrt(1/n_A + 1/n_B)). The within and across pairs
share realisations, so the standard error is a guide, not an exact one. Python standard library
only."""
import argparse
import itertools
import math
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import compare_profiles as cp  # noqa: E402  (the pairwise comparison, one source)


def figure_changes(base: Path, other: Path) -> dict:
    """figure -> pooled relative change of OTHER against BASE."""
    return {fig: c["rel"] for fig, c in cp.figure_comparisons(base, other).items()
            if c["n"] and math.isfinite(c["rel"])}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--a", nargs="+", type=Path, required=True)
    ap.add_argument("--b", nargs="+", type=Path, required=True)
    args = ap.parse_args()
    if len(args.a) + len(args.b) < 3:
        sys.exit("compare_realisations: needs at least two realisations of one setting for the scatter")
    within = [figure_changes(x, y) for s in (args.a, args.b) for x, y in itertools.combinations(s, 2)]
    across = [figure_changes(x, y) for x in args.a for y in args.b]
    factor = math.sqrt(1.0 / len(args.a) + 1.0 / len(args.b))
    print(f"{len(args.a)} realisations of A, {len(args.b)} of B; {len(within)} within pairs, {len(across)} across")
    print(f"{'figure':8s} {'A -> B (mean)':>14s} {'scatter':>9s} {'se of A -> B':>13s} {'in se':>6s}")
    for fig in sorted(set().union(*across)):
        ac = [c[fig] for c in across if fig in c]
        wi = [c[fig] for c in within if fig in c]
        if not ac or not wi:
            continue
        mean = sum(ac) / len(ac)
        scatter = math.sqrt(sum(x * x for x in wi) / len(wi) / 2.0)
        se = scatter * factor
        print(f"{fig:8s} {100 * mean:+13.1f}% {100 * scatter:8.1f}% {100 * se:12.1f}% {mean / se if se else math.nan:6.1f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
