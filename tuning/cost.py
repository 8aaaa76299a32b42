"""Tuning cost: tracking error over Dryden seeds, control effort, divergence cap, bound penalty.

Everything is reduced on the fly inside the flight (`dobjax.fold`), so a value_and_grad through a
50 s flight stores only checkpoints (memory ~√T), never the trajectory (DESIGN.md §6).

Per flight (time averages over the logged samples, i.e. ∫ · dt / T):
    J = ‖x1 − x1d‖² + (z − zd)² + w_ψ (ψ − ψd)² + w_u ‖(U − U_hover) / U_scale‖²
against the *raw* set-point. A flight that diverged (|φ|, |θ| > 1.4 rad or non-finite) is frozen by
the simulator and its cost replaced by `cap`; the others are capped smoothly, cap·tanh(J / cap).
Over seeds: the mean, or the CVaR (mean of the worst α fraction). The bound conditions (49, 65, 80)
enter as a squared-hinge penalty on the relative margin r_j = 1 − smoothmax‖h_j e_j‖ / l_j ≥ δ.
"""

from __future__ import annotations

import dataclasses
from typing import NamedTuple

import jax
import jax.numpy as jnp

from dobjax import fold, model
from dobjax.params import Config, Gains, Params
from tuning.constraints import T_SKIP

T_LATE = 10.0  # "late" RMS (disturbance rejection) counts samples from this time on [s]


@dataclasses.dataclass(frozen=True)
class CostConfig:
    """Static weights of the cost (hashable: part of the jit key)."""

    w_psi: float = 1.0  # heading weight [m²/rad²]
    w_u: float = 1e-3  # control-effort weight
    u_scale: tuple = (22.0, 0.2, 0.2, 0.2)  # effort normalisation [N, N m, N m, N m]
    cap: float = 10.0  # soft cap of one flight's cost, and the cost of a diverged flight
    objective: str = "mean"  # "mean" or "cvar"
    alpha: float = 0.25  # CVaR fraction (worst α of the seeds)
    w_bound: float = 10.0  # weight of the bound-condition penalty
    safety: float = 0.1  # δ: required relative margin of each bound condition
    rel_temperature: float = 0.002  # log-sum-exp temperature τ_j = this · l_j


class FlightStats(NamedTuple):
    """Per-flight running sums and maxima, accumulated sample by sample."""

    n: jnp.ndarray  # () samples
    sse_pos: jnp.ndarray  # () Σ ‖p − p_d‖² [m²]
    sse_psi: jnp.ndarray  # () Σ (ψ − ψd)² [rad²]
    effort: jnp.ndarray  # () Σ ‖(U − U_hover)/U_scale‖²
    n_late: jnp.ndarray  # () samples with t ≥ T_LATE
    sse_late: jnp.ndarray  # () Σ ‖p − p_d‖² over those [m²]
    lse_top: jnp.ndarray  # (3,) running max of ‖h_j e_j‖ (log-sum-exp pivot), conditions 49/65/80
    lse_sum: jnp.ndarray  # (3,) Σ exp((‖h_j e_j‖ − top) / τ_j)
    e_max: jnp.ndarray  # (6,) exact max |d − d̂| per channel after T_SKIP [N, N m]


def _stats0(dtype) -> FlightStats:
    z = jnp.zeros((), dtype)
    return FlightStats(z, z, z, z, z, z, jnp.zeros(3, dtype), jnp.zeros(3, dtype),
                       jnp.zeros(6, dtype))


def _update(cc: CostConfig, params: Params, tau):
    """The per-sample reduction handed to `fold`."""
    u_hover = jnp.stack([params.m * params.g, 0.0, 0.0, 0.0])
    u_scale = jnp.asarray(cc.u_scale)

    def update(acc: FlightStats, smp):
        X, t = smp["X"], smp["t"]
        e_pos = jnp.stack([X[0] - params.x1d[0], X[1] - params.x1d[1], X[8] - params.x5d[0]])
        se_pos = e_pos @ e_pos
        se_psi = (X[9] - params.x5d[1]) ** 2
        effort = jnp.sum(((smp["U"] - u_hover) / u_scale) ** 2)
        late = (t >= T_LATE).astype(se_pos.dtype)
        e = jnp.abs(smp["d"] - smp["dhat"])
        counted = t >= T_SKIP
        v = (e * model.h_diag(params)).reshape(3, 2)
        top = jnp.where(counted, jnp.maximum(acc.lse_top, v.max(axis=1)), acc.lse_top)
        top = jax.lax.stop_gradient(top)  # the pivot: log-sum-exp is exact whatever its value
        v = jnp.where(counted, v, top[:, None])  # double where: no overflow even when unused
        new_terms = jnp.where(counted, jnp.sum(jnp.exp((v - top[:, None]) / tau[:, None]), axis=1),
                              0.0)
        lse_sum = acc.lse_sum * jnp.exp((acc.lse_top - top) / tau) + new_terms
        return FlightStats(
            n=acc.n + 1, sse_pos=acc.sse_pos + se_pos, sse_psi=acc.sse_psi + se_psi,
            effort=acc.effort + effort, n_late=acc.n_late + late,
            sse_late=acc.sse_late + late * se_pos, lse_top=top, lse_sum=lse_sum,
            e_max=jnp.where(counted, jnp.maximum(acc.e_max, e), acc.e_max),
        ), None

    return update


def _temperature(cc: CostConfig, gains: Gains):
    """τ_j = rel · l_j (3,), held constant; floored so that l_j = 0 (the baseline) stays finite."""
    return jax.lax.stop_gradient(cc.rel_temperature * jnp.maximum(jnp.asarray(gains.l), 1e-6))


def flight_stats(cfg: Config, cc: CostConfig, params: Params, gains: Gains, key):
    """One flight reduced to (FlightStats, diverged)."""
    tau = _temperature(cc, gains)
    acc0 = _stats0(jnp.zeros(()).dtype)
    stats, _, diverged = fold(cfg, params, gains, key, _update(cc, params, tau), acc0)
    return stats, diverged


def flight_cost(cc: CostConfig, stats: FlightStats, diverged):
    """J of one flight, soft-capped; a diverged flight costs `cap`."""
    J = (stats.sse_pos + cc.w_psi * stats.sse_psi + cc.w_u * stats.effort) / stats.n
    return jnp.where(diverged, cc.cap, cc.cap * jnp.tanh(J / cc.cap))


def aggregate(cc: CostConfig, J):
    """Mean or CVaR_α over seeds."""
    if cc.objective == "mean":
        return jnp.mean(J)
    n_tail = max(1, int(round(cc.alpha * J.shape[0])))
    return jnp.mean(jax.lax.top_k(J, n_tail)[0])


def smooth_dob_bounds(stats: FlightStats, tau):
    """Log-sum-exp over seeds and time of ‖h_j e_j‖ (3,): a smooth, upper e_max of (49, 65, 80)."""
    top = jax.lax.stop_gradient(stats.lse_top.max(axis=0))
    total = jnp.sum(stats.lse_sum * jnp.exp((stats.lse_top - top[None, :]) / tau[None, :]), axis=0)
    return top + tau * jnp.log(jnp.maximum(total, 1.0))  # ≥ 1 as soon as one sample counted


def bound_penalty(cc: CostConfig, gains: Gains, smooth_max):
    """Squared hinge on the relative margins r_j = 1 − smoothmax_j / l_j, required ≥ δ."""
    r = 1.0 - smooth_max / jnp.maximum(gains.l, 1e-6)
    return cc.w_bound * jnp.sum(jax.nn.relu(cc.safety - r) ** 2), r


def batch_stats(cfg: Config, cc: CostConfig, params: Params, gains: Gains, keys):
    return jax.vmap(flight_stats, in_axes=(None, None, None, None, 0))(cfg, cc, params, gains, keys)


def loss(cfg: Config, cc: CostConfig, params: Params, gains: Gains, keys):
    """Scalar training loss and a dict of diagnostics."""
    stats, diverged = batch_stats(cfg, cc, params, gains, keys)
    J = flight_cost(cc, stats, diverged)
    smax = smooth_dob_bounds(stats, _temperature(cc, gains))
    pen, r = bound_penalty(cc, gains, smax)
    if cfg.controller == "baseline":  # ref. [32] has no discontinuous terms: no (49, 65, 80)
        pen = jnp.zeros_like(pen)
    obj = aggregate(cc, J)
    aux = dict(objective=obj, penalty=pen, rel_margin=r, n_diverged=jnp.sum(diverged),
               rms=jnp.sqrt(stats.sse_pos / stats.n), J=J)
    return obj + pen, aux


def evaluate(cfg: Config, cc: CostConfig, params: Params, gains: Gains, keys):
    """Held-out report: per-flight RMS (whole flight, t ≥ T_LATE), DOB maxima, exact margins."""
    stats, diverged = batch_stats(cfg, cc, params, gains, keys)
    h = model.h_diag(params)
    per_cond = (stats.e_max * h[None, :]).reshape(-1, 3, 2).max(axis=(0, 2))
    return dict(
        rms=jnp.sqrt(stats.sse_pos / stats.n),
        rms_late=jnp.sqrt(stats.sse_late / jnp.maximum(stats.n_late, 1)),
        rms_psi=jnp.sqrt(stats.sse_psi / stats.n),
        e_max=stats.e_max.max(axis=0),
        margins=jnp.asarray(gains.l) - per_cond,
        J=flight_cost(cc, stats, diverged),
        diverged=diverged,
    )
