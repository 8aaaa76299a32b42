"""Actuator faults: eq (17) typed from the paper, its mixer form, the failure switch, rotor lag."""

import jax.numpy as jnp
import numpy as np
import pytest
from helpers import eq17_by_hand

from dobjax import faults
from dobjax.params import Params

P = Params()


def mixer_by_hand(la=P.la, b=P.b, d=P.kd):
    """'+' quad, rotor 1 at the front: U = Mix T (T the rotor thrusts), yaw torque d/b per N."""
    c = d / b
    return np.array([
        [1.0, 1.0, 1.0, 1.0],  # U1: total thrust
        [0.0, -la, 0.0, la],  # U2: roll, rotors 2 and 4
        [-la, 0.0, la, 0.0],  # U3: pitch, rotors 1 (front) and 3
        [-c, c, -c, c],  # U4: reaction torques, alternating spin
    ])


@pytest.mark.parametrize("lam", [0.0, 0.3, 0.6, 0.95, 1.0])
def test_failure_matrix_is_the_printed_eq17(lam):
    np.testing.assert_allclose(np.asarray(faults.failure_matrix(lam, P)), eq17_by_hand(lam),
                               rtol=1e-12, atol=1e-12)


@pytest.mark.parametrize("lam", [0.2, 0.6, 0.8])
def test_eq17_is_mixer_times_rotor_effectiveness_times_inverse_mixer(lam):
    M = mixer_by_hand()
    expected = M @ np.diag([lam, 1.0, 1.0, 1.0]) @ np.linalg.inv(M)
    np.testing.assert_allclose(np.asarray(faults.failure_matrix(lam, P)), expected,
                               rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(eq17_by_hand(lam), expected, rtol=1e-12, atol=1e-12)


def test_eq17_with_other_geometry():
    """The matrix follows l_a, b and d, not just the default values."""
    p = P._replace(la=0.31, b=2.0e-5, kd=3.0e-6)
    np.testing.assert_allclose(np.asarray(faults.failure_matrix(0.45, p)),
                               eq17_by_hand(0.45, la=0.31, b=2.0e-5, d=3.0e-6),
                               rtol=1e-12, atol=1e-12)


def test_healthy_rotor_is_the_identity_and_roll_is_never_affected():
    np.testing.assert_allclose(np.asarray(faults.failure_matrix(1.0, P)), np.eye(4), atol=1e-12)
    F = np.asarray(faults.failure_matrix(0.6, P))
    # Row and column 2: U2 is untouched by a front-rotor failure (the paper's d_p ≡ 0, Fig 1).
    np.testing.assert_allclose(F[1], [0, 1, 0, 0], atol=1e-15)
    np.testing.assert_allclose(F[:, 1], [0, 1, 0, 0], atol=1e-15)


def test_hover_thrust_loses_a_tenth_with_lambda_06():
    """Equal rotor thrusts T = U1/4: the front rotor gives 0.6 T, so Ū1 = 3.6 T, a pitching moment
    Ū3 = l_a (T3 − T1) = 0.4 l_a T appears, and Ū4 = (d/b)(−T1 + T2 − T3 + T4) = 0.4 (d/b) T."""
    U = np.array([P.m * P.g, 0.0, 0.0, 0.0])
    T = U[0] / 4
    Ubar = np.asarray(faults.failure_matrix(0.6, P)) @ U
    c = P.kd / P.b
    np.testing.assert_allclose(Ubar, [3.6 * T, 0.0, P.la * 0.4 * T, c * 0.4 * T], rtol=1e-12,
                               atol=1e-15)


def test_apply_failure_switches_on_at_t_fail():
    U = jnp.asarray([20.0, 0.1, -0.2, 0.05])
    before = np.asarray(faults.apply_failure(U, 29.999, P))
    at = np.asarray(faults.apply_failure(U, 30.0, P))
    after = np.asarray(faults.apply_failure(U, 45.0, P))
    np.testing.assert_allclose(before, np.asarray(U), rtol=0, atol=0)
    np.testing.assert_allclose(at, eq17_by_hand(0.6) @ np.asarray(U), rtol=1e-12)
    np.testing.assert_allclose(after, eq17_by_hand(0.6) @ np.asarray(U), rtol=1e-12)
    early = P._replace(t_fail=5.0, lam=0.3)
    np.testing.assert_allclose(np.asarray(faults.apply_failure(U, 6.0, early)),
                               eq17_by_hand(0.3) @ np.asarray(U), rtol=1e-12)


def test_rotor_lag_is_first_order_with_pole_20_and_unity_dc_gain():
    U_cmd = jnp.asarray([22.0, 0.1, -0.1, 0.02])
    U_act = jnp.asarray([20.0, 0.0, 0.0, 0.0])
    np.testing.assert_allclose(np.asarray(faults.lag_rate(U_act, U_cmd, P)),
                               20.0 * (np.asarray(U_cmd) - np.asarray(U_act)), rtol=1e-15)
    np.testing.assert_allclose(np.asarray(faults.lag_rate(U_cmd, U_cmd, P)), 0.0, atol=0)
