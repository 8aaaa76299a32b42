"""Tuning: gradients vs finite differences, no NaN in the tuning box, resume, the cost parts."""

import math

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from dobjax import metrics, scenarios
from dobjax.params import paper_gains
from dobjax.sim import Trajectory
from tuning import constraints, cost, gate, optimize, training, uncertainty

HORIZON = 1.5  # longer than metrics.T_SKIP, so the bound-condition path is exercised
SETTLE = 0.5  # late window and failure onset (drawn in [0.5, 1.2] s) inside the flight
LOSS = jax.jit(cost.loss, static_argnums=(0, 1))  # one compile per problem shape, not per call
SPEC = uncertainty.active(uncertainty.load_spec(uncertainty.DEFAULT_SPEC),
                          scenarios.scenario1()[0])[0]


def make_problem(name="scenario1", seeds=2, law="tanh", **overrides):
    """A robust training problem of `seeds` drawn plants, as `python -m tuning.optimize` builds."""
    cfg, nominal, spec, settle = training.scenario_spec(
        name, dict(uncertainty.load_spec(uncertainty.DEFAULT_SPEC)), HORIZON, 1e-3, SETTLE,
        overrides, law)
    cc = cost.CostConfig()
    prob = training.problem(cfg, cc, nominal, spec, settle, 0, seeds, paper_gains())
    return cfg, cc, prob


@pytest.fixture(scope="module")
def problem():
    """Exactly what `python -m tuning.optimize --horizon 1.5 --settle 0.5 --seeds 2
    --tune-filters --tune-lead --tune-cross` builds, the gradient tests below differentiate."""
    cfg, cc, prob = make_problem()
    gains = paper_gains()
    theta = optimize.to_theta(gains, tune_filters=True, tune_lead=True, tune_cross=True)
    return (cfg,), cc, (prob,), gains, theta


@pytest.fixture(scope="module")
def field_problem():
    """Scenario 3's training problem of 2 flights (motor limits, sensor noise, 250 Hz control)."""
    return make_problem("scenario3")


def _fd_gradient(problem, h=1e-5):
    cfgs, cc, probs, gains, theta = problem
    f = jax.jit(lambda th: cost.loss(cfgs, cc, probs, optimize.to_gains(th, gains))[0])
    fd = {}
    for name, v in theta.items():
        g = np.zeros(v.shape)
        for idx in np.ndindex(v.shape):
            up = theta | {name: v.at[idx].add(h)}
            dn = theta | {name: v.at[idx].add(-h)}
            g[idx] = (f(up) - f(dn)) / (2 * h)
        fd[name] = g
    return fd


@pytest.fixture(scope="module")
def fd_grad(problem):
    return _fd_gradient(problem)


def _rel_err(a, b):
    a = np.concatenate([np.ravel(a[k]) for k in sorted(a)])
    b = np.concatenate([np.ravel(b[k]) for k in sorted(b)])
    return np.linalg.norm(a - b) / np.linalg.norm(b)


@pytest.mark.parametrize("mode", ["reverse", "forward"])
def test_gradient_matches_central_differences(problem, fd_grad, mode):
    cfgs, cc, probs, gains, theta = problem
    (val, aux), grad = optimize.make_value_and_grad(cfgs, cc, gains, mode)(theta, probs)
    assert np.isfinite(float(val))
    assert _rel_err(grad, fd_grad) < 1e-5
    # every decision variable matters and each component agrees, not just the norm
    for name in theta:
        np.testing.assert_allclose(grad[name], fd_grad[name], rtol=1e-4,
                                   atol=1e-6 * np.abs(fd_grad[name]).max())


def test_sat_law_gradient_matches_central_differences(field_problem):
    """`--law sat`: the loss through sat(z/ε) is piecewise smooth (a kink wherever |z| crosses ε),
    and its reverse-mode gradient agrees with central differences, 16 variables, scenario 3. There
    sensor noise drives z past ε, so the two laws fly differently: the paper's gains chatter more
    in U3 with sat than with tanh on every flight."""
    cfg, cc, prob = make_problem("scenario3", law="sat")
    assert cfg.disc == "sat"
    gains = paper_gains()
    theta = optimize.to_theta(gains, tune_filters=False)
    sat = ((cfg,), cc, (prob,), gains, theta)
    _, grad = optimize.make_value_and_grad(sat[0], cc, gains, "reverse")(theta, (prob,))
    assert _rel_err(grad, _fd_gradient(sat)) < 1e-4
    tanh_ref = field_problem[2].ref
    assert np.all(prob.ref.chatter[:, 1] > 1.05 * tanh_ref.chatter[:, 1])


def test_no_nan_gradient_in_tuning_box(problem):
    """32 random gain draws, log-uniform within ×/÷ 3 of the paper's (ε in [0.1, 1], L_d in
    [1, 40]): the tuner's reverse-mode gradient is finite for each (the program compiled once,
    as for the central-difference check above)."""
    cfgs, cc, probs, gains, theta = problem
    rng = np.random.default_rng(0)
    n = 32
    draws = {name: np.asarray(v) + rng.uniform(-np.log(3), np.log(3), (n,) + v.shape)
             for name, v in theta.items()}
    draws["Ld"] = rng.uniform(np.log(1.0), np.log(40.0), (n, 6))
    draws["eps"] = rng.uniform(np.log(0.1), np.log(1.0), n)
    vg = optimize.make_value_and_grad(cfgs, cc, gains, "reverse")
    for i in range(n):
        (val, _), grad = vg({name: jnp.asarray(v[i]) for name, v in draws.items()}, probs)
        assert np.isfinite(float(val)), f"loss not finite at draw {i}"
        for name, g in grad.items():
            assert np.all(np.isfinite(np.asarray(g))), f"NaN gradient w.r.t. {name} at draw {i}"


def test_cvar_is_mean_of_worst_fraction():
    J = jnp.array([1.0, 4.0, 2.0, 3.0, 0.5, 0.25, 8.0, 0.0])
    assert float(cost.aggregate(cost.CostConfig(objective="cvar", alpha=0.25), J)) == 6.0
    assert float(cost.aggregate(cost.CostConfig(objective="mean"), J)) == pytest.approx(18.75 / 8)
    both = cost.aggregate(cost.CostConfig(objective="mean+cvar", alpha=0.25), J)
    assert float(both) == pytest.approx(0.5 * (6.0 + 18.75 / 8))


def test_raw_cost_is_the_late_mean_square_error():
    """n_late = 4 samples of ‖e‖² summing to 8 m² and e_ψ² summing to 2 rad²: J = 2 + w_ψ·0.5."""
    stats = metrics.init(jnp.float64)._replace(
        n=jnp.array(10.0), n_late=jnp.array(4.0), sq_late=jnp.array([8.0, 5.0, 3.0, 2.0]))
    assert float(cost.raw_cost(cost.CostConfig(w_psi=3.0), stats)) == pytest.approx(2 + 1.5)


def _samples(n=50, seed=0):
    """Hand-made samples: tilt, rotor commands and DOB errors known in advance."""
    rng = np.random.default_rng(seed)
    t = np.arange(n) * 0.1
    X = np.zeros((n, 12))
    X[:, 4] = 0.3 * np.sin(t)  # roll
    X[:, 5] = rng.uniform(-0.2, 0.2, n)  # pitch
    X[:, 9] = np.pi + 0.1  # heading just past π: the error must wrap
    U = rng.normal(0, 0.1, (n, 4))
    rotor = rng.uniform(-1.0, 13.0, (n, 4))
    return [dict(t=jnp.asarray(t[i]), X=jnp.asarray(X[i]), U=jnp.asarray(U[i]),
                 d=jnp.asarray(rng.normal(0, 0.1, 6)), dhat=jnp.zeros(6),
                 rotor_cmd=jnp.asarray(rotor[i])) for i in range(n)], X, U, rotor


def _reduce(smps, sm, settle=1.0, gains=None):
    p = scenarios.scenario1()[1]._replace(thrust_max=11.0)
    update = metrics.make_update(p, p, gains or paper_gains(), sm, settle, 0.1)
    acc = metrics.init(jnp.float64)
    for smp in smps:
        acc, _ = update(acc, smp)
    return acc


@pytest.mark.parametrize("scale", [1.0, 1e-2, 1e-4])
def test_smooth_constraint_figures_tend_to_the_exact_ones(scale):
    """Smooth max tilt ≥ exact, within τ log N, → exact as τ → 0; smooth saturated fraction →
    the counted fraction as the sigmoid width → 0; both exact ones computed here by hand."""
    smps, X, U, rotor = _samples()
    sm = metrics.Smoothing(tilt_tau=0.01 * scale, sat_width=0.5 * scale)
    acc = _reduce(smps, sm)
    tilt = np.abs(X[:, 4:6]).max()
    got = float(metrics.smooth_tilt(acc, sm))
    assert tilt <= got <= tilt + sm.tilt_tau * np.log(len(smps)) + 1e-12
    assert float(acc.tilt) == tilt
    sat = np.mean(np.any((rotor > 11.0) | (rotor < 0.0), axis=1))
    assert float(acc.n_sat / acc.n) == sat
    smooth_sat = float(metrics.smooth_saturation(acc))
    tol = {1.0: 0.2, 1e-2: 0.02, 1e-4: 1e-3}[scale]
    assert abs(smooth_sat - sat) < tol
    # the chattering figure: total variation of U2..U4 per second, by hand
    ex = metrics.exact(acc, paper_gains(), 0.1)
    tv = np.abs(np.diff(U[:, 1:], axis=0)).sum(axis=0) / (0.1 * (len(smps) - 1))
    np.testing.assert_allclose([ex["chatter_U2"], ex["chatter_U3"], ex["chatter_U4"]], tv,
                               rtol=1e-12)
    # the heading error wraps: desired 30°, actual π + 0.1 → 30° − 180° − 5.7°
    want = math.degrees(abs(math.remainder(math.radians(30) - np.pi - 0.1, 2 * np.pi)))
    assert float(ex["rms_psi_deg"]) == pytest.approx(want, rel=1e-9)


def _hand_traj():
    """Two flights, three samples; |d − d̂| chosen by hand."""
    t = jnp.array([0.0, 1.0, 2.0])
    e = np.zeros((2, 3, 6))
    e[0, 0] = 100.0  # before T_SKIP: must not count
    e[0, 1] = [0.9, -0.3, 0.01, 0.0, 1.0, 0.0]
    e[1, 2] = [0.1, 1.8, 0.0, -0.02, 0.0, 0.05]
    d = jnp.asarray(e)
    z = jnp.zeros_like(d)
    return Trajectory(t=jnp.stack([t, t]), X=None, U=None, U_applied=None, d=d, dhat=z, wind=None,
                      X_measured=None, rotor_cmd=None, diverged=None)


def test_bound_margins_by_hand():
    cfg, params, gains = scenarios.scenario1()
    m, (Ix, Iy, Iz) = params.m, params.I
    expect = gains.l - np.array([1.8 / m, max(0.01 / Ix, 0.02 / Iy), max(1.0 / m, 0.05 / Iz)])
    got = constraints.bound_margins(_hand_traj(), gains, params)
    np.testing.assert_allclose(got, expect, rtol=1e-12)
    for rel in (1e-3, 1e-6):
        smooth = _online_smooth_margins(_hand_traj(), gains, params, rel)
        assert np.all(smooth <= got) and np.all(got - smooth < rel * gains.l * np.log(12) + 1e-9)


def _online_smooth_margins(traj, gains, params, rel):
    """The tuner's log-sum-exp margins: each sample through `metrics.make_update`, flights
    combined by `metrics.smooth_bounds`."""
    sm = metrics.Smoothing(bound_rel=rel)
    update = metrics.make_update(params, params, gains, sm, 0.0, 1.0)
    X = jnp.zeros(12)
    flights = []
    for f in range(traj.d.shape[0]):
        acc = metrics.init(jnp.float64)
        for i in range(traj.d.shape[1]):
            smp = dict(t=traj.t[f, i], X=X, U=jnp.zeros(4), d=traj.d[f, i], dhat=traj.dhat[f, i])
            acc, _ = update(acc, smp)
        flights.append(acc)
    stats = jax.tree.map(lambda *leaves: jnp.stack(leaves), *flights)
    return np.asarray(gains.l - metrics.smooth_bounds(stats, gains, sm))


def test_diverging_flights_are_counted_not_nan():
    """The baseline at L_d = 4 diverges in scenario 2 (paper §4): the loss stays finite (l = 0
    there: no bound-condition penalty, and no 0/0 in its log-sum-exp)."""
    cfg, nominal, _ = scenarios.scenario2("baseline", Ld=[4.0] * 6, horizon=4.0, disc="tanh")
    gains = scenarios.baseline_gains()._replace(Ld=np.full(6, 4.0))
    cc = cost.CostConfig()
    prob = training.problem(cfg, cc, nominal, (), 0.0, 0, 2, gains)  # every reference flight
    val, aux = LOSS((cfg,), cc, (prob,), gains)
    assert np.isfinite(float(val)) and int(aux["n_diverged"]) == 2
    assert float(aux["objective"]) == cc.cap and float(aux["pen_bound"]) == 0.0


def _fake_vg(losses):
    """A value_and_grad stand-in returning the given losses in turn, gradient 1 everywhere."""
    calls = iter(losses)

    def vg(theta, keys):
        val = next(calls)
        aux = dict(objective=val, penalty=0.0, rel_margin=jnp.zeros(3),
                   n_diverged=jnp.asarray(0 if np.isfinite(val) else 2))
        return (jnp.asarray(val), aux), jax.tree.map(jnp.ones_like, theta)

    return vg


def test_descent_step_backs_off_from_a_worse_point():
    """Loss 1 → step; 0.5 → best, step; 5 (worse by > 10 %) → back to the best θ, half step; NaN
    → back again, quarter step. The best θ is the one that scored 0.5."""
    import optax

    opt = optax.sgd(0.1)
    theta = {"k": jnp.zeros(2)}
    tree = (theta, opt.init(theta), theta)
    meta = dict(step=0, history=[], best=None, scale=1.0)
    vg = _fake_vg([1.0, 0.5, 5.0, float("nan")])
    seen = []
    for _ in range(4):
        seen.append(np.asarray(tree[0]["k"]).copy())
        tree, meta = optimize.descent_step(tree, meta, vg, opt.update, None)
    assert [h["accepted"] for h in meta["history"]] == [True, True, False, False]
    np.testing.assert_allclose(seen, [[0, 0], [-0.1, -0.1], [-0.2, -0.2], [-0.1, -0.1]])
    np.testing.assert_allclose(tree[2]["k"], [-0.1, -0.1])  # best point
    np.testing.assert_allclose(tree[0]["k"], [-0.1, -0.1])  # restarted from it
    assert meta["scale"] == 0.25 and meta["best"]["loss"] == 0.5


def test_descent_step_regrows_the_step_after_new_best_points():
    """grow = 2^¼: refused (scale ½), then three new best points (× 2^¼ each), one accepted but
    not best (no growth), then new bests up to the cap of 1. With grow = 1 the halving stays."""
    import optax

    opt = optax.sgd(0.1)
    losses = [1.0, 2.0, 0.9, 0.8, 0.7, 0.75, 0.6, 0.5, 0.4]
    g = 2 ** 0.25
    for grow, scales in ((g, [1, 1, 0.5, 0.5 * g, 0.5 * g**2, 0.5 * g**3, 0.5 * g**3, 1, 1]),
                         (1.0, [1, 1] + [0.5] * 7)):
        theta = {"k": jnp.zeros(1)}
        tree = (theta, opt.init(theta), theta)
        meta = dict(step=0, history=[], best=None, scale=1.0)
        vg = _fake_vg(losses)
        for _ in losses:
            tree, meta = optimize.descent_step(tree, meta, vg, opt.update, None, grow)
        assert [h["scale"] for h in meta["history"]] == pytest.approx(scales)


def test_descent_step_compares_log_losses_by_difference():
    """A loss that is a mean of logs (`--combine log`) may be near 0 or negative: a step is
    refused when the loss rises by more than log 1.1 (10 % on the objectives' geometric mean),
    not by 10 % of itself. 0.01 → 0.05 is accepted there and refused on a plain loss; −1 → −0.95
    is accepted, −0.95 → −0.5 refused."""
    import optax

    opt = optax.sgd(0.1)
    for log_loss, losses, accepted in ((True, [0.01, 0.05, -1.0, -0.95, -0.5],
                                        [True, True, True, True, False]),
                                       (False, [0.01, 0.05], [True, False])):
        theta = {"k": jnp.zeros(1)}
        tree = (theta, opt.init(theta), theta)
        meta = dict(step=0, history=[], best=None, scale=1.0)
        vg = _fake_vg(losses)
        for _ in losses:
            tree, meta = optimize.descent_step(tree, meta, vg, opt.update, None, 1.0, log_loss)
        assert [h["accepted"] for h in meta["history"]] == accepted


def test_log_combine_counts_each_scenario_by_its_ratio(problem):
    """Two problems, the second the first with the paper's reference J divided by c = 50, so
    that its objective is c times the first's (the cap raised out of the way). Combined by their
    log, the loss is the two-copies loss + log(c) / 2 and its gradient is the same: a scenario
    counts by its ratio, whatever its scale. Combined by their mean, the second one's gradient
    dominates (c + 1) / 2 times the two-copies one."""
    cfgs, _, (prob,), gains, _ = problem
    theta = optimize.to_theta(gains, tune_filters=False, tune_lead=False, tune_cross=False)
    c = 50.0
    scaled = prob._replace(ref=prob.ref._replace(J=prob.ref.J / c))
    out = {}
    for combine in ("log", "mean"):
        cc = cost.CostConfig(cap=1e6, combine=combine)
        vg = jax.jit(jax.value_and_grad(
            lambda th, ps: cost.loss(cfgs * 2, cc, ps, optimize.to_gains(th, gains))[0]))
        out[combine] = [vg(theta, ps) for ps in ((prob, prob), (prob, scaled))]
    (same, g_same), (mixed, g_mixed) = out["log"]
    assert float(mixed - same) == pytest.approx(math.log(c) / 2, rel=1e-4)
    for name in theta:
        np.testing.assert_allclose(g_mixed[name], g_same[name], rtol=1e-3, atol=1e-7)
    (_, g_same), (_, g_mixed) = out["mean"]
    np.testing.assert_allclose(g_mixed["k"], (c + 1) / 2 * g_same["k"], rtol=1e-3)


def test_bound_conditions_are_not_penalised_under_sensor_noise(field_problem):
    """With l far below the DOB error every bound condition fails: scenario 1 pays the penalty
    w · Σ (δ − r_j)² with r_j ≈ 1 − max‖h e‖ / l_j ≪ 0; scenario 3 (sensor noise) pays none, and
    its gate has no bounds check, while scenario 1's has one."""
    gains = paper_gains()._replace(l=np.full(3, 1e-3))
    pens = {}
    for name in ("scenario1", "scenario3"):
        cfg, cc, prob = make_problem(name) if name == "scenario1" else field_problem
        aux = LOSS((cfg,), cc, (prob,), gains)[1]
        pens[name] = float(aux["pen_bound"])
        assert cost.bounds_apply(cfg) == (name == "scenario1")
    assert pens["scenario1"] > 1e3 and pens["scenario3"] == 0.0
    f = dict(flights=4, diverged=0, tilt_deg=dict(max=1.0), bounds_hold=0.5)
    pair = dict(flights=4, paper=dict(chatter=[1.0] * 3, sat_frac=0.0, max_tilt_deg=1.0),
                tuned=dict(chatter=[1.0] * 3, sat_frac=0.0, max_tilt_deg=1.0),
                tilted=dict(limit_deg=25.0, paper=0, tuned=0, only_paper=0, only_tuned=0))
    report = {"sat": {"paper": f, "tuned": f, "paired": pair}}
    names = [[c[0] for c in gate.checks(report, scenarios.get(n)[0], 2, 0.02)]
             for n in ("scenario1", "scenario3")]
    assert "bounds" in names[0] and "bounds" not in names[1]


def test_relative_penalties_compare_the_flights_neither_gain_set_lost(field_problem):
    """A flight the paper's gains lost (ref.ok False) drops out of the chattering and saturation
    comparison: whatever the paper's figures on it, the penalty equals that of the problem made of
    the other flight alone."""
    cfg, _, prob = field_problem
    cc = cost.CostConfig(max_chatter=0.5, max_saturation=1e-6)
    ref = prob.ref._replace(ok=jnp.array([True, False]),
                            chatter=prob.ref.chatter.at[1].mul(100.0),
                            saturation=prob.ref.saturation.at[1].set(0.9))
    cut = jax.tree.map(lambda a: a[:1], (prob.plants, prob.keys, prob.ref._replace(J=None)))
    alone = prob._replace(plants=cut[0], keys=cut[1], ref=cut[2]._replace(J=prob.ref.J))
    gains = paper_gains()._replace(k=paper_gains().k * 1.2)
    pen = [LOSS((cfg,), cc, (p,), gains)[1] for p in (prob._replace(ref=ref), alone)]
    for k in ("pen_chatter", "pen_saturation"):
        assert float(pen[0][k]) == pytest.approx(float(pen[1][k]), rel=1e-5)
    assert float(pen[0]["pen_chatter"]) > 0.1


def test_saturation_penalty_aims_below_the_gates_limit(field_problem):
    """Gains that saturate the rotors more than the paper's on scenario 3: the penalty with margin m
    is that of a limit (1 − m) × max_saturation without one, and larger than without the margin."""
    cfg, _, prob = field_problem
    gains = paper_gains()._replace(k=paper_gains().k * 3.0)

    def pen(max_sat, margin):
        cc = cost.CostConfig(max_saturation=max_sat, saturation_margin=margin)
        return float(LOSS((cfg,), cc, (prob,), gains)[1]["pen_saturation"])

    with_margin = pen(0.02, 0.5)
    assert with_margin == pytest.approx(pen(0.01, 0.0), rel=1e-6)
    assert with_margin > pen(0.02, 0.0) and with_margin > 0


def test_chatter_penalty_aims_below_the_gates_limit(problem):
    """At the paper's gains each chattering ratio is 1. With max_chatter 1 the gate's limit is met
    exactly; the training penalty aims at (1 − m) × 1 and so costs w · 3 · (1/(1 − m) − 1)²."""
    cfgs, _, probs, gains, _ = problem
    for margin in (0.0, 0.2):
        cc = cost.CostConfig(max_chatter=1.0, chatter_margin=margin, w_chatter=10.0)
        aux = LOSS(cfgs, cc, probs, gains)[1]
        assert float(aux["pen_chatter"]) == pytest.approx(10.0 * 3 * (1 / (1 - margin) - 1) ** 2,
                                                           rel=1e-5, abs=1e-9)
