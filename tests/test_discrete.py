"""Discrete-time control: U held on the control period and `control_delay` periods late, the
controller's own states one RK4 step per period (4th order in the period), the flight converging
to the continuous one at first order (the hold), and bad rates / delays refused before compiling."""

import functools

import jax
import numpy as np
import pytest
from test_validation import assert_one_line_naming, no_compile  # noqa: F401  (fixture)

from dobjax import scenarios, simulate

KEY = jax.random.PRNGKey(0)


def test_U_is_held_on_the_period_and_starts_with_the_first_command():
    """Scenario 3 (250 Hz = 4 steps, one sample of delay, noise), logged at every 1 ms step."""
    cfg, params, gains = scenarios.scenario3(horizon=0.2, log_every=1)
    assert (cfg.control_every, cfg.control_delay) == (4, 1)
    traj = jax.tree.map(np.asarray, simulate(cfg, params, gains, KEY))
    k = np.arange(1, len(traj.t))
    moves = np.any(traj.U[1:] != traj.U[:-1], axis=1)
    sees = np.any(traj.X_measured[1:] != traj.X_measured[:-1], axis=1)
    assert not moves[k % 4 != 0].any() and not sees[k % 4 != 0].any()
    assert sees[k % 4 == 0].all()  # a fresh, noisy measurement every period
    # one period of delay: periods 0 and 1 both apply U_0; from then on U moves every period
    assert not moves[:7].any() and moves[(k % 4 == 0) & (k >= 8)].all()


# A plant that cannot move (mass and inertia 1e30, next to no gravity), flown with the nominal
# model: the measurement stays X0, so the controller's command sequence is the same for every
# delay and every rate, and only how it is sampled, integrated and delayed differs.
FROZEN = dict(m=1e30, I=np.full(3, 1e30), g=1e-30)
STILL = dict(wind=False, dryden=False, failure=False, log_every=1, disc="tanh")  # smooth: RK4 keeps
# its order (sat's kinks cost it)


@functools.cache
def frozen_flight(rate: float, delay: int = 0, horizon: float = 0.4):
    cfg, params, gains = scenarios.scenario1(control_rate=rate, control_delay=delay,
                                             horizon=horizon, **STILL)
    plant = params._replace(**FROZEN)
    return jax.tree.map(np.asarray, simulate(cfg, plant, gains, KEY, model_params=params))


def test_the_plant_used_below_is_frozen():
    traj = frozen_flight(0.0)
    np.testing.assert_allclose(traj.X, np.broadcast_to(traj.X[0], traj.X.shape), atol=1e-25)


def test_a_command_acts_exactly_delay_periods_late(delay=2):
    U0, Ud = frozen_flight(200.0).U, frozen_flight(200.0, delay).U
    shift = delay * 5  # 200 Hz = 5 steps of 1 ms
    assert np.ptp(U0[:, 2]) > 1e-3  # the commands do change from period to period
    np.testing.assert_allclose(Ud[shift:], U0[:-shift], rtol=1e-12, atol=1e-12)
    np.testing.assert_array_equal(Ud[:shift], np.broadcast_to(U0[0], (shift, 4)))
    # and not one step or one period off
    assert np.abs(Ud[shift:] - U0[1:len(U0) - shift + 1]).max() > 1e-8
    assert np.abs(Ud[shift + 5:] - U0[:-shift - 5]).max() > 1e-6


def test_controller_states_advance_one_rk4_step_per_period():
    """With the measurement held (frozen plant) the only error of the sampled command at the
    sample instants against the continuous controller (RK4 at dt = 1 ms) is RK4 over one period
    P of the controller ODE: 4th order in P (an Euler or ZOH-of-the-rates update would be 1st)."""
    rates = [50.0, 100.0, 200.0]
    cont = frozen_flight(0.0).U  # continuous control: the controller ODE at dt = 1 ms
    at = np.arange(20, len(cont), 20)  # the 50 Hz sample instants, common to every rate
    errs = np.array([np.abs(frozen_flight(r).U[at] - cont[at]).max() for r in rates])
    order = np.polyfit(np.log(1 / np.array(rates)), np.log(errs), 1)[0]
    assert 3.6 < order < 4.4, (order, errs)


@pytest.mark.slow
def test_the_flight_converges_to_continuous_control_at_first_order():
    """100 → 1000 → 4000 Hz at dt = 0.25 ms against continuous control at the same dt, a smooth
    (tanh) 1 s set-point response: the zero-order hold of U and of the measurement shifts the
    command by P/2 on average, so the error is O(P)."""
    base = dict(dt=2.5e-4, horizon=1.0, log_every=40, dryden=False, failure=False, disc="tanh")
    X = {r: np.asarray(simulate(*scenarios.scenario1(control_rate=r, **base), KEY).X)
         for r in (0.0, 100.0, 1000.0, 4000.0)}
    assert np.ptp(X[0.0][:, 0]) > 0.1  # it moves (toward x1d = 0.8 m)
    rates = np.array([100.0, 1000.0, 4000.0])
    errs = np.array([np.abs(X[r] - X[0.0]).max() for r in rates])
    assert np.all(np.diff(errs) < 0)
    order = np.polyfit(np.log(1 / rates), np.log(errs), 1)[0]
    assert 0.85 < order < 1.15, (order, errs)


BAD = {
    "rate not a whole number of steps": (dict(control_rate=300.0), "control_rate"),
    "rate faster than the step": (dict(control_rate=2000.0), "control_rate"),
    "negative rate": (dict(control_rate=-250.0), "control_rate"),
    "infinite rate": (dict(control_rate=float("inf")), "control_rate"),
    "negative delay": (dict(control_rate=250.0, control_delay=-1), "control_delay"),
    "fractional delay": (dict(control_rate=250.0, control_delay=1.5), "control_delay"),
    "delay without a rate": (dict(control_delay=1), "control_delay"),
}


@pytest.mark.parametrize("case", list(BAD), ids=list(BAD))
def test_bad_rates_and_delays_are_rejected_before_compiling(case, no_compile):  # noqa: F811
    overrides, field = BAD[case]
    cfg, params, gains = scenarios.scenario1(horizon=1.0, **overrides)
    with pytest.raises(ValueError) as excinfo:
        simulate(cfg, params, gains, KEY)
    assert_one_line_naming(excinfo, field)
