"""Actuator faults: partial front-rotor failure (eqs 17–20), first-order rotor lag (scenario 2)."""

from __future__ import annotations

import jax.numpy as jnp

from dobjax.params import Params


def mixer(params: Params):
    """Rotor thrusts T (4,) → U (4,) for a '+' quad, rotor 1 at the front: U = Mix T."""
    la, c = params.la, params.kd / params.b
    return jnp.array([
        [1.0, 1.0, 1.0, 1.0],
        [0.0, -la, 0.0, la],
        [-la, 0.0, la, 0.0],
        [-c, c, -c, c],
    ])


def failure_matrix(lam, params: Params):
    """Eq (17): Ū = Mix · diag(λ, 1, 1, 1) · Mix⁻¹ U (DESIGN.md §3.7). (4, 4)"""
    M = mixer(params)
    eff = jnp.stack([jnp.asarray(lam), 1.0, 1.0, 1.0])
    return M @ (eff[:, None] * jnp.linalg.inv(M))


def apply_failure(U, t, params: Params):
    """Inputs acting on the body after the failure at t_fail (a traced float), eq (17)."""
    return jnp.where(t >= params.t_fail, failure_matrix(params.lam, params) @ U, U)


def lag_rate(U_act, U_cmd, params: Params):
    """Rotor lag U̇_act = p (U_cmd − U_act), unity DC gain, pole p = 20 rad/s (DESIGN.md §3.6)."""
    return params.lag_pole * (U_cmd - U_act)
