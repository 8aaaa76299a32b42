"""The lead on the DOB's estimate (`controller.dhat_lead`, docs/dhat_lead.md), against the
DOB's own first-order lag (eq 31), a hand-derived clip, and the closed loop; its gradient."""

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from dobjax import scenarios, simulate
from dobjax.controller import dhat_lead
from dobjax.params import paper_gains
from test_tuning import make_problem
from tuning import optimize

L = 4.0  # the paper's L_d
W = 20.0
R = 0.7  # ramp of the true disturbance [N/s]


def _ramp(tau, t_end=6.0, dt=1e-3):
    """d = R t, d̂ its first-order lag d̂' = L (d − d̂) (eq 31), the lead's q by its own rate,
    RK4 in float64. Returns (d at t_end, what the law reads at t_end)."""
    gains = paper_gains()._replace(dlead=np.full(6, tau), dlead_w=W, dlead_clip=1e3)

    def rate(t, s):
        dhat, q = s
        return jnp.stack([L * (R * t - dhat), dhat_lead(dhat, q, gains)[1]])

    def step(s, t):
        k1 = rate(t, s)
        k2 = rate(t + dt / 2, s + dt / 2 * k1)
        k3 = rate(t + dt / 2, s + dt / 2 * k2)
        k4 = rate(t + dt, s + dt * k3)
        return s + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4), None

    n = round(t_end / dt)
    s, _ = jax.lax.scan(step, jnp.zeros((2, 6)), dt * jnp.arange(n))
    return R * n * dt, np.asarray(dhat_lead(s[0], s[1], gains)[0])


def test_lead_of_one_over_ld_cancels_the_dob_lag_on_a_ramp():
    """On a ramp of slope R, eq (31) leaves d̂ behind d by R / L_d; the lead reads d̂ + τ × its
    slope once q has settled, so τ = 1 / L_d reads d itself, and τ = 0 leaves the lag."""
    d, read = _ramp(0.0)
    np.testing.assert_allclose(d - read, R / L, rtol=1e-8)
    d, read = _ramp(1.0 / L)
    np.testing.assert_allclose(read, d, atol=1e-8 * R)


def test_clip_bounds_the_kick_of_a_step():
    """q at rest at 0, d̂ stepped to D: unclipped the lead adds τ ω D; the clip caps it at ±c."""
    g = paper_gains()._replace(dlead=np.array([0.1, 0.1, 0.0, 0.1, 0.1, 0.1]), dlead_w=W,
                               dlead_clip=0.3)
    D = np.array([0.1, -0.5, 2.0, 0.0, 1.0, -1.0])
    read, dq = (np.asarray(x) for x in dhat_lead(D, np.zeros(6), g))
    np.testing.assert_allclose(read, D + np.array([0.2, -0.3, 0.0, 0.0, 0.3, -0.3]), atol=1e-15)
    np.testing.assert_allclose(dq, W * D, atol=1e-15)


@pytest.mark.slow
def test_lead_on_z_shrinks_the_altitude_error_of_the_gust_ramps():
    """Scenario 1 without turbulence, 10–27 s: the gust ramps (eq 12) ramp the vertical drag, and
    the altitude error there is the DOB's lag of it. With τ = 1 / L_d on z (unclipped), it falls
    more than 5× (the DOB estimate itself is unchanged to 1 %: the lead acts on the law only)."""
    cfg, params, gains = scenarios.scenario1(dryden=False, horizon=28.0)

    def fly(tau):
        g = gains._replace(dlead=np.array([0.0, 0.0, 0.0, 0.0, tau, 0.0]), dlead_clip=10.0)
        traj = simulate(cfg, params, g, jax.random.key(0))
        w = (np.asarray(traj.t) > 10.0) & (np.asarray(traj.t) < 27.0)
        ez = np.abs(np.asarray(traj.X)[w, 8] - params.x5d[0]).max()
        return ez, np.abs(np.asarray(traj.dhat - traj.d)[w, 4]).max()

    (ez0, lag0), (ez1, lag1) = fly(0.0), fly(1.0 / gains.Ld[4])
    assert ez1 < ez0 / 5
    assert abs(lag1 / lag0 - 1.0) < 0.01


def test_tuner_leaves_channels_at_zero_off_and_differentiates_the_others():
    """`--tune-dlead`: θ ↔ gains round trip keeps the τ = 0 channels at 0 (gradient exactly 0
    there), and the reverse-mode gradient of the others matches central differences."""
    cfg, cc, prob = make_problem()
    gains = paper_gains()._replace(dlead=np.array([0.2, 0.2, 0.0, 0.0, 0.2, 0.0]),
                                   dlead_clip=10.0)
    theta = optimize.to_theta(gains, tune_filters=False, tune_dlead=True)
    np.testing.assert_allclose(optimize.to_gains(theta, gains).dlead, gains.dlead, rtol=1e-15)
    _, grad = optimize.make_value_and_grad((cfg,), cc, gains, "reverse")(theta, (prob,))
    f = jax.jit(lambda th: optimize._loss(th, (prob,), (cfg,), cc, gains)[0])
    h = 1e-5
    fd = np.array([(f(theta | {"dlead": theta["dlead"].at[i].add(h)})
                    - f(theta | {"dlead": theta["dlead"].at[i].add(-h)})) / (2 * h)
                   for i in range(6)])
    g = np.asarray(grad["dlead"])
    assert np.all(g[[2, 3, 5]] == 0.0) and np.all(fd[[2, 3, 5]] == 0.0)
    assert np.all(np.abs(g[[0, 1, 4]]) > 0)
    np.testing.assert_allclose(g, fd, rtol=1e-4, atol=1e-6 * np.abs(fd).max())
