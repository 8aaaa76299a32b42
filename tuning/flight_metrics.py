"""Per-flight metrics of a sweep: the shared definitions of `dobjax.metrics` as table columns.

Model uncertainty is a plant–model *mismatch*: every draw (m, I, C_d, λ, the onset, W6, the lag
pole, …) changes the plant `params` only, while the controller and the DOB keep the nominal `model`
of eq 26 (`dobjax.fold(..., model_params=model)`); the mismatch enters the lumped disturbance d of
eq 23, which the DOB has to estimate. The bound-condition margins use the nominal h_j.
"""

from __future__ import annotations

from dobjax import metrics
from dobjax.params import Config, Gains, Params

DOB_COLS = ("dob_dx_N", "dob_dy_N", "dob_dp_Nm", "dob_dq_Nm", "dob_dz_N", "dob_dr_Nm")
MARGIN_COLS = ("margin_l2", "margin_l4", "margin_l6")
CHATTER_COLS = ("chatter_U2", "chatter_U3", "chatter_U4")
FIGURES = ("rms_pos_m", "max_pos_m", "rms_xy_m", "rms_z_m", "rms_psi_deg", "max_psi_deg",
           "rms_pos_all_m", "max_tilt_deg") + CHATTER_COLS + ("sat_frac",)  # keys of metrics.exact
METRICS = FIGURES + DOB_COLS + MARGIN_COLS
DEFINITIONS = {
    "rms_pos_m, max_pos_m": "RMS / max of the 3-D position error ||set-point - (x, y, z)|| "
                            "for t >= settle_s (late window) [m]",
    "rms_xy_m, rms_z_m": "RMS of the horizontal / altitude error for t >= settle_s [m]",
    "rms_psi_deg, max_psi_deg": "RMS / max |heading error| (wrapped) for t >= settle_s [deg]",
    "rms_pos_all_m": "RMS of the 3-D position error over the whole flight [m]",
    "max_tilt_deg": "max |roll|, |pitch| over the whole flight [deg]",
    "chatter_U*": "total variation per second of U2, U3, U4 over the logged samples [N m/s]",
    "sat_frac": "fraction of logged samples with a commanded rotor thrust outside [0, thrust_max] "
                "(0 without motor limits)",
    "dob_*": "max |d - dhat| of the DOB per channel for t >= t_skip_s [N, N m]",
    "margin_l*": "bound conditions (49, 65, 80): l_j - max ||h_j e_j||_inf for t >= t_skip_s; "
                 "> 0 holds",
    "statistics": "over the flights that did not diverge; percentiles by linear interpolation",
    "divergence_rate_ci95": "Wilson score interval, 95 %",
}


def flight_metrics(cfg: Config, params: Params, gains: Gains, key, settle: float,
                   model: Params) -> dict:
    """Fly the plant `params` with a controller built on `model`, reduced on the fly to the
    columns of `METRICS` (see `DEFINITIONS`) and `diverged`."""
    stats, diverged = metrics.flight_stats(cfg, model, params, gains, key, settle)
    ex = metrics.exact(stats, gains, cfg.dt * cfg.log_every)
    out = {c: ex[c] for c in FIGURES}
    out.update(zip(DOB_COLS, ex["dob"]))
    out.update(zip(MARGIN_COLS, ex["margins"]))
    return out | {"diverged": diverged}
