"""Curvature-aware steps of the tuner: L-BFGS (strong-Wolfe line search) and Levenberg–Marquardt.

Both are `Method`s of `tuning.optimize.descent_step`, the safeguard every optimizer runs inside
(a point worse than the best seen is refused, θ goes back and the step is halved). Each does its
own globalisation inside `update`, so a step it returns has already been seen to descend and the
safeguard is the backstop, not the step-size control:

- **L-BFGS** (optax's `scale_by_lbfgs`: the two-loop recursion over the last `memory` pairs,
  Nocedal & Wright alg. 7.4) with a strong-Wolfe line search run from the host (`wolfe_search`,
  N&W alg. 3.5/3.6). Every trial point is one call of the tuner's compiled value_and_grad, the
  same program the first point's gradient comes from: a line search inside a jitted step (optax's
  zoom search) holds the closed loop's value_and_grad twice, once in each branch of its
  `lax.cond`, and XLA compiled that step for about 25 s on top of it. The value and gradient at
  the accepted point are kept in the state and reused at the next step, with the point stored
  beside them so that a point the safeguard moved is never given a stale gradient.
- **Levenberg–Marquardt** on the cost's least-squares structure: the loss of `tuning.cost.loss`
  is exactly L(θ) = ‖r(θ)‖², with one residual per logged sample of every training flight and
  tracking-error component — flight i's late error e_t scaled by √(w_i J_i / (raw_i n_late)),
  J_i the capped relative flight cost, raw_i its raw value and w_i its weight in the mean/CVaR
  aggregate (constant between changes of the worst-α set) — and one per penalty term,
  √(w/n)·(x/limit − 1)₊ (`cost.Term`: each squared hinge of `cost.problem_loss` is a sum of such
  squares). Step (JᵀJ + μ D) δ = −Jᵀr with D = diag(JᵀJ) (Marquardt's scaling: invariant to the
  units of each log-gain), μ adapted by the gain ratio ϱ = (L − L(θ+δ)) / (L − ‖r + Jδ‖²)
  (Nielsen 1999: μ ← μ·max(1/3, 1 − (2ϱ − 1)³) on success, μ ← μ·ν, ν ← 2ν on failure). Trial
  points cost one forward pass each; the Jacobian is computed only at accepted points, and only
  JᵀJ, Jᵀr and ‖r‖² leave its compiled program (`normal_equations`).

  *Why per-sample residuals*: with one residual per flight, r_i = √(w_i J_i), J had rank B + the
  active penalties (4 on the study's 4 flights, whatever the 16 or 28 variables), so the
  Gauss–Newton model saw 4 directions and LM stalled (the study at commit 8da6719: 1.279 → 1.138
  in 16 steps). The tracking error at each sample is close to linear in a small gain change; the
  square root of its mean over a flight is not. With B flights of S late samples J has 4·B·S rows
  and full column rank.

  *Why `jax.jacfwd`*: m (≈ 4·B·S, 10⁵ and more) is far larger than n (16 or 28). Forward mode
  gives all of J in one vectorised pass of n tangents, with memory independent of the horizon
  (no checkpointed reverse scan): J costs about what the forward-mode *gradient*
  (`optimize --mode forward`) costs. Reverse mode would need m cotangent sweeps (`jacrev`), or
  one `jvp` + `vjp` pair per CG iteration of an inexact Gauss–Newton solve. Measured on 8
  flights of 30 s (scenario 1, 16 variables, loaded 2-core CPU, one residual per flight then): a
  16-tangent jacfwd of the loss took 38–54 s, one reverse value_and_grad 78–84 s, a forward pass
  1.1–1.3 s. With JᵀJ in hand (n × n) the linear solve is free.

The safeguard's value at θ comes from a forward pass (`vg` returns no gradient): derivatives are
computed in `update`, only for points the safeguard accepted, by one compiled function each (the
tuner's value_and_grad, `jacobian_jit`) called outside the jitted steps, so no derivative program
is compiled twice. Every state counts its evaluations
(`n_vg` value_and_grads, `n_jac` Jacobians, `n_fwd` forward passes beyond the safeguard's one per
step), so a caller can charge them (`experiments.study.budget`).
"""

from __future__ import annotations

import dataclasses
import functools
import math
from collections.abc import Callable
from typing import NamedTuple

import jax
import jax.numpy as jnp
import numpy as np
import optax
from jax.flatten_util import ravel_pytree

from dobjax import metrics
from tuning import cost

METHODS = ("lbfgs", "lm")


@dataclasses.dataclass(frozen=True)
class Objective:
    """The training loss as a function of the decision variables (static, hashable: a jit key)."""

    cfgs: tuple  # one Config per problem
    cc: cost.CostConfig
    to_gains: Callable  # θ, base → Gains (`optimize.to_gains`)

    def loss(self, theta, problems, base):
        """(loss, diagnostics) of `cost.loss`."""
        return cost.loss(self.cfgs, self.cc, problems, self.to_gains(theta, base))

    def residuals(self, theta, problems, base):
        """(r, n_diverged) with ‖r‖² = the loss (`residuals`)."""
        return residuals(self, theta, problems, base)


class Method(NamedTuple):
    """What `optimize.descent_step` runs: init(θ) → state; vg(θ, problems) → ((loss, aux), {});
    update(_, state, θ) → (updates, state)."""

    init: Callable
    vg: Callable
    update: Callable


def _finite(tree):
    return jnp.all(jnp.stack([jnp.all(jnp.isfinite(x)) for x in jax.tree.leaves(tree)]))


@functools.partial(jax.jit, static_argnums=(2,))
def value(theta, problems, obj: Objective, base):
    """((loss, diagnostics), {}): the safeguard's forward pass (no gradient)."""
    return obj.loss(theta, problems, base), {}


# ----------------------------------------------------------------------------- L-BFGS
def _cubic_step(lo, hi):
    """The minimiser of the cubic through (α, φ, φ') at both ends of the bracket (Nocedal &
    Wright eq. 3.59), kept inside its middle 80 %; the midpoint where the cubic has none."""
    (a0, f0, d0), (a1, f1, d1) = np.asarray(lo, np.float64), np.asarray(hi, np.float64)
    mid, w = 0.5 * (a0 + a1), abs(a1 - a0)
    with np.errstate(all="ignore"):  # 0/0 or ∞ − ∞: no cubic minimiser, bisect
        t1 = d0 + d1 - 3.0 * (f0 - f1) / (a0 - a1)
        t2 = np.sign(a1 - a0) * np.sqrt(t1 * t1 - d0 * d1)
        a = a1 - (a1 - a0) * (d1 + t2 - t1) / (d1 - d0 + 2.0 * t2)
    if not np.isfinite(a):
        return float(mid)
    return float(min(max(a, min(a0, a1) + 0.1 * w), max(a0, a1) - 0.1 * w))


def wolfe_search(phi, f0: float, d0: float, alpha: float = 1.0, c1: float = 1e-4,
                 c2: float = 0.9, max_evals: int = 16):
    """A step length α > 0 along a descent direction (φ'(0) = d0 < 0) that meets the strong Wolfe
    conditions φ(α) ≤ φ(0) + c1 α φ'(0) and |φ'(α)| ≤ c2 |φ'(0)|: steps from `alpha`, doubling,
    until a bracket holds such a point, then zooms into it by safeguarded cubic interpolation
    (Nocedal & Wright, alg. 3.5 and 3.6). `phi(α)` → (φ(α), φ'(α), payload), called at most
    `max_evals` times; a non-finite φ counts as +∞ (the step is too long).
    Returns (α, payload, evaluations): where no point met both conditions, the lowest point that
    met the first; α = 0 and payload None where none did."""
    seen = []  # (α, φ, payload) of the points with sufficient decrease

    def evaluate(a):
        f, d, payload = phi(a)
        if not (math.isfinite(f) and math.isfinite(d)):
            f, d = math.inf, math.nan
        decrease = f <= f0 + c1 * a * d0
        if decrease:
            seen.append((a, f, payload))
        return (a, f, d), decrease, abs(d) <= -c2 * d0, payload

    n, lo, hi = 0, (0.0, f0, d0), None  # hi: the bracket's other end, None while bracketing
    if not d0 < 0:
        return 0.0, None, n
    while n < max_evals:
        # bracketing (alg. 3.5): `alpha`, then doubling; zoom (alg. 3.6) once bracketed
        pt, decrease, curved, payload = evaluate(_cubic_step(lo, hi) if hi else
                                                 2.0 * lo[0] or alpha)
        n += 1
        if not decrease or pt[1] >= lo[1]:
            hi = pt
        elif curved:
            return pt[0], payload, n
        else:  # pt is the new lo; the old one bounds the bracket where φ rises towards it
            if pt[2] * (hi[0] - lo[0] if hi else 1.0) >= 0:
                hi = lo
            lo = pt
    if not seen:
        return 0.0, None, n
    a, _, payload = min(seen, key=lambda s: s[1])
    return a, payload, n


class LbfgsState(NamedTuple):
    memory: optax.OptState  # optax.scale_by_lbfgs: the last `memory` (s, y) pairs
    point: dict  # θ at which …
    value: jnp.ndarray  # () … the loss and …
    grad: dict  # … its gradient are known (from the last line search)
    n_vg: jnp.ndarray  # () value_and_grad evaluations so far (line searches included)
    n_ls: jnp.ndarray  # () those of the last line search


@functools.cache
def _direction_transform(memory: int):
    return optax.chain(optax.scale_by_lbfgs(memory_size=memory), optax.scale(-1.0))


@functools.partial(jax.jit, static_argnums=3)
def _direction(memory_state, grad, theta, memory: int):
    """(p = −H ∇, slope ∇·p, the memory with the pair that ends at θ): the two-loop recursion."""
    p, memory_state = _direction_transform(memory).update(grad, memory_state, theta)
    return p, optax.tree.vdot(grad, p), memory_state


def _at(theta, point) -> bool:
    """θ is exactly the stored point (host-side: decides which derivative work to do)."""
    return all(np.array_equal(np.asarray(a), np.asarray(b))
               for a, b in zip(jax.tree.leaves(theta), jax.tree.leaves(point)))


def lbfgs(obj: Objective, base, problems, vg=None, memory: int = 10, max_ls: int = 16) -> Method:
    """L-BFGS with a strong-Wolfe line search (`wolfe_search`, at most `max_ls` value_and_grads
    per step, the full step tried first). `vg` (θ, problems → ((loss, aux), ∇)) is the one
    compiled value_and_grad every evaluation calls, the line search's too, from the host
    (default: reverse mode; `optimize.make_method` passes the tuner's `make_value_and_grad`)."""
    vg = vg or (lambda theta, probs: _value_and_grad(theta, probs, obj, base))

    def init(theta):
        z = jnp.zeros((), jnp.int32)
        nowhere = jax.tree.map(lambda v: jnp.full_like(v, jnp.nan), theta)  # no θ equals it
        mem = _direction_transform(memory).init(theta)  # strongly typed, as `_direction` returns
        dtype = jax.tree.leaves(theta)[0].dtype
        return LbfgsState(mem, nowhere, jnp.full((), jnp.nan, dtype), nowhere, z, z)

    def update(_, state, theta):
        fresh = not (_at(theta, state.point) and bool(jnp.isfinite(state.value)))
        if fresh:
            (value, _), grad = vg(theta, problems)
        else:
            value, grad = state.value, state.grad
        p, slope, mem = _direction(state.memory, grad, theta, memory)

        def phi(alpha):
            step = optax.tree.scale(alpha, p)
            point = optax.apply_updates(theta, step)
            (v, _), g = vg(point, problems)
            return float(v), float(optax.tree.vdot(g, p)), (step, point, v, g)

        slope = float(slope) if _finite(p) else math.nan  # never step on a NaN: stay
        alpha, found, n = wolfe_search(phi, float(value), slope, max_evals=max_ls)
        if found is None:  # no descent found: stay; the safeguard sees the same point
            found = (jax.tree.map(jnp.zeros_like, p), theta, value, grad)
        step, point, value, grad = found
        n_vg = state.n_vg + int(fresh) + n
        return step, LbfgsState(mem, point, jnp.asarray(value), grad, n_vg, jnp.asarray(n))

    return Method(init, lambda theta, probs: value(theta, probs, obj, base), update)


@functools.partial(jax.jit, static_argnums=(2,))
def _value_and_grad(theta, problems, obj: Objective, base):
    return jax.value_and_grad(obj.loss, has_aux=True)(theta, problems, base)


# ----------------------------------------------------------------------------- Levenberg–Marquardt
def _safe_sqrt(x):
    """√x with a zero (not NaN) derivative where x = 0 (flights outside the CVaR tail)."""
    pos = x > 0
    return jnp.where(pos, jnp.sqrt(jnp.where(pos, x, 1.0)), 0.0)


def flight_weights(cc: cost.CostConfig, J):
    """w (B,) with Σ w_i J_i = `cost.aggregate(cc, J)`: the mean, the CVaR of the worst α
    (weight 1/k on the k worst flights), or their average. Constant between changes of the
    worst-k set, so it carries no gradient (as `lax.top_k`'s selection)."""
    B = J.shape[0]
    k = max(1, int(round(cc.alpha * B)))
    tail = jnp.zeros(B, J.dtype).at[jax.lax.top_k(jax.lax.stop_gradient(J), k)[1]].set(1.0 / k)
    mean = jnp.full(B, 1.0 / B, J.dtype)
    return {"mean": mean, "cvar": tail, "mean+cvar": 0.5 * (mean + tail)}[cc.objective]


def problem_residuals(cfg, cc: cost.CostConfig, prob: cost.Problem, gains):
    """(r, n_diverged) of one problem with ‖r‖² = `cost.problem_loss`'s value.

    The flight costs are written as the squares they are: flight i's late tracking error at every
    logged sample, e_pos and √w_ψ e_ψ, scaled by √(w_i J_i / (raw_i n_late)) (J_i the capped
    relative cost, raw_i its raw value, w_i its weight in the aggregate), so Σ_t r² = w_i J_i; one
    more residual per flight holds the effort term (w_u) or, for a diverged flight, √(w_i cap).
    Then the penalties' residuals (`cost.penalty_terms`: bounds 49/65/80, tilt per flight,
    chattering per channel, saturation with motor limits)."""
    stats, err, diverged = cost.batch_stats(cfg, cc, prob.model, prob.plants, gains, prob.keys,
                                            prob.settle, fly=metrics.flight_errors)
    raw = cost.raw_cost(cc, stats)
    J = cost.flight_costs(cc, raw, diverged, prob.ref)
    w = flight_weights(cc, J)
    healthy = ~diverged & (raw > 0)
    c = jnp.where(healthy, w * J / jnp.where(healthy, raw, 1.0), 0.0)  # (B,) Σ_t r² = c raw
    per_sample = err * jnp.sqrt(jnp.asarray([[[1.0, 1.0, 1.0, cc.w_psi]]], err.dtype))
    per_sample = per_sample * _safe_sqrt(c / jnp.maximum(stats.n_late, 1))[:, None, None]
    per_flight = jnp.where(diverged, _safe_sqrt(w * cc.cap),
                           _safe_sqrt(c * cc.w_u * stats.effort / stats.n))
    terms, _ = cost.penalty_terms(cfg, cc, prob, gains, stats, diverged)
    parts = [jnp.where(diverged[:, None, None], 0.0, per_sample).ravel(), per_flight]
    parts += [terms[k].residuals() for k in cost.PENALTIES if k in terms]
    return jnp.concatenate(parts), jnp.sum(diverged)


def residuals(obj: Objective, theta, problems, base):
    """(r, n_diverged) over every problem, scaled so that ‖r‖² = `cost.loss` (mean over
    problems)."""
    gains = obj.to_gains(theta, base)
    out = [problem_residuals(cfg, obj.cc, p, gains) for cfg, p in zip(obj.cfgs, problems)]
    scale = jnp.sqrt(1.0 / len(out))
    return scale * jnp.concatenate([r for r, _ in out]), sum(n for _, n in out)


class LmState(NamedTuple):
    point: dict  # θ at which the normal equations were formed
    f: jnp.ndarray  # () ‖r‖² at `point`
    A: jnp.ndarray  # (n, n) JᵀJ at `point`, J = ∂r/∂x wrt the flattened θ
    g: jnp.ndarray  # (n,) Jᵀr at `point`
    n_div: jnp.ndarray  # () diverged training flights at `point`
    mu: jnp.ndarray  # () damping μ (relative to diag JᵀJ)
    nu: jnp.ndarray  # () Nielsen's growth factor of μ after a failed trial
    n_jac: jnp.ndarray  # () Jacobians evaluated so far
    n_fwd: jnp.ndarray  # () trial forward passes so far


def jacobian(obj, theta, problems, base):
    """(r, J = ∂r/∂x, n_diverged) at θ, x the flattened θ: one `jax.jacfwd` pass."""
    x, unravel = ravel_pytree(theta)

    def f(x):
        r, n_div = obj.residuals(unravel(x), problems, base)
        return r, (r, n_div)

    J, (r, n_div) = jax.jacfwd(f, has_aux=True)(x)
    return r, J, n_div.astype(jnp.int32)


jacobian_jit = jax.jit(jacobian, static_argnums=0)


@functools.partial(jax.jit, static_argnums=0)
def normal_equations(obj, theta, problems, base):
    """(‖r‖², JᵀJ, Jᵀr, n_diverged) at θ: all an LM step needs, J (one row per residual: per
    logged sample of every flight) never leaves the compiled program."""
    r, J, n_div = jacobian(obj, theta, problems, base)
    return r @ r, J.T @ J, J.T @ r, n_div


@functools.partial(jax.jit, static_argnums=(5, 6, 7))
def _lm_step(state: LmState, theta, eqs, fresh, problems, obj: Objective, max_trials: int,
             max_step: float, base):
    x, unravel = ravel_pytree(theta)
    f0, A, g, n_div = eqs
    # back at the same point: the last step was refused (by the safeguard or by every trial)
    mu = jnp.where(fresh, state.mu, state.mu * state.nu)
    nu = jnp.where(fresh, state.nu, 2.0 * state.nu)
    D = jnp.maximum(jnp.diag(A), 1e-12 * jnp.max(jnp.diag(A)) + 1e-30)

    def trial(c):
        mu, nu, _, _, k = c
        # each variable bounded (a box trust region); the model must still predict descent
        d = jnp.clip(jnp.linalg.solve(A + mu * jnp.diag(D), -g), -max_step, max_step)
        pred = -(2.0 * g @ d + d @ A @ d)  # ‖r‖² − ‖r + J d‖²
        f1, aux = obj.loss(unravel(x + d), problems, base)
        gain = (f0 - f1) / pred
        ok = jnp.isfinite(f1) & (pred > 0) & (gain > 0) & (aux["n_diverged"] <= n_div)
        mu_ok = mu * jnp.maximum(1.0 / 3.0, 1.0 - (2.0 * jnp.minimum(gain, 1.0) - 1.0) ** 3)
        return (jnp.where(ok, mu_ok, mu * nu), jnp.where(ok, 2.0, 2.0 * nu), d, ok, k + 1)

    init = (mu, nu, jnp.zeros_like(x), jnp.zeros((), bool), jnp.zeros((), jnp.int32))
    mu, nu, d, ok, k = jax.lax.while_loop(lambda c: ~c[3] & (c[4] < max_trials), trial, init)
    d = jnp.where(ok, d, 0.0)
    return unravel(d), LmState(theta, f0, A, g, n_div, mu, nu,
                               state.n_jac + fresh.astype(state.n_jac.dtype), state.n_fwd + k)


def lm(obj: Objective, base, problems, mu0: float = 1e-2, max_trials: int = 6,
       max_step: float = 1.0) -> Method:
    """Levenberg–Marquardt with Marquardt scaling; at most `max_trials` forward passes per step,
    and no variable moved by more than `max_step` in one step (log-gains: a factor e), each
    clipped on its own. Marquardt's D = diag JᵀJ leaves a direction the flights hardly see almost
    undamped: without the bound a study run took the roll-moment DOB gain L_d3 to exp(−8265),
    switching that channel off; scaling the whole step down to the bound instead stalled LM (the
    other variables then moved by 10⁻⁴)."""
    def init(theta):
        x = ravel_pytree(theta)[0]
        z, n = jnp.zeros((), jnp.int32), x.shape[0]
        nowhere = jax.tree.map(lambda v: jnp.full_like(v, jnp.nan), theta)  # no θ equals it
        return LmState(nowhere, jnp.zeros((), x.dtype), jnp.zeros((n, n), x.dtype),
                       jnp.zeros(n, x.dtype), z, jnp.asarray(mu0, x.dtype),
                       jnp.asarray(2.0, x.dtype), z, z)

    def update(_, state, theta):
        fresh = not _at(theta, state.point)
        eqs = (normal_equations(obj, theta, problems, base) if fresh
               else (state.f, state.A, state.g, state.n_div))
        return _lm_step(state, theta, eqs, jnp.asarray(fresh), problems, obj, max_trials,
                        max_step, base)

    return Method(init, lambda theta, probs: value(theta, probs, obj, base), update)


def make(name: str, obj: Objective, base, problems, vg=None) -> Method:
    """`lbfgs` (its gradient from `vg` where none is stored) or `lm`."""
    return lbfgs(obj, base, problems, vg) if name == "lbfgs" else lm(obj, base, problems)


def evaluations(state) -> dict:
    """Derivative work a curvature method's state has counted (see the module docstring)."""
    return dict(vg=int(getattr(state, "n_vg", 0)), jac=int(getattr(state, "n_jac", 0)),
                fwd=int(getattr(state, "n_fwd", 0)))
