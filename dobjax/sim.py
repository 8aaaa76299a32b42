"""The closed loop: one vector field, fixed-step RK4, nested `lax.scan` over time, vmap over seeds.

Time runs as nested scans (logged blocks → steps) under `jax.checkpoint`; `fold` lets a
caller reduce the logged samples on the fly (the tuner's cost) so nothing of length T is stored.
Dryden noise and the failure switch are held constant within a step (docs/values.md).

Discrete-time control (`Config.control_rate` > 0, period P = `control_every` RK4 steps): at
t_j = j·P the controller measures Y_j = X(t_j) (+ sensor noise), computes U_j and d̂_j, and
advances its own states (six command filters, seven compensators, the DOB) to t_{j+1} by one RK4
step of its ODE ċ = F(Y_j, c) of length P with the measurement held. U_j enters a queue of
`control_delay` + 1 commands and acts `control_delay` periods later, held (zero-order hold) over
its period; the first command fills the queue. Why one RK4 step: the controller is nonlinear in
its own states (v2, v3 and u1 go through g2 and ∂w/∂x3), so an exact ZOH exists only for its linear
parts, while RK4 integrates the whole ODE to O(P⁴) per period; its real stability interval
|λP| < 2.78 covers the fastest controller pole (H4, a double pole at −20 rad/s) down to 50 Hz with
room to spare (|λP| = 0.4). The error against continuous control is dominated by the hold of U and
of the measurement, O(P) globally: the flight converges to the continuous one at first order in P
(tests/test_discrete.py fits it). The plant steps at dt in between, under the held command, and
costs no controller evaluation: 4 per period instead of 4 per RK4 step.
"""

from __future__ import annotations

import dataclasses
import functools
import math
from typing import NamedTuple

import jax
import jax.numpy as jnp
import numpy as np
from jax.sharding import Mesh, NamedSharding, PartitionSpec

from dobjax import controller, faults, vec, wind
from dobjax import model as dynamics
from dobjax.controller import CtrlState
from dobjax.params import Config, Gains, Params, validate

MAX_TILT = 1.4  # |φ|, |θ| beyond this [rad] counts as diverged (docs/values.md)
# Sensor noise of sample j is normal(fold_in(fold_in(key, SENSOR_STREAM), j)); the Dryden noise
# uses fold_in(key, i) with i = step // noise_every < 2^31 − 1 for any horizon below ~6 years:
# the two streams never share a key.
SENSOR_STREAM = 2**31 - 1


class State(NamedTuple):
    X: jnp.ndarray  # (12,) plant, paper ordering
    ctrl: CtrlState  # command filters, compensators, DOB
    lag: jnp.ndarray  # (4,) inputs applied after rotor lag [N, N m]
    dryden: jnp.ndarray  # (5,) Dryden filter states


class Hold(NamedTuple):
    """What a discrete-time controller holds between its samples."""

    queue: jnp.ndarray  # (control_delay + 1, 4) commands U_{j−delay} … U_j; queue[0] acts now
    Xm: jnp.ndarray  # (12,) the last measurement Y_j
    dhat: jnp.ndarray  # (6,) the DOB estimate at the last sample
    rho: jnp.ndarray  # () the thrust's effectiveness ρ̂ at the last sample


class Trajectory(NamedTuple):
    t: jnp.ndarray  # (N,) [s]
    X: jnp.ndarray  # (N, 12) paper ordering [x, y, vx, vy, φ, θ, p, q, z, ψ, vz, r]
    U: jnp.ndarray  # (N, 4) commanded [U1 N, U2..U4 N m]
    U_applied: jnp.ndarray  # (N, 4) acting on the body, after failure and rotor lag
    # (N, 6) true lumped disturbance B_d⁺(Ẋ − f(X, U)), eq (23), U1 taken as ρ̂ U1 [N, N m]
    d: jnp.ndarray
    dhat: jnp.ndarray  # (N, 6) DOB estimate, eq (27)
    wind: jnp.ndarray  # (N, 3) wind velocity, inertial [m/s]
    X_measured: jnp.ndarray  # (N, 12) what the controller saw: X (continuous), else Y_j held
    rotor_cmd: jnp.ndarray  # (N, 4) commanded rotor thrusts Mix⁻¹ U, before any limit [N]
    diverged: jnp.ndarray  # () bool: |φ| or |θ| > 1.4 rad or non-finite at some step


def initial_state(cfg: Config, params: Params, gains: Gains, model: Params) -> State:
    """Hover at z0, filters and compensators at rest, d̂(0) = 0, lag at the first command."""
    X0 = jnp.zeros(12).at[8].set(params.z0)
    ctrl = controller.initial_state(X0, gains, model, cfg)  # û = U(0), the lead at rest
    return State(X0, ctrl, motors(ctrl.u, cfg, params), jnp.zeros(wind.N_DRYDEN))


def motors(U, cfg: Config, params: Params):
    """The wrench the motors are driven to for the command U: U itself, or with
    `cfg.actuator_limits` each rotor limited to [0, thrust_max] (smoothly with tanh)."""
    if cfg.actuator_limits:
        return faults.saturate(U, params, cfg)
    return U


def vector_field(t, s: State, n, t_step, cfg: Config, params: Params, gains: Gains,
                 model: Params):
    """Closed-loop derivative at time t with noise sample n (3,). Returns (Ṡ, outputs).

    `params` is the plant and its environment; `model` is what the controller and the DOB believe
    (eq 26: m, g, I) and fly to (the set-point). d is the lumped disturbance of eq 23 with respect
    to that model, so a model mismatch shows up in d, as unmodeled dynamics do; with the thrust
    taken as ρ̂ U1 (`controller.effectiveness`), as the law and the DOB take it.
    """
    U, dctrl, dhat = controller.control(s.X, s.ctrl, gains, model, cfg)
    Xdot, dlag, ddryden, out = plant_rates(t, s, U, n, t_step, cfg, params, model)
    return State(Xdot, dctrl, dlag, ddryden), out | dict(dhat=dhat, X_measured=s.X, rho=s.ctrl.rho)


def held_field(t, s: State, hold: Hold, n, t_step, cfg: Config, params: Params, model: Params):
    """Derivative of the plant, lag and Dryden states under the held command `hold.queue[0]`
    (discrete-time control: the controller's states do not move between samples; `s.ctrl` is
    passed through untouched). Returns (Ṡ with ctrl = s.ctrl's structure left empty, outputs)."""
    Xdot, dlag, ddryden, out = plant_rates(t, s, hold.queue[0], n, t_step, cfg, params, model)
    return State(Xdot, (), dlag, ddryden), out | dict(dhat=hold.dhat, X_measured=hold.Xm,
                                                      rho=hold.rho)


def plant_rates(t, s: State, U, n, t_step, cfg: Config, params: Params, model: Params):
    """Rates of the plant, rotor-lag and Dryden states under the command U, and the outputs
    U, U_applied, wind and Ẋ (`sample_outputs` turns Ẋ into d and adds rotor_cmd). Returns
    (Ẋ, lag rate, Dryden rate, outputs)."""
    U_body = motors(U, cfg, params)
    if cfg.rotor_lag:
        dlag, U_body = faults.lag_rate(s.lag, U_body, params), s.lag
    else:
        dlag = jnp.zeros_like(s.lag)
    U_body = faults.apply_failure(U_body, t_step, params) if cfg.failure else U_body
    v = s.X[dynamics.VEL]
    v_wind = wind.mean_wind(t, params) if cfg.wind else jnp.zeros(3, dtype=v.dtype)
    if cfg.dryden:
        V = wind.smooth_speed(v - v_wind if cfg.airspeed_turbulence else v, params.V_min)
        ddryden, gust = wind.dryden_rates(s.dryden, n, s.X[8], V, cfg.noise_every * cfg.dt, params)
        v_wind = v_wind + gust
    else:
        ddryden = jnp.zeros_like(s.dryden)
    windy = cfg.wind or cfg.dryden
    force = wind.drag(v, v_wind, dynamics.angles(s.X), params) if windy else jnp.zeros(3, v.dtype)
    Xdot = dynamics.plant(s.X, U_body, force, params)
    return Xdot, dlag, ddryden, dict(U=U, U_applied=U_body, wind=v_wind, Xdot=Xdot)


def sample_outputs(X, out: dict, params: Params, model: Params) -> dict:
    """A logged sample's outputs from the `out` of a first stage evaluated at state X: with
    d (eq 23, from that stage's Ẋ, the thrust taken as ρ̂ U1) and the rotor commands, which are
    computed once per sample instead of at every step (`plant_rates` leaves them out)."""
    out = dict(out)
    Xdot, rho = out.pop("Xdot"), out.pop("rho")
    d = dynamics.Bd_pinv(Xdot - dynamics.f(X, controller.as_modelled(out["U"], rho), model), model)
    return out | dict(d=d, rotor_cmd=faults.unmix(out["U"], params))


def measurement(X, key, j, cfg: Config, params: Params):
    """Y_j = X + noise (12,): white, std `params.noise_std` = (position, velocity, Euler angles,
    body rates) per block, drawn from the SENSOR_STREAM of `key` (independent of the Dryden
    noise). X itself without `cfg.sensor_noise`."""
    if not cfg.sensor_noise:
        return X
    std = jnp.zeros(12, X.dtype)
    for block, sigma in zip((dynamics.POS, dynamics.VEL, dynamics.ANG, dynamics.RATE),
                            params.noise_std, strict=True):
        std = std.at[block].set(sigma)
    k = jax.random.fold_in(jax.random.fold_in(key, SENSOR_STREAM), j)
    return X + std * jax.random.normal(k, (12,), X.dtype)


def control_sample(s: State, hold: Hold, j, key, cfg: Config, params: Params, gains: Gains,
                   model: Params):
    """Sample j of the discrete-time controller (module docstring): measure, compute U_j and d̂_j,
    advance the controller one period by one RK4 step with Y_j held, queue U_j."""
    Y = measurement(s.X, key, j, cfg, params)

    def rate(_, c):
        U, dc, dhat = controller.control(Y, c, gains, model, cfg)
        return dc, (U, dhat)

    ctrl, (U, dhat) = rk4(rate, 0.0, s.ctrl, cfg.control_every * cfg.dt, has_aux=True,
                          remat=cfg.checkpoint)
    return s._replace(ctrl=ctrl), Hold(jnp.concatenate([hold.queue[1:], U[None]]), Y, dhat,
                                     s.ctrl.rho)


def initial_hold(s0: State, key, cfg: Config, params: Params, gains: Gains, model: Params):
    """(state, hold) after the sample at t = 0: the queue filled with U_0, the lag state at U_0's
    wrench (as `initial_state` does for continuous control)."""
    empty = Hold(jnp.zeros((cfg.control_delay + 1, 4), s0.X.dtype), s0.X, jnp.zeros(6, s0.X.dtype),
                 s0.ctrl.rho)
    s, hold = control_sample(s0, empty, 0, key, cfg, params, gains, model)
    queue = jnp.broadcast_to(hold.queue[-1], hold.queue.shape)
    return s._replace(lag=motors(queue[0], cfg, params)), hold._replace(queue=queue)


def _axpy(a, x, y):
    return jax.tree.map(lambda xi, yi: yi + a * xi, x, y)


# Classical RK4 as (c_i, b_i): stage i evaluates at t + c_i dt, s + c_i dt k_{i−1}; weights b_i.
RK4_TABLEAU = ((0.0, 1 / 6), (0.5, 1 / 3), (0.5, 1 / 3), (1.0, 1 / 6))


def _rk4_inline(f, t, s, dt):
    """RK4 with the first stage inline and the other three as one scan: (s_new, its aux)."""
    def stage(carry, cb):
        incr, k = carry
        k = f(t + cb[0] * dt, _axpy(cb[0] * dt, k, s))[0]
        return (_axpy(cb[1], k, incr), k), None

    k1, aux = f(t, s)
    incr = jax.tree.map(lambda k: RK4_TABLEAU[0][1] * k, k1)
    (incr, _), _ = jax.lax.scan(stage, (incr, k1), jnp.asarray(RK4_TABLEAU[1:]))
    return _axpy(dt, incr, s), aux


def _rk4_scan(f, t, s, dt):
    """The same step with all four stages as one scan; the first stage's aux kept by a select."""
    aux0 = jax.tree.map(lambda a: jnp.zeros(a.shape, a.dtype), jax.eval_shape(f, t, s)[1])

    def stage(carry, cb):
        incr, k, aux = carry
        k, a = f(t + cb[0] * dt, _axpy(cb[0] * dt, k, s))
        aux = jax.tree.map(lambda new, old: jnp.where(cb[2] > 0, new, old), a, aux)
        return (_axpy(cb[1], k, incr), k, aux), None

    zero = jax.tree.map(jnp.zeros_like, s)
    table = jnp.asarray([(c, b, float(i == 0)) for i, (c, b) in enumerate(RK4_TABLEAU)])
    (incr, _, aux), _ = jax.lax.scan(stage, (zero, zero, aux0), table)
    return _axpy(dt, incr, s), aux


def _explicit(f, *args):
    """(g, consts): g(*args, *consts) == f(*args), with every value f closes over (gains,
    plant parameters, noise samples, tracers of enclosing transformations) an argument of g,
    so that a `custom_jvp` may differentiate with respect to it."""
    closed, shape = jax.make_jaxpr(f, return_shape=True)(*args)
    tree = jax.tree.structure(shape)

    def g(*a):
        n = len(a) - len(closed.consts)
        flat = jax.core.eval_jaxpr(closed.jaxpr, a[n:], *jax.tree.leaves(a[:n]))
        return jax.tree.unflatten(tree, flat)
    return g, closed.consts


def rk4(fun, t, s, dt, has_aux: bool = False, remat: bool = False):
    """One classical Runge–Kutta step of ṡ = fun(t, s).

    Flown with the first stage inline and the other three as one `lax.scan` over `RK4_TABLEAU`
    (two copies of `fun` in the program: the fastest forward pass); differentiated (a
    `custom_jvp`, forward and reverse mode) as the same step with all four stages in one scan:
    one copy of `fun` in every derivative program, which XLA compiles in about 0.6× the time
    (docs/speed.md). The two agree to rounding. With `has_aux`, fun returns (ṡ, aux) and rk4
    returns (s_new, the aux of the first stage, i.e. at (t, s)).
    With `remat`, each stage is under `jax.checkpoint`: the reverse pass keeps a stage's inputs
    and recomputes `fun`'s intermediates where they are needed, instead of storing each of them
    per stage and step (on CPU every stored intermediate is a kernel of its own both ways; in
    benchmarks/gradients.py this made value_and_grad 1.4× faster and its XLA compile 1.6× faster).
    Call it inside a scan (as `fold` does): the checkpoint leaves CSE to the scan.
    """
    f = fun if has_aux else (lambda t_, x: (fun(t_, x), None))
    f = jax.checkpoint(f, prevent_cse=False) if remat else f
    g, consts = _explicit(f, t, s)

    @jax.custom_jvp
    def step(t, s, consts):
        return _rk4_inline(lambda t_, x: g(t_, x, *consts), t, s, dt)

    @step.defjvp
    def _(primals, tangents):
        return jax.jvp(lambda t, s, c: _rk4_scan(lambda t_, x: g(t_, x, *c), t, s, dt),
                       primals, tangents)

    s_new, aux = step(t, s, consts)
    return (s_new, aux) if has_aux else s_new


def _healthy(s: State, hold: Hold | None = None):
    finite = jnp.all(vec.stack([jnp.all(jnp.isfinite(x)) for x in jax.tree.leaves((s, hold))]))
    return finite & jnp.all(jnp.abs(s.X[4:6]) < MAX_TILT)


def _where(c, a, b):
    return jax.tree.map(lambda x, y: jnp.where(c, x, y), a, b)


def _key_zero(key):
    """0 computed from `key`. Added to a flight's initial state (and making its `alive` flag),
    it makes the start batched under vmap over keys, as every later state is: JAX's scan batching
    rule traces a scan body again whenever a carry that entered unbatched leaves it batched, and
    the three nested time scans traced the closed loop 2 × 2 × 2 times (lowering took ~20 %
    longer)."""
    typed = jax.dtypes.issubdtype(key.dtype, jax.dtypes.prng_key)
    bits = jax.random.key_data(key) if typed else key
    return jnp.ravel(bits)[0] * 0


def _segment_length(n: int) -> int:
    """The largest divisor of n not above √n: blocks per checkpointed segment."""
    return max(d for d in range(1, math.isqrt(n) + 1) if n % d == 0)


def _nbytes(tree) -> int:
    return sum(x.size * x.dtype.itemsize for x in jax.tree.leaves(tree))


def checkpoint_levels(budget: int, n_steps: int, n_blocks: int, step_bytes: int,
                      block_bytes: int) -> int:
    """How many levels of time scans `fold`'s reverse pass checkpoints, within `budget` bytes
    per flight: 0 where every step's four stage inputs and its carry (5 × step_bytes) fit, so
    that only the RK4 stages are recomputed; 1 where one state per logged block (block_bytes)
    fits, and each block is flown again in the reverse pass; 2 beyond (segments of blocks,
    memory ~√T)."""
    if n_steps * (len(RK4_TABLEAU) + 1) * step_bytes <= budget:
        return 0
    return 1 if n_blocks * block_bytes <= budget else 2


REVERSE_BUDGET = 2**30  # bytes the reverse pass of one batch on one device may keep


def per_flight(tree, flights: int):
    """`tree` (the gains) repeated along a new leading axis, to vmap over with the `flights`
    that share it. Closed over by the vmapped flights, a leaf's cotangent is summed over the
    batch at each use, one reduction per gain read at every RK4 stage of the reverse pass;
    vmapped as copies, each flight accumulates its own and the broadcast's transpose sums them
    once, after the time scans. The forward program is the same (XLA folds the broadcast)."""
    return jax.tree.map(lambda x: jnp.broadcast_to(x, (flights,) + jnp.shape(x)), tree)


def batch_budget(cfg: Config, flights: int) -> Config:
    """cfg with `checkpoint_budget` set so that `flights` flights flown at once (vmapped on one
    device) keep at most `REVERSE_BUDGET` bytes for the reverse pass between them."""
    return dataclasses.replace(cfg, checkpoint_budget=max(1, REVERSE_BUDGET // flights))


def fold(cfg: Config, params: Params, gains: Gains, key, update, acc0, model_params=None):
    """Fly one flight, calling `acc, y = update(acc, sample)` at every logged sample.

    `model_params` (default: `params`) is the controller's model of the plant: pass the nominal
    Params there and perturbed ones as `params` to fly a plant–model mismatch.
    A sample is a dict (t, X, U, U_applied, d, dhat, wind, X_measured, rotor_cmd) taken every
    `cfg.log_every` steps, t = 0 included; with discrete-time control U, d̂ and X_measured are those
    held over the step that starts at t (the sample at a control instant shows the new command).
    A sample's outputs are those of the first RK4 stage of the step that starts there, so logging
    costs no extra vector-field evaluation (only the last sample, at t = T, has one of its own);
    d and the rotor commands are computed from that stage once per sample (`sample_outputs`).
    After a divergence the state is frozen and the outputs are those of the safe state the frozen
    flight steps (the initial one).
    Time is a `lax.scan` over logged blocks of steps, and the reverse pass keeps what
    `cfg.checkpoint_budget` bytes per flight allow (`checkpoint_levels`): every step's RK4 stage
    inputs where they fit; else one state per block, each block under `jax.checkpoint` and flown
    again; else checkpointed segments of blocks (memory ~√T). The stages are recomputed in each.
    Dryden noise is drawn once per sample and block (the stream of `wind.noise`, unchanged).
    Returns (acc, ys stacked over samples, diverged).
    """
    dt = cfg.dt
    model = params if model_params is None else model_params
    every = cfg.control_every
    s0, hold0 = initial_state(cfg, params, gains, model), None
    if every:
        s0, hold0 = initial_hold(s0, key, cfg, params, gains, model)
    zero = _key_zero(key)  # the flight's start, tied to its key
    s0, hold0 = jax.tree.map(lambda x: x + zero.astype(x.dtype), (s0, hold0))
    L, ne = cfg.log_every, cfg.noise_every
    n_draws = (ne - math.gcd(L, ne) + L - 1) // ne + 1  # noise samples one block can touch

    def block_noise(k0):
        """(L, 3): the Dryden sample of each step k0 … k0 + L − 1."""
        if not cfg.dryden:
            return jnp.zeros((L, 3))
        j0 = k0 // ne
        draws = jax.vmap(lambda j: wind.noise(key, j * ne, ne))(j0 + jnp.arange(n_draws))
        return draws[(k0 + jnp.arange(L)) // ne - j0]

    def fields(t, s, hold, n, k):
        if every:
            return held_field(t, s, hold, n, k * dt, cfg, params, model)
        return vector_field(t, s, n, k * dt, cfg, params, gains, model)

    def advance(s, hold, n, k):
        """One RK4 step from step k, its outputs at (k dt, s); with discrete control, the sample
        due at its end."""
        if not every:
            s, out = rk4(lambda t, x: fields(t, x, hold, n, k), k * dt, s, dt, has_aux=True,
                         remat=cfg.checkpoint)
            return s, hold, out
        plant, out = rk4(lambda t, x: fields(t, x, hold, n, k), k * dt, s._replace(ctrl=()), dt,
                         has_aux=True, remat=cfg.checkpoint)
        j, due = (k + 1) // every, (k + 1) % every == 0  # k is not batched: a real branch
        s, hold = jax.lax.cond(due, lambda a, h: control_sample(a, h, j, key, cfg, params, gains,
                                                                 model),
                               lambda a, h: (a, h), plant._replace(ctrl=s.ctrl), hold)
        return s, hold, out

    def step(carry, n):
        s, hold, k, alive = carry
        # a frozen flight steps a safe state: no NaN, even unused
        s_in, hold_in = _where(alive, (s, hold), (s0, hold0))
        s_new, hold_new, out = advance(s_in, hold_in, n, k)
        ok = alive & _healthy(s_new, hold_new)
        s_new, hold_new = _where(ok, (s_new, hold_new), (s, hold))
        return (s_new, hold_new, k + 1, ok), out

    def block(carry, _):
        flight, acc = carry
        s, k, alive = flight[0], flight[2], flight[3]
        flight, outs = jax.lax.scan(step, flight, block_noise(k))
        X_in = jnp.where(alive, s.X, s0.X)  # where the first stage was evaluated (see `step`)
        out = sample_outputs(X_in, jax.tree.map(lambda o: o[0], outs), params, model)
        acc, y = update(acc, dict(t=k * dt, X=s.X, **out))
        return (flight, acc), y

    n_blocks = cfg.n_log - 1
    flight0 = (s0, hold0, jnp.asarray(0), zero == 0)  # k unbatched: see `advance`
    levels = checkpoint_levels(cfg.checkpoint_budget, cfg.n_steps, n_blocks, _nbytes(flight0),
                               _nbytes((flight0, acc0))) if cfg.checkpoint else 0
    if levels == 2:
        seg = _segment_length(n_blocks)
        inner = jax.checkpoint(block, prevent_cse=False)  # scan already keeps CSE out

        @functools.partial(jax.checkpoint, prevent_cse=False)
        def segment(carry, _):
            return jax.lax.scan(inner, carry, None, length=seg)

        (flight, acc), ys = jax.lax.scan(segment, (flight0, acc0), None, length=n_blocks // seg)
        ys = jax.tree.map(lambda y: y.reshape((-1,) + y.shape[2:]), ys)
    else:
        body = jax.checkpoint(block, prevent_cse=False) if levels else block
        (flight, acc), ys = jax.lax.scan(body, (flight0, acc0), None, length=n_blocks)
    s, hold, k, alive = flight
    s_in, hold_in = _where(alive, (s, hold), (s0, hold0))
    n_last = wind.noise(key, k, ne) if cfg.dryden else jnp.zeros(3)
    _, out = fields(k * dt, s_in, hold_in, n_last, k)
    acc, y = update(acc, dict(t=k * dt, X=s.X, **sample_outputs(s_in.X, out, params, model)))
    ys = jax.tree.map(lambda a, b: jnp.concatenate([a, b[None]]), ys, y)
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


def split_devices(n: int, devices=None) -> tuple:
    """The first of the local `devices` (default: all), as many as the most that divide n."""
    devices = tuple(jax.local_devices() if devices is None else devices)
    return devices[:max(k for k in range(1, len(devices) + 1) if n % k == 0)]  # 1 divides


def over_devices(fn, batched: tuple, n: int, devices=None):
    """`fn`, which its caller vmaps over axis 0 of the arguments flagged in `batched` (n long),
    split with `shard_map` over `split_devices(n, devices)`; `fn` itself on one.

    Each device flies its share of the batch; the other arguments are copied to every device.
    Under autodiff the cotangent of a copied argument is summed over the devices, and comes back
    whole on each of them (`whole_on`)."""
    devices = split_devices(n, devices)
    if len(devices) == 1:
        return fn
    batch, whole = PartitionSpec("batch"), PartitionSpec()
    return jax.shard_map(fn, mesh=_mesh(devices), out_specs=batch,
                         in_specs=tuple(batch if b else whole for b in batched), check_vma=False)


def _mesh(devices) -> Mesh:
    return Mesh(np.array(devices), ("batch",))


def whole_on(tree, n: int):
    """`tree` placed whole on each of `split_devices(n)`, as `over_devices(…, n)` returns what it
    sums over them: a loop that feeds such results back into a jitted step (θ of a descent) and
    starts from the host would call the step with two placements, which `jax.jit` compiles
    twice. On one device, `tree` as it is."""
    devices = split_devices(n)
    if len(devices) == 1:
        return tree
    return jax.device_put(tree, NamedSharding(_mesh(devices), PartitionSpec()))


@functools.cache
def _batched(cfg: Config, params_axis, devices: tuple):
    """jit(vmap(rollout)), split over `devices` (as many as the padded batch is a multiple of)."""
    def run(params, gains, keys, model_params):
        return jax.vmap(rollout, in_axes=(None, params_axis, None, 0, None))(cfg, params, gains,
                                                                            keys, model_params)

    return jax.jit(over_devices(run, (params_axis == 0, False, True, False), len(devices),
                                devices))


def _pad(tree, n: int):
    """Repeat the last entry along axis 0 until the length is n."""
    return jax.tree.map(lambda x: jnp.concatenate([x, jnp.repeat(x[-1:], n - x.shape[0], 0)]),
                        tree)


def simulate_batch(cfg: Config, params: Params, gains: Gains, keys, batched_params: bool = False,
                   model_params=None, devices=None):
    """vmap over keys (B, …) and, with `batched_params`, over a Params with leading axis B.

    `model_params` (unbatched): the controller's model, e.g. the nominal Params (see `fold`).
    The batch is split over `devices` (default: every local device, e.g. one per CPU core when
    JAX is started with several CPU devices; see `tuning.io.configure_jax`), padded to a
    multiple of their number. Several devices fuse differently from one, so results agree with
    a single device to rounding, not bitwise.
    """
    validate(cfg, params, gains, batched_params)
    if model_params is not None:
        validate(cfg, model_params, gains)
    n = keys.shape[0]
    devices = tuple(jax.local_devices() if devices is None else devices)[:max(n, 1)]
    keys = jax.device_put(keys, devices[0]) if len(devices) == 1 else jnp.asarray(keys)
    padded = -(-n // len(devices)) * len(devices)
    if padded != n:
        keys = _pad(keys, padded)
        params = _pad(jax.tree.map(jnp.asarray, params), padded) if batched_params else params
    fn = _batched(cfg, 0 if batched_params else None, devices)
    traj = fn(params, gains, keys, model_params)
    return jax.tree.map(lambda x: x[:n], traj) if padded != n else traj
