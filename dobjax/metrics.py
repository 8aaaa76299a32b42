"""Flight metrics, defined once: per-sample errors and the on-the-fly reduction of a flight.

Every consumer — the tuner's cost and its reports, the Monte-Carlo sweep, the validation gate —
reduces a flight with `update` (handed to `dobjax.fold`) into one `FlightStats` and reads its
figures from `exact` (reports) or `smooth` (the differentiable constraints).

Definitions (errors are desired − actual, as the paper's eqs 33, 67):
- tracking error e = (x_d − x, y_d − y, z_d − z, wrap(ψ_d − ψ)), heading wrapped to [−π, π);
- late RMS: RMS of ‖e_pos‖ (and of e_xy, e_z, e_ψ) over the samples with t ≥ `settle`
  (the set-point step of the first seconds left out);
- max tilt: max over the flight of max(|φ|, |θ|);
- chattering: total variation per second of U2, U3, U4, Σ_k |U(t_k) − U(t_{k−1})| / T, over the
  logged samples (every `log_every` steps: 10 ms by default);
- DOB maxima: max |d − d̂| per channel for t ≥ `T_SKIP` (the observer start-up transient left
  out, d̂(0) = 0 while d(0) ≠ 0), and the bound-condition terms ‖h_j e_j‖∞ of eqs (49, 65, 80);
- saturation time: fraction of samples at which some commanded rotor thrust lies outside
  [0, thrust_max] (only where the sample carries `rotor_cmd`; 0 otherwise).

Smooth counterparts (for gradients) and their exact limits as the smoothing → 0:
- max over time of a quantity v: log-sum-exp with temperature τ, accumulated online with a
  stop-gradient pivot, exact ≤ smooth ≤ exact + τ log N;
- saturation time: the mean of σ(violation / w), → the exact fraction as w → 0.
"""

from __future__ import annotations

import dataclasses
from typing import NamedTuple

import jax
import jax.numpy as jnp

from dobjax import model as dynamics
from dobjax.params import Config, Gains, Params
from dobjax.sim import fold
from dobjax.vec import stack

T_SKIP = 1.0  # DOB start-up transient left out of the DOB maxima and bounds (49, 65, 80) [s]
SETTLE = 10.0  # default start of the late window [s]


def wrap(a):
    """Angle(s) wrapped to [−π, π)."""
    return (a + jnp.pi) % (2 * jnp.pi) - jnp.pi


def tracking_error(X, setpoint: Params):
    """(4,) e = desired − actual of x, y, z [m] and ψ [rad, wrapped]; X in paper order (eq 21)."""
    return stack([setpoint.x1d[0] - X[0], setpoint.x1d[1] - X[1], setpoint.x5d[0] - X[8],
                  wrap(setpoint.x5d[1] - X[9])])


def tilt(X):
    """max(|φ|, |θ|) [rad]."""
    return jnp.max(jnp.abs(X[4:6]))


def rotor_violation(rotor_cmd, thrust_max):
    """How far the most saturated rotor's command lies outside [0, thrust_max] [N] (≤ 0: none)."""
    return jnp.max(jnp.maximum(rotor_cmd - thrust_max, -rotor_cmd))


@dataclasses.dataclass(frozen=True)
class Smoothing:
    """Static smoothing of the differentiable constraint figures (hashable: part of a jit key)."""

    tilt_tau: float = 0.004  # log-sum-exp temperature of the max tilt [rad] (0.23°)
    bound_rel: float = 0.002  # log-sum-exp temperature of ‖h_j e_j‖, relative to l_j
    sat_width: float = 0.5  # width w of the sigmoid saturation indicator [N] (≈ 1/10 of hover)


class Lse(NamedTuple):
    """An online log-sum-exp of v over samples: smooth max = top + τ log Σ exp((v − top)/τ)."""

    top: jnp.ndarray  # running max of v (the pivot; no gradient flows through it)
    sum: jnp.ndarray  # Σ exp((v − top) / τ)


def lse_update(acc: Lse, v, tau, counted) -> Lse:
    """Add sample v (same shape as acc) if `counted`; exact whatever the pivot's value."""
    top = jax.lax.stop_gradient(jnp.where(counted, jnp.maximum(acc.top, v), acc.top))
    v = jnp.where(counted, v, top)  # double where: no overflow where the sample is unused
    new = jnp.where(counted, jnp.exp((v - top) / tau), 0.0)
    return Lse(top, acc.sum * jnp.exp((acc.top - top) / tau) + new)


def lse_value(acc: Lse, tau):
    """The smooth max of the samples: ≥ the exact max, by at most τ log N."""
    return acc.top + tau * jnp.log(jnp.maximum(acc.sum, 1.0))  # ≥ 1 once a sample counted


def lse_merge(acc: Lse, tau) -> Lse:
    """One log-sum-exp over the leading axis (flights) of per-flight ones; τ of one flight."""
    top = jax.lax.stop_gradient(acc.top.max(axis=0))
    return Lse(top, jnp.sum(acc.sum * jnp.exp((acc.top - top[None]) / tau[None]), axis=0))


class FlightStats(NamedTuple):
    """Running sums and maxima of one flight, accumulated sample by sample."""

    n: jnp.ndarray  # () samples
    n_late: jnp.ndarray  # () samples with t ≥ settle
    sq: jnp.ndarray  # (4,) Σ ‖e_pos‖², ‖e_xy‖², e_z², e_ψ² over the whole flight
    sq_late: jnp.ndarray  # (4,) the same over t ≥ settle
    err_max: jnp.ndarray  # (2,) max ‖e_pos‖ [m], max |e_ψ| [rad] over t ≥ settle
    effort: jnp.ndarray  # () Σ ‖(U − U_hover) / U_scale‖²
    tilt: jnp.ndarray  # () exact max tilt [rad]
    tilt_lse: Lse  # () smooth max tilt
    u_prev: jnp.ndarray  # (3,) U2, U3, U4 at the previous sample [N m]
    tv: jnp.ndarray  # (3,) Σ |ΔU2|, |ΔU3|, |ΔU4| [N m]
    dob: jnp.ndarray  # (6,) max |d − d̂| after T_SKIP [N, N m]
    bound: jnp.ndarray  # (3,) max ‖h_j e_j‖∞ after T_SKIP, conditions (49, 65, 80)
    bound_lse: Lse  # (3,) its smooth counterpart
    n_sat: jnp.ndarray  # () samples with a rotor command outside [0, thrust_max]
    sat_soft: jnp.ndarray  # () Σ σ(violation / w)


U_SCALE = (22.0, 0.2, 0.2, 0.2)  # effort normalisation [N, N m, N m, N m]


def bound_temperature(gains: Gains, sm: Smoothing):
    """τ_j = bound_rel · l_j (3,), held constant; floored so that l_j = 0 (baseline) is finite."""
    return jax.lax.stop_gradient(sm.bound_rel * jnp.maximum(jnp.asarray(gains.l), 1e-6))


def init(dtype=None) -> FlightStats:
    dtype = jnp.zeros(()).dtype if dtype is None else dtype
    z, z3 = jnp.zeros((), dtype), jnp.zeros(3, dtype)
    return FlightStats(z, z, jnp.zeros(4, dtype), jnp.zeros(4, dtype), jnp.zeros(2, dtype), z, z,
                       Lse(z, z), z3, z3, jnp.zeros(6, dtype), z3, Lse(z3, z3), z, z)


def make_update(model: Params, plant: Params, gains: Gains, sm: Smoothing, settle: float,
                sample_dt: float, emit: bool = False):
    """The per-sample reduction handed to `dobjax.fold`.

    `model` is what the controller believes (the set-point, h_j of the bounds, hover thrust);
    `plant` supplies the rotor limit. `sample_dt` is the logging interval: window edges are taken
    half a sample early, since t = k·dt is inexact in float32. With `emit`, each sample also
    yields its tracking error e (4,) inside the late window and 0 before it (what `sq_late` sums).
    """
    half = 0.5 * sample_dt
    u_hover = stack([model.m * model.g, 0.0, 0.0, 0.0])
    u_scale = jnp.asarray(U_SCALE)
    h = dynamics.h_diag(model)
    tau_b = bound_temperature(gains, sm)
    thrust_max = getattr(plant, "thrust_max", None)

    def update(acc: FlightStats, smp):
        t, X, U = smp["t"], smp["X"], smp["U"]
        e = tracking_error(X, model)
        sq = stack([jnp.sum(e[:3] ** 2), jnp.sum(e[:2] ** 2), e[2] ** 2, e[3] ** 2])
        late = t >= settle - half
        skip = t >= T_SKIP - half
        first = acc.n == 0
        dob_e = jnp.abs(smp["d"] - smp["dhat"])
        v = (dob_e * h).reshape(3, 2).max(axis=1)
        if "rotor_cmd" in smp and thrust_max is not None:
            viol = rotor_violation(smp["rotor_cmd"], thrust_max)
            n_sat, sat_soft = (viol > 0).astype(t.dtype), jax.nn.sigmoid(viol / sm.sat_width)
        else:
            n_sat = sat_soft = jnp.zeros((), acc.n.dtype)
        tl = tilt(X)
        return FlightStats(
            n=acc.n + 1, n_late=acc.n_late + late, sq=acc.sq + sq,
            sq_late=acc.sq_late + jnp.where(late, sq, 0.0),
            err_max=jnp.maximum(acc.err_max, jnp.where(
                late, stack([jnp.sqrt(sq[0] + 1e-30), jnp.abs(e[3])]), 0.0)),
            effort=acc.effort + jnp.sum(((U - u_hover) / u_scale) ** 2),
            tilt=jnp.maximum(acc.tilt, tl),
            tilt_lse=lse_update(acc.tilt_lse, tl, sm.tilt_tau, True),
            u_prev=U[1:], tv=acc.tv + jnp.where(first, 0.0, jnp.abs(U[1:] - acc.u_prev)),
            dob=jnp.where(skip, jnp.maximum(acc.dob, dob_e), acc.dob),
            bound=jnp.where(skip, jnp.maximum(acc.bound, v), acc.bound),
            bound_lse=lse_update(acc.bound_lse, v, tau_b, skip),
            n_sat=acc.n_sat + n_sat, sat_soft=acc.sat_soft + sat_soft,
        ), (jnp.where(late, e, 0.0) if emit else None)

    return update


def flight_stats(cfg: Config, model: Params, plant: Params, gains: Gains, key,
                 settle: float = SETTLE, sm: Smoothing = Smoothing()):
    """Fly `plant` under a controller built on `model` (a plant–model mismatch when they differ),
    reduced on the fly to (FlightStats, diverged)."""
    stats, _, diverged = _fly(cfg, model, plant, gains, key, settle, sm, emit=False)
    return stats, diverged


def flight_errors(cfg: Config, model: Params, plant: Params, gains: Gains, key,
                  settle: float = SETTLE, sm: Smoothing = Smoothing()):
    """`flight_stats` and the late tracking error of every logged sample: (FlightStats,
    e (n_log, 4) — 0 before `settle` —, diverged). Σ over samples of e_pos² is `sq_late[0]`."""
    return _fly(cfg, model, plant, gains, key, settle, sm, emit=True)


def _fly(cfg, model, plant, gains, key, settle, sm, emit):
    update = make_update(model, plant, gains, sm, settle, cfg.dt * cfg.log_every, emit)
    return fold(cfg, plant, gains, key, update, init(), model_params=model)


def duration(stats: FlightStats, sample_dt: float):
    """Length of the logged flight [s]."""
    return jnp.maximum(stats.n - 1, 1) * sample_dt


def exact(stats: FlightStats, gains: Gains, sample_dt: float) -> dict:
    """The per-flight figures of a report (SI units, angles in degrees), batched or not."""
    deg = 180.0 / jnp.pi
    rms = jnp.sqrt(stats.sq_late / jnp.maximum(stats.n_late, 1)[..., None])
    chatter = stats.tv / duration(stats, sample_dt)[..., None]
    return dict(
        rms_pos_m=rms[..., 0], max_pos_m=stats.err_max[..., 0], rms_xy_m=rms[..., 1],
        rms_z_m=rms[..., 2], rms_psi_deg=rms[..., 3] * deg, max_psi_deg=stats.err_max[..., 1] * deg,
        rms_pos_all_m=jnp.sqrt(stats.sq[..., 0] / stats.n), max_tilt_deg=stats.tilt * deg,
        chatter_U2=chatter[..., 0], chatter_U3=chatter[..., 1], chatter_U4=chatter[..., 2],
        sat_frac=stats.n_sat / stats.n,
        dob=stats.dob,
        margins=jnp.broadcast_to(jnp.asarray(gains.l), stats.bound.shape) - stats.bound,
    )


def smooth_tilt(stats: FlightStats, sm: Smoothing):
    """Per-flight smooth max tilt [rad] (≥ the exact one, by at most τ log N)."""
    return lse_value(stats.tilt_lse, sm.tilt_tau)


def smooth_bounds(stats: FlightStats, gains: Gains, sm: Smoothing, keep=None):
    """Smooth max over flights (leading axis; those with `keep`, default all) and time of
    ‖h_j e_j‖ (3,), conditions 49/65/80."""
    tau = bound_temperature(gains, sm)
    acc = stats.bound_lse
    if keep is not None:  # a left-out flight: pivot at the lowest one, nothing summed
        low = jax.lax.stop_gradient(acc.top.min(axis=0))
        acc = Lse(jnp.where(keep[:, None], acc.top, low[None]),
                  jnp.where(keep[:, None], acc.sum, 0.0))
    return lse_value(lse_merge(acc, tau), tau)


def smooth_saturation(stats: FlightStats):
    """Per-flight smooth fraction of time some rotor is saturated."""
    return stats.sat_soft / stats.n
