"""The paper's bound conditions (49, 65, 80): l_j > ‖h_j e_j,max‖∞, j ∈ {2, 4, 6}.

e_r = d_r − d̂_r is the DOB estimation error of disturbance block r (eq 23 / 46), e_r,max its
measured maximum over time and over every flight given (docs/tuning.md). The first `T_SKIP` seconds
are left out: d̂(0) = 0 while d(0) ≠ 0 makes the first instants an observer start-up transient,
not an estimation error the discontinuous terms are meant to dominate.

`bound_margins` is the exact margin (for reports). The tuner's differentiable version, a log-sum-exp
accumulated inside the flight, is `tuning.cost.smooth_dob_bounds`.
"""

from __future__ import annotations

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
