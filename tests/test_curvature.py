"""tuning.curvature: L-BFGS (strong-Wolfe search) and Levenberg–Marquardt inside the tuner's safeguard.

Convex and Rosenbrock least squares with known minimisers check that each method converges to the
minimum through `optimize.descent_step`; a short flight checks the residual form against
`cost.loss` (‖r‖² = the loss, J against central differences) and that each method lowers the
tuning loss; a resume from a checkpoint continues bit for bit.
"""

import dataclasses
import types

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from tuning import cost, curvature, optimize

# ----------------------------------------------------------------------------- test objectives
A = np.array([[3.0, 1.0, 0.0], [1.0, 2.0, 0.5], [0.0, 0.5, 1.0], [1.0, 0.0, 1.0]])
B = np.array([1.0, -2.0, 0.5, 3.0])
X_LSQ = np.linalg.lstsq(A, B, rcond=None)[0]  # minimiser of ‖A x − b‖²


@dataclasses.dataclass(frozen=True)
class Quadratic:
    """‖A x − b‖² over θ = {"x": (3,)}: convex, minimiser from the normal equations."""

    def residuals(self, theta, problems, base):
        return jnp.asarray(A) @ theta["x"] - jnp.asarray(B), jnp.zeros((), jnp.int32)

    def loss(self, theta, problems, base):
        r, n = self.residuals(theta, problems, base)
        return r @ r, dict(n_diverged=n, rel_margin=jnp.zeros(3))


@dataclasses.dataclass(frozen=True)
class Rosenbrock:
    """(10 (y − x²))² + (1 − x)²: minimum 0 at (1, 1), a curved, badly scaled valley."""

    def residuals(self, theta, problems, base):
        x, y = theta["x"][0], theta["x"][1]
        return jnp.stack([10.0 * (y - x**2), 1.0 - x]), jnp.zeros((), jnp.int32)

    loss = Quadratic.loss


def _run(method, theta, steps):
    tree = (theta, method.init(theta), theta)
    meta = dict(step=0, history=[], best=None, scale=1.0)
    for _ in range(steps):
        tree, meta = optimize.descent_step(tree, meta, method.vg, method.update, None)
        meta["step"] += 1
    return tree, meta


@pytest.mark.parametrize("name", curvature.METHODS)
def test_quadratic_converges_to_the_normal_equations(name):
    obj = Quadratic()
    method = {"lbfgs": curvature.lbfgs, "lm": curvature.lm}[name](obj, None, None)
    step = {"lbfgs": curvature._direction, "lm": curvature._lm_step}[name]
    compiled = step._cache_size()
    tree, meta = _run(method, {"x": jnp.zeros(3)}, 12)
    assert step._cache_size() - compiled <= 1  # the first state has the types the step returns
    np.testing.assert_allclose(tree[2]["x"], X_LSQ, atol=1e-6)
    f_min = float(np.sum((A @ X_LSQ - B) ** 2))
    assert meta["best"]["loss"] == pytest.approx(f_min, abs=1e-9)
    losses = [h["loss"] for h in meta["history"]]
    assert all(b <= a + 1e-12 for a, b in zip(losses, losses[1:]))  # monotone: no step refused
    assert all(h["accepted"] for h in meta["history"])


@pytest.mark.parametrize("name,steps", [("lbfgs", 45), ("lm", 45)])
def test_rosenbrock_reaches_its_minimum(name, steps):
    obj = Rosenbrock()
    method = {"lbfgs": curvature.lbfgs, "lm": curvature.lm}[name](obj, None, None)
    tree, meta = _run(method, {"x": jnp.array([-1.2, 1.0])}, steps)
    np.testing.assert_allclose(tree[2]["x"], [1.0, 1.0], atol=1e-4)
    assert meta["best"]["loss"] < 1e-8


def test_lm_on_linear_residuals_is_one_gauss_newton_step():
    """With μ → 0 and linear r, one step lands on the minimiser: (AᵀA) δ = −Aᵀ r."""
    method = curvature.lm(Quadratic(), None, None, mu0=1e-12, max_step=np.inf)
    theta = {"x": jnp.array([0.3, -0.2, 0.1])}
    state = method.init(theta)
    d, state = method.update({}, state, theta)
    np.testing.assert_allclose(theta["x"] + d["x"], X_LSQ, atol=1e-8)
    assert int(state.n_jac) == 1 and int(state.n_fwd) == 1
    r0 = A @ np.asarray(theta["x"]) - B  # linear residuals: J = A
    np.testing.assert_allclose(state.A, A.T @ A)
    np.testing.assert_allclose(state.g, A.T @ r0)
    assert float(state.f) == pytest.approx(float(r0 @ r0))


def test_lm_step_is_bounded_in_every_variable():
    """The Gauss–Newton step from 0 is X_LSQ (every component > 1 in size); bounded at 0.25,
    LM's first step is that step clipped to ±0.25 in each variable (it still descends), and
    the run still reaches the minimiser."""
    method = curvature.lm(Quadratic(), None, None, mu0=1e-12, max_step=0.25)
    d, _ = method.update({}, method.init({"x": jnp.zeros(3)}), {"x": jnp.zeros(3)})
    assert np.min(np.abs(X_LSQ)) > 1
    np.testing.assert_allclose(d["x"], 0.25 * np.sign(X_LSQ), rtol=1e-12)
    tree, _ = _run(method, {"x": jnp.zeros(3)}, 20)
    np.testing.assert_allclose(tree[2]["x"], X_LSQ, atol=1e-6)


def test_lbfgs_reuses_the_line_search_gradient():
    """After the first step, each step's gradient comes from the line search: the count of
    value_and_grads is the line-search count plus one (the very first point)."""
    method = curvature.lbfgs(Quadratic(), None, None)
    theta = {"x": jnp.zeros(3)}
    state = method.init(theta)
    total_ls = 0
    for _ in range(4):
        d, state = method.update({}, state, theta)
        total_ls += int(state.n_ls)
        theta = jax.tree.map(lambda a, b: a + b, theta, d)
    assert int(state.n_vg) == total_ls + 1
    # a point the safeguard moved (here: back to the start) is never given the stored gradient
    _, moved = method.update({}, state, {"x": jnp.zeros(3)})
    n_ls = int(moved.n_ls)
    assert int(moved.n_vg) == int(state.n_vg) + 1 + n_ls


def _line(f, df):
    return lambda a: (f(a), df(a), a)


@pytest.mark.parametrize("f, df, alpha, n", [
    (lambda a: (a - 2.0) ** 2, lambda a: 2.0 * (a - 2.0), 1.0, 1),     # the full step is Wolfe
    (lambda a: (a - 20.0) ** 2, lambda a: 2.0 * (a - 20.0), 2.0, 2),   # |φ'(2)| = 36 = c2 |φ'(0)|
    (lambda a: (a - 1.0) ** 2 if a <= 0.3 else np.inf,                  # +∞ past 0.3: halved from
     lambda a: 2.0 * (a - 1.0) if a <= 0.3 else np.nan, 0.25, 3),      # 1 (no cubic) to 0.25
])
def test_wolfe_search_by_hand(f, df, alpha, n):
    a, payload, evals = curvature.wolfe_search(_line(f, df), f(0.0), df(0.0))
    assert (a, payload, evals) == (alpha, alpha, n)


def test_wolfe_search_zooms_into_an_overshot_step_and_meets_both_conditions():
    """φ = (α − 0.01)²: the full step overshoots 100-fold; the zoom's cubic is exact on a
    quadratic but kept inside the bracket's middle 80 %, so it reaches 0.01 in three steps."""
    f, df = (lambda a: (a - 0.01) ** 2), (lambda a: 2.0 * (a - 0.01))
    a, _, evals = curvature.wolfe_search(_line(f, df), f(0.0), df(0.0))
    assert f(a) <= f(0.0) + 1e-4 * a * df(0.0) and abs(df(a)) <= 0.9 * abs(df(0.0))
    assert a == pytest.approx(0.01, rel=1e-12) and evals == 3  # 1 → 0.1 → 0.01


def test_cubic_step_bisects_where_the_cubic_has_no_minimiser():
    """Equal slopes on a straight line: the cubic's formula divides 0 by 0."""
    assert curvature._cubic_step((0.0, 0.0, -1.0), (1.0, -1.0, -1.0)) == 0.5
    assert curvature._cubic_step((0.0, 1.0, -2.0), (1.0, np.inf, np.nan)) == 0.5  # φ = +∞


def test_wolfe_search_never_steps_uphill():
    up = _line(lambda a: 1.0 + a, lambda a: 1.0)
    assert curvature.wolfe_search(up, 1.0, 1.0) == (0.0, None, 0)  # not a descent direction
    # a slope that lies (φ rises): every trial fails, and the search stays at α = 0
    assert curvature.wolfe_search(up, 1.0, -1.0, max_evals=5) == (0.0, None, 5)


def test_wolfe_search_without_a_wolfe_point_returns_the_lowest_point_it_saw():
    """φ = −α never flattens (|φ'| = 1 > c2): four trials 1, 2, 4, 8 all descend; 8 is lowest."""
    assert curvature.wolfe_search(_line(lambda a: -a, lambda a: -1.0), 0.0, -1.0,
                                  max_evals=4) == (8.0, 8.0, 4)


def test_lbfgs_evaluates_through_its_one_value_and_grad():
    """Every value_and_grad of an L-BFGS run, the line search's included, is a call of the
    given `vg` (the tuner's one compiled program): the calls equal the state's count."""
    calls = []

    def vg(theta, problems):
        calls.append(1)
        return curvature._value_and_grad(theta, problems, Quadratic(), None)
    method = curvature.lbfgs(Quadratic(), None, None, vg=vg)
    tree, _ = _run(method, {"x": jnp.zeros(3)}, 6)
    assert len(calls) == int(tree[1].n_vg) > 6


def test_lm_refused_step_raises_the_damping_and_reuses_the_jacobian():
    """Called again at the same θ (the safeguard refused the step), LM keeps J, multiplies μ by
    ν and returns the Marquardt step (AᵀA + μ diag AᵀA) δ = −Aᵀ(A θ − b) for that μ."""
    method = curvature.lm(Quadratic(), None, None, mu0=0.5, max_step=np.inf)
    theta = {"x": jnp.array([0.3, -0.2, 0.1])}
    _, s1 = method.update({}, method.init(theta), theta)
    d2, s2 = method.update({}, s1, theta)
    assert int(s2.n_jac) == int(s1.n_jac) == 1  # no new Jacobian
    mu2 = float(s1.mu) * float(s1.nu)
    AtA = A.T @ A
    r = A @ np.asarray(theta["x"]) - B
    want = np.linalg.solve(AtA + mu2 * np.diag(np.diag(AtA)), -A.T @ r)
    np.testing.assert_allclose(d2["x"], want, rtol=1e-10)


# ----------------------------------------------------------------------------- a short flight
@pytest.fixture(scope="module")
def flight():
    args = optimize.parse_args(["--horizon", "1.5", "--settle", "0.5", "--seeds", "2",
                                "--no-progress", "--w-tilt", "10", "--max-tilt", "0.5"])
    scen, cc, cfgs, problems, paper, base = optimize.setup(args)
    return args, cc, cfgs, problems, base


def _both(obj):
    """The residuals and the loss in one program: XLA compiles the flights once for both."""
    return lambda *a: (obj.residuals(*a), obj.loss(*a))


def test_residuals_square_to_the_loss_with_every_penalty_and_a_diverged_flight():
    """‖r‖² = cost.loss where every penalty is active (bounds in scenario 1; tilt, chattering and
    motor saturation in scenario 3, whose limits the tight flags below make bind) and some but
    not all flights diverge (k × e^1.2): the penalties are compared on the flights neither gain
    set lost, exactly as the loss does."""
    args = optimize.parse_args(["--horizon", "1.5", "--settle", "0.5", "--seeds", "3",
                                "--no-progress", "--scenario", "scenario1", "--scenario",
                                "scenario3", "--law", "sat", "--max-tilt", "0.5", "--max-chatter",
                                "0.5", "--max-saturation", "1e-3", "--safety", "0.9"])
    _, cc, cfgs, problems, _, base = optimize.setup(args)
    obj = curvature.Objective(tuple(cfgs), cc, optimize.to_gains)
    theta = optimize.to_theta(base, False)
    theta = dict(theta, k=theta["k"] + 1.2)
    (r, n_div), (val, aux) = jax.jit(_both(obj))(theta, problems, base)
    assert 0 < int(n_div) < 6 and int(n_div) == int(aux["n_diverged"])
    for k in ("pen_bound", "pen_tilt", "pen_chatter", "pen_saturation"):
        assert float(aux[k]) > 0, k
    assert float(r @ r) == pytest.approx(float(val), rel=1e-10)


@pytest.mark.slow  # compiles a 16-tangent jacfwd of the closed loop
def test_residuals_square_to_the_tuning_loss(flight):
    """‖r‖² = cost.loss with the tilt penalty active (limit 0.5°: every flight exceeds it), and
    the Jacobian of r matches central differences."""
    args, cc, cfgs, problems, base = flight
    obj = curvature.Objective(cfgs, cc, optimize.to_gains)
    theta = optimize.to_theta(base, False)
    theta = dict(theta, k=theta["k"] + 0.1 * jnp.arange(6.0))  # off the paper's point
    both = jax.jit(_both(obj))
    (r, _), (val, aux) = both(theta, problems, base)
    res = lambda *a: both(*a)[0]  # noqa: E731
    assert float(aux["pen_tilt"]) > 0
    assert float(r @ r) == pytest.approx(float(val), rel=1e-10)
    r, J, _ = curvature.jacobian_jit(obj, theta, problems, base)
    x, unravel = jax.flatten_util.ravel_pytree(theta)
    h = 1e-5
    for i in (0, 3, 7, 15):  # k1, k4, l2 (log), ε
        e = jnp.zeros_like(x).at[i].set(h)
        fd = (res(unravel(x + e), problems, base)[0]
              - res(unravel(x - e), problems, base)[0]) / (2 * h)
        np.testing.assert_allclose(J[:, i], fd, rtol=1e-5, atol=1e-7 * float(jnp.abs(J).max()))
    # one residual per logged sample: J sees every direction, not one per flight (2 here)
    assert np.linalg.matrix_rank(np.asarray(J)) == x.shape[0]
    f, A, g, _ = curvature.normal_equations(obj, theta, problems, base)
    np.testing.assert_allclose(A, J.T @ J, rtol=1e-12)
    np.testing.assert_allclose(g, J.T @ r, rtol=1e-12, atol=1e-14)
    assert float(f) == pytest.approx(float(r @ r), rel=1e-12)


@pytest.mark.slow
@pytest.mark.parametrize("name", curvature.METHODS)
def test_each_method_lowers_the_tuning_loss_and_resumes_bit_for_bit(flight, name, tmp_path):
    args, cc, cfgs, problems, base = flight
    run = types.SimpleNamespace(**dict(vars(args), optimizer=name, steps=2,
                                       out=str(tmp_path / "g.yaml"), checkpoint_every=1,
                                       resume=False))
    theta, meta, _ = optimize.tune(run, cfgs, cc, problems, base)
    losses = [h["loss"] for h in meta["history"]]
    assert meta["best"]["loss"] < losses[0]
    resumed = types.SimpleNamespace(**dict(vars(run), steps=3, resume=True))
    full = types.SimpleNamespace(**dict(vars(run), steps=3, out=str(tmp_path / "f.yaml")))
    a, _, _ = optimize.tune(resumed, cfgs, cc, problems, base)
    b, _, _ = optimize.tune(full, cfgs, cc, problems, base)
    for k in a:
        np.testing.assert_array_equal(np.asarray(a[k]), np.asarray(b[k]))


def test_flight_weights_reproduce_the_aggregate():
    J = jnp.array([0.5, 2.0, 1.0, 4.0, 0.1, 3.0, 0.2, 0.7])
    for objective in cost.OBJECTIVES:
        cc = cost.CostConfig(objective=objective, alpha=0.25)
        w = curvature.flight_weights(cc, J)
        # by hand: mean 11.5 / 8 = 1.4375, CVaR of the 2 worst (4, 3) = 3.5
        want = {"mean": 1.4375, "cvar": 3.5, "mean+cvar": 0.5 * (1.4375 + 3.5)}[objective]
        assert float(w @ J) == pytest.approx(want)
        assert float(cost.aggregate(cc, J)) == pytest.approx(want)
