"""The rotor limits in the DOB's input (`controller.dob_input`, docs/dob_sat.md) by hand, and the
closed loop it leaves alone where no rotor reaches a limit."""

import jax
import numpy as np
import pytest

from dobjax import paper_gains, scenarios, simulate
from dobjax.controller import dob_input
from dobjax.params import Config, Params


def _wrench(T, p: Params):
    """U of rotor thrusts T for the '+' quad, rotor 1 at the front, written out: ΣT,
    la (T4 − T2), la (T3 − T1), (kd / b)(−T1 + T2 − T3 + T4)."""
    c = p.kd / p.b
    return np.array([sum(T), p.la * (T[3] - T[1]), p.la * (T[2] - T[0]),
                     c * (-T[0] + T[1] - T[2] + T[3])])


@pytest.mark.parametrize("w", [np.ones(4), np.array([0.0, 1.0, 1.0, 1.0]), np.full(4, 0.5)])
def test_the_dob_takes_the_wrench_of_the_limited_rotors(w):
    """Rotor 1 commanded 2 N past T_max and rotor 3 to −1 N: the DOB takes, per channel, w of
    the way from the command to the wrench of (T_max, 5, 0, 6); within the limits the command
    itself."""
    p, cfg = Params(), Config(disc="sat", actuator_limits=True)
    over = np.array([p.thrust_max + 2.0, 5.0, -1.0, 6.0])
    U, U_lim = _wrench(over, p), _wrench(np.array([p.thrust_max, 5.0, 0.0, 6.0]), p)
    got = np.asarray(dob_input(U, paper_gains()._replace(dob_sat=w), p, cfg))
    np.testing.assert_allclose(got, U + w * (U_lim - U), rtol=1e-12, atol=1e-12)
    inside = _wrench(np.array([5.0, 6.0, 4.0, 5.5]), p)
    np.testing.assert_allclose(np.asarray(dob_input(inside, paper_gains()._replace(dob_sat=w),
                                                    p, cfg)), inside, rtol=1e-12, atol=1e-12)


def test_at_zero_weight_the_dob_takes_the_command():
    p = Params()
    U = _wrench(np.array([p.thrust_max + 2.0, 5.0, -1.0, 6.0]), p)
    np.testing.assert_array_equal(np.asarray(dob_input(U, paper_gains(), p,
                                                      Config(actuator_limits=True))), U)


def test_a_flight_whose_rotors_stay_within_their_limits_is_the_same_flight():
    """Scenario 3's first 3 s (before the failure; turbulence, lag, noise and discrete control
    on): no rotor command leaves [0, T_max], so the limits in the DOB's input change nothing
    but rounding; with a limit of 1.02 m g / 4 per rotor, just above hover, they do."""
    cfg, params, gains = scenarios.scenario3(horizon=3.0)
    key = jax.random.PRNGKey(3)
    base = simulate(cfg, params, gains, key)
    rotors = np.asarray(base.U) @ np.linalg.inv(np.stack([_wrench(e, params)
                                                          for e in np.eye(4)], axis=1)).T
    assert 0 < rotors.min() and rotors.max() < params.thrust_max
    on = simulate(cfg, params, gains._replace(dob_sat=np.ones(4)), key)
    np.testing.assert_allclose(np.asarray(on.X), np.asarray(base.X), rtol=0, atol=1e-12)
    weak = params._replace(thrust_max=1.02 * params.m * params.g / 4)
    off, on = (simulate(cfg, weak, gains._replace(dob_sat=w), key)
               for w in (np.zeros(4), np.ones(4)))
    assert np.max(np.abs(np.asarray(on.dhat) - np.asarray(off.dhat))) > 1e-2
