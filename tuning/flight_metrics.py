"""Per-flight metrics of a sweep, reduced on the fly while the flight is flown (`dobjax.fold`).

Errors are desired − actual, as the paper's eqs 33, 67: position error e = (x, y, z) − set-point;
RMS / max of ‖e‖, RMS of ‖e_xy‖ and |e_z|, RMS / max of the heading error, over t ≥ `settle`
(the set-point step of the first seconds left out); max tilt over the whole flight; max |d − d̂|
per channel and the bound-condition margins l_j − ‖h_j e_j‖∞ (eqs 49, 65, 80) over
t ≥ `constraints.T_SKIP`.

Model uncertainty is a plant–model *mismatch*: every draw (m, I, C_d, λ, the onset, W6, the lag
pole) changes the plant `params` only, while the controller and the DOB keep the nominal `model` of
eq 26 (`dobjax.fold(..., model_params=model)`); the mismatch enters the lumped disturbance d of
eq 23, which the DOB has to estimate. The bound-condition margins use the nominal h_j.
"""

from __future__ import annotations

from typing import NamedTuple

import jax.numpy as jnp

from dobjax import fold
from dobjax.params import Config, Gains, Params
from tuning.constraints import T_SKIP, scaled_errors

DOB_COLS = ("dob_dx_N", "dob_dy_N", "dob_dp_Nm", "dob_dq_Nm", "dob_dz_N", "dob_dr_Nm")
MARGIN_COLS = ("margin_l2", "margin_l4", "margin_l6")
METRICS = ("rms_pos_m", "max_pos_m", "rms_xy_m", "rms_z_m", "rms_psi_deg", "max_psi_deg",
           "max_tilt_deg") + DOB_COLS + MARGIN_COLS
DEFINITIONS = {
    "rms_pos_m, max_pos_m": "RMS / max of the 3-D position error ||(x, y, z) - set-point|| "
                            "for t >= settle_s [m]",
    "rms_xy_m, rms_z_m": "RMS of the horizontal / altitude error for t >= settle_s [m]",
    "rms_psi_deg, max_psi_deg": "RMS / max |heading error| for t >= settle_s [deg]",
    "max_tilt_deg": "max |roll|, |pitch| over the whole flight [deg]",
    "dob_*": "max |d - dhat| of the DOB per channel for t >= T_SKIP [N, N m]",
    "margin_l*": "bound conditions (49, 65, 80): l_j - max ||h_j e_j||_inf for t >= T_SKIP; "
                 "> 0 holds",
    "statistics": "over the flights that did not diverge; percentiles by linear interpolation",
    "divergence_rate_ci95": "Wilson score interval, 95 %",
}


class Acc(NamedTuple):
    """Running per-flight reductions over the logged samples."""

    n: jnp.ndarray  # () samples in the metrics window
    ss: jnp.ndarray  # (4,) Σ ‖e‖², Σ ‖e_xy‖², Σ e_z², Σ e_ψ² over the window
    mx: jnp.ndarray  # (2,) max ‖e‖ [m], max |e_ψ| [rad] over the window
    tilt: jnp.ndarray  # () max |φ|, |θ| [rad]
    dob: jnp.ndarray  # (6,) max |d − d̂| after T_SKIP
    hmax: jnp.ndarray  # (3,) max ‖h_j e_j‖∞ after T_SKIP


def flight_metrics(cfg: Config, params: Params, gains: Gains, key, settle: float,
                   model: Params) -> dict:
    """Fly the plant `params` with a controller built on `model`, reduced on the fly to the
    per-flight metrics (module docstring)."""
    half = 0.5 * cfg.dt * cfg.log_every  # t = k·dt is inexact in float32: half a sample early

    def update(acc: Acc, smp):
        t, X = smp["t"], smp["X"]
        e = jnp.stack([params.x1d[0] - X[0], params.x1d[1] - X[1], params.x5d[0] - X[8]])
        epsi = (params.x5d[1] - X[9] + jnp.pi) % (2 * jnp.pi) - jnp.pi
        pos2, xy2 = e @ e, e[:2] @ e[:2]
        win = t >= settle - half
        ss = acc.ss + jnp.where(win, jnp.stack([pos2, xy2, e[2] ** 2, epsi**2]), 0.0)
        mx = jnp.maximum(acc.mx, jnp.where(win, jnp.stack([jnp.sqrt(pos2), jnp.abs(epsi)]), 0.0))
        late = t >= T_SKIP  # as in tuning.constraints.scaled_errors
        dob = jnp.maximum(acc.dob, jnp.where(late, jnp.abs(smp["d"] - smp["dhat"]), 0.0))
        h = scaled_errors(jnp.reshape(t, (1,)), smp["d"][None], smp["dhat"][None], model)
        return Acc(acc.n + win, ss, mx, jnp.maximum(acc.tilt, jnp.max(jnp.abs(X[4:6]))), dob,
                   jnp.maximum(acc.hmax, h.max(axis=1))), ()

    z = jnp.zeros(())
    acc0 = Acc(z, jnp.zeros(4), jnp.zeros(2), z, jnp.zeros(6), jnp.zeros(3))
    acc, _, diverged = fold(cfg, params, gains, key, update, acc0, model_params=model)
    rms = jnp.sqrt(acc.ss / acc.n)
    deg = 180.0 / jnp.pi
    out = dict(rms_pos_m=rms[0], max_pos_m=acc.mx[0], rms_xy_m=rms[1], rms_z_m=rms[2],
               rms_psi_deg=rms[3] * deg, max_psi_deg=acc.mx[1] * deg, max_tilt_deg=acc.tilt * deg)
    out.update(zip(DOB_COLS, acc.dob))
    out.update(zip(MARGIN_COLS, jnp.asarray(gains.l) - acc.hmax))
    return out | {"diverged": diverged}
