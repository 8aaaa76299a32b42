"""When a scenario-3 sweep's lost flights are lost: before the failure or after it.

    python results/sensitivity/healthy_losses/loss_times.py FLIGHTS.csv LABEL=GAINS.yaml ...

Flies again each flight that FLIGHTS.csv (a 4096-flight sweep of scenario 3: default spec, base
seed 0, 50 s, sat law) marks lost for each gains label (`paper` needs no file). A lost flight's
state is frozen from the step it diverged on (`dobjax.sim.fold`), so the time it was lost is
that of the first logged sample after the state last changed. Prints, for each label and by the
failed rotor's hover authority ρ = λ T_max / (m g / 4), how many were lost before t = 10 s,
between 10 s and the failure onset, within 3 s of it, and later.
"""

import sys

import jax
import jax.numpy as jnp
import numpy as np

from dobjax import scenarios, simulate
from experiments.divergence_causes import authority
from tuning import uncertainty
from tuning.gains_io import resolve_gains
from tuning.montecarlo import flight_inputs
from tuning.sweep_io import read_flights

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
    result = read_flights(argv[0])
    rho, tf = authority(result.draws), result.draws["t_fail"]
    files = dict(a.split("=", 1) for a in argv[1:])
    print("| gains | ρ | " + " | ".join(WHEN) + " | lost |\n|---|---|---|---|---|---|---|")
    for label, m in result.metrics.items():
        lost = np.flatnonzero(m["diverged"])  # flight i is row i of a full sweep
        gains = resolve_gains(files.get(label, "paper"), paper)
        t = loss_times(cfg, nominal, spec, gains, lost)
        rho_l, tf_l = rho[lost], tf[lost]
        when = np.select([t < 10, t < tf_l, t < tf_l + 3], [0, 1, 2], 3)
        band = np.select([rho_l < 1, rho_l < 1.2], [0, 1], 2)
        for b, name in enumerate(BANDS):
            counts = [int(((band == b) & (when == w)).sum()) for w in range(4)]
            print(f"| {label} | {name} | " + " | ".join(map(str, counts)) + f" | {sum(counts)} |")


if __name__ == "__main__":
    main(sys.argv[1:])
