"""Robust tuning over scenarios 1–3, gated, with figures: the Adam run behind the headline.

    python -m experiments.tune_robust [--out DIR] [--preset NAME] [--plots-only] [TUNER FLAGS ...]

Runs `python -m tuning.optimize` with the flags of `PRESETS[NAME]` (default `adam`: the run of
results/tuning_adam, the headline until 2026-12-24 and one end of today's, results/tuning/run.sh;
`16var` and `field-tanh` reproduce earlier candidates (docs/candidates.md); any extra flag is
passed on and overrides them) and `--out DIR/tuned_gains.yaml --history DIR/history.json`,
then draws from what it wrote:
`cost_curve.png` (training loss, objective and each penalty per step; only where DIR holds a
history), `gate.png` (the validation gate's figures, paper vs tuned, per scenario, `sat` law) and,
per scenario, `SCEN_flight0.png` (validation flight 0 flown with both gain sets: position errors,
attitude, controls). `--plots-only` draws the figures from DIR without tuning: the headline's,
`--plots-only --out results/tuning`, come so from the gate's one-step run on its gains.
DIR defaults to results/tuning_adam.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys
from pathlib import Path

import jax
import numpy as np
import yaml
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from dobjax import simulate
from experiments import plotting as pl
from tuning import optimize, training, uncertainty
from tuning.gains_io import load_gains, resolve_gains
from tuning.io import cli_errors

# Scenarios 1–3 in training, 28 variables, tanh law (results/tuning_field: the gate refused it on
# one scenario-3 flight's tilt under the sat law)
FIELD_TANH = ["--scenario", "scenario1", "--scenario", "scenario2", "--scenario", "scenario3",
              "--tune-filters", "--chatter-margin", "0.1", "--saturation-margin", "0.5",
              "--regrow", "1.19", "--seeds", "8", "--horizon", "25", "--steps", "60",
              "--validate", "512"]
# The Adam run (results/tuning_adam): the same, trained on the sat law that the gate judges
ADAM = FIELD_TANH + ["--law", "sat"]
# The headline before it (results/tuning_16var): scenarios 1 and 2, 16 variables, scenario 3 in
# the gate only
SIXTEEN = ["--scenario", "scenario1", "--scenario", "scenario2", "--seeds", "8", "--horizon", "25",
           "--steps", "60", "--validate", "512", "--gate-scenario", "scenario3"]
PRESETS = {"adam": ADAM, "16var": SIXTEEN, "field-tanh": FIELD_TANH}
PENALTIES = ("pen_bound", "pen_tilt", "pen_chatter", "pen_saturation")


def cost_curve(history, path):
    fig = Figure(figsize=(7, 4), layout="constrained", dpi=110)
    FigureCanvasAgg(fig)
    ax = fig.subplots()
    steps = [h["step"] for h in history]
    losses = [h["loss"] for h in history]
    positive = min(losses) > 0
    loss_ax = ax if positive else ax.twinx()  # --combine log: a mean of logs, on a linear axis
    loss_ax.plot(steps, losses, "k-o", ms=3)
    ax.plot([], [], "k-o", ms=3, label="loss" if positive else "loss (right axis, linear)")
    ax.semilogy(steps, [h["objective"] for h in history], label="objective (× paper)")
    for p in PENALTIES:
        ax.semilogy(steps, [max(h.get(p, 0.0), 1e-6) for h in history], lw=1,
                    label=p.replace("pen_", "penalty: "))
    rejected = [h["step"] for h in history if not h["accepted"]]
    if rejected:
        loss_ax.plot(rejected, [history[s]["loss"] for s in rejected], "rx")
        ax.plot([], [], "rx", label="rejected step")
    ax.set_ylim(bottom=1e-6)
    ax.set_xlabel("optimizer step")
    ax.set_ylabel("relative to the paper gains")
    ax.grid(True, alpha=0.3, which="both")
    ax.legend(fontsize=7)
    ax.set_title("Robust tuning: training loss per step, on that step's training flights")
    pl.save(fig, path)


GATE_BARS = (("late RMS p50 [mm]", lambda f: f["rms_late_mm"]["p50"]),
             ("late RMS p99 [mm]", lambda f: f["rms_late_mm"]["p99"]),
             ("max tilt p95 [deg]", lambda f: f["tilt_deg"]["p95"]),
             ("chattering U3 [N m/s]", lambda f: f["chatter"][1]),
             ("diverged [%]", lambda f: 100 * f["diverged"] / f["flights"]))


def gate_figure(validation: dict, path):
    """Bars of the gate's `sat` figures, paper vs tuned, one panel per figure, per scenario."""
    names = list(validation)
    fig = Figure(figsize=(3.2 * len(GATE_BARS), 3.4), layout="constrained", dpi=110)
    FigureCanvasAgg(fig)
    x = np.arange(len(names))
    for ax, (title, get) in zip(fig.subplots(1, len(GATE_BARS)), GATE_BARS, strict=True):
        for i, (who, color) in enumerate((("paper", "tab:gray"), ("tuned", "tab:blue"))):
            ax.bar(x + 0.4 * (i - 0.5), [get(validation[n]["sat"][who]) for n in names], 0.4,
                   color=color, label=who)
        ax.set_xticks(x, names, fontsize=8)
        ax.set_title(title, fontsize=9)
        ax.grid(True, axis="y", alpha=0.3)
    ax.legend(fontsize=8)
    fig.suptitle("Validation gate, fresh flights, sat law")
    pl.save(fig, path)


def validation_flight(prov: dict, name: str, index: int = 0, seed: int | None = None,
                      horizon: float | None = None):
    """(cfg, nominal, plant, turbulence key) of validation flight `index` of scenario `name`,
    drawn as the gate of provenance `prov` drew it (its spec, overrides, horizon and dt), from
    base seed `seed` (default the file's), flown with the `sat` law for `horizon` seconds (default
    the gate's; the draws stay the gate's)."""
    entries = uncertainty.apply_overrides(uncertainty.load_spec(prov["spec"]), prov["vary"])
    cfg, nominal, spec, _ = training.scenario_spec(name, entries, prov["horizon"], prov["dt"],
                                                   prov["settle"])
    cfg = dataclasses.replace(cfg, disc="sat", horizon=cfg.horizon if horizon is None else horizon)
    plants, keys = training.draw_flights(spec, prov["seed"] if seed is None else seed, index, 1,
                                         nominal)
    return cfg, nominal, jax.tree.map(lambda a: a[0], plants), keys[0]


def fly(cfg, nominal, plant, key, gains: dict) -> dict:
    """{label: trajectory (NumPy)} of one flight per gain set of `gains` ({label: Gains}), the
    controller on the nominal model."""
    return {who: jax.tree.map(np.asarray, simulate(cfg, plant, g, key, model_params=nominal))
            for who, g in gains.items()}


def fly_both(cfg, nominal, plant, key, paper, tuned) -> dict:
    """{"paper", "tuned": trajectory (NumPy)} of one flight."""
    return fly(cfg, nominal, plant, key, {"paper": paper, "tuned": tuned})


COLORS = ("tab:gray", "tab:blue", "tab:orange", "tab:green")  # the first gain set: the paper's


def _legend(who: str) -> str:
    """"paper" → "paper gains", "tuned_gains" → "tuned gains"."""
    name = who.replace("_", " ")
    return name if name.endswith("gains") else f"{name} gains"


def draw_flight(trajs: dict, nominal, title: str, out: Path, stem: str):
    """Position errors, attitude and controls of each gain set of `trajs` ({label: trajectory},
    at most four): out/STEM_{position, …}.png."""
    curves = [pl.Curve(pl.Line(who, _legend(who), {"color": color}), traj,
                       np.asarray(nominal.x1d), np.asarray(nominal.x5d))
              for (who, traj), color in zip(trajs.items(), COLORS)]
    for kind, what in ((pl.POSITION_ERRORS, "position"), (pl.ATTITUDE, "attitude"),
                       (pl.CONTROLS, "controls")):
        pl.save(pl.figure(kind, curves, f"{title}: {what}"), out / f"{stem}_{what}.png")


def flight_figures(prov: dict, paper, tuned, out: Path):
    """Validation flight 0 of each scenario, both gain sets, `sat` law."""
    for name in prov["scenario"]:
        cfg, nominal, plant, key = validation_flight(prov, name)
        draw_flight(fly_both(cfg, nominal, plant, key, paper, tuned), nominal,
                    f"{name}, validation flight 0 (sat)", out, f"{name}_flight0")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="results/tuning_adam", help="output folder")
    ap.add_argument("--plots-only", action="store_true", help="only redraw the figures")
    ap.add_argument("--preset", choices=PRESETS, default="adam",
                    help="tuner flags: the Adam run's (default) or an earlier candidate's")
    args, tuner_flags = ap.parse_known_args(argv)
    out = Path(args.out)
    gains_file, history = out / "tuned_gains.yaml", out / "history.json"
    if not args.plots_only:
        rc = optimize.main(PRESETS[args.preset] + tuner_flags
                           + ["--out", str(gains_file), "--history", str(history)])
        if rc:
            return rc
    if not gains_file.is_file():
        raise ValueError(f"{gains_file}: no tuned gains to plot (the gate rejected them, or "
                         f"the tuner has not run)")
    prov = yaml.safe_load(gains_file.read_text())["provenance"]
    if history.is_file():
        cost_curve(json.loads(history.read_text()), out / "cost_curve.png")
    gate_figure(prov["validation"], out / "gate.png")
    flight_figures(prov, resolve_gains("paper"), load_gains(gains_file), out)
    return 0


if __name__ == "__main__":
    sys.exit(cli_errors(main))
