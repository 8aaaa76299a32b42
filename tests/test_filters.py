"""Command filters H_i(s) = a_i0 / (s² + a_i1 s + a_i0) against closed-form step responses."""

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from dobjax.filters import Filter, at_rest, filter_rate
from dobjax.params import paper_gains

DT = 1e-3


def integrate(a, u, t_end, y0=None):
    """RK4 of filter_rate under a constant input u; returns t (n+1,), y, dy (n+1, ..., 2)."""
    a, u = jnp.asarray(a, dtype=float), jnp.asarray(u, dtype=float)
    s0 = at_rest(jnp.zeros_like(u) if y0 is None else jnp.asarray(y0, dtype=float))

    def step(s, _):
        def f(s):
            return filter_rate(s, u, a)

        def add(s, k, h):
            return Filter(s.y + h * k.y, s.dy + h * k.dy)

        k1 = f(s)
        k2 = f(add(s, k1, DT / 2))
        k3 = f(add(s, k2, DT / 2))
        k4 = f(add(s, k3, DT))
        s = Filter(s.y + DT / 6 * (k1.y + 2 * k2.y + 2 * k3.y + k4.y),
                   s.dy + DT / 6 * (k1.dy + 2 * k2.dy + 2 * k3.dy + k4.dy))
        return s, s

    n = int(round(t_end / DT))
    _, traj = jax.lax.scan(step, s0, None, length=n)
    y = np.concatenate([np.asarray(s0.y)[None], np.asarray(traj.y)])
    dy = np.concatenate([np.asarray(s0.dy)[None], np.asarray(traj.dy)])
    return DT * np.arange(n + 1), y, dy


def step_critical(t, w):
    """Unit step of w²/(s+w)²: y = 1 − (1 + w t) e^(−w t), ẏ = w² t e^(−w t)."""
    return 1 - (1 + w * t) * np.exp(-w * t), w**2 * t * np.exp(-w * t)


def step_underdamped(t, w, zeta):
    wd = w * np.sqrt(1 - zeta**2)
    e = np.exp(-zeta * w * t)
    y = 1 - e * (np.cos(wd * t) + zeta / np.sqrt(1 - zeta**2) * np.sin(wd * t))
    return y, w / np.sqrt(1 - zeta**2) * e * np.sin(wd * t)


def step_overdamped(t, p1, p2):
    """Unit step of p1 p2 / ((s+p1)(s+p2))."""
    y = 1 - (p2 * np.exp(-p1 * t) - p1 * np.exp(-p2 * t)) / (p2 - p1)
    return y, p1 * p2 / (p2 - p1) * (np.exp(-p1 * t) - np.exp(-p2 * t))


CHECK_TIMES = (0.05, 0.2, 0.5, 1.0, 2.0)


def at_times(t, arr):
    idx = [int(round(tc / DT)) for tc in CHECK_TIMES]
    return t[idx], arr[idx]


def test_critically_damped_step_matches_closed_form():
    # a0 = 25, a1 = 10: 1 − (1 + 5t) e^(−5t)
    t, y, dy = integrate([25.0, 10.0], [1.0, -3.0], 2.0)
    tc, yc = at_times(t, y)
    _, dyc = at_times(t, dy)
    y_ref, dy_ref = step_critical(tc, 5.0)
    np.testing.assert_allclose(yc, np.outer(y_ref, [1.0, -3.0]), atol=1e-9)
    np.testing.assert_allclose(dyc, np.outer(dy_ref, [1.0, -3.0]), atol=1e-9)


def test_underdamped_step_matches_closed_form():
    # a0 = 25, a1 = 6: ω = 5, ζ = 0.6 — overshoots to 1 + e^(−ζπ/√(1−ζ²)) = 1.0948
    t, y, dy = integrate([25.0, 6.0], [2.0, 0.5], 2.0)
    tc, yc = at_times(t, y)
    _, dyc = at_times(t, dy)
    y_ref, dy_ref = step_underdamped(tc, 5.0, 0.6)
    np.testing.assert_allclose(yc, np.outer(y_ref, [2.0, 0.5]), atol=1e-9)
    np.testing.assert_allclose(dyc, np.outer(dy_ref, [2.0, 0.5]), atol=1e-9)
    assert y[:, 0].max() / 2.0 == pytest.approx(1 + np.exp(-0.6 * np.pi / 0.8), abs=1e-6)


def test_overdamped_step_matches_closed_form():
    # a0 = 4, a1 = 5: poles 1 and 4
    t, y, dy = integrate([4.0, 5.0], [1.0, 1.0], 2.0)
    tc, yc = at_times(t, y)
    _, dyc = at_times(t, dy)
    y_ref, dy_ref = step_overdamped(tc, 1.0, 4.0)
    np.testing.assert_allclose(yc[:, 0], y_ref, atol=1e-9)
    np.testing.assert_allclose(dyc[:, 0], dy_ref, atol=1e-9)


def test_table4_filter_stack_steps_and_dc_gain():
    """All six filters of Table 4 at once (a (6, 2)), each with its own step amplitude.

    Table 4's filters are all critically damped (a1 = 2√a0), so each follows step_critical with
    ω = √a0; after 20 s even H1 (ω = 1) has settled: unity DC gain, zero rate.
    """
    a = np.asarray(paper_gains().a)
    assert np.allclose(a[:, 1], 2 * np.sqrt(a[:, 0]))  # the premise, from Table 4
    amp = np.array([[0.8, -0.8], [1.0, 2.0], [-0.5, 0.25], [3.0, -1.0], [10.5, 0.52], [0.1, -0.2]])
    t, y, dy = integrate(a, amp, 20.0)
    for i in range(6):
        w = np.sqrt(a[i, 0])
        tc, yc = at_times(t, y[:, i])
        _, dyc = at_times(t, dy[:, i])
        y_ref, dy_ref = step_critical(tc, w)
        np.testing.assert_allclose(yc, np.outer(y_ref, amp[i]), atol=1e-8, err_msg=f"H{i + 1}")
        np.testing.assert_allclose(dyc, np.outer(dy_ref, amp[i]), atol=1e-7, err_msg=f"H{i + 1}")
    np.testing.assert_allclose(y[-1], amp, rtol=1e-6, atol=1e-9)  # unity DC gain
    np.testing.assert_allclose(dy[-1], 0.0, atol=1e-6)


def test_dy_is_the_derivative_of_y():
    """The rate state is the time derivative of the output (finite differences of y)."""
    t, y, dy = integrate([64.0, 16.0], [1.0, -1.0], 1.0)
    fd = (-y[4:] + 8 * y[3:-1] - 8 * y[1:-3] + y[:-4]) / (12 * DT)  # 5-point stencil, O(dt⁴)
    np.testing.assert_allclose(fd, dy[2:-2], atol=1e-7 * np.abs(dy).max())


def test_at_rest_is_an_equilibrium_and_rate_is_second_order_ode():
    a = jnp.asarray([25.0, 10.0])
    s = at_rest(jnp.asarray([0.3, -2.0]))
    rate = filter_rate(s, jnp.asarray([0.3, -2.0]), a)
    np.testing.assert_allclose(np.asarray(rate.y), 0.0, atol=0)
    np.testing.assert_allclose(np.asarray(rate.dy), 0.0, atol=0)
    # ÿ = a0 (u − y) − a1 ẏ, typed from H(s) = a0 / (s² + a1 s + a0)
    s = Filter(jnp.asarray([0.3, -2.0]), jnp.asarray([1.5, 0.5]))
    rate = filter_rate(s, jnp.asarray([1.0, 1.0]), a)
    np.testing.assert_allclose(np.asarray(rate.y), [1.5, 0.5])
    np.testing.assert_allclose(np.asarray(rate.dy), [25 * 0.7 - 10 * 1.5, 25 * 3.0 - 10 * 0.5])
