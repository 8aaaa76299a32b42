"""Plant (eqs 1–10) and the controller's model (eqs 24–26) against formulas typed in from the paper.

Every reference here is written by hand in NumPy from the printed equations (with the corrections
of docs/corrections.md): none is a number printed by the code under test.
"""

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from dobjax import faults, model, wind
from dobjax.params import Params

P = Params()
IX, IY, IZ = P.I
plant = jax.jit(model.plant)
f_model = jax.jit(model.f)
Bd = jax.jit(model.Bd)
Bd_pinv = jax.jit(model.Bd_pinv)
terms = jax.jit(model.terms)


def rot_by_hand(phi, theta, psi):
    """Eq (1) as printed, except R(3,1) = −sθ (docs/corrections.md §4)."""
    sf, cf, st, ct, sp, cp = (np.sin(phi), np.cos(phi), np.sin(theta), np.cos(theta),
                              np.sin(psi), np.cos(psi))
    return np.array([
        [ct * cp, sf * st * cp - cf * sp, cf * st * cp + sf * sp],
        [ct * sp, sf * st * sp + cf * cp, cf * st * sp - sf * cp],
        [-st, sf * ct, cf * ct],
    ])


def plant_by_hand(X, U, F, p=P):
    """Eqs (5), (7), (10) with an external inertial force F = (d_x, d_y, d_z) and no moment."""
    x, y, vx, vy, phi, th, pr, q, z, psi, vz, r = X
    U1, U2, U3, U4 = U
    sf, cf, st, ct, tt = np.sin(phi), np.cos(phi), np.sin(th), np.cos(th), np.tan(th)
    sp, cp = np.sin(psi), np.cos(psi)
    Ix, Iy, Iz = p.I
    ax = (sf * sp + cf * st * cp) * U1 / p.m + F[0] / p.m
    ay = (-sf * cp + cf * st * sp) * U1 / p.m + F[1] / p.m
    az = cf * ct * U1 / p.m - p.g + F[2] / p.m
    dphi = pr + sf * tt * q + cf * tt * r
    dth = cf * q - sf * r
    dpsi = sf / ct * q + cf / ct * r
    dp = ((Iy - Iz) * q * r + U2) / Ix
    dq = ((Iz - Ix) * pr * r + U3) / Iy
    dr = ((Ix - Iy) * pr * q + U4) / Iz
    return np.array([vx, vy, ax, ay, dphi, dth, dp, dq, vz, dpsi, az, dr])


def eq17_by_hand(lam, p=P):
    """The matrix of eq (17), typed from the paper (d is the rotor drag coefficient `kd`)."""
    la, b, d = p.la, p.b, p.kd
    return np.array([
        [(3 + lam) / 4, 0, (1 - lam) / (2 * la), (b - b * lam) / (4 * d)],
        [0, 1, 0, 0],
        [(la - la * lam) / 4, 0, (1 + lam) / 2, b * la * (-1 + lam) / (4 * d)],
        [(d - d * lam) / (4 * b), 0, d * (-1 + lam) / (2 * b * la), (3 + lam) / 4],
    ])


def random_state(rng):
    X = rng.uniform(-1.0, 1.0, 12) * np.array([5, 5, 3, 3, 0.9, 0.9, 2, 2, 20, 3.0, 3, 2])
    X[8] = abs(X[8]) + 1.0
    return X


def random_input(rng):
    return np.array([rng.uniform(5.0, 40.0), *rng.uniform(-1.0, 1.0, 3)])


# ---------------------------------------------------------------- rotation, eq 1


@pytest.mark.parametrize("angles", [(0.3, -0.7, 2.1), (-1.2, 0.4, -2.9), (0.0, 1.0, 0.5)])
def test_rotation_matches_eq1_and_zyx_composition(angles):
    phi, theta, psi = angles
    R = np.asarray(model.rotation(*angles))
    np.testing.assert_allclose(R, rot_by_hand(*angles), rtol=0, atol=1e-15)

    def Rx(a):
        return np.array([[1, 0, 0], [0, np.cos(a), -np.sin(a)], [0, np.sin(a), np.cos(a)]])

    def Ry(a):
        return np.array([[np.cos(a), 0, np.sin(a)], [0, 1, 0], [-np.sin(a), 0, np.cos(a)]])

    def Rz(a):
        return np.array([[np.cos(a), -np.sin(a), 0], [np.sin(a), np.cos(a), 0], [0, 0, 1]])

    np.testing.assert_allclose(R, Rz(psi) @ Ry(theta) @ Rx(phi), rtol=0, atol=1e-15)


def test_rotation_is_orthonormal_with_det_one_and_R31_minus_sin_theta():
    rng = np.random.default_rng(0)
    for _ in range(20):
        phi, theta, psi = rng.uniform(-np.pi, np.pi, 3)
        R = np.asarray(model.rotation(phi, theta, psi))
        np.testing.assert_allclose(R.T @ R, np.eye(3), rtol=0, atol=1e-14)
        assert np.linalg.det(R) == pytest.approx(1.0, abs=1e-14)
        assert R[2, 0] == pytest.approx(-np.sin(theta), abs=1e-15)  # printed +sθ is a typo


# ---------------------------------------------------------------- plant, eqs 5, 7, 10


def test_plant_matches_eqs_5_7_10_at_random_states():
    rng = np.random.default_rng(1)
    for _ in range(20):
        X, U, F = random_state(rng), random_input(rng), rng.normal(0.0, 3.0, 3)
        got = np.asarray(plant(jnp.asarray(X), jnp.asarray(U), jnp.asarray(F), P))
        np.testing.assert_allclose(got, plant_by_hand(X, U, F), rtol=1e-13, atol=1e-13)


@pytest.mark.parametrize("psi", [0.0, np.radians(30.0), -2.0])
def test_hover_is_an_equilibrium_of_the_plant_and_of_the_model(psi):
    X = np.zeros(12)
    X[8], X[9] = 10.0, psi
    U = np.array([P.m * P.g, 0.0, 0.0, 0.0])
    Xdot = np.asarray(model.plant(jnp.asarray(X), jnp.asarray(U), jnp.zeros(3), P))
    np.testing.assert_allclose(Xdot, np.zeros(12), rtol=0, atol=1e-14)
    # The controller's model must agree: g6(1,1) = cφcθ/m, not the printed cψcθ/m (which would
    # leave a residual vertical acceleration g(cos ψ − 1) at ψ = 30°; docs/corrections.md §1).
    fdot = np.asarray(model.f(jnp.asarray(X), jnp.asarray(U), P))
    np.testing.assert_allclose(fdot, np.zeros(12), rtol=0, atol=1e-14)


# ---------------------------------------------------------------- eq 26 decomposition


def test_Bd_is_the_block_matrix_of_eq25_and_Bd_pinv_its_pseudo_inverse():
    Bd_hand = np.zeros((12, 6))
    for row, col, h in [(2, 0, 1 / P.m), (3, 1, 1 / P.m), (6, 2, 1 / IX), (7, 3, 1 / IY),
                        (10, 4, 1 / P.m), (11, 5, 1 / IZ)]:
        Bd_hand[row, col] = h
    Bd_code = np.asarray(jax.jacfwd(lambda d: model.Bd(d, P))(jnp.zeros(6)))
    np.testing.assert_allclose(Bd_code, Bd_hand, rtol=1e-15, atol=0)
    v = np.random.default_rng(2).normal(size=12)
    np.testing.assert_allclose(np.asarray(model.Bd_pinv(jnp.asarray(v), P)),
                               np.linalg.pinv(Bd_hand) @ v, rtol=1e-12, atol=1e-12)


def test_model_plus_Bd_d_reproduces_the_plant_eq26():
    """f(X, U) + B_d d = plant(X, Ū, F_w), d built by hand from eqs 15–20 and 23 (x64, 1e-12)."""
    rng = np.random.default_rng(3)
    for _ in range(25):
        X, U = random_state(rng), random_input(rng)
        lam = rng.uniform(0.2, 1.0)
        v_wind = rng.normal(0.0, 6.0, 3)
        phi, theta, psi = X[4], X[5], X[9]
        sf, cf, st, ct, sp, cp = (np.sin(phi), np.cos(phi), np.sin(theta), np.cos(theta),
                                  np.sin(psi), np.cos(psi))
        # Wind drag, eqs 15–16: A_i = |R| A_b, F_j = −½ ρ C_dj A_j (v_j − v_wj)² sgn(v_j − v_wj).
        A = np.abs(rot_by_hand(phi, theta, psi)) @ P.Ab
        rel = X[[2, 3, 10]] - v_wind
        F = -0.5 * P.rho * P.Cd * A * rel**2 * np.sign(rel)
        # Failure, eqs 17–20.
        Ubar = eq17_by_hand(lam) @ U
        du1 = Ubar[0] - U[0]
        dux = (sf * sp + cf * st * cp) * du1
        duy = (-sf * cp + cf * st * sp) * du1
        duz = cf * ct * du1
        dup, duq, dur = Ubar[1] - U[1], Ubar[2] - U[2], Ubar[3] - U[3]
        d = np.array([F[0] + dux, F[1] + duy, dup, duq, F[2] + duz, dur])  # eq 23

        lhs = np.asarray(f_model(jnp.asarray(X), jnp.asarray(U), P) + Bd(jnp.asarray(d), P))
        rhs = np.asarray(plant(jnp.asarray(X), jnp.asarray(Ubar), jnp.asarray(F), P))
        np.testing.assert_allclose(lhs, rhs, rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(rhs, plant_by_hand(X, Ubar, F), rtol=1e-12, atol=1e-12)
        # and the code's own pieces agree with the hand ones
        np.testing.assert_allclose(
            np.asarray(wind.drag(jnp.asarray(X[[2, 3, 10]]), jnp.asarray(v_wind),
                                 jnp.asarray([phi, theta, psi]), P)), F, rtol=1e-12, atol=1e-14)
        np.testing.assert_allclose(np.asarray(faults.failure_matrix(lam, P)) @ U, Ubar,
                                   rtol=1e-12, atol=1e-12)
        back = np.asarray(Bd_pinv(jnp.asarray(rhs) - f_model(jnp.asarray(X), jnp.asarray(U), P),
                                  P))
        np.testing.assert_allclose(back, d, rtol=1e-10, atol=1e-11)


def test_dw_is_the_jacobian_of_w():
    rng = np.random.default_rng(4)
    for _ in range(5):
        X = jnp.asarray(random_state(rng))

        def w_of(x3, X=X):
            return model.terms(X.at[4:6].set(x3), P)["w"]

        jac = np.asarray(jax.jacfwd(w_of)(X[4:6]))
        np.testing.assert_allclose(np.asarray(terms(X, P)["dw"]), jac, rtol=1e-13, atol=1e-14)
        # w = (sφ, cφ sθ), eq 26, typed by hand
        np.testing.assert_allclose(np.asarray(terms(X, P)["w"]),
                                   [np.sin(X[4]), np.cos(X[4]) * np.sin(X[5])], atol=1e-15)


def test_trig_is_numpys_trig_with_autodiffs_derivatives():
    rng = np.random.default_rng(3)
    phi, theta, psi = (jnp.asarray(rng.uniform(-1.2, 1.2, size=16)) for _ in range(3))

    def plain(phi, theta, psi):
        return (jnp.sin(phi), jnp.cos(phi), jnp.sin(theta), jnp.cos(theta), jnp.tan(theta),
                jnp.sin(psi), jnp.cos(psi))

    trig = jax.vmap(model.trig)
    for got, want in zip(jax.jit(trig)(phi, theta, psi), plain(phi, theta, psi)):
        assert np.array_equal(got, want)
    dirs = tuple(jnp.asarray(rng.normal(size=16)) for _ in range(3))
    _, got = jax.jvp(trig, (phi, theta, psi), dirs)
    _, want = jax.jvp(plain, (phi, theta, psi), dirs)
    for g, w in zip(got, want):
        np.testing.assert_allclose(g, w, rtol=1e-15, atol=1e-15)
    w = jnp.asarray(rng.normal(size=(7, 16)))
    grads = [jax.grad(lambda *a, f=f: sum(jnp.sum(wi * r) for wi, r in zip(w, f(*a))),
                      argnums=(0, 1, 2))(phi, theta, psi) for f in (trig, plain)]
    for g, want in zip(*grads):
        np.testing.assert_allclose(g, want, rtol=1e-14, atol=1e-15)


def test_a_closed_loop_evaluation_computes_each_angles_sine_and_cosine_once():
    """XLA:CPU recomputes sin and cos in every fusion that reads them unless `vec.once` keeps
    them (19 sines and 24 cosines before it): 3, 3 and one tangent, in the field and its vjp."""
    from dobjax import scenarios, sim

    cfg, params, gains = scenarios.scenario1()
    s0 = jax.tree.map(lambda x: jnp.broadcast_to(x, (32,) + x.shape),
                      sim.initial_state(cfg, params, gains, params))

    def field(s):
        return jax.vmap(lambda x: sim.vector_field(0.3, x, jnp.zeros(3), 0.3, cfg, params, gains,
                                                   params)[0])(s)

    def vjp(s):
        out, back = jax.vjp(field, s)
        return back(out)

    for fn in (field, vjp):
        hlo = jax.jit(fn).lower(s0).compile().as_text()
        batched = [line for line in hlo.splitlines() if " f64[32,1]{1,0} " in line]
        counts = {op: sum(f" {op}(" in line for line in batched)
                  for op in ("sine", "cosine", "tan")}
        assert counts == {"sine": 3, "cosine": 3, "tan": 1}, (fn, counts)
