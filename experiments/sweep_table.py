"""The README's sweep table: the headline against the paper's gains, one row per committed sweep.

    python -m experiments.sweep_table [--sweeps NAME=DIR ...] [--out results/sweep_table.md]

Each DIR is a sweep's output folder (`python -m tuning.sweep --gains paper --compare G`): its
flights.csv holds two gain sets on the same flights, the first the reference (the paper's gains)
and the second the one judged. For each sweep the row gives the flights each set lost (and those
only the second lost), then, over the flights neither lost (as the validation gate compares them,
`tuning.gate.kept`), the second set's late RMS position error (mean and p99), p95 of its max tilt
and its mean chattering of U2…U4, each as a ratio to the first set's on those flights, and last
the fraction of each set's own kept flights whose bound conditions (49, 65, 80) hold, as
summary.json counts it; – where no flight is left to count. Nothing is flown; the files are read
as written.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

from tuning.flight_metrics import CHATTER_COLS
from tuning.gate import kept
from tuning.io import cli_errors, write_atomic
from tuning.stats import bounds_hold
from tuning.sweep_io import read_flights

R = "results/tuning_blend"  # the headline's sweeps (results/tuning_blend/run.sh)
SWEEPS = (("scenario 1", f"{R}/sweep_scenario1"),
          ("scenario 1, base seed 1", f"{R}/sweep_scenario1_seed1"),
          ("scenario 3", f"{R}/sweep_scenario3"),
          ("scenario 3, base seed 1", f"{R}/sweep_scenario3_seed1"),
          ("scenario 3, every rotor healthy", f"{R}/sweep_scenario3_healthy"),
          ("scenario 2, its lag-pole range", f"{R}/sweep_scenario2"),
          ("scenario 1, outside the spec (2048)", f"{R}/wide_scenario1"),
          ("scenario 2, outside the spec (2048)", f"{R}/wide_scenario2"),
          ("scenario 3, outside the spec (2048)", f"{R}/wide_scenario3"))
HEADER = ("| sweep | lost, paper / {0} (only {0}) | late RMS error, mean / p99 | p95 tilt "
          "| chattering U2 / U3 / U4 | bound conditions hold, paper / {0} |\n|---|---|---|---|---|---|")


def row(a: dict, b: dict) -> dict:
    """The figures of gain set b against a (per-flight metrics of the same flights)."""
    both = kept(a, b)
    da, db = (np.asarray(m["diverged"], bool) for m in (a, b))

    def ratio(col, q):  # None where no flight is kept by both
        if not both.any():
            return None
        return float(q(np.asarray(b[col])[both]) / q(np.asarray(a[col])[both]))

    def pct(p):
        return lambda x: np.percentile(x, p)

    return dict(lost=(int(da.sum()), int(db.sum()), int((db & ~da).sum())),
                rms=(ratio("rms_pos_m", np.mean), ratio("rms_pos_m", pct(99))),
                tilt=ratio("max_tilt_deg", pct(95)),
                chatter=tuple(ratio(c, np.mean) for c in CHATTER_COLS),
                bounds=(bounds_hold(a), bounds_hold(b)))


def _num(x: float | None, fmt: str, scale: float = 1.0) -> str:
    return "–" if x is None else format(scale * x, fmt)


def line(name: str, r: dict) -> str:
    """One markdown row; – where a figure has no flight to stand on."""
    pa, pb, only = r["lost"]
    ratios = (f"{_num(r['rms'][0], '.3f')} / {_num(r['rms'][1], '.3f')}× "
              f"| {_num(r['tilt'], '.2f')}× | {' / '.join(_num(c, '.2f') for c in r['chatter'])}×")
    bounds = " / ".join(_num(x, ".4g", 100) for x in r["bounds"])
    return f"| {name} | {pa} / {pb} ({only}) | {ratios} | {bounds} % |"


def table(sweeps, label: str = "the headline") -> str:
    rows = []
    for name, folder in sweeps:
        res = read_flights(Path(folder) / "flights.csv")
        if len(res.metrics) != 2:
            raise ValueError(f"{folder}/flights.csv: {len(res.metrics)} gain sets, expected 2 "
                             "(a sweep with --compare)")
        rows.append(line(name, row(*res.metrics.values())))
    return "\n".join([HEADER.format(label), *rows]) + "\n"


def _sweep(text: str) -> tuple[str, str]:
    name, sep, folder = text.rpartition("=")
    if not sep or not name:
        raise argparse.ArgumentTypeError(f"expected NAME=DIR, got {text!r}")
    return name, folder


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m experiments.sweep_table",
                                 description=__doc__.splitlines()[0],
                                 formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    ap.add_argument("--sweeps", nargs="+", type=_sweep, metavar="NAME=DIR",
                    default=list(SWEEPS), help="row name and sweep folder (its flights.csv)")
    ap.add_argument("--label", default="the headline", help="what the second gain set is called")
    ap.add_argument("--out", default="results/sweep_table.md")
    args = ap.parse_args(argv)
    text = table(args.sweeps, args.label)
    write_atomic(args.out, text)
    print(text, end="")
    return 0


if __name__ == "__main__":
    sys.exit(cli_errors(main))
