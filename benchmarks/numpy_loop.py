"""Scenario 1 as a plain NumPy float64 RK4 loop: the baseline `benchmarks/throughput.py` divides by.

What a user without JAX would write, straight from the paper's equations (and docs/corrections.md,
docs/values.md for what the paper leaves open): one flight, one Python-level RK4 step after
another, a flat state vector, scalar trigonometry from `math`. It shares no code with `dobjax`;
`tests/test_numpy_loop.py` checks that the two agree, so the ratio in the throughput benchmark
compares the same flight.

State (61,) = X (12, paper ordering, eq 21) | filters H1..H6 outputs y (6, 2) | their rates ẏ (6, 2)
| compensators w11 w12 w13 w21 w22 w31 w51 (7, 2) | DOB state z (6) | Dryden filter states (5).
"""

from __future__ import annotations

import math

import numpy as np

# Table 1, Table 4 and docs/values.md (scenario 1: wind, gusts, Dryden, front-rotor failure, `sat`).
SCENARIO1 = dict(
    m=2.25, g=9.81, I=(41.3e-3, 42.2e-3, 75.9e-3), rho=1.225, Cd=(1.0, 1.0, 1.0),
    Ab=(0.01, 0.01, 0.02), la=0.2, b=3.0e-5, kd=1.0e-6, v_const=(-4.0, -4.0, -2.0),
    gust1=(-4.0, -4.0, -2.0), gust2=(-8.0, -8.0, -4.0), gust_t=(10.0, 15.0, 20.0, 25.0),
    W6=20.0, V_min=1.0, lam=0.6, t_fail=30.0, x1d=(0.8, 0.8), x5d=(10.5, math.radians(30.0)),
    z0=10.0, k=(1.0, 6.0, 15.0, 20.0, 1.0, 2.0), l=(1.0, 20.0, 2.0), Ld=(4.0,) * 6,
    a=((1.0, 2.0), (25.0, 10.0), (64.0, 16.0), (400.0, 40.0), (1.0, 2.0), (25.0, 10.0)), eps=0.3,
    dt=1e-3, noise_every=10, log_every=10,
)
N_STATE = 61
DOB_ROWS = [2, 3, 6, 7, 10, 11]  # rows of X that B_d reaches (eq 25)


def _ramp(t, t1, t2, v1, v2):
    """1 − cos gust, eq (12), held before t1 and after t2."""
    s = min(max((t - t1) / (t2 - t1), 0.0), 1.0)
    return v1 + 0.5 * (v2 - v1) * (1.0 - math.cos(math.pi * s))


def _failure_matrix(lam, la, b, d):
    """Eq (17) as printed (front rotor at effectiveness λ)."""
    return np.array([
        [(3 + lam) / 4, 0, (1 - lam) / (2 * la), (b - b * lam) / (4 * d)],
        [0, 1, 0, 0],
        [(la - la * lam) / 4, 0, (1 + lam) / 2, b * la * (-1 + lam) / (4 * d)],
        [(d - d * lam) / (4 * b), 0, d * (-1 + lam) / (2 * b * la), (3 + lam) / 4],
    ])


def _solve2(A, b):
    """A⁻¹ b for a 2 × 2 matrix (Cramer's rule)."""
    det = A[0, 0] * A[1, 1] - A[0, 1] * A[1, 0]
    return np.array([A[1, 1] * b[0] - A[0, 1] * b[1], A[0, 0] * b[1] - A[1, 0] * b[0]]) / det


class Scenario1:
    """The closed loop of scenario 1; `p` overrides entries of `SCENARIO1`."""

    def __init__(self, **p):
        unknown = set(p) - set(SCENARIO1)
        if unknown:
            raise ValueError(f"unknown scenario-1 parameter {sorted(unknown)[0]!r}")
        self.p = {name: float(v) if np.ndim(v) == 0 else np.asarray(v, dtype=float)
                  for name, v in {**SCENARIO1, **p}.items()}
        P = self.p
        self.h = np.array([1 / P["m"], 1 / P["m"], 1 / P["I"][0], 1 / P["I"][1], 1 / P["m"],
                           1 / P["I"][2]])  # diagonals of h2, h4, h6 (eq 26)
        self.fail = _failure_matrix(P["lam"], P["la"], P["b"], P["kd"])
        self.gains = [float(x) for x in P["k"]], [float(x) for x in P["l"]]
        self.sat = lambda z: np.minimum(np.maximum(z / P["eps"], -1.0), 1.0)

    def initial_state(self):
        """Hover at z0; H1, H5 at rest at the initial outputs; z such that d̂(0) = 0."""
        s = np.zeros(N_STATE)
        s[8] = self.p["z0"]
        s[12 + 8:12 + 10] = s[8], s[9]  # H5 output = (z, ψ)(0); H1 output = (x, y)(0) = 0
        s[50:56] = -self.p["Ld"] * s[DOB_ROWS] / self.h
        return s

    def model(self, X, trig):
        """The controller's model: the blocks of eq (26) at state X."""
        P = self.p
        Ix, Iy, Iz = P["I"]
        sf, cf, st, ct, tt, sp, cp = trig
        p, q, r = X[6], X[7], X[11]
        blocks = dict(
            g2u=np.array([[sp, cp], [-cp, sp]]) / P["m"],
            w=np.array([sf, cf * st]),
            dw=np.array([[cf, 0.0], [-sf * st, cf * ct]]),
            f3=np.array([cf * tt * r, -sf * r]),
            g3=np.array([[1.0, sf * tt], [0.0, cf]]),
            f4=np.array([(Iy - Iz) / Ix * q * r, (Iz - Ix) / Iy * p * r]),
            g4=np.array([1 / Ix, 1 / Iy]),
            f5=np.array([0.0, sf / ct * q]),
            g5=np.array([1.0, cf / ct]),
            f6=np.array([-P["g"], (Ix - Iy) / Iz * p * q]),
            g6=np.array([cf * ct / P["m"], 1 / Iz]),
        )
        return blocks

    def field(self, t, s, n, t_step):
        """(ṡ (61,), outputs U, U_applied, d, d̂, wind) at time t, noise sample n (3,)."""
        P, h, sat = self.p, self.h, self.sat
        X = s[0:12]
        y, dy = s[12:24].reshape(6, 2), s[24:36].reshape(6, 2)
        w11, w12, w13, w21, w22, w31, w51 = s[36:50].reshape(7, 2)
        zd, xi = s[50:56], s[56:61]
        (k1, k2, k3, k4, k5, k6), (l2, l4, l6) = self.gains
        phi, theta, psi = X[4], X[5], X[9]
        trig = (math.sin(phi), math.cos(phi), math.sin(theta), math.cos(theta),
                math.tan(theta), math.sin(psi), math.cos(psi))
        b = self.model(X, trig)
        dhat = zd + P["Ld"] * X[DOB_ROWS] / h  # eq (27) with L = L_d B_d⁺ (29)
        x1, x2, x4, x5, x6 = X[0:2], X[2:4], X[6:8], X[8:10], X[10:12]

        # Altitude and heading, eqs (67)–(78).
        z51 = y[4] - x5
        v5 = (dy[4] - b["f5"] + k5 * z51) / b["g5"]
        z61 = y[5] - x6
        z52 = z51 - w51
        u2 = (dy[5] + b["g5"] * z52 - b["f6"] - h[4:6] * dhat[4:6] + k6 * z61
              + l6 * sat(z61)) / b["g6"]
        dw51 = -k5 * w51 + b["g5"] * (v5 - y[5])
        g2 = u2[0] * b["g2u"]  # g2(x5, U1) of eq (26) at the commanded thrust

        # Horizontal position, eqs (33)–(63); eqs (45) and (63) with the filter rates (§3.2–3).
        z11 = y[0] - x1
        v1 = dy[0] + k1 * z11
        z21 = y[1] - x2
        z12 = z11 - w11
        v2 = _solve2(g2, dy[1] + z12 + k2 * z21 + l2 * sat(z21) - h[0:2] * dhat[0:2])
        dw11 = -k1 * w11 + v1 - y[1]
        z31 = y[2] - b["w"]
        z22 = z21 - w21
        A = b["dw"] @ b["g3"]
        v3 = _solve2(A, dy[2] + g2.T @ z22 - b["dw"] @ b["f3"] + k3 * z31)
        dw12 = -k1 * w12 + w21
        dw21 = -k2 * w21 - w12 + g2 @ (v2 - y[2]) - l2 * sat(z21) + l2 * sat(z22)
        z41 = y[3] - x4
        z32 = z31 - w31
        z23 = z22 - w22
        u1 = (dy[3] + A.T @ z32 - b["f4"] - h[2:4] * dhat[2:4] + k4 * z41
              + l4 * sat(z41)) / b["g4"]
        dw13 = -k1 * w13 + w22
        dw22 = -k2 * w22 + g2 @ w31 - w13 - l2 * sat(z22) + l2 * sat(z23)
        dw31 = -k3 * w31 + A @ (v3 - y[3]) - g2.T @ w22
        U = np.array([u2[0], u1[0], u1[1], u2[1]])

        # Command filters H1..H6 (eqs 34, 41, 52, 59, 68, 74): ÿ = a0 (u − y) − a1 ẏ.
        u_filt = np.stack([P["x1d"], v1, v2, v3, P["x5d"], v5])
        ddy = P["a"][:, :1] * (u_filt - y) - P["a"][:, 1:] * dy
        f_dob = np.concatenate([g2 @ b["w"], b["f4"] + b["g4"] * U[1:3],
                                b["f6"] + b["g6"] * np.array([U[0], U[3]])])  # B_d rows of (25)
        dz = -P["Ld"] * (dhat + f_dob / h)  # eq (27): ż = −L_d z − L_d(B_d⁺ f + L_d B_d⁺ x)

        # Plant inputs after the failure (eq 17), wind (12–14) and drag (15–16).
        U_body = self.fail @ U if t_step >= P["t_fail"] else U
        t1, t2, t3, t4 = P["gust_t"]
        v_wind = np.array([P["v_const"][i] + _ramp(t, t1, t2, 0.0, P["gust1"][i])
                           + _ramp(t, t3, t4, 0.0, P["gust2"][i] - P["gust1"][i])
                           for i in range(3)])
        v = X[[2, 3, 10]]
        zf = max(X[8], 1.0)
        base = 0.177 + 0.000823 * zf
        sigma = np.array([0.1 * P["W6"] / base**0.4] * 2 + [0.1 * P["W6"]])
        T = np.array([zf / base**1.2] * 2 + [zf]) / math.sqrt(v @ v + P["V_min"] ** 2)
        K = sigma * np.sqrt(T / math.pi) * np.array([math.sqrt(2.0), 1.0, 1.0])
        wn = n * math.sqrt(math.pi / (P["noise_every"] * P["dt"]))
        dxi = np.array([
            (K[0] * wn[0] - xi[0]) / T[0],
            xi[2], (wn[1] - 2 * T[1] * xi[2] - xi[1]) / T[1] ** 2,
            xi[4], (wn[2] - 2 * T[2] * xi[4] - xi[3]) / T[2] ** 2,
        ])
        v_wind = v_wind + np.array([xi[0], K[1] * (xi[1] + math.sqrt(3) * T[1] * xi[2]),
                                    K[2] * (xi[3] + math.sqrt(3) * T[2] * xi[4])])
        sf, cf, st, ct, tt, sp, cp = trig
        R = np.array([
            [ct * cp, sf * st * cp - cf * sp, cf * st * cp + sf * sp],
            [ct * sp, sf * st * sp + cf * cp, cf * st * sp - sf * cp],
            [-st, sf * ct, cf * ct],
        ])  # eq (1), R(3,1) = −sθ (docs/corrections.md)
        rel = v - v_wind
        drag = -0.5 * P["rho"] * P["Cd"] * (np.abs(R) @ P["Ab"]) * rel * np.abs(rel)

        # Rigid body, eqs (5), (7), (10).
        p, q, r = X[6], X[7], X[11]
        I = P["I"]  # noqa: E741
        acc = (U_body[0] * R[:, 2] + drag) / P["m"] - np.array([0.0, 0.0, P["g"]])
        Xdot = np.empty(12)
        Xdot[[0, 1, 8]] = v
        Xdot[[2, 3, 10]] = acc
        Xdot[[4, 5, 9]] = [p + sf * tt * q + cf * tt * r, cf * q - sf * r, (sf * q + cf * r) / ct]
        Xdot[[6, 7, 11]] = [((I[1] - I[2]) * q * r + U_body[1]) / I[0],
                            ((I[2] - I[0]) * p * r + U_body[2]) / I[1],
                            ((I[0] - I[1]) * p * q + U_body[3]) / I[2]]
        d = (Xdot[DOB_ROWS] - f_dob) / h  # eq (23): B_d⁺ (ẋ − f(x, u))
        sdot = np.concatenate([Xdot, dy.ravel(), ddy.ravel(),
                               np.concatenate([dw11, dw12, dw13, dw21, dw22, dw31, dw51]), dz,
                               dxi])
        return sdot, dict(U=U, U_applied=U_body, d=d, dhat=dhat, wind=v_wind)

    def step(self, k, s, n):
        """One classical RK4 step from t = k dt; noise and failure held over the step (§4)."""
        dt = self.p["dt"]
        t = k * dt
        k1 = self.field(t, s, n, t)[0]
        k2 = self.field(t + dt / 2, s + dt / 2 * k1, n, t)[0]
        k3 = self.field(t + dt / 2, s + dt / 2 * k2, n, t)[0]
        k4 = self.field(t + dt, s + dt * k3, n, t)[0]
        return s + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)

    def fly(self, horizon: float, noise):
        """Fly `horizon` seconds with noise samples `noise` (M, 3), one per `noise_every` steps.

        Returns dict of logs every `log_every` steps, t = 0 included: t, X, U, U_applied, d,
        dhat, wind.
        """
        dt, every, log_every = (self.p["dt"], int(self.p["noise_every"]),
                                int(self.p["log_every"]))
        n_steps = int(round(horizon / dt))
        s = self.initial_state()
        logs = []
        for k in range(n_steps + 1):
            n = noise[k // every]
            if k % log_every == 0:
                logs.append((k * dt, s[:12].copy(), self.field(k * dt, s, n, k * dt)[1]))
            if k < n_steps:
                s = self.step(k, s, n)
        out = {name: np.stack([o[name] for _, _, o in logs]) for name in logs[0][2]}
        return dict(t=np.array([t for t, _, _ in logs]), X=np.stack([x for _, x, _ in logs]),
                    **out)


def noise_samples(horizon: float, seed: int = 0, p=SCENARIO1):
    """Standard-normal noise for a flight, one sample per `noise_every` steps (M, 3)."""
    n = int(round(horizon / p["dt"])) // p["noise_every"] + 1
    return np.random.default_rng(seed).standard_normal((n, 3))
