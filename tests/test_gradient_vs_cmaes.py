"""experiments.gradient_vs_cmaes (experiments.study): budget accounting, the race, the held-out
flights, and the smallest configuration end to end.

The race is checked on quadratic stand-ins (fast, known minimum); the problem and the end-to-end
run fly the real closed loop (scenario 1, 1.5 s, 2 flights).
"""

import itertools
import json
import types

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from experiments.study import budget, cli, problem, runners
from tuning import montecarlo

H, N_TRAIN, N_HELD = 1.5, 2, 3


def test_step_cost_charges_each_evaluation_at_its_price():
    rho = dict(vg=20.0, jac=30.0)
    F = 48.0  # 2 flights of 1.5 s, 16 scenarios' worth: any number
    assert budget.step_cost("adam", None, None, rho, F) == 20.0 * 48.0
    a = types.SimpleNamespace(n_vg=3, n_jac=0, n_fwd=0)
    b = types.SimpleNamespace(n_vg=5, n_jac=0, n_fwd=0)  # two value_and_grads (line search)
    assert budget.step_cost("lbfgs", a, b, rho, F) == 48.0 * (1 + 2 * 20.0)
    a = types.SimpleNamespace(n_jac=1, n_fwd=2)
    b = types.SimpleNamespace(n_jac=2, n_fwd=5)  # one Jacobian, three trial points
    assert budget.step_cost("lm", a, b, rho, F) == 48.0 * (1 + 3 + 30.0)


def test_measure_is_the_median_over_interleaved_calls():
    durations = iter([0.5, 10.0, 30.0, 0.4, 12.0, 28.0, 0.6, 11.0, 29.0])
    clock = [0.0]

    def fake():
        clock[0] += next(durations)

    out = budget.measure({"vg": fake, "jac": fake}, fake, reps=3, timer=lambda: clock[0])
    assert out["seconds"]["forward"] == pytest.approx([0.5, 0.4, 0.6])
    assert out["rho"]["vg"] == pytest.approx(11.0 / 0.5)
    assert out["rho"]["jac"] == pytest.approx(29.0 / 0.5)


def test_to_reach():
    cps = [dict(flight_s=0.0, wall_s=0.0, loss=1.0), dict(flight_s=10.0, wall_s=2.0, loss=0.5),
           dict(flight_s=20.0, wall_s=4.0, loss=0.4)]
    assert budget.to_reach(cps, 0.5) == (10.0, 2.0)
    assert budget.to_reach(cps, 0.45) == (20.0, 4.0)
    assert budget.to_reach(cps, 0.1) is None


# ----------------------------------------------------------------------------- the race
TARGET = np.array([0.3, -0.2, 0.5])


def _f(x):
    return float(np.sum((np.asarray(x) - TARGET) ** 2))


class Descent(runners.Run):
    """A stand-in gradient run: a fixed charge per step, steepest descent on the quadratic."""

    def __init__(self, name, charge, x0=np.zeros(3)):
        super().__init__(name, np.asarray(x0))
        self.x, self.next_cost = np.array(x0, dtype=float), charge

    def step(self, timer):
        t0 = timer()
        val = _f(self.x)
        if val < self.best_loss:
            self.best_loss, self.best_x = val, self.x.copy()
        self.x = self.x - 0.25 * 2 * (self.x - TARGET)
        self._record(self.next_cost, timer() - t0, val)


def _race(budget_total=60.0, eval_every=10.0):
    p = types.SimpleNamespace(x0=np.zeros(3), forward_flight_s=1.0)
    pop = lambda X: jnp.asarray([_f(x) for x in np.asarray(X)])  # noqa: E731
    runs = [Descent("gd", 5.0)] + [runners.CMARun(f"cma{s}", p, pop, _f, s, 0.3, 4)
                                   for s in (0, 1)]
    seen, order = [], []
    for r in runs:
        step = r.step

        def wrapped(timer, r=r, step=step):
            order.append((r.name, {q.name: (q.spent, q.next_cost) for q in runs}))
            step(timer)
        r.step = wrapped
    counter = itertools.count()

    def evaluate(x):
        seen.append(np.array(x))
        return dict(loss=_f(x))

    runners.race(runs, budget_total, evaluate, eval_every, timer=lambda: float(next(counter)))
    return runs, seen, order


def test_race_budget_interleaving_and_uncharged_evaluations():
    runs, seen, order = _race()
    gd, cma0, _ = runs
    for r in runs:
        assert 0 < r.spent <= 60.0
        assert r.spent + r.next_cost > 60.0  # stopped because the next step would not fit
        assert r.spent == pytest.approx(sum(t["charge"] for t in r.trace))
        best = [t["best_loss"] for t in r.trace]
        assert all(b1 <= b0 for b0, b1 in zip(best, best[1:]))
        assert r.checkpoints[0]["flight_s"] == 0.0 and r.checkpoints[0]["loss"] == _f(np.zeros(3))
        assert r.checkpoints[-1]["step"] == r.steps
        assert r.checkpoints[-1]["loss"] < r.checkpoints[0]["loss"]
        assert r.wall == r.steps  # the fake clock ticks once per timer call, twice per step
    assert gd.steps == 12  # 60 / 5
    assert cma0.trace[0]["charge"] == 1.0  # the start point: one forward pass
    assert all(t["charge"] == 4.0 for t in cma0.trace[1:])  # λ = 4 forward passes
    for name, state in order:  # the run that steps is one with the least budget spent
        fits = [s for s, nxt in state.values() if s + nxt <= 60.0]
        assert state[name][0] == min(fits)
    assert sum(np.array_equal(x, np.zeros(3)) for x in seen) == 1  # x0 evaluated once for all


def test_handoff_polishes_from_the_first_runs_best_point():
    """CMA-ES (λ = 4, 1 flight-s per point) while its next generation fits 20 flight-s, then
    steepest descent (5 per step) from CMA-ES's best point; the race's budget holds for the
    whole, and the incumbent only improves."""
    p = types.SimpleNamespace(x0=np.zeros(3), forward_flight_s=1.0)
    pop = lambda X: jnp.asarray([_f(x) for x in np.asarray(X)])  # noqa: E731
    starts = []

    def then(x):
        starts.append(np.array(x))
        return Descent("gd", 5.0, x)

    h = runners.HandoffRun("cma then gd", runners.CMARun("", p, pop, _f, 0, 0.3, 4), then, 20.0)
    runners.race([h], 60.0, lambda x: dict(loss=_f(x)), 10.0)
    stages = [t["stage"] for t in h.trace]
    n_first = stages.count("first")
    assert stages == ["first"] * n_first + ["then"] * (len(stages) - n_first)
    assert [t["charge"] for t in h.trace[:n_first]] == [1.0] + [4.0] * (n_first - 1)
    assert sum(t["charge"] for t in h.trace[:n_first]) <= 20.0 < \
        sum(t["charge"] for t in h.trace[:n_first]) + 4.0  # handed off when λ no longer fit
    assert all(t["charge"] == 5.0 for t in h.trace[n_first:])
    assert h.spent == pytest.approx(sum(t["charge"] for t in h.trace)) and h.spent <= 60.0
    np.testing.assert_array_equal(starts[0], h.first.best_x)  # polish starts at CMA's best
    best = [t["best_loss"] for t in h.trace]
    assert all(b1 <= b0 for b0, b1 in zip(best, best[1:]))
    assert h.best_loss < h.first.best_loss and h.done is False


def test_cma_runs_have_their_own_reproducible_streams():
    p = types.SimpleNamespace(x0=np.zeros(3), forward_flight_s=1.0)
    state = np.random.get_state()[1].copy()
    a, b, c = (runners.CMARun(n, p, None, None, s, 0.3, 4) for n, s in (("a", 3), ("b", 4),
                                                                         ("c", 3)))
    xs = {"a": [], "b": [], "c": []}
    for _ in range(3):
        for r in (a, b, c):
            X = np.asarray(r.es.ask())
            xs[r.name].append(X)
            r.es.tell(list(X), np.sum(X**2, axis=1).tolist())
    assert all(np.array_equal(x, y) for x, y in zip(xs["a"], xs["c"]))
    assert not np.allclose(xs["a"][0], xs["b"][0])
    assert np.array_equal(np.random.get_state()[1], state)


# ----------------------------------------------------------------------------- the problem
@pytest.fixture(scope="module")
def prob():
    args = problem.tuner_args(["scenario1"], H, 0.5, N_TRAIN, N_HELD, 0, tune_filters=False)
    return problem.make(args)


@pytest.mark.slow  # builds the problem: compiles the paper gains' reference flights
def test_heldout_flights_are_the_gates_and_disjoint_from_training(prob):
    cfg, nominal, spec, settle = prob.scen["scenario1"]
    for i in range(N_HELD):  # flight i of the sweep's seed scheme, as the gate flies it
        _, plant, key = montecarlo.flight_inputs(spec, 0, i, nominal)
        np.testing.assert_array_equal(jax.random.key_data(prob.held[0].keys[i]),
                                      jax.random.key_data(key))
        np.testing.assert_array_equal(prob.held[0].plants.m[i], plant.m)
    held = {tuple(np.ravel(jax.random.key_data(k))) for k in prob.held[0].keys}
    train = {tuple(np.ravel(jax.random.key_data(k))) for k in prob.train[0].keys}
    assert not held & train
    assert prob.n == 16 and prob.forward_flight_s == N_TRAIN * H


@pytest.mark.slow
def test_smallest_configuration_runs_end_to_end(tmp_path):
    out = tmp_path / "study"
    rc = cli.main(["--out", str(out), "--horizon", str(H), "--settle", "0.5", "--seeds", "2",
                   "--holdout", "2", "--sizes", "16", "--repeats", "1", "--sigma0", "0.3",
                   "--budget", "200", "--eval-every", "100", "--ratio-reps", "1",
                   "--methods", *cli.METHODS])
    assert rc == 0
    for name in ("table.md", "results.json", "heldout_cost.png"):
        assert (out / name).stat().st_size > 0
    doc = json.loads((out / "results.json").read_text())
    part = doc["parts"]["16 variables"]
    assert set(part["runs"]) == {"Adam (lr 0.05)", "L-BFGS", "Levenberg-Marquardt",
                                 "CMA-ES seed 0", "CMA-ES seed 0 then Adam",
                                 "Adam, fresh flights per step"}
    # fresh flights: after the first step, the best point and the paper's reference flown on them
    fixed, fresh = (part["runs"][n]["trace"] for n in ("Adam (lr 0.05)",
                                                       "Adam, fresh flights per step"))
    F = part["F"]
    assert fresh[0]["charge"] == fixed[0]["charge"] == pytest.approx(part["rho"]["vg"] * F)
    assert len(fresh) > 1 and all(t["charge"] == pytest.approx((part["rho"]["vg"] + 2) * F)
                                  for t in fresh[1:])
    paper = part["paper"]["loss"]
    for name, run in part["runs"].items():
        assert run["steps"] >= 1
        last = run["trace"][-1]
        assert last["flight_s"] - last["charge"] <= 200.0  # every step began within the budget
        if name not in ("L-BFGS", "Levenberg-Marquardt"):  # fixed prices: the budget holds
            assert run["flight_s"] <= 200.0  # (a line search, or a new LM Jacobian after a
            # refused step that reused the old one, costs more than the step before it)
        assert run["checkpoints"][0]["loss"] == paper  # every run starts at the paper's gains
        assert run["checkpoints"][-1]["train_loss"] == run["trace"][-1]["best_loss"]
        if name != "Adam, fresh flights per step":  # on fixed flights the best never worsens;
            # resampled, it is judged again on each step's flights, not on the first step's
            assert run["checkpoints"][-1]["train_loss"] <= run["trace"][0]["loss"]
    assert part["rho"]["vg"] > 1 and part["rho"]["jac"] > 1
    assert "Levenberg-Marquardt" in (out / "table.md").read_text()
