"""The light airframes' lost flights (fly.sh's sweeps, 256 per scenario) of the headline with four
values of k2, binned by the effective x, y velocity-loop gain k2 · m_model / m: the controller
computes its thrust with the model's mass, so on an airframe of mass m a command asks for
m_model / m times the acceleration it means (docs/sweeps.md, "Outside the spec: the light
airframe"). If the losses are the loop's, each set's losses start at about the same effective gain.

    python results/sweep_wide/light/k2_eff.py > results/sweep_wide/light/k2_eff.md
"""
import numpy as np

from dobjax.params import Params
from experiments.divergence_causes import binned
from tuning.gains_io import load_gains
from tuning.sweep_io import read_flights

D = "results/sweep_wide/light"
SETS = ("k2_back", "k2_6.5", "k2_7", "headline")
EDGES = np.round(np.arange(6.8, 10.81, 0.4), 1)


def main():
    bins = [f"{lo:.1f}–{hi:.1f}" for lo, hi in zip(EDGES[:-1], EDGES[1:])]
    print("Flights lost / flown in each bin of k2 · m_model / m (m_model = "
          f"{Params().m:g} kg; the mass 15–25 % below it):\n")
    for s in ("scenario2", "scenario3"):
        print(f"| {s}: k2 | " + " | ".join(bins) + " |")
        print("|---|" + "---|" * len(bins))
        for name in SETS:
            r = read_flights(f"{D}/{name}/{s}/flights.csv")
            lost = list(r.metrics.values())[1]["diverged"]
            k2 = float(load_gains(f"{D}/{name}/gains.yaml").k[1])
            cells = binned(lost, k2 * Params().m / np.asarray(r.draws["m"]), EDGES)
            print(f"| {k2:.2f} ({name}) | "
                  + " | ".join(f"{n_lost} / {n}" if n else "" for n_lost, n in cells) + " |")
        print()


if __name__ == "__main__":
    main()
