"""Prototype, not kept: the DOB driven by the wrench of the limited rotor thrusts (anti-windup).

    AW=1 PYTHONPATH=. python results/sensitivity/dob_antiwindup/run.py ARGS   # ARGS of experiments.sensitivity

With AW=1 and motor limits on (scenario 3), `controller.control` feeds the DOB (eq 27) with
Mix · clip(Mix⁻¹ U, 0, T_max) at the model's nominal T_max instead of U, so that the DOB does not
read the wrench the saturated rotors cannot give as a disturbance. AW=0 runs the committed code.
"""
import os, sys
import dobjax.controller as C
from dobjax import faults, model, observer

def control(X, cs, gains, params, cfg):
    t = model.terms(X, params)
    U_d, dH, dw, dhat, dq = C.law(X, t, cs, gains, params, cfg)
    U, du = C.lead(U_d, cs.u, gains.lead, params)
    U_dob = faults.saturate(U, params, smooth=cfg.disc == "tanh") if cfg.actuator_limits else U
    dz = observer.rate(dhat, X, U_dob, gains.Ld, params, t)
    return U, C.CtrlState(dH, dw, dz, du, dq), dhat

if os.environ.get("AW") == "1":
    C.control = control
from tuning.io import cli_errors
from experiments import sensitivity
sys.exit(cli_errors(sensitivity.main))
