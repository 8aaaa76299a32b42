"""How much steady wind each gain set holds: scenario 1's airframe in calm air (no turbulence, no
rotor failure), a head wind along x that rises from 0 over the first 30 s (eq 12's 1 − cos ramp)
and is then held to 40 s, the paper's and the headline's gains on the same flights. The drag
grows with the wind and with the pitch (the tilted airframe shows the wind its larger area,
eq 16), so the pitch the airframe must hold climbs steeply near the end of the envelope. Run from the repository root:

    python results/wind_envelope/envelope.py [GAINS.yaml ...] > results/wind_envelope/envelope.md

results/wind_envelope/envelope.md: `envelope.py results/tuning/tuned_gains.yaml
results/tuning_rho/tuned_gains.yaml` (the headline and the headline before it).

Each gains file given is a column after the paper's (default: the headline,
results/tuning/tuned_gains.yaml).
"""

from __future__ import annotations

import sys

import jax
import jax.numpy as jnp
import numpy as np

from dobjax import scenarios
from dobjax.sim import simulate_batch
from tuning.gains_io import load_gains
from tuning.io import configure_jax

WINDS = np.arange(26.0, 41.0, 1.0)  # head wind [m/s]
RAMP = np.array([0.0, 30.0, 31.0, 32.0])  # the first ramp over 0–30 s; the second adds nothing
LATE = 32.0  # the steady part of the flight [s]


def main(argv=None) -> None:
    files = (sys.argv[1:] if argv is None else argv) or ["results/tuning/tuned_gains.yaml"]
    configure_jax()
    cfg, nominal, paper = scenarios.scenario1(horizon=40.0, dryden=False, failure=False,
                                              disc="sat")
    sets = {"paper": paper} | {f: load_gains(f) for f in files}
    n = len(WINDS)
    plants = jax.tree.map(lambda x: jnp.broadcast_to(jnp.asarray(x), (n,) + jnp.shape(x)),
                          nominal)
    wind = np.zeros((n, 3))
    wind[:, 0] = -WINDS
    plants = plants._replace(v_const=jnp.zeros((n, 3)), gust1=jnp.asarray(wind),
                             gust2=jnp.asarray(wind), gust_t=jnp.broadcast_to(RAMP, (n, 4)))
    keys = jax.random.split(jax.random.PRNGKey(0), n)
    print(f"scenario 1, calm air, head wind along x ramped up over 0–30 s, {cfg.horizon:g} s, sat "
          f"law; pitch over t ≥ {LATE:g} s: mean (std) [deg], or the time the flight was lost\n")
    print("| head wind [m/s] | " + " | ".join(sets) + " |")
    print("|---|" + "---|" * len(sets))
    cells = []
    for g in sets.values():
        traj = simulate_batch(cfg, plants, g, keys, batched_params=True, model_params=nominal)
        t, X = np.asarray(traj.t[0]), np.asarray(traj.X)
        pitch = np.degrees(X[:, t >= LATE, 5])
        lost = np.asarray(traj.diverged, bool)
        frozen = np.argmax(np.all(np.diff(X, axis=1) == 0, axis=2), axis=1)  # first frozen sample
        cells.append([f"lost at {t[j]:.1f} s" if d else f"{p.mean():.1f} ({p.std():.2f})"
                      for d, j, p in zip(lost, frozen, pitch)])
    for i, v in enumerate(WINDS):
        print(f"| {v:g} | " + " | ".join(c[i] for c in cells) + " |")


if __name__ == "__main__":
    main()
