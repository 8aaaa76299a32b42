"""Disturbance-observer-based command-filtered backstepping controller, eqs (32–80).

`control` returns the commanded inputs U = [U1, U2, U3, U4] and the time derivative of the
controller's own state (six command filters, seven compensators, the DOB). Corrections of
docs/corrections.md are applied (§2, §3): eqs (45) and (63) use the filter *rates* v̂̇1 and v̂̇3.

The baseline of ref. [32] (docs/corrections.md §10) is the same law with no discontinuous terms
and no reference prefilters H1, H5: the set-point enters directly with zero derivative.

Beyond the paper, the law's output U_d passes through the actuator lead (`lead`, docs/lead.md),
eq (56)'s cross term g2ᵀ z22 is weighted by `Gains.cross` (docs/cross.md), and the law may read
the DOB's estimate through a clipped lead (`dhat_lead`, docs/dhat_lead.md), and the DOB may take
the rotors' limits into the wrench it assumes applied (`dob_input`, docs/dob_sat.md), and the yaw
moment may yield first where a rotor would pass its limit (`allocate`, docs/yaw_yield.md), and
the law and the DOB may take the thrust as ρ̂ U1 with an on-line estimate ρ̂ of its effectiveness
(`effectiveness`, docs/effectiveness.md). With `lead` and `cross` at 1 and `dlead`, `dob_sat`,
`yaw_yield` and `rho_w` at 0, their defaults, the law is the paper's exactly.
"""

from __future__ import annotations

from typing import NamedTuple

import jax.numpy as jnp

from dobjax import faults, model, observer
from dobjax.filters import Filter, at_rest, filter_rate
from dobjax.params import Config, Gains, Params
from dobjax.vec import mm, mtv, mv, stack, unstack


class CtrlState(NamedTuple):
    H: Filter  # y, dy (6, 2): command filters H1..H6 (eqs 34, 41, 52, 59, 68, 74)
    w: jnp.ndarray  # (7, 2) compensators w11, w12, w13, w21, w22, w31, w51
    z: jnp.ndarray  # (6,) DOB state, eq (27)
    u: jnp.ndarray  # (4,) the lead's motor model: the wrench motors of pole p̂ would apply
    q: jnp.ndarray  # (6,) d̂ low-passed at Gains.dlead_w, for the lead on d̂ (`dhat_lead`)
    rho: jnp.ndarray  # () the thrust's effectiveness ρ̂ as the law takes it (`effectiveness`)


def discontinuity(kind: str, eps):
    """sgn (as printed), sat(z/ε) (the paper's simulations) or tanh(z/ε) (smooth, for tuning)."""
    if kind == "sgn":
        return jnp.sign
    if kind == "sat":
        return lambda z: jnp.clip(z / eps, -1.0, 1.0)
    return lambda z: jnp.tanh(z / eps)


def solve2(A, b):
    """A⁻¹ b for a 2×2 matrix, by Cramer's rule."""
    (a11, a12), (a21, a22) = (unstack(row) for row in unstack(A))
    b1, b2 = unstack(b)
    return stack([a22 * b1 - a12 * b2, a11 * b2 - a21 * b1]) / (a11 * a22 - a12 * a21)


def initial_state(X0, gains: Gains, params: Params, cfg: Config) -> CtrlState:
    """H1, H5 at rest at the initial outputs; compensators 0; d̂(0) = 0 (docs/values.md); the
    lead's motor model at rest at the first command, so that U(0) = U_d(0); the lead on d̂ at
    rest at d̂(0) = 0; the thrust's effectiveness ρ̂(0) = 1, the model's."""
    zero = jnp.zeros(2, dtype=X0.dtype)
    H = [at_rest(X0[0:2]), at_rest(zero), at_rest(zero), at_rest(zero), at_rest(X0[8:10]),
         at_rest(zero)]
    H = Filter(stack([h.y for h in H]), stack([h.dy for h in H]))
    z0 = observer.initial_state(X0, gains.Ld, params)
    cs = CtrlState(H, jnp.zeros((7, 2), dtype=X0.dtype), z0, jnp.zeros(4, dtype=X0.dtype),
                   jnp.zeros(6, dtype=X0.dtype), jnp.ones((), dtype=X0.dtype))
    return cs._replace(u=law(X0, model.terms(X0, params), cs, gains, params, cfg)[0])


def lead(U_d, u, L, params: Params):
    """Actuator lead (docs/lead.md): U = U_d + (L − 1)(U_d − û), û̇ = L p̂ (U_d − û), per
    wrench channel (L (4,)).

    û is what motors of the model's lag pole p̂ (`params.lag_pole`) apply under U. Started at
    rest, they then apply û exactly: a first-order lag of U_d with pole L p̂ instead of p̂. As a
    filter U_d → U it is (1 + s/p̂) / (1 + s/(L p̂)): phase lead for L > 1, lag for L < 1.
    Returns (U, û̇).
    """
    e = U_d - u
    return U_d + (L - 1.0) * e, L * params.lag_pole * e


def dhat_lead(dhat, q, gains: Gains):
    """Lead on the DOB's estimate (docs/dhat_lead.md): the law reads
    d̂ + clip(τ ω (d̂ − q), ±c) for d̂, q̇ = ω (d̂ − q), per channel τ = `gains.dlead`,
    ω = `gains.dlead_w`, c = `gains.dlead_clip`.

    Unclipped, d̂ → d̂ + τ ω (d̂ − q) is the filter 1 + τ s / (1 + s/ω): on a ramp of d̂ it reads
    ahead by τ seconds once q has settled (ω (d̂ − q) → the slope), which offsets the DOB's own
    first-order lag 1/L_d (eq 31) for τ ≈ 1/L_d below ω. The clip bounds the kick where d̂ jumps
    (the failure instant). τ = 0 is the paper's law. Returns (d̂ as the law reads it, q̇).
    """
    e = dhat - q
    ahead = jnp.clip(jnp.asarray(gains.dlead) * gains.dlead_w * e, -gains.dlead_clip,
                     gains.dlead_clip)
    return dhat + ahead, gains.dlead_w * e


def dob_input(U, gains: Gains, params: Params, cfg: Config):
    """The wrench the DOB takes as applied (docs/dob_sat.md): U + w (sat(U) − U) per wrench
    channel, w = `gains.dob_sat`, sat(U) the wrench of the rotor thrusts limited to [0, T_max]
    of the model (`faults.saturate`, smooth with the tanh law, as the plant's limit). At w = 0,
    the default, it is U, the command the motors receive: the paper's DOB (eq 27)."""
    w = jnp.asarray(gains.dob_sat)
    return U + w * (faults.saturate(U, params, cfg) - U)


def allocate(U, gains: Gains, params: Params):
    """The yaw moment yields first at the rotor limits (docs/yaw_yield.md): U4 moves by w of
    the way to clip(U4, −c₋, c₊), w = `gains.yaw_yield`, c± the largest yaw moment of either sign
    that the rotor thrusts of (U1, U2, U3, 0) leave room for within [0, T_max] of the model; U1–U3
    are kept. A yaw moment U4 moves rotors 2 and 4 by +U4 / 4c and rotors 1 and 3 by −U4 / 4c,
    c = kd / b (`faults.unmix`), so c₊ = 4c · min(T_max − T2, T_max − T4, T1, T3) and c₋ the
    same with the pairs swapped, each at least 0. At w = 0, the default, it is U: the paper's
    law."""
    u1, u2, u3, u4 = unstack(U)
    T1, T2, T3, T4 = unstack(faults.unmix(stack([u1, u2, u3, jnp.zeros_like(u4)]), params))
    scale, top = 4 * params.kd / params.b, params.thrust_max
    up = scale * jnp.maximum(jnp.minimum(jnp.minimum(top - T2, top - T4), jnp.minimum(T1, T3)), 0)
    down = scale * jnp.maximum(jnp.minimum(jnp.minimum(top - T1, top - T3), jnp.minimum(T2, T4)),
                               0)
    return stack([u1, u2, u3, u4 + gains.yaw_yield * (jnp.clip(u4, -down, up) - u4)])


def effectiveness(dhat, U1, gains: Gains, params: Params, t: dict):
    """The thrust's effectiveness ρ̂ (docs/effectiveness.md): the law and the DOB take the
    thrust U1 as ρ̂ U1 in the model of eq (26), and ρ̂ follows the altitude channel's estimate,
    ρ̂̇ = ω h5 d̂5 / (g6(1,1) U1), ω = `gains.rho_w`.

    On an airframe of mass m the thrust gives m_model / m times the acceleration the model
    reckons (a weaker rotor less): the DOB sees the difference as d5, h5 d̂5 = (ρ − ρ̂) g6(1,1) U1
    with the other vertical disturbances, and ρ̂ moves towards ρ at the rate ω. ω = 0 keeps ρ̂ = 1:
    the paper's law. The thrust is taken as at least a quarter of the hover's, so a command near
    zero does not blow the rate up. Returns ρ̂̇."""
    thrust = jnp.maximum(U1, 0.25 * params.m * params.g)
    return gains.rho_w * model.h_diag(params)[4] * dhat[4] / (t["g6"][0] * thrust)


def as_modelled(U, rho):
    """The wrench U with its thrust taken as ρ̂ U1, as the law and the DOB model it
    (`effectiveness`)."""
    return U * stack([rho, 1.0, 1.0, 1.0])


def control(X, cs: CtrlState, gains: Gains, params: Params, cfg: Config):
    """Control law, actuator lead, allocation and controller dynamics. Returns (U (4,),
    CtrlState rate, d̂ (6,)). The DOB is driven by U, the command the motors receive, or with
    `dob_sat` by the wrench it takes as applied (`dob_input`).

    The controller's model of the rotor limits (`allocate`, `dob_input`) is the airframe's: on
    one without limits (`Config.actuator_limits` off) it has none, and neither acts."""
    t = model.terms(X, params)  # one evaluation for the law and the DOB's f(x, u)
    U_d, dH, dw, dhat, dq = law(X, t, cs, gains, params, cfg)
    U, du = lead(U_d, cs.u, gains.lead, params)
    applied = U
    if cfg.actuator_limits:
        U = allocate(U, gains, params)
        applied = dob_input(U, gains, params, cfg)
    drho = effectiveness(dhat, applied[0], gains, params, t)
    dz = observer.rate(dhat, X, as_modelled(applied, cs.rho), gains.Ld, params, t)
    return U, CtrlState(dH, dw, dz, du, dq, drho), dhat


def law(X, t: dict, cs: CtrlState, gains: Gains, params: Params, cfg: Config):
    """The paper's control law, eqs (32–80), at X with the model's `terms` t there, reading d̂
    through `dhat_lead`. Returns (U_d (4,), command-filter rates, compensator rates (7, 2),
    d̂ (6,), the lead's q̇ (6,))."""
    k1, k2, k3, k4, k5, k6 = unstack(jnp.asarray(gains.k))
    baseline = cfg.controller == "baseline"
    sgn = discontinuity(cfg.disc, gains.eps)
    l2, l4, l6 = (0.0, 0.0, 0.0) if baseline else unstack(jnp.asarray(gains.l))
    dhat = observer.estimate(cs.z, X, gains.Ld, params)
    dread, dq = dhat_lead(dhat, cs.q, gains)
    hd2, hd4, hd6 = unstack((model.h_diag(params) * dread).reshape(3, 2))  # h2 d̂, h4 d̂, h6 d̂
    y, dy = unstack(cs.H.y), unstack(cs.H.dy)
    w11, w12, w13, w21, w22, w31, w51 = unstack(cs.w)
    x1, x2, x3, x4, x5, x6 = unstack(X.reshape(6, 2))
    if baseline:
        x1d, dx1d, x5d, dx5d = params.x1d, 0.0, params.x5d, 0.0
    else:
        x1d, dx1d, x5d, dx5d = y[0], dy[0], y[4], dy[4]

    # Altitude and heading, eqs (67–78).
    z51 = x5d - x5
    v5 = (dx5d - t["f5"] + k5 * z51) / t["g5"]  # (71)
    z61 = y[5] - x6  # (73)
    z52 = z51 - w51
    u2 = (dy[5] + t["g5"] * z52 - t["f6"] - hd6 + k6 * z61
          + l6 * sgn(z61)) / t["g6"]  # (78)
    dw51 = -k5 * w51 + t["g5"] * (v5 - y[5])
    U1, U4 = unstack(u2)
    g2 = U1 * t["g2u"]  # the commanded thrust, as the model of eq (39) is written

    # Horizontal position, eqs (33–63).
    z11 = x1d - x1  # (33)
    v1 = dx1d + k1 * z11  # (37)
    z21 = y[1] - x2  # (40)
    z12 = z11 - w11
    v2 = solve2(g2, dy[1] + z12 + k2 * z21 + l2 * sgn(z21) - hd2)  # (45)
    dw11 = -k1 * w11 + v1 - y[1]
    z31 = y[2] - t["w"]  # (51)
    z22 = z21 - w21
    A = mm(t["dw"], t["g3"])  # ∂w/∂x3 · g3
    v3 = solve2(A, dy[2] + gains.cross * mtv(g2, z22) - mv(t["dw"], t["f3"])
                + k3 * z31)  # (56), the cross term weighted (docs/cross.md)
    dw12 = -k1 * w12 + w21
    dw21 = -k2 * w21 - w12 + mv(g2, v2 - y[2]) - l2 * sgn(z21) + l2 * sgn(z22)
    z41 = y[3] - x4  # (58)
    z32 = z31 - w31
    z23 = z22 - w22
    u1 = (dy[3] + mtv(A, z32) - t["f4"] - hd4 + k4 * z41
          + l4 * sgn(z41)) / t["g4"]  # (63)
    dw13 = -k1 * w13 + w22
    dw22 = -k2 * w22 + mv(g2, w31) - w13 - l2 * sgn(z22) + l2 * sgn(z23)
    dw31 = -k3 * w31 + mv(A, v3 - y[3]) - mtv(g2, w22)

    U2, U3 = unstack(u1)
    U_d = stack([U1 / cs.rho, U2, U3, U4])  # the effective thrust U1 from ρ̂ U1 (`effectiveness`)
    filter_in = stack([params.x1d, v1, v2, v3, params.x5d, v5]).astype(cs.H.y.dtype)
    dH = filter_rate(cs.H, filter_in, gains.a)
    dw = stack([dw11, dw12, dw13, dw21, dw22, dw31, dw51])
    return U_d, dH, dw, dhat, dq
