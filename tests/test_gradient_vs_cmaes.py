"""experiments.gradient_vs_cmaes: budget accounting, the race, and the vmapped population loss.

The race is checked on a quadratic stand-in for the simulator (fast, known minimum); only the
population loss flies the real closed loop (scenario 1, 0.5 s, 2 seeds, 3 members).
"""

import itertools

import jax
import jax.numpy as jnp
import numpy as np
import pytest
from jax.flatten_util import ravel_pytree

from dobjax import paper_gains
from experiments import gradient_vs_cmaes as gc
from tuning import cost, optimize

H, N_TRAIN, N_HELD = 0.5, 2, 3


@pytest.fixture(scope="module")
def problem():
    return gc.make_problem(H, N_TRAIN, N_HELD, seed=0)


def test_flight_second_arithmetic():
    assert gc.forward_flight_s(8, 10.0) == 80.0
    assert gc.forward_flight_s(12 * 8, 10.0) == 960.0  # a CMA-ES generation, λ = 12
    assert gc.gradient_flight_s(25.0, 8, 10.0) == 2000.0  # ρ · seeds · horizon


def test_measure_ratio_is_median_over_interleaved_calls():
    # vg calls take 10, 12, 11 s, forward calls 0.5, 0.4, 0.6 s on a fake clock
    durations = iter([10.0, 0.5, 12.0, 0.4, 11.0, 0.6])
    clock = [0.0]

    def timer():
        return clock[0]

    def fake(*_):
        clock[0] += next(durations)
        return jnp.zeros(())

    out = gc.measure_ratio(fake, fake, None, None, reps=3, timer=timer)
    assert out["value_and_grad_s"] == pytest.approx([10.0, 12.0, 11.0])
    assert out["forward_s"] == pytest.approx([0.5, 0.4, 0.6])
    assert out["ratio"] == pytest.approx(11.0 / 0.5)


def test_problem_shares_seed_sets_and_paper_start(problem):
    assert np.array_equal(problem.train, optimize.seed_keys(0, 0, N_TRAIN))
    assert np.array_equal(problem.held, optimize.seed_keys(0, N_TRAIN, N_HELD))
    train = {tuple(k) for k in np.asarray(problem.train)}
    assert not train & {tuple(k) for k in np.asarray(problem.held)}
    theta = problem.unravel(jnp.asarray(problem.x0))
    assert set(theta) == {"k", "l", "Ld", "eps"} and problem.x0.shape == (16,)
    paper = problem.base
    for name in ("k", "l", "Ld", "eps"):
        np.testing.assert_allclose(np.exp(theta[name]), getattr(paper, name), rtol=1e-6)
    np.testing.assert_allclose(paper.k, [1.0, 6.0, 15.0, 20.0, 1.0, 2.0])  # Table 4
    assert paper.eps == 0.3


class Recorder:
    """Quadratic stand-ins for the simulator's loss, recording every call's point and keys."""

    def __init__(self, problem):
        self.target = jnp.asarray(problem.x0) + 0.3
        self.calls = []  # (fn name, x (16,), keys)
        self.evaluated = []

    def _f(self, x):
        return jnp.sum((x - self.target) ** 2)

    def value_and_grad(self, theta, keys):
        x, unravel = ravel_pytree(theta)
        self.calls.append(("vg", np.asarray(x), np.asarray(keys)))
        val, g = jax.value_and_grad(self._f)(x)
        return (val, {}), unravel(g)

    def loss(self, theta, keys):
        x = ravel_pytree(theta)[0]
        self.calls.append(("loss", np.asarray(x), np.asarray(keys)))
        return self._f(x)

    def population(self, X, keys):
        self.calls.append(("population", np.asarray(X), np.asarray(keys)))
        return jax.vmap(self._f)(X)

    def evaluate(self, x):
        self.evaluated.append(np.array(x))
        return dict(loss=float(self._f(jnp.asarray(x))))

    def fns(self):
        return gc.Fns(self.value_and_grad, self.loss, self.population, None)


def _race(problem, budget=60.0, eval_every=10.0):
    rec = Recorder(problem)
    fns = rec.fns()
    ratio = 5.0
    step_cost = gc.gradient_flight_s(ratio, N_TRAIN, H)  # 5 flight-s
    runs = [gc.AdamRun("adam", fns, problem, step_cost, lr=0.05)]
    runs += [gc.CMARun(f"cma{s}", fns, problem, s, sigma0=0.3, popsize=4) for s in (0, 1)]
    spent_before = []
    orig = [r.step for r in runs]
    for r, step in zip(runs, orig, strict=True):
        def wrapped(timer, r=r, step=step):
            spent_before.append((r.name, {q.name: (q.spent, q.next_cost) for q in runs}))
            step(timer)
        r.step = wrapped
    counter = itertools.count()
    gc.race(runs, budget, rec.evaluate, eval_every, timer=lambda: float(next(counter)))
    return rec, runs, budget, spent_before


def test_both_methods_start_from_the_paper_gains_and_see_the_same_keys(problem):
    rec, runs, _, _ = _race(problem)
    firsts = {}
    for name, x, keys in rec.calls:
        np.testing.assert_array_equal(keys, np.asarray(problem.train))  # identical data
        firsts.setdefault(name, x)
        if name == "loss":  # CMA-ES's step 0, one per CMA-ES run: the paper's gains
            np.testing.assert_array_equal(x, problem.x0)
    assert sum(name == "loss" for name, _, _ in rec.calls) == 2
    np.testing.assert_array_equal(firsts["vg"], problem.x0)  # Adam's first gradient
    for r in runs:  # the first held-out checkpoint is the paper's gains, for every run
        assert r.checkpoints[0]["flight_s"] == 0.0
        assert r.checkpoints[0]["loss"] == runs[0].checkpoints[0]["loss"]
    assert runs[1].trace[0]["loss"] == pytest.approx(float(rec._f(jnp.asarray(problem.x0))))


def test_race_budget_interleaving_and_uncharged_evaluations(problem):
    rec, runs, budget, spent_before = _race(problem)
    adam, cma0, cma1 = runs
    for r in runs:
        assert 0 < r.spent <= budget
        assert r.spent + r.next_cost > budget  # stopped because the next step would not fit
        costs = np.diff([0.0] + [t["flight_s"] for t in r.trace])
        assert r.spent == pytest.approx(costs.sum())  # evaluations add nothing
        best = [t["best_loss"] for t in r.trace]
        assert all(b1 <= b0 for b0, b1 in zip(best, best[1:], strict=False))
        assert r.wall == r.steps  # the fake clock ticks once per timer call, twice per step
        assert r.checkpoints[-1]["step"] == r.steps
        assert r.checkpoints[-1]["loss"] < r.checkpoints[0]["loss"]  # both improve the quadratic
    assert adam.steps == int(budget // adam.next_cost)
    assert cma0.trace[0]["flight_s"] == gc.forward_flight_s(N_TRAIN, H)  # the x0 evaluation
    assert np.allclose(np.diff([t["flight_s"] for t in cma0.trace]),
                       gc.forward_flight_s(4 * N_TRAIN, H))
    for name, state in spent_before:  # the run that steps is one with the least budget spent
        fits = [s for s, nxt in state.values() if s + nxt <= budget]
        assert state[name][0] == min(fits)
    # one held-out evaluation per distinct incumbent: x0 once for all three runs
    n_x0 = sum(np.array_equal(x, problem.x0) for x in rec.evaluated)
    assert n_x0 == 1


def test_cma_runs_have_their_own_reproducible_streams(problem):
    fns = Recorder(problem).fns()
    state = np.random.get_state()[1].copy()
    a, b, c = (gc.CMARun(n, fns, problem, s, popsize=4) for n, s in (("a", 3), ("b", 4), ("c", 3)))
    xs = {"a": [], "b": [], "c": []}
    for _ in range(3):  # interleaved: a, b, c, a, b, c, ...
        for r in (a, b, c):
            X = np.asarray(r.es.ask())
            xs[r.name].append(X)
            r.es.tell(list(X), np.sum(X**2, axis=1).tolist())
    assert all(np.array_equal(x, y) for x, y in zip(xs["a"], xs["c"], strict=True))
    assert not np.allclose(xs["a"][0], xs["b"][0])
    assert np.array_equal(np.random.get_state()[1], state)  # global numpy state untouched


def test_heldout_penalty_matches_the_training_penalty_on_exact_maxima():
    cc = cost.CostConfig()
    l_gains = np.array([1.0, 20.0, 2.0])
    margins = np.array([0.5, 1.0, 0.05])  # relative 0.5, 0.05, 0.025: two below δ = 0.1
    ev = dict(rms=np.array([0.1, 0.2]), rms_late=np.array([0.1, 0.2]), e_max=np.zeros(6),
              margins=margins, diverged=np.array([False, False]), J=np.array([0.2, 0.4]))
    s = gc.heldout_summary(cc, l_gains, ev)
    smax = jnp.asarray(l_gains - margins)
    pen, r = cost.bound_penalty(cc, paper_gains()._replace(l=jnp.asarray(l_gains)), smax)
    assert s["penalty"] == pytest.approx(float(pen))
    np.testing.assert_allclose(s["rel_margins"], r)
    assert s["loss"] == pytest.approx(0.3 + float(pen))


def test_to_reach():
    cps = [dict(flight_s=0.0, wall_s=0.0, loss=1.0), dict(flight_s=10.0, wall_s=2.0, loss=0.5),
           dict(flight_s=20.0, wall_s=4.0, loss=0.4)]
    assert gc.to_reach(cps, 0.5) == (10.0, 2.0)
    assert gc.to_reach(cps, 0.45) == (20.0, 4.0)
    assert gc.to_reach(cps, 0.1) is None


def test_break_even_ratio():
    adam = gc.Run("adam", np.zeros(1), steps=4)
    adam.checkpoints = [dict(flight_s=0.0, wall_s=0.0, step=0, loss=1.0),
                        dict(flight_s=80.0, wall_s=8.0, step=3, loss=0.5),  # reached at step 3
                        dict(flight_s=99.0, wall_s=9.0, step=4, loss=0.5)]
    cma = gc.Run("cma", np.zeros(1))
    cma.checkpoints = [dict(flight_s=0.0, wall_s=0.0, loss=1.0),
                       dict(flight_s=48.0, wall_s=2.0, loss=0.6),
                       dict(flight_s=96.0, wall_s=4.0, loss=0.45)]
    # CMA-ES needs 96 flight-s for 0.5; Adam's 3 steps over 2 seeds of 3 s would cost 3·2·3·ρ
    assert gc.break_even_ratio(adam, cma, n_seeds=2, horizon=3.0) == pytest.approx(96.0 / 18.0)
    cma.checkpoints = cma.checkpoints[:2]
    assert gc.break_even_ratio(adam, cma, n_seeds=2, horizon=3.0) is None


def test_population_equals_per_member_loss(problem):
    fns = gc.make_fns(problem)
    rng = np.random.default_rng(0)
    steps = np.concatenate([np.zeros((1, 16)), 0.2 * rng.standard_normal((2, 16))])
    X = problem.x0[None, :] + steps
    got = np.asarray(fns.population(jnp.asarray(X), problem.train))
    one = jax.jit(optimize._loss, static_argnums=(2, 3))
    want = [float(one(problem.unravel(jnp.asarray(x)), problem.train, problem.cfg, problem.cc,
                      problem.params, problem.base)[0]) for x in X]
    np.testing.assert_allclose(got, want, rtol=1e-10)
    assert len(set(np.round(got, 12))) == 3  # the members really differ
