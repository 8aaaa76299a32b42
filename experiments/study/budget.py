"""Flight-second accounting: what each evaluation costs, and when a run reaches a target.

A forward loss over the training flights costs F = scenarios × flights × horizon flight-seconds.
A derivative is charged at its measured price in forward passes, measured in the same process on
the same flights after compiling: ρ_vg = t(value_and_grad) / t(forward) (reverse mode, what Adam
and L-BFGS's line search use) and ρ_J = t(Jacobian of the residuals, jacfwd) / t(forward) (LM).
Per step:
- a first-order optimizer (Adam): one value_and_grad, ρ_vg F;
- L-BFGS: the safeguard's forward F, plus ρ_vg F per value_and_grad its state counted (the line
  search's, and one where no stored gradient matched the point);
- LM: F, plus ρ_J F per Jacobian and F per trial point its state counted;
- CMA-ES: λ F per generation (F for the start point's evaluation).
"""

from __future__ import annotations

import time

import jax
import numpy as np

from tuning import curvature


def measure(fns: dict, forward, reps: int = 2, timer=time.perf_counter) -> dict:
    """{name: ρ} = median t(fn) / median t(forward), calls interleaved; fns compiled already.
    Each fn and `forward` take no argument."""
    times = {k: [] for k in ("forward", *fns)}
    for _ in range(reps):
        for name, fun in (("forward", forward), *fns.items()):
            t0 = timer()
            jax.block_until_ready(fun())
            times[name].append(timer() - t0)
    fwd = float(np.median(times["forward"]))
    return dict(rho={k: float(np.median(times[k])) / fwd for k in fns}, seconds=times)


def step_cost(kind: str, before, after, rho: dict, F: float) -> float:
    """Flight-seconds of one descent step of a tuner optimizer, from its state's counters."""
    if kind not in curvature.METHODS:
        return rho["vg"] * F
    a, b = curvature.evaluations(before), curvature.evaluations(after)
    d = {k: b[k] - a[k] for k in a}
    return F * (1 + d["fwd"] + rho["vg"] * d["vg"] + rho["jac"] * d["jac"])


def to_reach(checkpoints, target: float):
    """(flight-s, wall s) of the first held-out checkpoint at or below `target`; None if never."""
    for c in checkpoints:
        if c["loss"] <= target:
            return c["flight_s"], c["wall_s"]
    return None
