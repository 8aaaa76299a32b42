"""The paper's bound conditions (49, 65, 80): l_j > ‖h_j e_j,max‖∞, j ∈ {2, 4, 6}.

e_r = d_r − d̂_r is the DOB estimation error of disturbance block r (eq 23 / 46), e_r,max its
measured maximum over time and over every flight given (DESIGN.md §6). The first `T_SKIP` seconds
are left out: d̂(0) = 0 while d(0) ≠ 0 makes the first instants an observer start-up transient,
not an estimation error the discontinuous terms are meant to dominate.

`bound_margins` is the exact margin (for reports); `smooth_bound_margins` replaces the maxima by a
log-sum-exp (≥ the max, within τ log N of it) so a gradient reaches every step near the maximum.
"""

from __future__ import annotations

import jax
import jax.numpy as jnp

from dobjax import model
from dobjax.params import Gains, Params

T_SKIP = 1.0  # observer start-up transient left out of e_max [s]
CONDITIONS = ("l2 (49)", "l4 (65)", "l6 (80)")


def scaled_errors(t, d, dhat, params: Params):
    """|h_j e_j| after the transient, grouped by condition: (3, samples · 2).

    t (N,), d and dhat (…, N, 6). Samples before T_SKIP are set to 0 (they never count).
    """
    late = jnp.broadcast_to((t >= T_SKIP)[:, None], d.shape[-2:]).reshape(-1)
    e = jnp.abs(d - dhat).reshape(-1, d.shape[-2] * 6)  # (flights, N·6)
    e = jnp.where(late, e, 0.0).reshape(-1, 6) * model.h_diag(params)[None, :]  # (samples, 6)
    return e.reshape(-1, 3, 2).transpose(1, 0, 2).reshape(3, -1)


def _times(traj):
    """The (N,) sample times of a single or batched trajectory."""
    return traj.t.reshape(-1, traj.t.shape[-1])[0]


def bound_margins(traj, gains: Gains, params: Params):
    """l_j − ‖h_j e_j,max‖∞ (3,) over all flights in `traj` (batched or not)."""
    e = scaled_errors(_times(traj), traj.d, traj.dhat, params)
    return jnp.asarray(gains.l) - e.max(axis=1)


def smooth_max(x, rel_temperature: float):
    """τ log Σ exp(x / τ) along the last axis, τ = rel_temperature · max(x) (held constant)."""
    top = jax.lax.stop_gradient(x.max(axis=-1, keepdims=True))
    tau = rel_temperature * top + 1e-12
    return (top + tau * jnp.log(jnp.sum(jnp.exp((x - top) / tau), axis=-1, keepdims=True)))[..., 0]


def smooth_bound_margins(traj, gains: Gains, params: Params, rel_temperature: float = 0.005,
                         safety: float = 0.0):
    """l_j − (1 + δ) smoothmax ‖h_j e_j‖ (3,): differentiable in the gains through e and l."""
    e = scaled_errors(_times(traj), traj.d, traj.dhat, params)
    return gains.l - (1.0 + safety) * smooth_max(e, rel_temperature)
