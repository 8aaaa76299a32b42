"""Paper, headline and a candidate on the same sweep flights: `experiments.sweep_table`'s figures of
each against the paper's gains.

    python results/tuning_rho_adam/compare.py [--dir results/tuning_rho_adam] > compare.md

The candidate's sweeps (DIR/sweep_SCEN: the headline, then the candidate, flights 0..N-1) and the
headline's (results/tuning_rho/sweep_SCEN: the paper, then the headline) draw the same flights;
the headline's flights must agree in both, the same lost and each late RMS error within 1 %
(batches of another size round otherwise: up to 0.26 % in scenario 3), or the script stops.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from experiments.sweep_table import HEADER, line, row
from tuning.sweep_io import read_flights


def first(metrics: dict, n: int) -> dict:
    return {k: np.asarray(v)[:n] for k, v in metrics.items()}


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dir", default="results/tuning_rho_adam")
    ap.add_argument("--label", default="step 5")
    args = ap.parse_args(argv)
    print(HEADER.format("the gains"))
    for scen in ("scenario1", "scenario3"):
        head, cand = read_flights(Path(args.dir) / f"sweep_{scen}" / "flights.csv").metrics.values()
        n = len(np.asarray(head["rms_pos_m"]))
        paper, head0 = (first(m, n) for m in read_flights(
            Path("results/tuning_rho") / f"sweep_{scen}" / "flights.csv").metrics.values())
        same = np.array_equal(np.asarray(head["diverged"]), head0["diverged"]) and np.allclose(
            np.asarray(head["rms_pos_m"], float), head0["rms_pos_m"], rtol=0.01, equal_nan=True)
        if not same:
            raise SystemExit(f"error: {scen}: the headline's flights differ between the sweeps")
        print(line(f"{scen}, {n} flights: the headline", row(paper, head)))
        print(line(f"{scen}, {n} flights: {args.label}", row(paper, cand)))


if __name__ == "__main__":
    main()
