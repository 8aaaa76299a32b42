"""The closed loop: RK4, equilibrium, convergence order, batching, logged diagnostics, and the
independent float64 reference trajectory of scenario 2 (tests/data/README.md)."""

from pathlib import Path

import jax
import jax.numpy as jnp
import numpy as np
import pytest
from helpers import batch_flights, eq17_by_hand, flight, tree_allclose, tree_max_abs_diff

from dobjax import faults, scenarios, sim, simulate, simulate_batch, wind
from dobjax import model as dynamics
from dobjax.params import Params

P = Params()
TRUTH = Path(__file__).with_name("data") / "scenario2_paper.npz"


# ---------------------------------------------------------------- the integrator


def test_rk4_step_is_the_fourth_order_taylor_polynomial_on_a_linear_pytree():
    """For ṡ = A s one classical RK4 step is exactly Σ_{k≤4} (hA)^k / k! s."""
    A = np.array([[-0.3, 1.2], [-2.0, -0.1]])
    s0 = {"a": jnp.asarray([1.0, -0.5]), "b": jnp.asarray(2.0)}
    h = 0.1

    def fun(t, s):
        return {"a": jnp.asarray(A) @ s["a"], "b": -3.0 * s["b"]}

    s1 = sim.rk4(fun, 0.0, s0, h)
    hA = h * A
    taylor = np.eye(2) + hA + hA @ hA / 2 + hA @ hA @ hA / 6 + hA @ hA @ hA @ hA / 24
    np.testing.assert_allclose(np.asarray(s1["a"]), taylor @ np.asarray(s0["a"]), rtol=1e-14)
    x = -3.0 * h
    assert float(s1["b"]) == pytest.approx(2.0 * (1 + x + x**2 / 2 + x**3 / 6 + x**4 / 24),
                                           rel=1e-14)


def test_rk4_is_exact_for_a_cubic_in_time():
    """ṡ = 4t³ − 3t² + 1 (state-independent): RK4 reduces to Simpson's rule, exact for cubics;
    this pins the stage times t, t + h/2, t + h/2, t + h."""
    def fun(t, s):
        return 4 * t**3 - 3 * t**2 + 1.0 + 0.0 * s

    t0, h = 0.7, 0.3
    s1 = float(sim.rk4(fun, t0, jnp.asarray(0.0), h))

    def antiderivative(t):
        return t**4 - t**3 + t

    assert s1 == pytest.approx(antiderivative(t0 + h) - antiderivative(t0), rel=1e-14)


def test_rk4_remat_gradient_is_the_analytic_derivative_of_the_taylor_step():
    """ṡ = −a s: one step is s0·p(x), p(x) = 1 + x + x²/2 + x³/6 + x⁴/24 with x = −a h, so
    d s1 / d a = −h s0 p'(x), with the stages stored or recomputed (`remat`) alike; only the
    remat program holds a checkpoint."""
    a, h, s0 = 1.7, 0.2, 0.9

    def step(a_, remat):
        return sim.rk4(lambda t, s: -a_ * s, 0.0, jnp.asarray(s0), h, remat=remat)

    x = -a * h
    exact = -h * s0 * (1 + x + x**2 / 2 + x**3 / 6)
    for remat in (False, True):
        grad = jax.grad(step)(a, remat)
        assert float(grad) == pytest.approx(exact, rel=1e-12), remat
        prims = primitives(jax.make_jaxpr(step, static_argnums=1)(a, remat).jaxpr)
        assert (prims["remat2"] > 0) == remat, prims


def equations(jaxpr, in_loop=False):
    """(equation, whether a scan or while loop holds it) over a jaxpr and every jaxpr nested in
    its equations."""
    for eqn in jaxpr.eqns:
        yield eqn, in_loop
        for v in eqn.params.values():
            for sub in v if isinstance(v, (tuple, list)) else (v,):
                inner = getattr(sub, "jaxpr", sub)
                if hasattr(inner, "eqns"):
                    yield from equations(inner, in_loop or eqn.primitive.name in ("scan", "while"))


def primitives(jaxpr):
    """{primitive name: count} over a jaxpr and every jaxpr nested in its equations."""
    import collections

    return collections.Counter(eqn.primitive.name for eqn, _ in equations(jaxpr))


def _nonlinear_step(rk4, g, s, remat=False):
    """A pytree state, a closed-over parameter vector g and an aux output, through `rk4`."""
    def fun(t, x):
        rate = {"p": -g[0] * jnp.sin(x["p"]) + g[1] * x["q"] * t,
                "q": -g[2] * x["q"] ** 3 + x["p"]}
        return rate, {"r": g[0] * x["p"] * x["q"]}

    return rk4(fun, 0.3, s, 0.05, has_aux=True, remat=remat)


@pytest.mark.parametrize("remat", [False, True])
def test_rk4_is_differentiated_as_the_four_stage_scan_and_agrees_with_the_inline_step(remat):
    """`rk4` flies `_rk4_inline` and differentiates `_rk4_scan` (a custom_jvp): the two are the
    same step, so forward mode, reverse mode with respect to a closed-over parameter, and vmap
    all agree with plain autodiff of the inline step, to float64 rounding; without
    differentiation rk4 is the inline step bit for bit."""
    g = jnp.asarray([0.8, 1.3, 0.4])
    s = {"p": jnp.asarray([0.2, -1.1]), "q": jnp.asarray([0.5, 0.9])}

    def rk4_inline(fun, t, x, dt, has_aux, remat):
        return sim._rk4_inline(jax.checkpoint(fun) if remat else fun, t, x, dt)

    ours = lambda g_, s_: _nonlinear_step(sim.rk4, g_, s_, remat)  # noqa: E731
    plain = lambda g_, s_: _nonlinear_step(rk4_inline, g_, s_, remat)  # noqa: E731
    assert tree_max_abs_diff(ours(g, s), plain(g, s)) == 0.0
    tangents = (jnp.asarray([0.3, -0.2, 0.7]), {"p": jnp.asarray([1.0, 0.5]),
                                                "q": jnp.asarray([-0.4, 0.2])})
    (out_a, tan_a), (out_b, tan_b) = (jax.jvp(h, (g, s), tangents) for h in (ours, plain))
    assert tree_max_abs_diff(out_a, out_b) < 1e-14 and tree_max_abs_diff(tan_a, tan_b) < 1e-13

    def loss(h):
        return lambda g_: jnp.sum(h(g_, s)[0]["p"] ** 2) + jnp.sum(h(g_, s)[1]["r"])

    np.testing.assert_allclose(jax.grad(loss(ours))(g), jax.grad(loss(plain))(g), rtol=1e-13)
    gs = jnp.stack([g, 1.1 * g])
    np.testing.assert_allclose(jax.vmap(jax.grad(loss(ours)))(gs),
                               jax.vmap(jax.grad(loss(plain)))(gs), rtol=1e-13)


def test_the_derivative_program_holds_one_copy_of_the_vector_field():
    """The gradient of one step traces the vector field once per stage scan, half as often as
    autodiff of the inline step (first stage + scan); the forward program holds two copies."""
    g = jnp.asarray([0.8, 1.3, 0.4])
    s = {"p": jnp.asarray([0.2, -1.1]), "q": jnp.asarray([0.5, 0.9])}

    def count(rk4, grad):
        f = lambda g_: jnp.sum(_nonlinear_step(rk4, g_, s, remat=True)[0]["p"])  # noqa: E731
        return primitives(jax.make_jaxpr(jax.grad(f) if grad else f)(g).jaxpr)["sin"]

    def rk4_inline(fun, t, x, dt, has_aux, remat):
        return sim._rk4_inline(jax.checkpoint(fun), t, x, dt)

    assert count(sim.rk4, grad=False) == count(rk4_inline, grad=False) == 2
    assert 2 * count(sim.rk4, grad=True) == count(rk4_inline, grad=True)


SMOOTH = dict(wind=False, dryden=False, failure=False, disc="tanh", horizon=2.0)


def test_checkpoint_levels_follow_the_budget_at_their_boundaries():
    """1000 steps of 100 B (each keeps 4 stage inputs and its carry: 500 000 B in all), 100
    blocks of 120 B (12 000 B): level 0 from 500 000 B of budget per flight, 1 from 12 000 B, 2
    below; and a batch's budget is the device's shared by its flights."""
    def level(budget):
        return sim.checkpoint_levels(budget, 1000, 100, 100, 120)

    assert [level(b) for b in (500_000, 499_999, 12_000, 11_999, 1)] == [0, 1, 1, 2, 2]
    cfg, _, _ = scenarios.scenario1()
    assert sim.batch_budget(cfg, 64).checkpoint_budget == sim.REVERSE_BUDGET // 64


def test_the_reverse_pass_is_the_same_at_every_checkpoint_level(monkeypatch):
    """value_and_grad of a fold-reduced loss over 4 flights of 0.5 s of scenario 3 (float64, as
    every test), their budget set by `batch_budget` from three device budgets: every step's stage
    inputs kept (level 0), one state per block (1), segments of blocks (2). The value and the
    gradient are the same to rounding; each level keeps less memory than the one before, and at
    level 0 the batch keeps no more than its budget (a state is 770 B here, so level 0 needs
    500 × 5 × 770 B ≈ 1.9 MB per flight, and one state per block about 38 kB)."""
    cfg, params, gains = scenarios.scenario3(horizon=0.5)
    keys = jax.random.split(jax.random.PRNGKey(1), 4)
    # level 1's 4 MB would hold one flight's stage inputs, not the four flights' (1 MB each)
    device_budgets = {0: 4 * 2_500_000, 1: 4 * 1_000_000, 2: 4 * 1_000}

    def loss(g):
        c = sim.batch_budget(cfg, keys.shape[0])
        update = lambda acc, smp: (acc + jnp.sum(smp["X"][:3] ** 2), None)  # noqa: E731
        fly = lambda k: sim.fold(c, params, g, k, update, jnp.zeros(()))[0]  # noqa: E731
        return jnp.mean(jax.vmap(fly)(keys))

    runs = {}
    for level, budget in device_budgets.items():
        monkeypatch.setattr(sim, "REVERSE_BUDGET", budget)
        runs[level] = jax.jit(jax.value_and_grad(loss)).lower(gains).compile()
    out = {level: exe(gains) for level, exe in runs.items()}
    for level in (1, 2):
        assert tree_allclose(out[level], out[0], rtol=1e-12, atol=1e-15), level
    temp = {level: exe.memory_analysis().temp_size_in_bytes for level, exe in runs.items()}
    assert device_budgets[0] >= temp[0] > 2 * temp[1] and temp[1] > temp[2], temp


def test_per_flight_gains_sum_their_cotangents_once_after_the_time_scans():
    """Gains closed over by vmapped flights have their cotangent summed over the batch inside
    the reverse time scans, at each use; `per_flight` copies, vmapped with the flights, are
    summed after them, with no reduction over the batch in any loop, and give the gradient of
    the flights differentiated one by one (scenario 1, 0.3 s, 11 flights, float64). The mean
    wind is off: the same on every flight, it adds a sum over the batch toward the plant's
    cotangent, which the gradient does not ask for and XLA drops."""
    cfg, params, gains = scenarios.scenario1(horizon=0.3, wind=False)
    keys = jax.random.split(jax.random.PRNGKey(2), 11)
    update = lambda acc, smp: (acc + jnp.sum(smp["X"][:3] ** 2), None)  # noqa: E731

    def fly(g, k):
        return sim.fold(cfg, params, g, k, update, jnp.zeros(()))[0]

    def shared(g):
        return jnp.mean(jax.vmap(lambda k: fly(g, k))(keys))

    def copied(g):
        return jnp.mean(jax.vmap(fly)(sim.per_flight(g, keys.shape[0]), keys))

    def batch_sums_in_loops(loss):
        jaxpr = jax.make_jaxpr(jax.grad(loss))(gains).jaxpr
        return sum(eqn.primitive.name == "reduce_sum" and in_loop and 0 in eqn.params["axes"]
                   and eqn.invars[0].aval.shape[0] == keys.shape[0]
                   for eqn, in_loop in equations(jaxpr))

    assert batch_sums_in_loops(shared) > 0 and batch_sums_in_loops(copied) == 0
    grad_one = jax.jit(jax.grad(fly))
    looped = jax.tree.map(lambda *g: sum(g) / len(g), *[grad_one(gains, k) for k in keys])
    assert tree_allclose(jax.jit(jax.grad(copied))(gains), looped, rtol=1e-10, atol=1e-14)


def test_rk4_converges_at_fourth_order_in_the_closed_loop():
    """Disturbance-free, smooth (tanh) flight, 2 s, logged every 40 ms at four step sizes."""
    dts = [4e-3, 2e-3, 1e-3, 5e-4]
    X = {}
    for dt in dts:
        log_every = int(round(0.04 / dt))
        cfg, params, gains = scenarios.scenario1(**SMOOTH, dt=dt, log_every=log_every)
        traj = simulate(cfg, params, gains, jax.random.PRNGKey(0))
        np.testing.assert_allclose(np.asarray(traj.t), 0.04 * np.arange(51), atol=1e-12)
        X[dt] = np.asarray(traj.X)
    assert np.ptp(X[5e-4][:, 0]) > 0.05  # the flight actually moves (toward x1d = 0.8 m)
    errs = np.array([np.abs(X[dt] - X[5e-4]).max() for dt in dts[:3]])
    order = np.polyfit(np.log(dts[:3]), np.log(errs), 1)[0]
    assert 3.5 < order < 4.5, (order, errs)


# ---------------------------------------------------------------- equilibrium


def test_closed_loop_hover_at_the_set_point_stays_put():
    """Set-point = initial state, no wind / failure / lag: nothing may move (to round-off).

    Same Config as one of the convergence runs above, so it reuses that compilation.
    """
    cfg, params, gains = scenarios.scenario1(**SMOOTH, dt=1e-3, log_every=40,
                                             x1d=np.array([0.0, 0.0]), x5d=np.array([10.0, 0.0]))
    traj = simulate(cfg, params, gains, jax.random.PRNGKey(0))
    X0 = np.zeros(12)
    X0[8] = 10.0
    np.testing.assert_allclose(np.asarray(traj.X), np.broadcast_to(X0, traj.X.shape), rtol=0,
                               atol=1e-9)
    np.testing.assert_allclose(np.asarray(traj.U),
                               np.broadcast_to([P.m * P.g, 0, 0, 0], traj.U.shape), atol=1e-9)
    np.testing.assert_allclose(np.asarray(traj.dhat), 0.0, atol=1e-9)
    np.testing.assert_allclose(np.asarray(traj.d), 0.0, atol=1e-9)
    assert not bool(traj.diverged)
    assert traj.t.shape == (cfg.n_log,) and float(traj.t[-1]) == pytest.approx(2.0)


# ---------------------------------------------------------------- batching and diagnostics

SEEDS = (0, 1, 2)


def test_simulate_batch_equals_single_runs():
    """Scenario 1 with Dryden turbulence: a batch over three keys equals three single flights.

    (Full 50 s, so the flights are shared with the paper-claims tests of test_scenarios.py.)
    """
    batch = batch_flights("scenario1", SEEDS)
    singles = [flight("scenario1", seed) for seed in SEEDS]
    stacked = jax.tree.map(lambda *xs: np.stack(xs), *singles)
    assert tree_allclose(batch, stacked, rtol=1e-10, atol=1e-12), tree_max_abs_diff(batch, stacked)
    assert batch.X.shape == (3, 5001, 12)
    # The seeds matter: different turbulence, hence different flights.
    assert np.abs(batch.wind[0] - batch.wind[1]).max() > 0.1


def test_logged_disturbance_is_drag_plus_failure_by_hand():
    """d of the Trajectory (eq 23) rebuilt from the logged state, inputs and wind: drag
    (eqs 15–16) + failure force resolved by eq 19 + failure moments eq 20 (λ = 0.6 from 30 s)."""
    tr = flight("scenario1", 0)
    t, X, U, vw, d, Uapp = tr.t, tr.X, tr.U, tr.wind, tr.d, tr.U_applied
    phi, th, psi = X[:, 4], X[:, 5], X[:, 9]
    sf, cf, st, ct, sp, cp = (np.sin(phi), np.cos(phi), np.sin(th), np.cos(th), np.sin(psi),
                              np.cos(psi))
    R = np.stack([np.stack([ct * cp, sf * st * cp - cf * sp, cf * st * cp + sf * sp], -1),
                  np.stack([ct * sp, sf * st * sp + cf * cp, cf * st * sp - sf * cp], -1),
                  np.stack([-st, sf * ct, cf * ct], -1)], -2)  # (N, 3, 3), eq 1
    rel = X[:, [2, 3, 10]] - vw
    F = -0.5 * P.rho * P.Cd * np.einsum("nij,j->ni", np.abs(R), P.Ab) * rel**2 * np.sign(rel)
    failed = t >= 30.0
    assert failed.any() and (~failed).any()
    Ubar = np.where(failed[:, None], U @ eq17_by_hand(0.6).T, U)
    du = Ubar - U
    expected = np.stack([F[:, 0] + R[:, 0, 2] * du[:, 0], F[:, 1] + R[:, 1, 2] * du[:, 0],
                         du[:, 1], du[:, 2], F[:, 2] + R[:, 2, 2] * du[:, 0], du[:, 3]], -1)
    np.testing.assert_allclose(d, expected, rtol=1e-9, atol=1e-10)
    np.testing.assert_allclose(Uapp, Ubar, rtol=1e-12, atol=1e-12)
    # the logged wind is the mean profile (eq 12) plus a Dryden gust of a few m/s
    ts = t[::50]
    gust = vw[::50] - np.stack([np.asarray(wind.mean_wind(ti, P)) for ti in ts])
    assert 0.3 < np.abs(gust).mean() < 5.0


@pytest.mark.slow
def test_simulate_batch_over_params_equals_single_runs():
    cfg, params, gains = scenarios.scenario1()
    masses = np.array([2.0, 2.25, 2.6])
    batched = params._replace(
        **{name: np.stack([np.asarray(getattr(params, name), dtype=float)] * 3)
           for name in params._fields})
    batched = batched._replace(m=masses)
    keys = jnp.stack([jax.random.PRNGKey(s) for s in SEEDS])
    out = jax.tree.map(np.asarray, simulate_batch(cfg, batched, gains, keys, batched_params=True))
    for i in range(3):
        single = flight("scenario1", SEEDS[i], m=float(masses[i]))
        one = jax.tree.map(lambda a, i=i: a[i], out)
        assert tree_allclose(one, single, rtol=1e-10, atol=1e-12), tree_max_abs_diff(one, single)
    assert np.abs(out.U[0, :, 0] - out.U[2, :, 0]).max() > 1.0  # the mass matters


# ---------------------------------------------------------------- the independent reference


def test_scenario2_matches_the_independent_reference_trajectory():
    ref = np.load(TRUTH)  # part of the repository: missing is a failure, never a skip
    traj = flight("scenario2", controller="paper")
    np.testing.assert_allclose(traj.t, ref["t"], rtol=0, atol=1e-9)
    assert not bool(traj.diverged)
    for name in ("X", "U", "d", "dhat"):
        got, want = getattr(traj, name), ref[name]
        assert got.shape == want.shape, name
        err = np.abs(got - want).max()
        assert err < 1e-12, f"{name}: max |error| {err:.3e}"  # float64 round-off (≈2e-13)


def test_model_mismatch_enters_the_lumped_disturbance():
    """With the controller's model at the nominal mass and the plant heavier, the logged d_z at
    t = 0 is m_model·(U1/m_plant − U1/m_model) (eq 23 with respect to the model), and passing the
    plant itself as the model changes nothing."""
    cfg, params, gains = scenarios.scenario1(horizon=0.5, wind=False, dryden=False, failure=False)
    heavy = params._replace(m=2.6)
    key = jax.random.PRNGKey(0)
    mismatch = simulate(cfg, heavy, gains, key, model_params=params)
    U1 = float(mismatch.U[0, 0])
    expect = params.m * (U1 / heavy.m - U1 / params.m)
    np.testing.assert_allclose(float(mismatch.d[0, 4]), expect, rtol=1e-12)
    same = simulate(cfg, heavy, gains, key, model_params=heavy)
    plain = simulate(cfg, heavy, gains, key)
    np.testing.assert_array_equal(np.asarray(same.X), np.asarray(plain.X))
    assert not np.allclose(np.asarray(mismatch.X), np.asarray(plain.X))


def test_a_frozen_flight_logs_eq23_at_the_safe_state_it_steps():
    """d (eq 23) and the rotor commands are computed once per sample from the sample's first
    stage. Rebuilt from the logged U and U_applied through the model's own functions (scenario 2
    has no wind), at X(t) while the flight lives and at X(0) once it has diverged and steps its
    safe initial state (scenario 2's baseline at L_d = 4 I diverges within 1–3 s)."""
    tr = flight("scenario2", controller="baseline", Ld=[4.0] * 6, horizon=4.0)
    held = np.all(tr.X == tr.X[-1], axis=1)  # the frozen state from its first sample on
    first = np.argmax(held)  # alive or not, depending on where in its block it diverged
    assert bool(tr.diverged) and 10 < held.sum() < len(tr.t) - 10 and held[first:].all()
    P2 = scenarios.scenario2()[1]
    for i in [*range(0, first, 7), *range(first + 1, len(tr.t), 7)]:
        X = jnp.asarray(tr.X[0] if held[i] else tr.X[i])
        Xdot = dynamics.plant(X, jnp.asarray(tr.U_applied[i]), jnp.zeros(3), P2)
        d = dynamics.Bd_pinv(Xdot - dynamics.f(X, jnp.asarray(tr.U[i]), P2), P2)
        np.testing.assert_allclose(tr.d[i], np.asarray(d), rtol=1e-9, atol=1e-12, err_msg=str(i))
        np.testing.assert_allclose(tr.rotor_cmd[i], np.asarray(faults.unmix(tr.U[i], P2)),
                                   rtol=1e-12)
