"""Plant parameters, controller gains and the static run configuration.

Three kinds of object (docs/architecture.md): `Params` and `Gains` are pytrees of float leaves
that may be differentiated or swept; `Config` is static and resolved once in Python. Values are
Table 1 and Table 4 of the paper plus the choices of docs/values.md.
"""

from __future__ import annotations

import dataclasses
import math
from typing import Literal, NamedTuple

import jax
import jax.numpy as jnp
import numpy as np


class Params(NamedTuple):
    """Plant, environment and scenario parameters (Table 1, docs/corrections.md, docs/values.md).
    SI units throughout.

    Default sensor noise `noise_std`, one standard deviation per control sample: position 2 cm
    (RTK-GNSS: ~1 cm + 1 ppm horizontal, about twice that vertical, e.g. u-blox ZED-F9P; motion
    capture is better than 1 mm, so 2 cm is the outdoor case); velocity 5 cm/s (the same
    receivers' Doppler velocity); Euler angles 0.005 rad = 0.3° (roll/pitch of an IMU attitude
    filter, typically 0.1–0.5°; heading, from dual-antenna RTK or a magnetometer, given the same);
    body rates 0.01 rad/s = 0.6°/s (MEMS gyros: ~0.005–0.015 °/s/√Hz, ~0.1–0.2 °/s over a 125 Hz
    band; propeller vibration on a flying airframe raises that several times). White at the
    control rate: this overstates the high-frequency content of a 10–20 Hz GNSS fix fused by an
    EKF and leaves out its slow, correlated errors.
    """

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
    V_min: float = 1.0  # floor of the Dryden speed V, docs/corrections.md §9 [m/s]
    lam: float = 0.6  # front-rotor effectiveness after failure, eq 17 [-]
    t_fail: float = 30.0  # failure onset [s]
    lag_pole: float = 20.0  # rotor-lag pole, docs/corrections.md §6 [rad/s]
    x1d: jnp.ndarray = np.array([0.8, 0.8])  # (2,) horizontal set-point [m]
    x5d: jnp.ndarray = np.array([10.5, math.radians(30.0)])  # (2,) altitude [m], heading [rad]
    z0: float = 10.0  # initial altitude [m]
    thrust_max: float = 2.25 * 9.81 / 2  # per-rotor limit [N]: thrust-to-weight 2 (m g / 2)
    # (4,) sensor white-noise std per control sample: position [m], velocity [m/s], Euler angles
    # [rad], body rates [rad/s] (RTK-GNSS or motion capture + IMU: see the class docstring)
    noise_std: jnp.ndarray = np.array([0.02, 0.05, 0.005, 0.01])


class Gains(NamedTuple):
    """Controller and observer gains (Table 4). `l = (l2, l4, l6)`, `Ld` the diagonal of L_d.

    `lead` and `cross` are not in the paper. `lead` holds the ratio L of the actuator lead per
    wrench channel (U1 thrust, U2 roll, U3 pitch, U4 yaw moment; `controller.lead`,
    docs/lead.md), which makes motors with the model's lag pole p̂ act L times faster on it.
    `cross` is the weight c of the cross term g2ᵀ z22 in v3 (eq 56), which cancels the coupling
    g2 z31 of eq (53) in V̇3 (eq 57) when c = 1; it carries the velocity error, sensor noise
    included, into the attitude-rate command unfiltered (docs/cross.md).
    `dlead`, `dlead_w` and `dlead_clip` are the lead on the DOB's estimate
    (`controller.dhat_lead`, docs/dhat_lead.md): per channel, the law reads d̂ ahead by about
    τ = `dlead` seconds, through a low-pass at ω = `dlead_w`, the correction clipped at
    ±`dlead_clip`. `dob_sat` is, per wrench channel, the weight w with which the DOB takes the
    rotors' limits into the wrench it assumes applied (`controller.dob_input`, docs/dob_sat.md).
    `yaw_yield` is the weight w with which the yaw moment yields first where a rotor command would
    pass its limit (`controller.allocate`, docs/yaw_yield.md). `rho_w` is the rate ω at which the
    law's estimate of the thrust's effectiveness follows the DOB's altitude channel
    (`controller.effectiveness`, docs/effectiveness.md). The defaults (lead 1, cross 1, dlead 0,
    dob_sat 0, yaw_yield 0, rho_w 0) are the paper's law exactly.
    """

    k: jnp.ndarray  # (6,) backstepping gains k1..k6
    l: jnp.ndarray  # noqa: E741  (3,) discontinuous-term gains l2, l4, l6
    Ld: jnp.ndarray  # (6,) DOB gains, diagonal of L_d [1/s]
    a: jnp.ndarray  # (6, 2) command filters H1..H6: rows (a_i0, a_i1)
    eps: float  # width of sat / tanh [same units as the error it acts on]
    # (4,) actuator lead ratio L per wrench channel U1..U4 [-]; 1: none (the paper)
    lead: jnp.ndarray = np.ones(4)
    cross: float = 1.0  # weight c of eq (56)'s cross term g2ᵀ z22 [-]; 1: the paper
    # (6,) lead τ on d̂ per DOB channel (x, y, roll, pitch, z, yaw) [s]; 0: none (the paper)
    dlead: jnp.ndarray = np.zeros(6)
    dlead_w: float = 20.0  # the lead's low-pass ω [rad/s]
    dlead_clip: float = 0.3  # bound c on the lead's correction, in d̂'s units [N, N m]
    # (4,) weight w per wrench channel U1..U4 of the rotor limits in the DOB's input [-]; 0: none
    dob_sat: jnp.ndarray = np.zeros(4)
    yaw_yield: float = 0.0  # weight w of the yaw moment's yield at the rotor limits [-]; 0: none
    rho_w: float = 0.0  # rate ω of the thrust-effectiveness estimate [rad/s]; 0: none (the paper)


def paper_gains() -> Gains:
    """Table 4, with ε = 0.3 (docs/values.md)."""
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
    disc: Disc = "sat"  # discontinuity in the control law, docs/values.md
    controller: str = "paper"  # "paper" or "baseline" (ref. [32], no prefilters H1, H5)
    wind: bool = True  # constant wind + gust profile (eq 12)
    dryden: bool = True  # Dryden turbulence (eqs 13–14)
    airspeed_turbulence: bool = False  # Dryden V from airspeed instead of ground speed (§3.9)
    failure: bool = True  # partial rotor failure (eq 17)
    rotor_lag: bool = False  # first-order rotor lag (scenario 2)
    noise_every: int = 10  # Dryden noise sample time in steps (Ts = 0.01 s at dt = 1e-3)
    checkpoint: bool = True  # rematerialise the time scans and RK4 stages in reverse mode
    checkpoint_budget: int = 2**22  # bytes per flight the reverse pass may keep (sim.fold)
    actuator_limits: bool = False  # rotor thrusts limited to [0, thrust_max] (faults.actuate)
    control_rate: float = 0.0  # controller sample rate [Hz]; 0: continuous, inside every RK4 stage
    control_delay: int = 0  # computation delay [control samples], with a control rate
    sensor_noise: bool = False  # the controller and the DOB see X + noise (with a control rate)

    @property
    def n_steps(self) -> int:
        return int(round(self.horizon / self.dt))

    @property
    def n_log(self) -> int:
        """Number of logged samples, t = 0 included."""
        return self.n_steps // self.log_every + 1

    @property
    def control_every(self) -> int:
        """RK4 steps per control period (0: continuous control)."""
        return int(round(1.0 / (self.control_rate * self.dt))) if self.control_rate else 0


POSITIVE_PARAMS = ("m", "g", "I", "la", "b", "kd", "V_min", "lag_pole", "z0", "thrust_max")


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
    for name in ("log_every", "noise_every", "checkpoint_budget"):
        v = getattr(cfg, name)
        if not (isinstance(v, int) and v >= 1):
            raise ValueError(f"cfg.{name} must be a positive integer, got {v!r}")
    if cfg.n_steps % cfg.log_every:
        raise ValueError(f"cfg.log_every={cfg.log_every} does not divide the {cfg.n_steps} steps")
    if cfg.disc not in DISCS:
        raise ValueError(f"cfg.disc must be one of {DISCS}, got {cfg.disc!r}")
    if cfg.controller not in CONTROLLERS:
        raise ValueError(f"cfg.controller must be one of {CONTROLLERS}, got {cfg.controller!r}")
    _check_sampling(cfg)
    for name, value in params._asdict().items():
        shape = np.shape(Params._field_defaults[name])
        if batched_params:
            shape = (np.shape(params.m)[:1] or (None,)) + shape
        arr = _leaf(value, f"params.{name}", shape)
        if name in POSITIVE_PARAMS and arr is not None and np.any(arr <= 0):
            raise ValueError(f"params.{name} must be positive, got {arr.tolist()}")
        if name == "noise_std" and arr is not None and np.any(arr < 0):
            raise ValueError(f"params.noise_std must be non-negative, got {arr.tolist()}")
    if cfg.actuator_limits:
        _check_hover(params)
    check_gains(gains)


def _check_sampling(cfg: Config) -> None:
    """Control rate (a whole number of RK4 steps per period), delay, and what needs a rate."""
    rate = cfg.control_rate
    if isinstance(rate, bool) or not isinstance(rate, (int, float)) or not (
            math.isfinite(rate) and rate >= 0):
        raise ValueError(f"cfg.control_rate must be a non-negative finite number [Hz], got "
                         f"{rate!r}")
    if rate:
        steps = 1.0 / (rate * cfg.dt)
        if steps < 1 - 1e-9 or abs(steps - round(steps)) > 1e-9 * steps:
            raise ValueError(f"cfg.control_rate={rate:g} Hz: the period 1/rate = {1 / rate:g} s "
                             f"is not a whole number of RK4 steps (dt = {cfg.dt:g} s)")
    delay = cfg.control_delay
    if isinstance(delay, bool) or not isinstance(delay, int) or delay < 0:
        raise ValueError(f"cfg.control_delay must be a non-negative integer, got {delay!r}")
    for name in ("control_delay", "sensor_noise"):
        if getattr(cfg, name) and not rate:
            raise ValueError(f"cfg.{name} needs a discrete-time controller: set cfg.control_rate")


def _check_hover(params: Params) -> None:
    """With motor saturation, four rotors at thrust_max must lift the vehicle: 4 T_max > m g."""
    tm, m, g = (params.thrust_max, params.m, params.g)
    if any(isinstance(v, jax.core.Tracer) for v in (tm, m, g)):
        return  # traced: no numbers to check (see `_leaf`)
    if np.any(4 * np.asarray(tm) <= np.asarray(m) * np.asarray(g)):
        raise ValueError(f"params.thrust_max={np.asarray(tm).tolist()} N cannot hover: "
                         f"4 thrust_max must exceed m g = {(np.asarray(m) * g).tolist()} N")


def _leaf(value, where: str, shape: tuple) -> np.ndarray | None:
    """`value` as a finite float array of `shape` (ValueError naming `where` otherwise).

    A traced value (under `jax.grad`, `jax.vmap`, `jax.jit`) has no numbers to check: its shape
    is checked and None returned, so the public entry points stay differentiable and vmappable.
    """
    if isinstance(value, jax.core.Tracer):
        arr, got = None, tuple(value.shape)
    else:
        try:
            arr = np.asarray(value, dtype=float)
        except (TypeError, ValueError):
            raise ValueError(f"{where} must be numeric, got {value!r}") from None
        got = arr.shape
    if got != shape:
        raise ValueError(f"{where} must have shape {shape}, got {got}")
    if arr is not None and not np.all(np.isfinite(arr)):
        raise ValueError(f"{where} must be finite, got {arr.tolist()}")
    return arr


GAIN_SHAPES = {"k": (6,), "l": (3,), "Ld": (6,), "a": (6, 2), "eps": (), "lead": (4,),
               "cross": (), "dlead": (6,), "dlead_w": (), "dlead_clip": (), "dob_sat": (4,),
               "yaw_yield": (), "rho_w": ()}

# may be 0: no discontinuous term, cross term, d̂ lead, rotor limits in the DOB's input, yield,
# effectiveness estimate
NON_NEGATIVE = ("l", "cross", "dlead", "dob_sat", "yaw_yield", "rho_w")


def check_gains(gains: Gains, where: str = "gains") -> None:
    """Shape, finiteness and sign of every gain; ValueError naming the field (traced gains:
    shape only, see `_leaf`)."""
    for name, shape in GAIN_SHAPES.items():
        arr = _leaf(getattr(gains, name), f"{where}.{name}", shape)
        if arr is None:  # traced: shape checked only
            continue
        bad = arr < 0 if name in NON_NEGATIVE else arr <= 0
        if np.any(bad):
            sign = "non-negative" if name in NON_NEGATIVE else "positive"
            raise ValueError(f"{where}.{name} must be {sign}, got {arr.tolist()}")
