"""Flight metrics of stored trajectories for the experiment reports, one idea per function.

Errors follow the paper's sign (eqs 33, 67): e = desired − actual. Positions in metres, the heading
error in radians inside the functions and in degrees in the reports. Every function takes plain
arrays (a `Trajectory` converted with `numpy.asarray`) and returns floats, arrays or None.
"""

from __future__ import annotations

import math

import jax
import jax.numpy as jnp
import numpy as np

from dobjax import metrics as flight
from dobjax.params import Params

OUTPUTS = ("x", "y", "z", "psi")  # the four tracked outputs, x1 = (x, y), x5 = (z, ψ)
OUTPUT_UNITS = ("m", "m", "m", "deg")
DOB_CHANNELS = ("dx", "dy", "dp", "dq", "dz", "dr")  # eq (23) order
DOB_UNITS = ("N", "N", "Nm", "Nm", "N", "Nm")
INPUTS = ("U1", "U2", "U3", "U4")
INPUT_UNITS = ("N", "Nm", "Nm", "Nm")
BAND = (0.05, 0.05, 0.05, math.radians(1.0))  # settling band of x, y, z [m] and ψ [rad]


def tracking_errors(X, x1d, x5d):
    """(N, 4) errors e = desired − actual of x, y, z [m] and ψ [rad] (wrapped), X (N, 12) in paper
    order: `dobjax.metrics.tracking_error`, the one definition the tuner and the sweep use too."""
    setpoint = Params()._replace(x1d=jnp.asarray(x1d), x5d=jnp.asarray(x5d))
    return np.asarray(jax.vmap(lambda x: flight.tracking_error(x, setpoint))(jnp.asarray(X)))


def frozen_from(X) -> int:
    """Index of the first sample from which X stays constant (len(X) − 1 if it moves to the end).

    `dobjax.sim` freezes a diverged flight at its last healthy state (docs/architecture.md), so for
    a flight flagged `diverged` this is where it diverged, to within one logging interval.
    """
    X = np.asarray(X)
    moving = np.flatnonzero(np.any(X[1:] != X[:-1], axis=1))
    return int(moving[-1]) + 1 if moving.size else 0


def healthy_length(X, diverged) -> int:
    """Number of leading samples that are a live flight: all of them, or up to the freeze."""
    return frozen_from(X) + 1 if diverged else len(X)


def settling_time(t, e, band):
    """First time after which |e| stays ≤ band; None if the last sample is outside the band."""
    outside = np.flatnonzero(np.abs(np.asarray(e)) > band)
    if outside.size == 0:
        return float(t[0])
    if outside[-1] == len(e) - 1:
        return None
    return float(t[outside[-1] + 1])


def max_abs_after(t, y, t0):
    """Column-wise max |y| over samples with t ≥ t0; None where there are none. (M,) or None."""
    keep = np.asarray(t) >= t0
    if not np.any(keep):
        return None
    return np.max(np.abs(np.asarray(y)[keep]), axis=0)


def total_variation_rate(t, u):
    """Column-wise total variation Σ|Δu| divided by the duration [units of u per second]."""
    u = np.asarray(u)
    duration = float(t[-1] - t[0])
    return np.sum(np.abs(np.diff(u, axis=0)), axis=0) / duration


def _named(values, names, units, scale=None):
    """{name_unit: float} from an array; None stays None, non-finite becomes None (JSON-safe)."""
    if values is None:
        return None
    values = np.asarray(values, dtype=float) * (1.0 if scale is None else np.asarray(scale))
    return {f"{n}_{u}": (float(v) if np.isfinite(v) else None)
            for n, u, v in zip(names, units, values, strict=True)}


_DEG_PSI = np.array([1.0, 1.0, 1.0, 180.0 / math.pi])  # errors → reporting units (ψ in degrees)


def flight_metrics(traj, x1d, x5d, *, transient_s=1.0, late_s=10.0, band=BAND) -> dict:
    """All the reported metrics of one flight, as a JSON-ready dict.

    `traj` has numpy fields t, X, U, d, dhat, diverged (a converted `dobjax.Trajectory`).
    A diverged flight is measured up to its divergence only (`healthy_length`).
    """
    n = healthy_length(traj.X, bool(traj.diverged))
    t, X, U = traj.t[:n], traj.X[:n], traj.U[:n]
    e = tracking_errors(X, x1d, x5d)
    settle = [settling_time(t, e[:, i], band[i]) for i in range(4)]
    tilt = np.degrees(np.max(np.abs(X[:, 4:6]), axis=0))
    return {
        "diverged": bool(traj.diverged),
        "diverged_at_s": float(t[-1]) if traj.diverged else None,
        "final_error": _named(e[-1], OUTPUTS, OUTPUT_UNITS, _DEG_PSI),
        "max_error": _named(np.max(np.abs(e), axis=0), OUTPUTS, OUTPUT_UNITS, _DEG_PSI),
        "max_error_late": _named(max_abs_after(t, e, late_s), OUTPUTS, OUTPUT_UNITS, _DEG_PSI),
        "settling_time_s": dict(zip(OUTPUTS, settle, strict=True)),
        "max_dob_error": _named(max_abs_after(t, traj.d[:n] - traj.dhat[:n], transient_s),
                                DOB_CHANNELS, DOB_UNITS),
        "max_tilt_deg": {"roll": float(tilt[0]), "pitch": float(tilt[1])},
        "max_abs_input": _named(np.max(np.abs(U), axis=0), INPUTS, INPUT_UNITS),
        "chattering_per_s": _named(total_variation_rate(t, U), INPUTS, INPUT_UNITS),
    }


def definitions(*, transient_s=1.0, late_s=10.0, band=BAND) -> dict:
    """What each key of `flight_metrics` means, for the head of metrics.json."""
    return {
        "error": "desired - actual (paper eqs 33, 67); x, y, z in m, psi in deg",
        "final_error": "error at the last healthy sample",
        "max_error": "max |error| over the flight (includes the initial offset)",
        "max_error_late": f"max |error| for t >= {late_s} s",
        "settling_time_s": (f"first time after which |error| stays within "
                            f"{band[0] * 100:g} cm / {math.degrees(band[3]):g} deg; "
                            "null if it never settles"),
        "max_dob_error": f"max |d - dhat| per channel for t >= {transient_s} s [N, N m]",
        "max_tilt_deg": "max |roll|, |pitch| [deg]",
        "max_abs_input": "max |U_i| of the commanded inputs [N, N m]",
        "chattering_per_s": ("total variation of U_i per second, sampled every log_interval_s "
                             "[N/s, N m/s]"),
        "diverged_at_s": "time the flight was frozen as diverged (|roll| or |pitch| > 1.4 rad)",
        "wall_time_s": "simulate() wall time including JIT compile; wall_time_cached_s without",
    }
