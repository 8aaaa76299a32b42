"""Held-out loss (`cost.loss`, the tuner's objective) of gains files on validation flights 0…N−1.

    python results/monitor_demo/heldout.py N GAINS [GAINS ...]    # GAINS: 'paper' or a YAML file

The problem is the one of the runs beside this file: scenario 1, the default spec, 30 s flights,
late window from 10 s, the tuner's default cost; the flights are the gate's validation flights.
"""
import sys
from tuning.io import configure_jax
configure_jax()
import jax, numpy as np
from tuning import optimize, training, cost
from tuning.gains_io import load_gains, resolve_gains
argv = ["--tune-filters", "--seeds", "4", "--horizon", "30", "--settle", "10", "--out", "/tmp/heldout_unused.yaml"]
args = optimize.parse_args(argv)
scen, cc, cfgs, _, paper, base = optimize.setup(args)
cfg, nominal, spec, settle = scen["scenario1"]
n = int(sys.argv[1])
held = (training.problem(cfg, cc, nominal, spec, settle, 0, n, paper, start=0),)
f = jax.jit(lambda g: cost.loss(cfgs, cc, held, g))
for path in sys.argv[2:]:
    g = resolve_gains(path, paper)
    val, aux = f(g)
    print(path, "held-out loss", float(val), {k: float(v) for k, v in aux.items() if np.ndim(v) == 0})
