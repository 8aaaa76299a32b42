"""The cross term of eq (56) weighted by `Gains.cross` (docs/cross.md): where it acts in the law,
and what it carries of the sensor noise in the closed loop."""

import jax
import jax.numpy as jnp
import numpy as np

from dobjax import model, scenarios, simulate
from dobjax.controller import initial_state, law


def test_the_weight_moves_only_the_attitude_rate_command_by_its_cross_term():
    """At a state away from the set-point, with compensators and filters off rest: U_d does not
    depend on c (v3 reaches U only through H4), H4's acceleration moves by a40 (c − 1) times
    (∂w/∂x3 g3)⁻¹ g2ᵀ z22, the term written out by hand from eqs (40, 42, 56), and the
    compensator w31, driven by (∂w/∂x3 g3)(v3 − v̂3), by (c − 1) g2ᵀ z22; every other rate is
    the same."""
    cfg, params, gains = scenarios.scenario1()
    X = jnp.asarray([0.3, -0.2, 0.4, -0.1, 0.05, -0.08, 0.1, 0.2, 4.5, 0.3, 0.2, -0.1])
    cs = initial_state(X, gains, params, cfg)
    rng = np.random.default_rng(0)
    cs = cs._replace(H=cs.H._replace(y=cs.H.y + 0.1 * rng.standard_normal(cs.H.y.shape),
                                     dy=cs.H.dy + 0.1 * rng.standard_normal(cs.H.dy.shape)),
                     w=jnp.asarray(0.05 * rng.standard_normal(cs.w.shape)))
    t = model.terms(X, params)

    def at(c):
        U, dH, dw, dhat, _ = law(X, t, cs, gains._replace(cross=c), params, cfg)
        return jax.tree.map(np.asarray, (U, dH, dw, dhat))

    one, half = at(1.0), at(0.5)
    U1 = one[0][0]
    g2 = U1 * np.asarray(t["g2u"])
    z22 = (np.asarray(cs.H.y[1]) - np.asarray(X[2:4])) - np.asarray(cs.w[3])  # z21 − w21
    A = np.asarray(t["dw"]) @ np.asarray(t["g3"])
    dv3 = np.linalg.solve(A, g2.T @ z22)  # ∂v3/∂c
    a40 = float(gains.a[3, 0])
    np.testing.assert_allclose(half[0], one[0], rtol=0, atol=1e-12)
    np.testing.assert_allclose(one[1].dy[3] - half[1].dy[3], 0.5 * a40 * dv3, rtol=1e-10)
    assert np.abs(0.5 * a40 * dv3).max() > 1e-2  # the term is not negligible at this state
    rest = [np.delete(np.asarray(x.dy), 3, axis=0) for x in (one[1], half[1])]
    np.testing.assert_array_equal(rest[0], rest[1])
    np.testing.assert_array_equal(one[1].y, half[1].y)
    np.testing.assert_allclose(one[2][5] - half[2][5], 0.5 * g2.T @ z22, rtol=1e-10)
    np.testing.assert_array_equal(one[2][:5], half[2][:5])
    np.testing.assert_array_equal(one[3], half[3])


def _chatter(c, noise_std):
    """Mean total variation per second of U2, U3 over 4 flights of 3 s of scenario 3 (no rotor
    loss, no turbulence) with the given sensor-noise stds."""
    cfg, params, gains = scenarios.scenario3(horizon=3.0, dryden=False, failure=False)
    params = params._replace(noise_std=np.asarray(noise_std, float))
    gains = gains._replace(cross=c)
    U = np.stack([np.asarray(simulate(cfg, params, gains, jax.random.PRNGKey(i)).U)
                  for i in range(4)])
    return np.abs(np.diff(U[:, :, 1:3], axis=1)).sum(axis=1).mean() / 3.0


def test_the_cross_term_carries_the_velocity_noise_into_the_moments():
    """With velocity noise alone (5 cm/s per sample), halving c halves the roll and pitch
    moments' chattering to within a third (the cross term is most of the noise's path: g2ᵀ z22
    enters v3 unfiltered, H4's rate passes it to U); with attitude-rate noise alone, which does
    not pass through z22, c changes it by less than 10 %."""
    vel, rate = [0.0, 0.05, 0.0, 0.0], [0.0, 0.0, 0.0, 0.01]
    ratio_vel = _chatter(0.5, vel) / _chatter(1.0, vel)
    ratio_rate = _chatter(0.5, rate) / _chatter(1.0, rate)
    assert 0.5 / 1.33 < ratio_vel < 0.5 * 1.33, ratio_vel
    assert abs(ratio_rate - 1) < 0.1, ratio_rate
