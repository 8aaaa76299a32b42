"""When a scenario-3 sweep's lost flights are lost: before the failure or after it.

    python results/sensitivity/healthy_losses/loss_times.py FLIGHTS.csv LABEL=GAINS.yaml ...

Flies again each flight that FLIGHTS.csv (a 4096-flight sweep of scenario 3: default spec, base
seed 0, 50 s, sat law) marks lost for each gains label (`paper` needs no file). A lost flight's
state is frozen from the step it diverged on (`dobjax.sim.fold`), so the time it was lost is
that of the first logged sample after the state last changed. Prints, for each label and by the
failed rotor's hover authority ρ = λ T_max / (m g / 4), how many were lost before t = 10 s,
between 10 s and the failure onset, within 3 s of it, and later.
"""

import csv
import sys

import jax
import jax.numpy as jnp
import numpy as np

from dobjax import scenarios, simulate
from tuning import uncertainty
from tuning.gains_io import resolve_gains
from tuning.montecarlo import flight_inputs

WHEN = ("before 10 s", "10 s to the failure", "its first 3 s", "later")
BANDS = ("ρ < 1", "1 ≤ ρ < 1.2", "ρ ≥ 1.2")


def loss_times(cfg, nominal, spec, gains, flights, width=128):
    """Time [s] at which each of `flights` was lost: the state is frozen from then on."""
    def one(i):
        _, plant, key = flight_inputs(spec, 0, i, nominal)
        traj = simulate(cfg, plant, gains, key, model_params=nominal)
        moved = jnp.any(traj.X[1:] != traj.X[:-1], axis=1)
        last = moved.shape[0] - 1 - jnp.argmax(moved[::-1])  # the last step the state moved
        return traj.t[last + 1]
    run = jax.jit(jax.vmap(one))
    idx = np.asarray(flights, np.int32)
    out = [np.asarray(run(jnp.asarray(np.pad(c, (0, width - len(c)), mode="edge"))))[:len(c)]
           for c in (idx[s:s + width] for s in range(0, len(idx), width))]
    return np.concatenate(out) if out else np.zeros(0)


def main(argv):
    cfg, nominal, paper = scenarios.get("scenario3", horizon=50.0, disc="sat")
    spec, _ = uncertainty.active(uncertainty.load_spec(uncertainty.DEFAULT_SPEC), cfg)
    rows = list(csv.DictReader(open(argv[0])))
    files = dict(a.split("=", 1) for a in argv[1:])
    print("| gains | ρ | " + " | ".join(WHEN) + " | lost |\n|---|---|---|---|---|---|---|")
    for label in dict.fromkeys(r["gains"] for r in rows):
        lost = [r for r in rows if r["gains"] == label and r["diverged"] == "true"]
        gains = resolve_gains(files.get(label, "paper"), paper)
        t = loss_times(cfg, nominal, spec, gains, [int(r["flight"]) for r in lost])
        rho = np.array([float(r["lam"]) * float(r["thrust_max"]) / (float(r["m"]) * 9.81 / 4)
                        for r in lost])
        tf = np.array([float(r["t_fail"]) for r in lost])
        when = np.select([t < 10, t < tf, t < tf + 3], [0, 1, 2], 3)
        band = np.select([rho < 1, rho < 1.2], [0, 1], 2)
        for b, name in enumerate(BANDS):
            counts = [int(((band == b) & (when == w)).sum()) for w in range(4)]
            print(f"| {label} | {name} | " + " | ".join(map(str, counts)) + f" | {sum(counts)} |")


if __name__ == "__main__":
    main(sys.argv[1:])
