"""Tuning: gradients vs finite differences, no NaN in the tuning box, resume, the cost parts."""

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from dobjax import scenarios
from dobjax.sim import Trajectory
from tuning import constraints, cost, optimize
from tuning.gains_io import load_gains

HORIZON = 1.5  # longer than constraints.T_SKIP, so the bound-condition path is exercised


@pytest.fixture(scope="module")
def problem():
    """Exactly what `python -m tuning.optimize --horizon 1.5 --seeds 2 --tune-filters` builds, so
    the resume test below reuses the compiled gradient."""
    cfg, params, gains = scenarios.get("scenario1", horizon=HORIZON, dt=1e-3, disc="tanh")
    cc = cost.CostConfig()
    keys = optimize.seed_keys(0, 0, 2)
    theta = optimize.to_theta(gains, tune_filters=True)
    return cfg, cc, params, gains, keys, theta


def _fd_gradient(problem, h=1e-5):
    cfg, cc, params, gains, keys, theta = problem
    f = jax.jit(lambda th: cost.loss(cfg, cc, params, optimize.to_gains(th, gains), keys)[0])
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
    cfg, cc, params, gains, keys, theta = problem
    (val, aux), grad = optimize.make_value_and_grad(cfg, cc, params, gains, mode)(theta, keys)
    assert np.isfinite(float(val))
    assert _rel_err(grad, fd_grad) < 1e-5
    # every decision variable matters and each component agrees, not just the norm
    for name in theta:
        np.testing.assert_allclose(grad[name], fd_grad[name], rtol=1e-4,
                                   atol=1e-6 * np.abs(fd_grad[name]).max())


def test_no_nan_gradient_in_tuning_box(problem):
    """100 random gain draws, log-uniform within ×/÷ 3 of the paper's (ε in [0.1, 1], L_d in
    [1, 40]): the reverse-mode gradient is finite for each."""
    cfg, cc, params, gains, keys, theta = problem
    rng = np.random.default_rng(0)
    n = 100
    draws = {name: np.asarray(v) + rng.uniform(-np.log(3), np.log(3), (n,) + v.shape)
             for name, v in theta.items()}
    draws["Ld"] = jnp.asarray(rng.uniform(np.log(1.0), np.log(40.0), (n, 6)))
    draws["eps"] = jnp.asarray(rng.uniform(np.log(0.1), np.log(1.0), n))
    grad_of = jax.value_and_grad(optimize._loss, has_aux=True)
    all_draws = jax.jit(jax.vmap(lambda th: grad_of(th, keys[:1], cfg, cc, params, gains)))
    (val, aux), grad = all_draws(draws)
    assert np.all(np.isfinite(val))
    for name, g in grad.items():
        bad = ~np.all(np.isfinite(np.asarray(g).reshape(n, -1)), axis=1)
        assert not bad.any(), f"NaN gradient w.r.t. {name} at draws {np.flatnonzero(bad)}"


def _argv(out, steps, *extra):
    return ["--horizon", str(HORIZON), "--seeds", "2", "--holdout", "2", "--steps", str(steps),
            "--tune-filters", "--checkpoint-every", "2", "--out", str(out), "--no-progress",
            *extra]


def test_resume_after_interruption_gives_same_gains(tmp_path, monkeypatch, problem):
    straight = optimize.main(_argv(tmp_path / "a.yaml", 4))

    real_save = optimize.save_checkpoint

    def save_then_die(*args, **kwargs):
        real_save(*args, **kwargs)
        raise KeyboardInterrupt  # killed right after the checkpoint at step 2

    monkeypatch.setattr(optimize, "save_checkpoint", save_then_die)
    with pytest.raises(KeyboardInterrupt):
        optimize.main(_argv(tmp_path / "b.yaml", 4))
    assert not (tmp_path / "b.yaml").exists()
    monkeypatch.setattr(optimize, "save_checkpoint", real_save)
    resumed = optimize.main(_argv(tmp_path / "b.yaml", 4, "--resume"))

    a, b = load_gains(tmp_path / "a.yaml"), load_gains(tmp_path / "b.yaml")
    for name in a._fields:
        np.testing.assert_array_equal(np.asarray(getattr(a, name)), np.asarray(getattr(b, name)))
    assert [h["loss"] for h in straight["history"]] == [h["loss"] for h in resumed["history"]]
    assert not np.array_equal(a.k, scenarios.scenario1()[2].k)  # it did move


def test_resume_refuses_a_different_run(tmp_path, problem):
    optimize.main(_argv(tmp_path / "a.yaml", 2))
    with pytest.raises(ValueError, match="different run.*lr"):
        optimize.main(_argv(tmp_path / "a.yaml", 4, "--resume", "--lr", "0.5"))


def test_cvar_is_mean_of_worst_fraction():
    J = jnp.array([1.0, 4.0, 2.0, 3.0, 0.5, 0.25, 8.0, 0.0])
    assert float(cost.aggregate(cost.CostConfig(objective="cvar", alpha=0.25), J)) == 6.0
    assert float(cost.aggregate(cost.CostConfig(objective="mean"), J)) == pytest.approx(18.75 / 8)


def test_flight_cost_caps_smoothly_and_counts_divergence():
    cc = cost.CostConfig(cap=10.0)
    stats = cost._stats0(jnp.float64)._replace(n=jnp.array(4.0), sse_pos=jnp.array(4.0 * 50.0))
    assert float(cost.flight_cost(cc, stats, jnp.array(False))) == pytest.approx(10 * np.tanh(5))
    assert float(cost.flight_cost(cc, stats, jnp.array(True))) == 10.0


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
    rel = 1e-3
    smooth = _online_smooth_margins(_hand_traj(), gains, params, rel)
    assert np.all(smooth <= got) and np.all(got - smooth < rel * gains.l * np.log(12) + 1e-9)


def _online_smooth_margins(traj, gains, params, rel):
    """The tuner's log-sum-exp margins: each sample through `cost._update`, flights combined."""
    cc = cost.CostConfig(rel_temperature=rel)
    tau = cost._temperature(cc, gains)
    update = cost._update(cc, params, tau)
    X = jnp.zeros(12)
    flights = []
    for f in range(traj.d.shape[0]):
        acc = cost._stats0(jnp.float64)
        for i in range(traj.d.shape[1]):
            smp = dict(t=traj.t[f, i], X=X, U=jnp.zeros(4), d=traj.d[f, i], dhat=traj.dhat[f, i])
            acc, _ = update(acc, smp)
        flights.append(acc)
    stats = jax.tree.map(lambda *leaves: jnp.stack(leaves), *flights)
    return np.asarray(gains.l - cost.smooth_dob_bounds(stats, tau))


def test_diverging_flights_are_counted_not_nan():
    """The baseline at L_d = 4 diverges in scenario 2 (paper §4): the loss stays finite (l = 0
    there: no bound-condition penalty, and no 0/0 in its log-sum-exp)."""
    cfg, params, gains = scenarios.scenario2("baseline", Ld=[4.0] * 6, horizon=4.0, disc="tanh")
    cc = cost.CostConfig()
    keys = optimize.seed_keys(0, 0, 2)
    val, aux = jax.jit(cost.loss, static_argnums=(0, 1))(cfg, cc, params, gains, keys)
    assert np.isfinite(float(val)) and int(aux["n_diverged"]) == 2
    assert float(aux["objective"]) == cc.cap and float(aux["penalty"]) == 0.0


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
