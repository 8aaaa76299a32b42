"""Test scenario 1 of the paper (§4, Figs 1–7): wind, gusts, Dryden turbulence, rotor failure.

    python -m experiments.scenario1 [--out DIR] [--gains FILE] [--seed N] [--horizon S]
        [--airframe FILE]

Flies the paper's controller with `sat` (Figs 1–5) and with `sgn` (Figs 6–7, `sat` overlaid in
black for comparison) and writes the seven figures and `metrics.json` into `--out` (default
results/scenario1). `--gains` flies both with a gains YAML instead of Table 4.
"""

from __future__ import annotations

import sys

import experiments as ex
from dobjax import scenarios
from experiments import plotting as pl
from tuning.gains_io import resolve_gains
from tuning.io import cli_errors

SAT = pl.Line("sat", "sat", {"color": "tab:blue"})
SAT_REF = pl.Line("sat", "sat (Figs 3–5)", {"color": "black", "lw": 0.8, "alpha": 0.8})
SGN = pl.Line("sgn", "sgn", {"color": "tab:blue"})
S1 = "Test scenario 1"
SGN_NOTE = ("U is logged at the 1 ms RK4 step boundaries; sgn switches inside each step, so these "
            "samples are biased (U2, U3 by about l4·I ≈ 0.8 N m)")

FIGURES = [
    pl.Spec("fig1_disturbances.png", pl.DISTURBANCES,
            f"Fig. 1 — {S1}: disturbing forces and moments (sat)", [SAT]),
    pl.Spec("fig2_dob_error.png", pl.DOB_ERRORS,
            f"Fig. 2 — {S1}: disturbance observer estimation error (sat)", [SAT]),
    pl.Spec("fig3_position_errors.png", pl.POSITION_ERRORS,
            f"Fig. 3 — {S1}: position errors (sat)", [SAT]),
    pl.Spec("fig4_attitude.png", pl.ATTITUDE,
            f"Fig. 4 — {S1}: roll, pitch and heading error (sat)", [SAT]),
    pl.Spec("fig5_controls.png", pl.CONTROLS, f"Fig. 5 — {S1}: control inputs (sat)", [SAT]),
    pl.Spec("fig6_errors_sgn.png", pl.OUTPUT_ERRORS,
            f"Fig. 6 — {S1}: output errors using sgn", [SGN, SAT_REF]),
    pl.Spec("fig7_controls_sgn.png", pl.CONTROLS,
            f"Fig. 7 — {S1}: control inputs using sgn", [SGN, SAT_REF], SGN_NOTE),
]


def runs(gains_spec: str, horizon: float, airframe=None) -> list[ex.Run]:
    """The two flights: the `sat` law of the paper's simulations and `sgn` as printed (eq 45)."""
    gains = resolve_gains(gains_spec, scenarios.scenario1()[2])._asdict()
    common = ex.overrides(horizon, airframe)
    return [ex.Run(disc, *scenarios.scenario1(disc=disc, **common, **gains))
            for disc in ("sat", "sgn")]


def main(argv=None) -> int:
    args = ex.parse(__doc__.splitlines()[0], "results/scenario1", argv)
    ex.use_float64()
    todo = runs(args.gains, args.horizon, args.airframe)
    flights = ex.fly_all(todo, args.seed, "scenario 1", args.out)
    ex.publish(args.out, "scenario1", FIGURES, todo, flights, pl.scenario1_events(todo[0].params),
               paper_figures="1-7", seed=args.seed, horizon_s=args.horizon, gains=args.gains,
               airframe=ex.airframe_record(args.airframe))
    return 0


if __name__ == "__main__":
    sys.exit(cli_errors(main))
