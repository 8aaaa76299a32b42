"""Tuning cost: late tracking error over drawn plants and turbulence, tail-aware, safety penalties.

A *problem* is one scenario's training flights: B plants drawn from an uncertainty spec (the
controller and the DOB keep the nominal model: a plant–model mismatch), B turbulence keys, and the
paper gains' figures on the same flights (`Reference`). Everything is reduced on the fly inside the
flight (`dobjax.fold` with `dobjax.metrics`), so a value_and_grad through a long flight stores only
checkpoints, never the trajectory.

Per flight, against the raw set-point, over the late window t ≥ settle of its scenario
(`tuning.training.late_window`; the metric definitions are `dobjax.metrics`'):
    J = mean ‖e_pos‖² + w_ψ mean e_ψ² (ψ wrapped) + w_u mean ‖(U − U_hover)/U_scale‖²,
divided by the paper gains' mean J on the same flights (so the paper scores ≈ 1 and the penalty
weights mean the same in every scenario), capped smoothly at `cap`; a diverged flight costs `cap`.
Over flights: the mean, the CVaR (mean of the worst α), or their average (default `mean+cvar`).

Penalties (squared hinges, each on a smooth figure whose exact counterpart the reports print;
over the flights that did not diverge — a diverged flight is priced by the cap — as in the gate):
- bound conditions (49, 65, 80): relative margin 1 − smoothmax‖h_j e_j‖ / l_j ≥ δ, the max over
  every training flight of the problem (where `bounds_apply`: not with sensor noise);
- max tilt ≤ max_tilt on every flight (log-sum-exp over time);
- chattering: the flights' mean total variation per second of U2…U4 ≤ (1 − chatter_margin) ×
  max_chatter × the paper's (the gate allows max_chatter: its flights are not the training ones);
- with motor limits on, the flights' mean fraction of time a rotor is saturated ≤ the paper's
  + (1 − saturation_margin) × max_saturation (the gate allows max_saturation). These two
  relative limits compare both gain sets on the flights neither diverged on: a flight that only
  the tuned gains survive is flown at the edge (saturated, busy), and counting it against them
  would penalise the rescue. (With thrust-to-weight 2 a 50 % rotor loss pins the front rotor
  near its limit whatever the gains: only the saturation the gains add is theirs to answer for.)
The loss is the mean over problems of objective + penalties; with `combine="log"`, of log(objective)
+ penalties: each scenario's objective then counts by its ratio, so that halving scenario 1's error
(objective ≈ 0.1 at good gains) weighs as much as halving scenario 3's (≈ 2, where lost flights cost
the cap), instead of a twentieth of it (docs/tuning.md, "Combining scenarios").
"""

from __future__ import annotations

import dataclasses
import math
from typing import NamedTuple

import jax
import jax.numpy as jnp

from dobjax import metrics
from dobjax.params import Config, Gains, Params
from dobjax.sim import batch_budget, over_devices, per_flight

OBJECTIVES = ("mean", "cvar", "mean+cvar")
COMBINES = ("mean", "log")


@dataclasses.dataclass(frozen=True)
class CostConfig:
    """Static weights and limits of the cost (hashable: part of the jit key)."""

    w_psi: float = 1.0  # heading weight [m²/rad²]
    w_u: float = 0.0  # control-effort weight (effort is priced by the chattering limit instead)
    cap: float = 10.0  # soft cap of one flight's relative cost, and the cost of a diverged flight
    objective: str = "mean+cvar"  # over flights: "mean", "cvar" or "mean+cvar" (their average)
    alpha: float = 0.25  # CVaR fraction (worst α of the flights)
    combine: str = "mean"  # over scenarios: the mean of objective ("mean") or of log objective
    w_bound: float = 10.0  # weight of the bound-condition penalty
    safety: float = 0.25  # δ: required relative margin of each bound condition (docs/tuning.md)
    max_tilt: float = math.radians(25.0)  # limit of every flight's max |φ|, |θ| [rad]
    w_tilt: float = 10.0
    max_chatter: float = 2.0  # limit of the mean chattering, × the paper gains' on the same flights
    chatter_margin: float = 0.0  # training aims at (1 − this) × max_chatter (docs/tuning.md)
    w_chatter: float = 10.0
    max_saturation: float = 0.02  # limit of the saturated time, above the paper gains' (fraction)
    saturation_margin: float = 0.0  # training aims at the paper's + (1 − this) × max_saturation
    w_saturation: float = 10.0
    smoothing: metrics.Smoothing = metrics.Smoothing()

    @property
    def chatter_limit(self) -> float:
        """The chattering ratio the training penalty allows (the gate allows max_chatter)."""
        return (1.0 - self.chatter_margin) * self.max_chatter

    @property
    def saturation_limit(self) -> float:
        """The saturated time above the paper's the training penalty allows (the gate allows
        max_saturation)."""
        return (1.0 - self.saturation_margin) * self.max_saturation


class Reference(NamedTuple):
    """The paper gains' figures on a problem's flights."""

    J: jnp.ndarray  # () mean raw J over the healthy flights
    chatter: jnp.ndarray  # (B, 3) total variation per second of U2, U3, U4 [N m/s], per flight
    saturation: jnp.ndarray  # (B,) fraction of time a rotor command is saturated, per flight
    ok: jnp.ndarray  # (B,) the flights the paper's gains fly without diverging


def healthy_mean(x, ok):
    """Mean of x over the flights (leading axis) where `ok`; 0 if there are none."""
    ok = ok.reshape(ok.shape + (1,) * (x.ndim - 1))
    return jnp.sum(jnp.where(ok, x, 0.0), axis=0) / jnp.maximum(jnp.sum(ok), 1)


class Problem(NamedTuple):
    """One scenario's training flights (a pytree: `plants` leaves carry the flight axis B)."""

    model: Params  # the nominal model the controller and the DOB use
    plants: Params  # (B, …) leaves: the plants flown
    keys: jnp.ndarray  # (B,) turbulence keys
    settle: jnp.ndarray  # () start of the late window of this scenario [s]
    ref: Reference  # the paper gains on these flights


def bounds_apply(cfg: Config) -> bool:
    """Whether the bound conditions (49, 65, 80) are penalised and gated in a scenario: not for
    the baseline of ref. [32] (no discontinuous terms), and not with sensor noise, where the DOB
    error they bound includes the measurement noise that the paper's proof takes as absent (the
    paper's own gains break them on 94 % of scenario 3's flights; docs/tuning.md). They are
    reported everywhere."""
    return cfg.controller != "baseline" and not cfg.sensor_noise


def sample_dt(cfg: Config) -> float:
    return cfg.dt * cfg.log_every


def batch_stats(cfg: Config, cc: CostConfig, model: Params, plants: Params, gains: Gains, keys,
                settle, fly=metrics.flight_stats):
    """`metrics.flight_stats` (or `fly`, e.g. `metrics.flight_errors`) vmapped over the plants'
    and keys' leading axis, split over the local devices (`dobjax.sim.over_devices`); the reverse
    pass of each device's share keeps what `dobjax.sim.REVERSE_BUDGET` allows (per problem: a loss
    over S scenarios may keep S times that)."""
    def run(plants, keys, gains, model, settle):
        c = batch_budget(cfg, keys.shape[0])
        return jax.vmap(lambda p, k, g: fly(c, model, p, g, k, settle, cc.smoothing))(
            plants, keys, per_flight(gains, keys.shape[0]))

    split = over_devices(run, (True, True, False, False, False), keys.shape[0])
    return split(plants, keys, gains, model, settle)


def raw_cost(cc: CostConfig, stats: metrics.FlightStats):
    """J of each flight, before normalisation and capping."""
    n_late = jnp.maximum(stats.n_late, 1)
    return (stats.sq_late[..., 0] + cc.w_psi * stats.sq_late[..., 3]) / n_late \
        + cc.w_u * stats.effort / stats.n


def flight_costs(cc: CostConfig, raw, diverged, ref: Reference):
    """Each flight's relative cost: raw J / the paper's, capped smoothly at `cap`; `cap` if it
    diverged."""
    return jnp.where(diverged, cc.cap, cc.cap * jnp.tanh(raw / ref.J / cc.cap))


def chatter(cfg: Config, stats: metrics.FlightStats):
    """(B, 3) total variation per second of U2, U3, U4 of each flight."""
    return stats.tv / metrics.duration(stats, sample_dt(cfg))[..., None]


def aggregate(cc: CostConfig, J):
    """Mean, CVaR_α, or their average over the flights (leading axis)."""
    n_tail = max(1, int(round(cc.alpha * J.shape[0])))
    cvar = jnp.mean(jax.lax.top_k(J, n_tail)[0])
    return {"mean": jnp.mean(J), "cvar": cvar, "mean+cvar": 0.5 * (jnp.mean(J) + cvar)}[
        cc.objective]


def over(x, limit):
    """(x / limit − 1)₊ elementwise: a penalty's residual (the squared hinge is its square)."""
    return jax.nn.relu(x / limit - 1.0)


def reference(cfg: Config, cc: CostConfig, model: Params, plants: Params, paper: Gains, keys,
              settle):
    """The paper gains' `Reference` on these flights (J over its healthy flights; if all of them
    diverged, J = 1, so the loss stays finite)."""
    stats, diverged = batch_stats(cfg, cc, model, plants, paper, keys, settle)
    ok = ~diverged
    J = healthy_mean(raw_cost(cc, stats), ok)
    return Reference(jnp.where(jnp.any(ok), J, 1.0), chatter(cfg, stats), stats.n_sat / stats.n,
                     ok)


class Term(NamedTuple):
    """A penalty w Σ x² / n (`x` the hinge residuals (x/limit − 1)₊ or margin shortfalls)."""

    w: float
    x: jnp.ndarray
    n: jnp.ndarray | float = 1.0

    def value(self):
        return self.w * (jnp.sum(self.x ** 2) / self.n)

    def residuals(self):
        """r with ‖r‖² = `value()`."""
        return jnp.sqrt(self.w / self.n) * jnp.ravel(self.x)


PENALTIES = ("bound", "tilt", "chatter", "saturation")


def penalty_terms(cfg: Config, cc: CostConfig, prob: Problem, gains: Gains, stats, diverged):
    """The penalties that apply in this scenario (`Term`s by name), and the bound conditions'
    relative margins (3,)."""
    sm = cc.smoothing
    ok = ~diverged  # a diverged flight is priced by the cap; its last moments would swamp these
    both = ok & prob.ref.ok  # the relative limits compare the two gain sets on the same flights
    r = 1.0 - metrics.smooth_bounds(stats, gains, sm, ok) / jnp.maximum(gains.l, 1e-6)
    ref_chatter = jnp.maximum(healthy_mean(prob.ref.chatter, both), 1e-9)
    terms = dict(
        tilt=Term(cc.w_tilt, jnp.where(ok, over(metrics.smooth_tilt(stats, sm), cc.max_tilt), 0.0),
                  jnp.maximum(jnp.sum(ok), 1)),
        chatter=Term(cc.w_chatter, over(healthy_mean(chatter(cfg, stats), both),
                                        cc.chatter_limit * ref_chatter)),
    )
    if bounds_apply(cfg):
        terms["bound"] = Term(cc.w_bound, jax.nn.relu(cc.safety - r))
    if getattr(cfg, "actuator_limits", False):
        terms["saturation"] = Term(cc.w_saturation, over(
            healthy_mean(metrics.smooth_saturation(stats), both),
            healthy_mean(prob.ref.saturation, both) + cc.saturation_limit))
    return terms, r


def problem_loss(cfg: Config, cc: CostConfig, prob: Problem, gains: Gains):
    """Objective (its log with `combine="log"`) + penalties of one problem, and its diagnostics
    (`objective` the objective itself)."""
    stats, diverged = batch_stats(cfg, cc, prob.model, prob.plants, gains, prob.keys,
                                  prob.settle)
    J = flight_costs(cc, raw_cost(cc, stats), diverged, prob.ref)
    obj = aggregate(cc, J)
    terms, r = penalty_terms(cfg, cc, prob, gains, stats, diverged)
    pen = {k: terms[k].value() if k in terms else 0.0 for k in PENALTIES}
    penalty = sum(pen.values())
    aux = dict(objective=obj, penalty=penalty, rel_margin=r, n_diverged=jnp.sum(diverged),
               **{f"pen_{k}": v for k, v in pen.items()})
    return (jnp.log(obj) if cc.combine == "log" else obj) + penalty, aux


def loss(cfgs: tuple, cc: CostConfig, problems: tuple, gains: Gains):
    """Scalar training loss over every problem (scenario) and a dict of diagnostics.

    Diagnostics are averaged over problems (so objective + penalty = loss with `combine="mean"`),
    `n_diverged` summed, `rel_margin` the worst problem's per condition.
    """
    parts = [problem_loss(cfg, cc, p, gains) for cfg, p in zip(cfgs, problems)]
    n = len(parts)
    aux = {k: sum(a[k] for _, a in parts) / n for k in parts[0][1] if k != "rel_margin"}
    aux["n_diverged"] = sum(a["n_diverged"] for _, a in parts)
    aux["rel_margin"] = jnp.min(jnp.stack([a["rel_margin"] for _, a in parts]), axis=0)
    return sum(v for v, _ in parts) / n, aux
