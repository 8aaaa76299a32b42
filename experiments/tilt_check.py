"""Does the gate's tilt check judge the gains or the draw? Resampled from a sweep's flights.

    python -m experiments.tilt_check [--flights A.csv B.csv ...] [--out results/tilt_check/table.md]

The gate compares the paper's and the tuned gains on the flights both survive of `--validate`
(512) flights per scenario (`tuning.gate`). This draws `--draws` sets of that many flights from a
sweep's flights.csv (the paper's gains and one other set, flown on the same flights) and checks
each set with two rules of tilt, at the limit `--limit`:

- the largest: the other set's largest tilt ≤ the larger of the limit and the paper's largest
  (the gate's rule until 2026-12-24): one flight's figure, against one flight's;
- the count: no more flights past the limit than the paper's, beyond chance (the gate's rule
  since: `gate.tilt_chance` > `gate.TILT_ALPHA`, a one-sided sign test).

Then the count rule's power: how often it fails a set that tilts past the limit r times as often
as the paper's gains do on the sweep (flights drawn independently, `--draws` times each), and,
for a scenario where the paper's gains never do, a set that does on a share q of the flights.
"""

from __future__ import annotations

import argparse
import sys

import numpy as np

from tuning import gate
from tuning.io import cli_errors, write_atomic
from tuning.sweep_io import read_flights

RATIOS = (1, 2, 3, 5, 10)  # tilted flights, × the paper's rate
SHARES = (0.002, 0.005, 0.01, 0.02, 0.05)  # tilted flights where the paper's gains tilt on none


def verdicts(mp: dict, mt: dict, limit: float) -> tuple[bool, bool, int]:
    """(largest rule passes, count rule passes, flights compared) of one set of flights."""
    pair = gate.paired(mp, mt, limit)
    largest = pair["tuned"]["max_tilt_deg"] <= max(limit, pair["paper"]["max_tilt_deg"])
    return largest, gate.tilt_chance(pair["tilted"]) > gate.TILT_ALPHA, pair["flights"]


def resampled(path: str, n: int, draws: int, limit: float, rng) -> dict:
    """Pass rates of both rules over `draws` random sets of n of the sweep's flights."""
    metrics = read_flights(path).metrics
    (other, mt), mp = next((k, v) for k, v in metrics.items() if k != "paper"), metrics["paper"]
    total = len(mp["diverged"])
    if not n <= total:
        raise ValueError(f"{path} has {total} flights, fewer than --subset {n}")
    runs = [verdicts(*({k: np.asarray(v)[s] for k, v in m.items()} for m in (mp, mt)), limit)
            for s in (rng.choice(total, n, replace=False) for _ in range(draws))]
    full = gate.paired(mp, mt, limit)
    return dict(path=path, other=other, largest=np.mean([r[0] for r in runs]),
                count=np.mean([r[1] for r in runs]), compared=np.mean([r[2] for r in runs]),
                tilted=full["tilted"], flights=full["flights"])


def power(n: int, p_paper: float, p_tuned: float, draws: int, rng) -> float:
    """Share of `draws` sets of n independent flights on which the count rule fails the tuned
    gains, each flight tilting past the limit with p_paper, p_tuned for the two sets."""
    fails = 0
    for _ in range(draws):
        a, b = rng.random(n) < p_tuned, rng.random(n) < p_paper
        tilted = dict(only_tuned=int((a & ~b).sum()), only_paper=int((b & ~a).sum()))
        fails += gate.tilt_chance(tilted) <= gate.TILT_ALPHA
    return fails / draws


def report(args, argv: list[str]) -> str:
    rng = np.random.default_rng(args.seed)
    rows = [resampled(p, args.subset, args.draws, args.limit, rng) for p in args.flights]
    out = [f"Tilt past {args.limit:g}°: {args.draws} random sets of {args.subset} of each sweep's "
           f"flights (`python -m experiments.tilt_check {' '.join(argv)}`).", "",
           "| sweep | set | flights both survive | past the limit: set / paper's (only set / only "
           "paper's) | largest rule passes | count rule passes |", "|---|---|---|---|---|---|"]
    for r in rows:
        t = r["tilted"]
        out.append(f"| {r['path']} | {r['other']} | {r['flights']} ({r['compared']:.0f} a set) | "
                   f"{t['tuned']} / {t['paper']} ({t['only_tuned']} / {t['only_paper']}) | "
                   f"{r['largest']:.1%} | {r['count']:.1%} |")
    ref = rows[0]
    n, rate = round(ref["compared"]), ref["tilted"]["paper"] / ref["flights"]
    out += ["", f"The count rule's power on {n} flights (the first sweep's flights both survive "
            f"in a set), the paper's gains past the limit on {rate:.2%} of them:", "",
            "| tilted flights, × the paper's | " + " | ".join(f"{r:g}" for r in RATIOS) + " |",
            "|---" * (len(RATIOS) + 1) + "|",
            "| the rule fails the set | " + " | ".join(
                f"{power(n, rate, r * rate, args.draws, rng):.1%}" for r in RATIOS) + " |",
            "", f"Where the paper's gains tilt past it on none of {args.subset} flights:", "",
            "| tilted flights, share | " + " | ".join(f"{q:.1%}" for q in SHARES) + " |",
            "|---" * (len(SHARES) + 1) + "|",
            "| the rule fails the set | " + " | ".join(
                f"{power(args.subset, 0.0, q, args.draws, rng):.1%}" for q in SHARES) + " |"]
    return "\n".join(out) + "\n"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m experiments.tilt_check", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--flights", nargs="+", default=["results/sweep_scenario3/flights.csv"],
                    help="sweeps' flights.csv, each of the paper's gains and one other set")
    ap.add_argument("--subset", type=int, default=512, help="flights a set (the gate's)")
    ap.add_argument("--draws", type=int, default=2000, help="sets drawn")
    ap.add_argument("--limit", type=float, default=25.0, help="tilt limit [deg] (--max-tilt)")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--out", help="also write the tables here (markdown)")
    argv = sys.argv[1:] if argv is None else list(argv)
    args = ap.parse_args(argv)
    if args.subset < 1 or args.draws < 1 or not 0 < args.limit < 90:
        raise ValueError("--subset and --draws must be at least 1, --limit between 0 and 90")
    text = report(args, argv)
    if args.out:
        write_atomic(args.out, text)
    print(text, end="")
    return 0


if __name__ == "__main__":
    sys.exit(cli_errors(main))
