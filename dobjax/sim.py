"""The closed loop: one vector field, fixed-step RK4, nested `lax.scan` over time, vmap over seeds.

Time runs as nested scans (segments → logged blocks → steps) under `jax.checkpoint`; `fold` lets a
caller reduce the logged samples on the fly (the tuner's cost) so nothing of length T is stored.
Dryden noise and the failure switch are held constant within a step (DESIGN.md §4).
"""

from __future__ import annotations

import math
from typing import NamedTuple

import jax
import jax.numpy as jnp

from dobjax import controller, faults, wind
from dobjax import model as dynamics
from dobjax.controller import CtrlState
from dobjax.params import Config, Gains, Params, validate

MAX_TILT = 1.4  # |φ|, |θ| beyond this [rad] counts as diverged (DESIGN.md §6)


class State(NamedTuple):
    X: jnp.ndarray  # (12,) plant, paper ordering
    ctrl: CtrlState  # command filters, compensators, DOB
    lag: jnp.ndarray  # (4,) inputs applied after rotor lag [N, N m]
    dryden: jnp.ndarray  # (5,) Dryden filter states


class Trajectory(NamedTuple):
    t: jnp.ndarray  # (N,) [s]
    X: jnp.ndarray  # (N, 12) paper ordering [x, y, vx, vy, φ, θ, p, q, z, ψ, vz, r]
    U: jnp.ndarray  # (N, 4) commanded [U1 N, U2..U4 N m]
    U_applied: jnp.ndarray  # (N, 4) acting on the body, after failure and rotor lag
    d: jnp.ndarray  # (N, 6) true lumped disturbance B_d⁺(Ẋ − f(X, U)), eq (23) [N, N m]
    dhat: jnp.ndarray  # (N, 6) DOB estimate, eq (27)
    wind: jnp.ndarray  # (N, 3) wind velocity, inertial [m/s]
    diverged: jnp.ndarray  # () bool: |φ| or |θ| > 1.4 rad or non-finite at some step


def initial_state(cfg: Config, params: Params, gains: Gains, model: Params) -> State:
    """Hover at z0, filters and compensators at rest, d̂(0) = 0, lag at the first command."""
    X0 = jnp.zeros(12).at[8].set(params.z0)
    ctrl = controller.initial_state(X0, gains, model)
    U0, _, _ = controller.control(X0, ctrl, gains, model, cfg)
    lag0 = faults.apply_failure(U0, 0.0, params) if cfg.failure else U0
    return State(X0, ctrl, lag0, jnp.zeros(wind.N_DRYDEN))


def vector_field(t, s: State, n, t_step, cfg: Config, params: Params, gains: Gains,
                 model: Params):
    """Closed-loop derivative at time t with noise sample n (3,). Returns (Ṡ, outputs).

    `params` is the plant and its environment; `model` is what the controller and the DOB believe
    (eq 26: m, g, I) and fly to (the set-point). d is the lumped disturbance of eq 23 with respect
    to that model, so a model mismatch shows up in d, as unmodeled dynamics do.
    """
    U, dctrl, dhat = controller.control(s.X, s.ctrl, gains, model, cfg)
    U_body = faults.apply_failure(U, t_step, params) if cfg.failure else U
    if cfg.rotor_lag:
        dlag, U_body = faults.lag_rate(s.lag, U_body, params), s.lag
    else:
        dlag = jnp.zeros_like(s.lag)
    v = s.X[dynamics.VEL]
    v_wind = wind.mean_wind(t, params) if cfg.wind else jnp.zeros(3, dtype=v.dtype)
    if cfg.dryden:
        V = wind.smooth_speed(v - v_wind if cfg.airspeed_turbulence else v, params.V_min)
        ddryden, gust = wind.dryden_rates(s.dryden, n, s.X[8], V, cfg.noise_every * cfg.dt, params)
        v_wind = v_wind + gust
    else:
        ddryden = jnp.zeros_like(s.dryden)
    windy = cfg.wind or cfg.dryden
    force = wind.drag(v, v_wind, s.X[dynamics.ANG], params) if windy else jnp.zeros(3, v.dtype)
    Xdot = dynamics.plant(s.X, U_body, force, params)
    d = dynamics.Bd_pinv(Xdot - dynamics.f(s.X, U, model), model)
    out = dict(U=U, U_applied=U_body, d=d, dhat=dhat, wind=v_wind)
    return State(Xdot, dctrl, dlag, ddryden), out


def _axpy(a, x, y):
    return jax.tree.map(lambda xi, yi: yi + a * xi, x, y)


def rk4(fun, t, s, dt):
    """One classical Runge–Kutta step of ṡ = fun(t, s)."""
    k1 = fun(t, s)
    k2 = fun(t + dt / 2, _axpy(dt / 2, k1, s))
    k3 = fun(t + dt / 2, _axpy(dt / 2, k2, s))
    k4 = fun(t + dt, _axpy(dt, k3, s))
    incr = jax.tree.map(lambda a, b, c, d: (a + 2 * b + 2 * c + d) / 6, k1, k2, k3, k4)
    return _axpy(dt, incr, s)


def _healthy(s: State):
    finite = jnp.all(jnp.stack([jnp.all(jnp.isfinite(x)) for x in jax.tree.leaves(s)]))
    return finite & jnp.all(jnp.abs(s.X[4:6]) < MAX_TILT)


def _where(c, a, b):
    return jax.tree.map(lambda x, y: jnp.where(c, x, y), a, b)


def _segment_length(n: int) -> int:
    """The largest divisor of n not above √n: blocks per checkpointed segment."""
    return max(d for d in range(1, math.isqrt(n) + 1) if n % d == 0)


def fold(cfg: Config, params: Params, gains: Gains, key, update, acc0, model_params=None):
    """Fly one flight, calling `acc, y = update(acc, sample)` at every logged sample.

    `model_params` (default: `params`) is the controller's model of the plant: pass the nominal
    Params there and perturbed ones as `params` to fly a plant–model mismatch.
    A sample is a dict (t, X, U, U_applied, d, dhat, wind) taken every `cfg.log_every` steps,
    t = 0 included. Time is two nested `lax.scan`s (segments of blocks of steps), each body under
    `jax.checkpoint`: reverse-mode memory grows like √T when `update` returns no y.
    Returns (acc, ys stacked over samples, diverged).
    """
    dt = cfg.dt
    model = params if model_params is None else model_params
    s0 = initial_state(cfg, params, gains, model)

    def noise(k):
        return wind.noise(key, k, cfg.noise_every) if cfg.dryden else jnp.zeros(3)

    def field(k):
        return lambda t, s: vector_field(t, s, noise(k), k * dt, cfg, params, gains, model)[0]

    def step(carry, _):
        s, k, alive = carry
        s_in = _where(alive, s, s0)  # a frozen flight steps a safe state: no NaN, even unused
        s_new = rk4(field(k), k * dt, s_in, dt)
        ok = alive & _healthy(s_new)
        return (_where(ok, s_new, s), k + 1, ok), None

    def sample(s, k):
        _, out = vector_field(k * dt, s, noise(k), k * dt, cfg, params, gains, model)
        return dict(t=k * dt, X=s.X, **out)

    remat = jax.checkpoint if cfg.checkpoint else (lambda f: f)

    @remat
    def block(carry, _):
        flight, acc = carry
        flight, _ = jax.lax.scan(step, flight, None, length=cfg.log_every)
        acc, y = update(acc, sample(flight[0], flight[1]))
        return (flight, acc), y

    @remat
    def segment(carry, _):
        return jax.lax.scan(block, carry, None, length=seg)

    n_blocks = cfg.n_log - 1
    seg = _segment_length(n_blocks)
    acc, y0 = update(acc0, sample(s0, jnp.asarray(0)))
    flight0 = (s0, jnp.asarray(0), jnp.asarray(True))
    ((_, _, alive), acc), ys = jax.lax.scan(segment, (flight0, acc), None, length=n_blocks // seg)
    ys = jax.tree.map(lambda a, b: jnp.concatenate([a[None], b.reshape((-1,) + b.shape[2:])]),
                      y0, ys)
    return acc, ys, ~alive


def rollout(cfg: Config, params: Params, gains: Gains, key, model_params=None) -> Trajectory:
    """One flight, traceable (no validation, no jit): the body of `simulate`."""
    _, logs, diverged = fold(cfg, params, gains, key, lambda acc, smp: (acc, smp), (),
                             model_params)
    return Trajectory(diverged=diverged, **logs)


_rollout = jax.jit(rollout, static_argnums=0)


def simulate(cfg: Config, params: Params, gains: Gains, key, model_params=None) -> Trajectory:
    """One closed-loop flight, jitted. Inputs are validated first (one-line ValueError).

    `model_params`: the controller's model, if it differs from the plant `params` (see `fold`).
    """
    validate(cfg, params, gains)
    if model_params is not None:
        validate(cfg, model_params, gains)
    return _rollout(cfg, params, gains, key, model_params)


def _batched(cfg, params, gains, keys, params_axis, model_params):
    return jax.vmap(rollout, in_axes=(None, params_axis, None, 0, None))(cfg, params, gains, keys,
                                                                        model_params)


_batched_jit = jax.jit(_batched, static_argnums=(0, 4))


def simulate_batch(cfg: Config, params: Params, gains: Gains, keys, batched_params: bool = False,
                   model_params=None):
    """vmap over keys (B, …) and, with `batched_params`, over a Params with leading axis B.

    `model_params` (unbatched): the controller's model, e.g. the nominal Params (see `fold`).
    """
    validate(cfg, params, gains, batched_params)
    if model_params is not None:
        validate(cfg, model_params, gains)
    return _batched_jit(cfg, params, gains, keys, 0 if batched_params else None, model_params)
