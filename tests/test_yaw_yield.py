"""The yaw moment's yield at the rotor limits (`controller.allocate`, docs/yaw_yield.md) by hand,
and the closed loop it leaves alone where no rotor reaches a limit."""

import jax
import numpy as np
import pytest

from dobjax import paper_gains, scenarios, simulate
from dobjax.controller import allocate
from dobjax.params import Params


def _wrench(T, p: Params):
    """U of rotor thrusts T for the '+' quad, rotor 1 at the front, written out: ΣT,
    la (T4 − T2), la (T3 − T1), (kd / b)(−T1 + T2 − T3 + T4)."""
    c = p.kd / p.b
    return np.array([sum(T), p.la * (T[3] - T[1]), p.la * (T[2] - T[0]),
                     c * (-T[0] + T[1] - T[2] + T[3])])


def _thrusts(U, p: Params):
    """Mix⁻¹ U, from `_wrench` by a linear solve."""
    M = np.stack([_wrench(e, p) for e in np.eye(4)], axis=1)
    return np.linalg.solve(M, np.asarray(U))


def _yielded(U, w=1.0, p=Params()):
    return np.asarray(allocate(np.asarray(U), paper_gains()._replace(yaw_yield=w), p))


P = Params()
TM = P.thrust_max
C = P.kd / P.b


@pytest.mark.parametrize("name, rotors, yaw_per_rotor, fits", [
    # hover, a yaw that asks rotors 2 and 4 for +8 N and 1 and 3 for −8 N: 1 and 3 reach 0 first
    ("hover", [5.5, 5.5, 5.5, 5.5], 8.0, [0.0, 11.0, 0.0, 11.0]),
    # pitch loads rotor 1; a negative yaw raises 1 and 3: rotor 1 reaches T_max after TM − 9 N
    ("pitched", [9.0, 5.0, 3.0, 5.0], -4.0, [TM, 5.0 - (TM - 9.0), 3.0 + TM - 9.0,
                                              5.0 - (TM - 9.0)]),
    # the same yaw fits where the pitch is smaller: nothing changes
    ("fits", [7.0, 5.0, 3.0, 5.0], -1.0, [8.0, 4.0, 4.0, 4.0]),
])
def test_the_yaw_moment_is_cut_to_what_the_rotors_leave_room_for(name, rotors, yaw_per_rotor,
                                                                  fits):
    """The rotors of (U1, U2, U3) are `rotors`; the command adds ±yaw_per_rotor (+ on 2 and 4).
    Yielded, the first three channels are kept and the rotors are `fits`, written by hand."""
    T = np.asarray(rotors) + yaw_per_rotor * np.array([-1.0, 1.0, -1.0, 1.0])
    got = _yielded(_wrench(T, P))
    np.testing.assert_allclose(got, _wrench(np.asarray(fits), P), rtol=0, atol=1e-12)
    assert np.all(_thrusts(got, P) >= -1e-12) and np.all(_thrusts(got, P) <= TM + 1e-12)


def test_past_a_limit_the_yaw_may_only_bring_the_rotor_back_and_a_weight_between():
    """Roll, pitch and thrust put rotor 1 1 N past T_max (rotors `over`, no yaw of their own:
    T1 + T3 = T2 + T4). A negative yaw would raise it further: none is left. A positive yaw
    lowers it, and is cut where rotor 3 (at 2 N) reaches 0: 4c · 2 N. With w = ½ the yaw moment
    moves half of the way to the cut."""
    over = np.array([TM + 1.0, (TM + 3.0) / 2, 2.0, (TM + 3.0) / 2])
    for yaw, cut in ((-0.3, 0.0), (0.3, 4 * C * 2.0)):
        U = _wrench(over, P) + np.array([0.0, 0.0, 0.0, yaw])
        np.testing.assert_allclose(_yielded(U), _wrench(over, P) + [0.0, 0.0, 0.0, cut],
                                   rtol=0, atol=1e-12)
    U = _wrench(np.array([5.5, 5.5, 5.5, 5.5]) + 8.0 * np.array([-1.0, 1.0, -1.0, 1.0]), P)
    half = _yielded(U, w=0.5)
    np.testing.assert_allclose(half[:3], U[:3], rtol=0, atol=1e-12)
    np.testing.assert_allclose(half[3], (8.0 + 5.5) / 2 * 4 * C, rtol=1e-12)


def test_at_zero_weight_the_command_is_untouched():
    U = _wrench(np.array([TM + 2.0, 5.0, -1.0, 6.0]), P)
    np.testing.assert_array_equal(_yielded(U, w=0.0), U)


def test_a_yaw_moment_with_room_has_slope_one_also_at_zero():
    """Inside the room the yield is the identity on U4, so its derivative is 1, at U4 = 0 too
    (a sign(U4)·min(|U4|, c) form would give 0 there)."""
    for u4 in (0.0, 0.01, -0.01):
        U = np.array([22.0, 0.0, 0.0, u4])
        grad = jax.grad(lambda u: allocate(u, paper_gains()._replace(yaw_yield=1.0), P)[3])(U)
        np.testing.assert_allclose(np.asarray(grad), [0.0, 0.0, 0.0, 1.0], atol=1e-12)


def test_a_flight_whose_rotors_stay_within_their_limits_is_the_same_flight():
    """Scenario 3's first 3 s (before the failure): no rotor command leaves [0, T_max], so the
    yield changes nothing. With the failure at 1 s instead, the paper's law commands a rotor past
    its limit at logged steps where roll, pitch and thrust alone would leave room; with the yield
    it does not at any, and the flight differs."""
    cfg, params, gains = scenarios.scenario3(horizon=3.0)
    key = jax.random.PRNGKey(3)
    base = simulate(cfg, params, gains, key)
    on = simulate(cfg, params, gains._replace(yaw_yield=1.0), key)
    np.testing.assert_array_equal(np.asarray(on.X), np.asarray(base.X))
    early = params._replace(t_fail=1.0)
    M = np.stack([_wrench(e, early) for e in np.eye(4)], axis=1)
    flights = [simulate(cfg, early, gains._replace(yaw_yield=w), key) for w in (0.0, 1.0)]
    for traj, past in zip(flights, (True, False)):
        U = np.asarray(traj.U)
        T, T_rp = (np.linalg.solve(M, u.T).T for u in (U, U * [1.0, 1.0, 1.0, 0.0]))
        room = np.all((T_rp >= 0) & (T_rp <= early.thrust_max), axis=1)
        out = np.any((T < -1e-9) | (T > early.thrust_max + 1e-9), axis=1)
        assert room.sum() > 100 and np.any(out & room) == past, (past, room.sum())
    assert np.max(np.abs(np.asarray(flights[1].X) - np.asarray(flights[0].X))) > 1e-3


def test_an_airframe_without_rotor_limits_flies_the_paper_law():
    """Scenario 1's airframe has no rotor limits, so the controller's model has none: the yield
    and the limits in the DOB's input change nothing, bit for bit, even past the failure, where
    rotor 1's command leaves [0, T_max] of the model (λ = 0.5, a 2.5 kg airframe: hover asks it
    for m g / 4λ > T_max)."""
    cfg, params, gains = scenarios.scenario1(horizon=2.0, dryden=False)
    params = params._replace(t_fail=0.5, lam=0.5, m=2.5)
    key = jax.random.PRNGKey(0)
    base = simulate(cfg, params, gains, key)
    assert np.max(np.linalg.solve(np.stack([_wrench(e, params) for e in np.eye(4)], axis=1),
                                  np.asarray(base.U).T)) > params.thrust_max
    on = simulate(cfg, params, gains._replace(yaw_yield=1.0, dob_sat=np.ones(4)), key)
    for name in ("X", "U", "dhat"):
        np.testing.assert_array_equal(np.asarray(getattr(on, name)),
                                      np.asarray(getattr(base, name)))
