"""Scenario 2's nominal flight, late RMS position error after t = 10 s, paper and headline gains.

Run it on the committed code and on the code with `kahan_prototype.patch` applied (a worktree),
in float32 and with `--x64`: results/benchmarks/kahan_prototype.txt.
"""

import argparse

import jax
import numpy as np

ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
ap.add_argument("--x64", action="store_true", help="fly in float64")
args = ap.parse_args()
jax.config.update("jax_enable_x64", args.x64)

from dobjax import scenarios, simulate  # noqa: E402
from tuning.gains_io import load_gains  # noqa: E402

cfg, params, paper = scenarios.scenario2()
for name, g in (("paper", paper), ("headline", load_gains("results/tuning/tuned_gains.yaml"))):
    traj = simulate(cfg, params, g, jax.random.PRNGKey(0))
    t, X = np.asarray(traj.t), np.asarray(traj.X, float)
    e = X[t > 10][:, [0, 1, 8]] - np.array([1.0, 1.0, 11.0])  # x, y, z (paper ordering)
    print(f"{traj.X.dtype} {name:8s} late RMS {1e3 * np.sqrt((e ** 2).sum(1).mean()):.5f} mm, "
          f"z at 50 s {1e3 * e[-1, 2]:+.4f} mm")
