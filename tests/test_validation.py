"""Bad inputs fail early: a one-line ValueError naming the field, raised before any compilation."""

import math
import re

import jax
import jax.numpy as jnp
import numpy as np
import pytest
from helpers import tree_allclose

from dobjax import scenarios, sim, simulate, simulate_batch
from dobjax.params import validate


@pytest.fixture
def no_compile(monkeypatch):
    """Make any attempt to trace/compile a flight fail loudly."""
    def boom(*args, **kwargs):
        raise AssertionError("a flight was compiled before the inputs were validated")

    monkeypatch.setattr(sim, "_rollout", boom)
    monkeypatch.setattr(sim, "_batched", boom)


def assert_one_line_naming(excinfo, field):
    msg = str(excinfo.value)
    assert "\n" not in msg.strip(), msg
    assert re.search(rf"\b{re.escape(field)}\b", msg), f"{field!r} not named in: {msg}"


def with_gain(name, index, value):
    cfg, params, gains = scenarios.scenario1(horizon=1.0)
    arr = np.array(getattr(gains, name), dtype=float)
    arr[index] = value
    return cfg, params, gains._replace(**{name: arr})


def with_param(name, value):
    cfg, params, gains = scenarios.scenario1(horizon=1.0)
    return cfg, params._replace(**{name: value}), gains


BAD = {
    "dt does not divide horizon": (lambda: scenarios.scenario1(dt=3e-3, horizon=1.0), "dt"),
    "log_every does not divide steps": (lambda: scenarios.scenario1(horizon=1.0, log_every=7),
                                        "log_every"),
    "zero checkpoint budget": (lambda: scenarios.scenario1(checkpoint_budget=0),
                               "checkpoint_budget"),
    "unknown disc": (lambda: scenarios.scenario1(disc="sign"), "disc"),
    "unknown controller": (lambda: scenarios.scenario1(controller="pid"), "controller"),
    "negative k": (lambda: with_gain("k", 1, -6.0), "k"),
    "zero Ld": (lambda: with_gain("Ld", 3, 0.0), "Ld"),
    "negative l": (lambda: with_gain("l", 0, -1.0), "l"),
    "negative filter gain": (lambda: with_gain("a", (2, 1), -16.0), "a"),
    "non-positive eps": (lambda: scenarios.scenario1(eps=0.0), "eps"),
    "wrong k shape": (lambda: scenarios.scenario1(k=[1.0, 6.0, 15.0, 20.0, 1.0]), "k"),
    "NaN mass": (lambda: with_param("m", math.nan), "m"),
    "NaN inertia": (lambda: with_param("I", np.array([41.3e-3, math.nan, 75.9e-3])), "I"),
    "inf set-point": (lambda: with_param("x1d", np.array([0.8, math.inf])), "x1d"),
    "negative mass": (lambda: with_param("m", -2.25), "m"),
    "NaN gain": (lambda: with_gain("k", 0, math.nan), "k"),
    "wrong set-point shape": (lambda: scenarios.scenario1(x1d=[0.8, 0.8, 1.0]), "x1d"),
    "non-numeric parameter": (lambda: scenarios.scenario1(m="heavy"), "m"),
    "NaN override": (lambda: scenarios.scenario1(W6=math.nan), "W6"),
}


@pytest.mark.parametrize("case", list(BAD), ids=list(BAD))
def test_simulate_rejects_bad_inputs_before_compiling(case, no_compile):
    make, field = BAD[case]
    cfg, params, gains = make()
    with pytest.raises(ValueError) as excinfo:
        simulate(cfg, params, gains, jax.random.PRNGKey(0))
    assert_one_line_naming(excinfo, field)
    with pytest.raises(ValueError) as excinfo:
        validate(cfg, params, gains)
    assert_one_line_naming(excinfo, field)


@pytest.mark.parametrize("case", ["dt does not divide horizon", "negative k", "NaN mass"])
def test_simulate_batch_rejects_bad_inputs_before_compiling(case, no_compile):
    make, field = BAD[case]
    cfg, params, gains = make()
    keys = jax.random.split(jax.random.PRNGKey(0), 2)
    with pytest.raises(ValueError) as excinfo:
        simulate_batch(cfg, params, gains, keys)
    assert_one_line_naming(excinfo, field)


def test_good_inputs_pass_validation():
    for cfg, params, gains in (scenarios.scenario1(), scenarios.scenario2(),
                               scenarios.scenario2("baseline"), scenarios.scenario1(l=[0, 0, 0])):
        assert validate(cfg, params, gains) is None


def test_unknown_scenario_name():
    with pytest.raises(ValueError) as excinfo:
        scenarios.get("nope")
    assert_one_line_naming(excinfo, "nope")


def test_unknown_override_keyword():
    with pytest.raises(ValueError) as excinfo:
        scenarios.scenario1(hoirzon=5.0)
    assert_one_line_naming(excinfo, "hoirzon")
    with pytest.raises(ValueError) as excinfo:
        scenarios.get("scenario2", controller="baseline", Ldd=[4.0] * 6)
    assert_one_line_naming(excinfo, "Ldd")


def test_unknown_scenario2_controller():
    with pytest.raises(ValueError) as excinfo:
        scenarios.scenario2(controller="pid")
    assert_one_line_naming(excinfo, "pid")


# ---------------------------------------------------------------- traced inputs
# Validation checks concrete values and only the shapes of traced ones, so the public entry points
# compose with jax.grad and jax.vmap.

GRAD_CASE = dict(horizon=0.5)


@pytest.mark.slow  # compiling the reverse pass of the closed loop takes most of a minute
def test_grad_of_simulate_matches_central_differences():
    """d x(T) / d gains by reverse mode through `simulate`, against central differences of
    `simulate` itself, along a random direction and along two single gains."""
    cfg, params, gains = scenarios.scenario1(**GRAD_CASE)
    key = jax.random.PRNGKey(3)
    gains = jax.tree.map(jnp.asarray, gains)

    def final_x(g):
        return simulate(cfg, params, g, key).X[-1, 0]

    grad = jax.grad(final_x)(gains)
    rng = np.random.default_rng(0)
    random = jax.tree.map(lambda x: jnp.asarray(rng.standard_normal(x.shape)) * x, gains)
    unit_k0 = jax.tree.map(jnp.zeros_like, gains)._replace(k=jnp.zeros(6).at[0].set(1.0))
    unit_l0 = jax.tree.map(jnp.zeros_like, gains)._replace(l=jnp.zeros(3).at[0].set(1.0))
    h = 1e-5
    for name, v in (("random", random), ("k1", unit_k0), ("l2", unit_l0)):
        ad = sum(float(jnp.vdot(a, b)) for a, b in zip(jax.tree.leaves(grad),
                                                        jax.tree.leaves(v), strict=True))
        step = [jax.tree.map(lambda x, y, s=s: x + s * h * y, gains, v) for s in (1, -1)]
        fd = (float(final_x(step[0])) - float(final_x(step[1]))) / (2 * h)
        assert ad != 0.0 and ad == pytest.approx(fd, rel=1e-6), name


def test_vmap_of_simulate_over_keys_equals_a_loop():
    cfg, params, gains = scenarios.scenario1(**GRAD_CASE)
    keys = jax.random.split(jax.random.PRNGKey(4), 3)
    batched = jax.vmap(lambda k: simulate(cfg, params, gains, k))(keys)
    for i in range(len(keys)):
        one = simulate(cfg, params, gains, keys[i])
        assert tree_allclose(jax.tree.map(lambda x, i=i: x[i], batched), one, rtol=1e-12,
                             atol=1e-12), i


def test_traced_gains_of_the_wrong_shape_are_still_rejected(no_compile):
    cfg, params, gains = scenarios.scenario1(horizon=1.0)
    bad = gains._replace(k=jnp.ones(5))
    with pytest.raises(ValueError) as excinfo:
        jax.grad(lambda g: simulate(cfg, params, g, jax.random.PRNGKey(0)).X[-1, 0])(bad)
    assert_one_line_naming(excinfo, "k")
