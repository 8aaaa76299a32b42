"""Prototype, not kept: magnitude limits in the command filters (Farrell-style command-filtered backstepping).

    WMAX=0.5 RMAX=0 PYTHONPATH=. python results/sensitivity/command_limits/run.py ARGS   # ARGS of experiments.sensitivity

WMAX clips the H3 input v2 (the desired w = (sin φ, cos φ sin θ)) to ±WMAX; RMAX clips the H4 input
v3 (desired body rates) to ±RMAX [rad/s]. 0 = no limit. The compensators see the unclipped v's.
"""
import os, sys
import jax.numpy as jnp
import dobjax.controller as C
from dobjax.vec import stack, unstack

WMAX = float(os.environ.get("WMAX", "0"))
RMAX = float(os.environ.get("RMAX", "0"))
_rate = C.filter_rate

def filter_rate(H, u, a):
    rows = list(unstack(u))
    if WMAX > 0:
        rows[2] = jnp.clip(rows[2], -WMAX, WMAX)
    if RMAX > 0:
        rows[3] = jnp.clip(rows[3], -RMAX, RMAX)
    return _rate(H, stack(rows), a)

C.filter_rate = filter_rate
from tuning.io import cli_errors
from experiments import sensitivity
sys.exit(cli_errors(sensitivity.main))
