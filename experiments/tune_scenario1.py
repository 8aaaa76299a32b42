"""Tune scenario 1 by gradient descent and compare the paper's gains with the tuned ones.

    python -m experiments.tune_scenario1 [--out DIR] [--seeds N] [--holdout N] [--horizon S]
                                         [--steps N] [--resume]

Runs `tuning.optimize` (k, l, L_d, ε and the filter a's, tanh law, mean objective) on `--seeds`
training seeds, then flies both gain sets on `--holdout` held-out seeds (disjoint, same run) and
writes into `--out` (default results/tuning): tuned_gains.yaml, history.json, summary.json and the
figures cost_curve.png, rms_histogram.png, position_errors.png, attitude.png, controls.png.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import jax
import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from dobjax import scenarios, simulate_batch
from experiments import metrics
from experiments import plotting as pl
from tuning import cost, optimize
from tuning.gains_io import load_gains
from tuning.io import cli_errors, write_atomic

CHATTER_FLIGHTS = 16  # held-out flights flown with full logs for chattering and the plots


def parse_args(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="results/tuning", help="output folder")
    ap.add_argument("--seeds", type=int, default=16, help="training seeds")
    ap.add_argument("--holdout", type=int, default=256, help="held-out seeds")
    ap.add_argument("--horizon", type=float, default=30.0, help="flight length [s]")
    ap.add_argument("--steps", type=int, default=40, help="optimizer steps")
    ap.add_argument("--lr", type=float, default=0.05, help="learning rate on log-gains")
    ap.add_argument("--resume", action="store_true", help="resume the tuning checkpoint")
    return ap.parse_args(argv)


def cost_curve(history, path):
    fig = Figure(figsize=(7, 4), layout="constrained", dpi=110)
    FigureCanvasAgg(fig)
    ax = fig.subplots()
    steps = [h["step"] for h in history]
    ax.semilogy(steps, [h["objective"] for h in history], label="tracking + effort (training)")
    ax.semilogy(steps, [max(h["penalty"], 1e-12) for h in history], label="bound penalty")
    ax.set_xlabel("optimizer step")
    ax.set_ylabel("cost [m²]")
    ax.set_ylim(bottom=1e-4)
    ax.grid(True, alpha=0.3, which="both")
    ax.legend()
    ax.set_title("Gradient tuning on scenario 1: training cost")
    pl.save(fig, path)


def rms_histogram(ev_paper, ev_tuned, path):
    fig = Figure(figsize=(10, 4), layout="constrained", dpi=110)
    FigureCanvasAgg(fig)
    for ax, key, title in zip(fig.subplots(1, 2), ("rms", "rms_late"),
                              ("whole flight", f"t ≥ {cost.T_LATE:g} s (disturbance rejection)"),
                              strict=True):
        for ev, name in ((ev_paper, "paper (Table 4)"), (ev_tuned, "tuned")):
            ax.hist(np.asarray(ev[key]) * 100, bins=30, alpha=0.6, label=name)
        ax.set_xlabel("RMS position error [cm]")
        ax.set_ylabel("held-out flights")
        ax.set_title(f"RMS error, {title}")
        ax.legend()
    pl.save(fig, path)


def chattering(trajs):
    """Mean over flights of the total variation per second of U2 and U3 [N m/s]."""
    t = trajs.t[0]
    return np.mean([metrics.total_variation_rate(t, U[:, 1:3]) for U in trajs.U], axis=0).tolist()


def main(argv=None) -> int:
    args = parse_args(argv)
    out = Path(args.out)
    gains_file = out / "tuned_gains.yaml"
    opt_argv = ["--scenario", "scenario1", "--seeds", str(args.seeds), "--holdout",
                str(args.holdout), "--horizon", str(args.horizon), "--steps", str(args.steps),
                "--lr", str(args.lr), "--tune-filters", "--out", str(gains_file), "--history",
                str(out / "history.json")] + (["--resume"] if args.resume else [])
    result = optimize.main(opt_argv)
    tuned = load_gains(gains_file)
    cfg, params, paper = scenarios.scenario1(horizon=args.horizon, disc="tanh")
    cc = cost.CostConfig()
    held = optimize.seed_keys(0, args.seeds, args.holdout)
    ev = {name: jax.tree.map(np.asarray, optimize._evaluate(cfg, cc, params, g, held))
          for name, g in (("paper", paper), ("tuned", tuned))}

    few = held[:CHATTER_FLIGHTS]
    trajs = {name: jax.tree.map(np.asarray, simulate_batch(cfg, params, g, few))
             for name, g in (("paper", paper), ("tuned", tuned))}
    chatter = {name: chattering(tr) for name, tr in trajs.items()}

    summary = {"command": "python -m experiments.tune_scenario1 " + " ".join(argv or sys.argv[1:]),
               "training_seeds": args.seeds, "holdout_seeds": args.holdout,
               "horizon_s": args.horizon, "disc": "tanh",
               "paper": result["paper"] | {"chattering_U2_U3": chatter["paper"]},
               "tuned": result["tuned"] | {"chattering_U2_U3": chatter["tuned"]}}
    for key in ("rms_mean", "rms_p95", "rms_late_mean", "rms_late_p95", "cost"):
        before = summary["paper"][key]
        summary[f"improvement_{key}"] = 1.0 - summary["tuned"][key] / before if before else None
    write_atomic(out / "summary.json", json.dumps(summary, indent=1))

    cost_curve(result["history"], out / "cost_curve.png")
    rms_histogram(ev["paper"], ev["tuned"], out / "rms_histogram.png")
    curves = [pl.Curve(pl.Line(name, label, {"color": color}),
                       jax.tree.map(lambda a: a[0], trajs[name]), np.asarray(params.x1d),
                       np.asarray(params.x5d))
              for name, label, color in (("paper", "paper gains (Table 4)", "tab:gray"),
                                         ("tuned", "tuned gains", "tab:blue"))]
    events = pl.scenario1_events(params)
    for kind, file, what in ((pl.POSITION_ERRORS, "position_errors.png", "position errors"),
                             (pl.ATTITUDE, "attitude.png", "roll, pitch, heading error"),
                             (pl.CONTROLS, "controls.png", "control inputs")):
        pl.save(pl.figure(kind, curves, f"Scenario 1, held-out seed: {what}, paper vs tuned",
                          events), out / file)
    print(json.dumps({k: v for k, v in summary.items() if k.startswith("improvement")}, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(cli_errors(main))
