"""Plant parameters, controller gains and the static run configuration.

Three kinds of object (DESIGN.md §2): `Params` and `Gains` are pytrees of float leaves that may be
differentiated or swept; `Config` is static and resolved once in Python.  Values are Table 1 and
Table 4 of the paper plus the choices of DESIGN.md §4.
"""

from __future__ import annotations

import dataclasses
import math
from typing import Literal, NamedTuple

import jax.numpy as jnp
import numpy as np


class Params(NamedTuple):
    """Plant, environment and scenario parameters (Table 1, DESIGN.md §3–4). SI units throughout."""

    m: float = 2.25  # mass [kg]
    g: float = 9.81  # gravity [m/s²]
    I: jnp.ndarray = np.array([41.3e-3, 42.2e-3, 75.9e-3])  # noqa: E741  (3,) Ix, Iy, Iz [kg m²]
    rho: float = 1.225  # air density [kg/m³]
    Cd: jnp.ndarray = np.array([1.0, 1.0, 1.0])  # (3,) drag coefficients, inertial x, y, z [-]
    Ab: jnp.ndarray = np.array([0.01, 0.01, 0.02])  # (3,) body-plane areas A_u, A_v, A_w [m²]
    la: float = 0.2  # arm length [m]
    b: float = 3.0e-5  # rotor thrust coefficient [N s²]
    kd: float = 1.0e-6  # rotor drag coefficient (the paper's d) [N m s²]
    v_const: jnp.ndarray = np.array([-4.0, -4.0, -2.0])  # (3,) constant wind, inertial [m/s]
    gust1: jnp.ndarray = np.array([-4.0, -4.0, -2.0])  # (3,) gust level after the first ramp [m/s]
    gust2: jnp.ndarray = np.array([-8.0, -8.0, -4.0])  # (3,) gust level after the second ramp [m/s]
    gust_t: jnp.ndarray = np.array([10.0, 15.0, 20.0, 25.0])  # (4,) ramp start/end times [s]
    W6: float = 20.0  # Dryden wind speed at 6 m, eq 14 [m/s]
    V_min: float = 1.0  # floor of the Dryden speed V, DESIGN.md §3.9 [m/s]
    lam: float = 0.6  # front-rotor effectiveness after failure, eq 17 [-]
    t_fail: float = 30.0  # failure onset [s]
    lag_pole: float = 20.0  # rotor-lag pole, DESIGN.md §3.6 [rad/s]
    x1d: jnp.ndarray = np.array([0.8, 0.8])  # (2,) horizontal set-point [m]
    x5d: jnp.ndarray = np.array([10.5, math.radians(30.0)])  # (2,) altitude [m], heading [rad]
    z0: float = 10.0  # initial altitude [m]


class Gains(NamedTuple):
    """Controller and observer gains (Table 4). `l = (l2, l4, l6)`, `Ld` the diagonal of L_d."""

    k: jnp.ndarray  # (6,) backstepping gains k1..k6
    l: jnp.ndarray  # noqa: E741  (3,) discontinuous-term gains l2, l4, l6
    Ld: jnp.ndarray  # (6,) DOB gains, diagonal of L_d [1/s]
    a: jnp.ndarray  # (6, 2) command filters H1..H6: rows (a_i0, a_i1)
    eps: float  # width of sat / tanh [same units as the error it acts on]


def paper_gains() -> Gains:
    """Table 4, with ε = 0.3 (DESIGN.md §4)."""
    return Gains(
        k=np.array([1.0, 6.0, 15.0, 20.0, 1.0, 2.0]),
        l=np.array([1.0, 20.0, 2.0]),
        Ld=np.full(6, 4.0),
        a=np.array([[1.0, 2.0], [25.0, 10.0], [64.0, 16.0], [400.0, 40.0], [1.0, 2.0],
                    [25.0, 10.0]]),
        eps=0.3,
    )


Disc = Literal["sgn", "sat", "tanh"]
DISCS = ("sgn", "sat", "tanh")
CONTROLLERS = ("paper", "baseline")


@dataclasses.dataclass(frozen=True)
class Config:
    """Static run configuration: never traced."""

    dt: float = 1e-3  # RK4 step [s]
    horizon: float = 50.0  # flight length [s]
    log_every: int = 10  # log one sample every this many steps
    disc: Disc = "sat"  # discontinuity in the control law, DESIGN.md §5
    controller: str = "paper"  # "paper" or "baseline" (ref. [32], no prefilters H1, H5)
    wind: bool = True  # constant wind + gust profile (eq 12)
    dryden: bool = True  # Dryden turbulence (eqs 13–14)
    airspeed_turbulence: bool = False  # Dryden V from airspeed instead of ground speed (§3.9)
    failure: bool = True  # partial rotor failure (eq 17)
    rotor_lag: bool = False  # first-order rotor lag (scenario 2)
    noise_every: int = 10  # Dryden noise sample time in steps (Ts = 0.01 s at dt = 1e-3)
    checkpoint: bool = True  # rematerialise the time scans in reverse mode (memory ~√T)

    @property
    def n_steps(self) -> int:
        return int(round(self.horizon / self.dt))

    @property
    def n_log(self) -> int:
        """Number of logged samples, t = 0 included."""
        return self.n_steps // self.log_every + 1


def validate(cfg: Config, params: Params, gains: Gains, batched_params: bool = False) -> None:
    """Raise ValueError with a one-line message naming the offending field.

    With `batched_params`, every Params leaf carries a leading batch axis of one common length.
    """
    if not (cfg.dt > 0 and math.isfinite(cfg.dt)):
        raise ValueError(f"cfg.dt must be a positive finite number, got {cfg.dt!r}")
    if not (cfg.horizon > 0 and math.isfinite(cfg.horizon)):
        raise ValueError(f"cfg.horizon must be a positive finite number, got {cfg.horizon!r}")
    n = cfg.horizon / cfg.dt
    if abs(n - round(n)) > 1e-6 * max(1.0, n):
        raise ValueError(f"cfg.dt={cfg.dt} does not divide cfg.horizon={cfg.horizon}")
    for name in ("log_every", "noise_every"):
        v = getattr(cfg, name)
        if not (isinstance(v, int) and v >= 1):
            raise ValueError(f"cfg.{name} must be a positive integer, got {v!r}")
    if cfg.n_steps % cfg.log_every:
        raise ValueError(f"cfg.log_every={cfg.log_every} does not divide the {cfg.n_steps} steps")
    if cfg.disc not in DISCS:
        raise ValueError(f"cfg.disc must be one of {DISCS}, got {cfg.disc!r}")
    if cfg.controller not in CONTROLLERS:
        raise ValueError(f"cfg.controller must be one of {CONTROLLERS}, got {cfg.controller!r}")
    for name, value in params._asdict().items():
        try:
            arr = np.asarray(value, dtype=float)
        except (TypeError, ValueError):
            raise ValueError(f"params.{name} must be numeric, got {value!r}") from None
        shape = np.shape(Params._field_defaults[name])
        if batched_params:
            shape = (np.shape(params.m)[:1] or (None,)) + shape
        if arr.shape != shape:
            raise ValueError(f"params.{name} must have shape {shape}, got {arr.shape}")
        if not np.all(np.isfinite(arr)):
            raise ValueError(f"params.{name} must be finite, got {arr.tolist()}")
    for name in ("m", "g", "I", "la", "b", "kd", "V_min", "lag_pole", "z0"):
        if np.any(np.asarray(getattr(params, name)) <= 0):
            value = np.asarray(getattr(params, name)).tolist()
            raise ValueError(f"params.{name} must be positive, got {value}")
    check_gains(gains)


GAIN_SHAPES = {"k": (6,), "l": (3,), "Ld": (6,), "a": (6, 2), "eps": ()}


def check_gains(gains: Gains, where: str = "gains") -> None:
    """Shape, finiteness and sign of every gain; ValueError naming the field."""
    for name, shape in GAIN_SHAPES.items():
        arr = np.asarray(getattr(gains, name), dtype=float)
        if arr.shape != shape:
            raise ValueError(f"{where}.{name} must have shape {shape}, got {arr.shape}")
        if not np.all(np.isfinite(arr)):
            raise ValueError(f"{where}.{name} must be finite, got {arr.tolist()}")
        bad = arr < 0 if name == "l" else arr <= 0
        if np.any(bad):
            sign = "non-negative" if name == "l" else "positive"
            raise ValueError(f"{where}.{name} must be {sign}, got {arr.tolist()}")
