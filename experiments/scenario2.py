"""Test scenario 2 of the paper (§4, Figs 8–10): rotor lag as unmodeled dynamics, no wind.

    python -m experiments.scenario2 [--out DIR] [--gains FILE] [--horizon S] [--airframe FILE]

Flies the paper's controller ("BS with sat"), the baseline of ref. [32] ("BS without sat",
L_d = 20 I) and the baseline at L_d = 4 I, which diverges: it is drawn up to its divergence (✕),
clipped to the y-range of the other two. Writes the three figures and `metrics.json` into `--out`
(default results/scenario2). `--gains` replaces the paper controller's gains only.
"""

from __future__ import annotations

import sys

import experiments as ex
from dobjax import scenarios
from experiments import plotting as pl
from tuning.gains_io import resolve_gains
from tuning.io import cli_errors

LINES = [
    pl.Line("paper", "BS with sat (this paper)", {"color": "tab:blue"}),
    pl.Line("baseline", "BS without sat [32], $L_d = 20I$", {"color": "tab:orange"}),
    pl.Line("baseline_Ld4", "BS without sat [32], $L_d = 4I$",
            {"color": "tab:red", "ls": "--"}, scale=False),
]
S2 = "Test scenario 2"
ZOOM_S = 10.0  # the figures show the first seconds: every flight has settled (or diverged) by then



def figures(t_max: float, horizon: float) -> list[pl.Spec]:
    """Figs 8–10, titled with the time window they show."""
    window = f" (first {t_max:g} s of {horizon:g} s)" if t_max < horizon else ""
    return [
        pl.Spec("fig8_position_errors.png", pl.POSITION_ERRORS,
                f"Fig. 8 — {S2}: position errors{window}", LINES),
        pl.Spec("fig9_attitude.png", pl.ATTITUDE,
                f"Fig. 9 — {S2}: roll, pitch and heading (yaw) error{window}", LINES),
        pl.Spec("fig10_controls.png", pl.CONTROLS, f"Fig. 10 — {S2}: control inputs{window}",
                LINES),
    ]


def runs(gains_spec: str, horizon: float, airframe=None) -> list[ex.Run]:
    """The paper's controller (Table 4 or a gains file), the baseline [32], and it at L_d = 4 I."""
    gains = resolve_gains(gains_spec, scenarios.scenario2("paper")[2])._asdict()
    common = ex.overrides(horizon, airframe)
    return [
        ex.Run("paper", *scenarios.scenario2("paper", **common, **gains)),
        ex.Run("baseline", *scenarios.scenario2("baseline", **common)),
        ex.Run("baseline_Ld4", *scenarios.scenario2("baseline", Ld=[4.0] * 6, **common)),
    ]


def main(argv=None) -> int:
    args = ex.parse(__doc__.splitlines()[0], "results/scenario2", argv, seed=False)
    ex.use_float64()
    todo = runs(args.gains, args.horizon, args.airframe)
    flights = ex.fly_all(todo, 0, "scenario 2", args.out)
    t_max = min(ZOOM_S, args.horizon)
    ex.publish(args.out, "scenario2", figures(t_max, args.horizon), todo, flights, t_max=t_max,
               paper_figures="8-10", horizon_s=args.horizon, gains=args.gains,
               airframe=ex.airframe_record(args.airframe))
    return 0


if __name__ == "__main__":
    sys.exit(cli_errors(main))
