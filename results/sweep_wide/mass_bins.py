"""The wide sweeps' flights lost by each gain set, binned by the airframe's mass against the
model's (2.25 kg): python results/sweep_wide/mass_bins.py [DIR ...] > results/sweep_wide/mass_bins.md
(default DIRs: results/sweep_wide/scenario1, scenario2, scenario3)."""
import sys

import numpy as np

from dobjax.params import Params
from experiments.divergence_causes import binned
from tuning.sweep_io import read_flights

EDGES = np.round(np.arange(0.75, 1.2501, 0.05), 2)


def main(dirs):
    bins = list(zip(EDGES[:-1], EDGES[1:]))
    print("Flights lost by the first / the second gain set of each sweep (paper / headline in "
          "run.sh's; flights in the bin), by m / m_model:\n")
    print("| sweep | " + " | ".join(f"{lo:.2f}–{hi:.2f}" for lo, hi in bins) + " |")
    print("|---|" + "---|" * len(bins))
    for d in dirs:
        r = read_flights(f"{d}/flights.csv")
        a, b = r.metrics.values()
        ratio = np.asarray(r.draws["m"]) / Params().m
        cells = [f"{la} / {lb} ({n})" for (la, n), (lb, _) in
                 zip(binned(a["diverged"], ratio, EDGES), binned(b["diverged"], ratio, EDGES))]
        print(f"| {d} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main(sys.argv[1:] or [f"results/sweep_wide/scenario{i}" for i in (1, 2, 3)])
