"""The quadrotor: the plant from physics (eqs 1–10) and the controller's model f, g, h (eqs 24–26).

State ordering is the paper's (eq 21): X = [x, y, ẋ, ẏ, φ, θ, p, q, z, ψ, ż, r] = (x1, …, x6).
The two are written independently so a test can check that f(X, U) + B_d d reproduces the plant.
"""

from __future__ import annotations

import jax
import jax.numpy as jnp
import numpy as np

from dobjax.params import Params
from dobjax.vec import array, mv, once, place, stack, unstack

# Index sets of the paper ordering.
POS = np.array([0, 1, 8])  # x, y, z
VEL = np.array([2, 3, 10])  # ẋ, ẏ, ż
ANG = np.array([4, 5, 9])  # φ, θ, ψ
RATE = np.array([6, 7, 11])  # p, q, r
DOB_ROWS = np.array([2, 3, 6, 7, 10, 11])  # rows of B_d that are non-zero: x2, x4, x6


def angles(X):
    """(φ, θ, ψ) of X, as the entries of one split (`unstack`) like every other read of them."""
    _, _, _, _, phi, theta, _, _, _, psi, _, _ = unstack(X)
    return phi, theta, psi


@jax.custom_jvp
def trig(phi, theta, psi):
    """(sφ, cφ, sθ, cθ, tθ, sψ, cψ), computed once however many terms read them (`vec.once`);
    its derivatives are written with them, so derivative programs compute them once too."""
    return once([jnp.sin(phi), jnp.cos(phi), jnp.sin(theta), jnp.cos(theta), jnp.tan(theta),
                 jnp.sin(psi), jnp.cos(psi)])


@trig.defjvp
def _trig_jvp(primals, tangents):
    dphi, dtheta, dpsi = tangents
    sf, cf, st, ct, tt, sp, cp = out = trig(*primals)
    return out, (cf * dphi, -sf * dphi, ct * dtheta, -st * dtheta, (1.0 + tt * tt) * dtheta,
                 cp * dpsi, -sp * dpsi)


def rotation(phi, theta, psi):
    """Body-to-inertial rotation, eq (1) with R(3,1) = −sθ (ZYX; docs/corrections.md §4)."""
    sf, cf, st, ct, _, sp, cp = trig(phi, theta, psi)
    return array([
        [ct * cp, sf * st * cp - cf * sp, cf * st * cp + sf * sp],
        [ct * sp, sf * st * sp + cf * cp, cf * st * sp - sf * cp],
        [-st, sf * ct, cf * ct],
    ])


def plant(X, U, force, params: Params):
    """Rigid-body vector field from physics, eqs (2–10).

    X (12,) paper ordering; U (4,) the inputs acting on the body [U1 N, U2..U4 N m];
    force (3,) external inertial force (drag, eq 15) [N]. Returns Ẋ (12,).
    """
    _, _, _, _, phi, theta, p, q, _, psi, _, r = unstack(X)
    u1, u2, u3, u4 = unstack(U)
    R = rotation(phi, theta, psi)
    acc = (u1 * R[:, 2] + force) / params.m - stack([0.0, 0.0, params.g])  # eqs 4–5
    sf, cf, _, ct, tt, _, _ = trig(phi, theta, psi)
    euler_rates = stack([  # eq 7
        p + sf * tt * q + cf * tt * r,
        cf * q - sf * r,
        (sf * q + cf * r) / ct,
    ])
    omega = stack([p, q, r])
    Iw = params.I * omega
    Ip, Iq, Ir = unstack(Iw)
    gyro = stack([q * Ir - r * Iq, r * Ip - p * Ir, p * Iq - q * Ip])  # ω × Iω
    domega = (-gyro + stack([u2, u3, u4])) / params.I  # eqs 8–10
    rows = np.concatenate([POS, VEL, ANG, RATE])
    return place(jnp.concatenate([X[VEL], acc, euler_rates, domega]), rows, 12)


def terms(X, params: Params):
    """The blocks of eq (26) that depend on the state only, g6(1,1) = cφ cθ / m
    (docs/corrections.md §1).

    g2 = U1 · `g2u`, since g2 is the only block that depends on an input.
    """
    _, _, _, _, phi, theta, p, q, _, psi, _, r = unstack(X)
    m, (Ix, Iy, Iz) = params.m, unstack(jnp.asarray(params.I))
    sf, cf, st, ct, tt, sp, cp = trig(phi, theta, psi)
    return dict(
        g2u=array([[sp, cp], [-cp, sp]]) / m,
        w=stack([sf, cf * st]),
        dw=array([[cf, 0.0], [-sf * st, cf * ct]]),  # ∂w/∂x3
        f3=stack([cf * tt * r, -sf * r]),
        g3=array([[1.0, sf * tt], [0.0, cf]]),
        f4=stack([(Iy - Iz) / Ix * q * r, (Iz - Ix) / Iy * p * r]),
        g4=stack([1.0 / Ix, 1.0 / Iy]),  # diagonal
        f5=stack([0.0, sf / ct * q]),
        g5=stack([1.0, cf / ct]),  # diagonal
        f6=stack([-params.g, (Ix - Iy) / Iz * p * q]),
        g6=stack([cf * ct / m, 1.0 / Iz]),  # diagonal
    )


def h_diag(params: Params):
    """Diagonals of h2, h4, h6 stacked: the non-zero entries of B_d, eq (25–26). (6,)"""
    one = jnp.ones(())
    return stack([one / params.m, one / params.m, one / params.I[0], one / params.I[1],
                  one / params.m, one / params.I[2]])


def f(X, U, params: Params, t=None):
    """The controller's model f(x, u) of eq (24–25); U = [U1, U2, U3, U4]. `t`: `terms(X,
    params)`, where the caller has it already (the controller shares it with its law)."""
    t = terms(X, params) if t is None else t
    _, x2, _, x4, _, x6 = unstack(X.reshape(6, 2))
    u1, u2, u3, u4 = unstack(U)
    return jnp.concatenate([
        x2,
        u1 * mv(t["g2u"], t["w"]),
        t["f3"] + mv(t["g3"], x4),
        t["f4"] + t["g4"] * stack([u2, u3]),
        t["f5"] + t["g5"] * x6,
        t["f6"] + t["g6"] * stack([u1, u4]),
    ])


def Bd_pinv(v, params: Params):
    """B_d⁺ v (6,) for v (12,): B_d has diagonal blocks h2, h4, h6, so B_d⁺ picks rows, divides."""
    return v[DOB_ROWS] / h_diag(params)


def Bd(d, params: Params):
    """B_d d for d (6,) = [dx, dy, dp, dq, dz, dr]. (12,)"""
    return place(h_diag(params) * d, DOB_ROWS, 12)
