"""Actuators: partial front-rotor failure (eqs 17–20), rotor lag (scenario 2), motor saturation.

Per rotor, in order (`dobjax.sim.plant_rates`): the commanded wrench U is split into the four
rotor thrusts by the inverse mixer and, with `Config.actuator_limits`, each is limited to
[0, thrust_max] (`saturate`); the rotor lag acts on the motors' thrusts; the failure then scales
the front rotor's thrust by λ (eq 17: a damaged rotor loses effectiveness at once, so after
t_fail it gives at most λ·thrust_max). Mixing is linear, so all of it can be written on wrenches.
"""

from __future__ import annotations

import jax
import jax.numpy as jnp

from dobjax.params import Config, Params
from dobjax.vec import array, mv, stack, unstack


def mixer(params: Params):
    """Rotor thrusts T (4,) → U (4,) for a '+' quad, rotor 1 at the front: U = Mix T."""
    la, c = params.la, params.kd / params.b
    return array([
        [1.0, 1.0, 1.0, 1.0],
        [0.0, -la, 0.0, la],
        [-la, 0.0, la, 0.0],
        [-c, c, -c, c],
    ])


def unmix(U, params: Params):
    """Mix⁻¹ U: the rotor thrusts T (4,) [N] that give the wrench U (4,), in closed form."""
    u1, u2, u3, u4 = unstack(U)
    total = u1 / 4
    roll, pitch = u2 / (2 * params.la), u3 / (2 * params.la)
    yaw = u4 * params.b / (4 * params.kd)
    return stack([total - pitch - yaw, total - roll + yaw, total + pitch - yaw,
                  total + roll + yaw])


SMOOTH_WIDTH = 0.02  # width w of the smooth thrust limit as a fraction of thrust_max


def limit_thrust(T, params: Params, smooth: bool):
    """Rotor thrusts limited to [0, thrust_max]: exact (`jnp.clip`) or smooth.

    The smooth limit is w·(softplus(T/w) − softplus((T − T_max)/w)), w = SMOOTH_WIDTH·T_max
    (0.22 N for the default 11.0 N): strictly increasing, inside (0, T_max) for every T, with
    slope σ(T/w) − σ((T − T_max)/w) > 0 everywhere, so a saturated rotor keeps a gradient. It
    departs from the clip by at most w·ln 2 (1.4 % of T_max) at the two corners and by less than
    w·e^(−δ/w) at a distance δ from them (< 1e-6 N at δ = 15 w = 3.3 N; hover sits 5.5 N away).
    """
    if not smooth:
        return jnp.clip(T, 0.0, params.thrust_max)
    w = SMOOTH_WIDTH * params.thrust_max
    return w * (jax.nn.softplus(T / w) - jax.nn.softplus((T - params.thrust_max) / w))


def saturate(U, params: Params, cfg: Config):
    """The wrench of the limited rotor thrusts: Mix · limit(Mix⁻¹ U), the limit smooth with the
    tanh law (a saturated rotor keeps a gradient), exact otherwise. (4,)"""
    return mv(mixer(params), limit_thrust(unmix(U, params), params, smooth=cfg.disc == "tanh"))


def failure_matrix(lam, params: Params):
    """Eq (17): Ū = Mix · diag(λ, 1, 1, 1) · Mix⁻¹ U (docs/corrections.md §7). (4, 4)"""
    M = mixer(params)
    eff = stack([lam, 1.0, 1.0, 1.0])
    return M @ (eff[:, None] * jnp.linalg.inv(M))


def apply_failure(U, t, params: Params):
    """Inputs acting on the body after the failure at t_fail (a traced float), eq (17).

    Ū = Mix · diag(λ, 1, 1, 1) · Mix⁻¹ U = U + (λ − 1) T₁ Mix e₁, T₁ = (Mix⁻¹ U)₁ the front rotor's
    thrust: `failure_matrix` @ U in closed form, without a 4 × 4 inverse at every evaluation.
    """
    lost = (params.lam - 1.0) * unmix(U, params)[0]
    return jnp.where(t >= params.t_fail, U + lost * mixer(params)[:, 0], U)


def lag_rate(U_act, U_cmd, params: Params):
    """Rotor lag U̇_act = p (U_cmd − U_act), unity DC gain, pole p = 20 rad/s.

    Scenario 2's τ = 20 read as a pole (docs/corrections.md §6)."""
    return params.lag_pole * (U_cmd - U_act)
