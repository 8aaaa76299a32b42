"""Scenario 3 (field conditions) next to scenario 1, and where the paper's gains stop working.

    python -m experiments.scenario3 [--out DIR] [--gains FILE] [--seed N] [--horizon S]
        [--airframe FILE]
    python -m experiments.scenario3 --grid [--seeds 64] [--grid-horizon 40] [--resume]
        [--rates 1000 500 250 100 50] [--noise 0 0.5 1 2 4] [--twr 1.5 2 3]

Flights (default): the paper's gains (or `--gains`) in scenario 1 and in scenario 3 — rotor lag,
motor saturation, sensor noise, 250 Hz control one sample late — on the same turbulence seed.
Writes into `--out` (default results/scenario3): s3_position_errors.png, s3_attitude.png,
s3_rotors.png (the four rotor thrusts acting on the body and those commanded, against the
limits [0, thrust_max], the front rotor's λ·thrust_max after the failure),
s3_measured.png (what the controller saw against the true state, a 0.2 s window) and
metrics.json.

Grid (`--grid`): control rate (1000, 500, 250, 100, 50 Hz) × sensor noise (×0, ×0.5, ×1, ×2, ×4
the default `Params.noise_std`) × thrust-to-weight (1.5, 2, 3; thrust_max = TWR·m·g/4), every
other setting scenario 3's, `--seeds` flights per cell with the sweep's machinery
(`tuning.montecarlo.run`: flight i's turbulence and sensor noise from fold_in(key(seed), i), no
model uncertainty, the same flights in every cell), in float32 as the sweep. 40 s by default:
the gusts (10–25 s) and the failure at 30 s, 10 s after it. Per cell: the divergence rate
(Wilson 95 % interval) and the late RMS position error (t ≥ 10 s, flights that did not diverge).
Writes grid.json, grid.md and grid_heatmap.png; grid.json is rewritten after every cell, and
`--resume` keeps the cells of an interrupted run with the same settings.
"""

from __future__ import annotations

import io
import json
import sys
import time
from pathlib import Path
from typing import NamedTuple

import numpy as np

import experiments as ex
from dobjax import faults, scenarios
from experiments import plotting as pl
from tuning.gains_io import resolve_gains
from tuning.io import check_flags, cli_errors, prepare_folder, to_json, write_atomic

RATES = (1000.0, 500.0, 250.0, 100.0, 50.0)  # [Hz]
NOISE = (0.0, 0.5, 1.0, 2.0, 4.0)  # factors on the default Params.noise_std
TWR = (1.5, 2.0, 3.0)  # thrust-to-weight ratios
SETTLE = 10.0  # [s] late window of the grid's RMS error
BATCH = 16  # flights vmapped together (fixes the last bits, as the sweep's --batch)

S1 = pl.Line("s1", "scenario 1 (paper conditions)", {"color": "tab:blue", "lw": 0.8})
S3 = pl.Line("s3", "scenario 3 (field conditions)", {"color": "tab:red", "lw": 0.8})
S3_CMD = pl.Line("s3_cmd", "scenario 3, commanded", {"color": "tab:red", "lw": 0.6, "ls": "--",
                                                     "alpha": 0.5, "zorder": 1}, scale=False)
LIMIT = pl.Line("limit", "limits (front rotor: λ·thrust_max after the failure)",
                {"color": "black", "lw": 1.0, "ls": ":"})
S3_TRUE = pl.Line("s3", "true state", {"color": "black", "lw": 1.2})
S3_SEEN = pl.Line("s3_seen", "measured (what the controller saw)",
                  {"color": "tab:red", "lw": 0.9, "drawstyle": "steps-post"})


class RotorTrace(NamedTuple):
    """What the rotor figure draws of a flight: per-rotor thrusts instead of wrenches."""

    t: np.ndarray  # (N,) [s]
    X: np.ndarray  # (N, 12): where a diverged flight froze
    diverged: bool
    T: np.ndarray  # (N, 4) rotor thrusts [N]


ROTORS = pl.Kind([(f"rotor {i}" + (" (front)" if i == 1 else ""), f"$T_{i}$ [N]")
                  for i in (1, 2, 3, 4)], (2, 2), lambda c: c.traj.T)
MEASURED = pl.Kind([("x", "x [m]"), ("altitude z", "z [m]"), ("roll", r"$\phi$ [deg]"),
                    ("roll rate", "p [deg/s]")], (2, 2),
                   lambda c: c.traj.X[:, [0, 8, 4, 6]] * [1.0, 1.0, 180 / np.pi, 180 / np.pi])
WINDOW_START, WINDOW_S = 20.0, 0.2  # [s] the measured-vs-true figure: 50 control periods


def window(horizon: float) -> tuple[float, float]:
    """The measured-vs-true figure's time span: from 20 s, or the flight's last 0.2 s."""
    start = max(0.0, min(WINDOW_START, horizon - WINDOW_S))
    return start, min(start + WINDOW_S, horizon)


def runs(gains_spec: str, horizon: float, airframe=None) -> list[ex.Run]:
    """Scenario 1 and scenario 3 with the same gains (Table 4 or a gains file)."""
    gains = resolve_gains(gains_spec, scenarios.scenario1()[2])._asdict()
    common = ex.overrides(horizon, airframe)
    return [ex.Run(name, *scenarios.get(name, **common, **gains))
            for name in ("scenario1", "scenario3")]


def derived_flights(todo: list[ex.Run], flights: dict, span) -> tuple[dict, dict]:
    """(runs, traces) of every curve the figures draw, by Line name."""
    s1, s3 = (flights[r.name].traj for r in todo)
    p3 = todo[1].params
    Mi = np.linalg.inv(np.asarray(faults.mixer(p3)))  # both scenarios fly the same airframe

    def rotors(traj, wrench):
        return RotorTrace(traj.t, traj.X, traj.diverged, wrench @ Mi.T)

    front = np.where(s3.t >= float(p3.t_fail), float(p3.lam), 1.0) * float(p3.thrust_max)
    limit = np.column_stack([front] + [np.full_like(front, float(p3.thrust_max))] * 3)
    seen = s3._replace(X=s3.X_measured)
    keep = (s3.t >= span[0] - 1e-9) & (s3.t <= span[1] + 1e-9)
    traces = {"s1": s1, "s3": s3, "s1_rotors": rotors(s1, s1.U_applied),
              "s3_rotors": rotors(s3, s3.U_applied), "s3_cmd": rotors(s3, s3.U),
              "limit": RotorTrace(s3.t, s3.X, False, limit),
              "s3_window": _window(s3, keep), "s3_seen_window": _window(seen, keep)}
    return {k: todo[0] if k.startswith("s1") else todo[1] for k in traces}, traces


def _window(traj, keep):
    return type(traj)(*(f[keep] if np.ndim(f) else f for f in traj))


def figures() -> list[pl.Spec]:
    return [
        pl.Spec("s3_position_errors.png", pl.POSITION_ERRORS,
                "Position errors: paper gains in scenario 1 and in field conditions", [S1, S3]),
        pl.Spec("s3_attitude.png", pl.ATTITUDE,
                "Roll, pitch and heading error: scenario 1 and field conditions", [S1, S3]),
        pl.Spec("s3_rotors.png", ROTORS, "Rotor thrusts acting on the body against their limits",
                [S3._replace(run="s3_rotors"), S1._replace(run="s1_rotors", style=S1.style | {
                    "lw": 1.2, "zorder": 3}), LIMIT, S3_CMD],
                "scenario 3: thrust-to-weight 2, rotor lag 20 rad/s; commanded (dashed) may lie "
                "outside the limits"),
    ]


def measured_figure(by_name: dict, trajs: dict, span, out: Path) -> None:
    """The measured vs true state in a short window, where the hold and the noise show."""
    lines = [S3_TRUE._replace(run="s3_window"), S3_SEEN._replace(run="s3_seen_window")]
    spec = pl.Spec("s3_measured.png", MEASURED,
                   f"Scenario 3: measured vs true state, t = {span[0]:g}–{span[1]:g} s",
                   lines, "250 Hz samples (held, drawn as steps) with RTK-GNSS + IMU noise; the "
                          "command acts one sample later")
    curves = [pl.Curve(ln, trajs[ln.run], np.asarray(by_name[ln.run].params.x1d),
                       np.asarray(by_name[ln.run].params.x5d)) for ln in lines]
    fig = pl.figure(spec.kind, curves, spec.title, t_max=span[1], note=spec.note)
    for ax in fig.axes:
        ax.set_xlim(*span)
        ax.relim(visible_only=True)
        ax.autoscale_view()
    pl.save(fig, out / spec.file)


def field_metrics(traj, params) -> dict:
    """What scenario 3 adds to `experiments.metrics.flight_metrics`: saturation and sensing."""
    cmd = np.asarray(traj.rotor_cmd)
    outside = (cmd < 0) | (cmd > float(params.thrust_max))
    err = np.asarray(traj.X_measured) - np.asarray(traj.X)
    blocks = {"position_m": [0, 1, 8], "velocity_m_s": [2, 3, 10], "angles_rad": [4, 5, 9],
              "rates_rad_s": [6, 7, 11]}
    return {
        "thrust_max_N": float(params.thrust_max),
        "saturated_fraction_any_rotor": float(np.mean(outside.any(axis=1))),
        "saturated_fraction_per_rotor": outside.mean(axis=0).tolist(),
        "max_rotor_command_N": cmd.max(axis=0).tolist(),
        "min_rotor_command_N": cmd.min(axis=0).tolist(),
        "measured_minus_true_rms": {k: float(np.sqrt(np.mean(err[:, i] ** 2)))
                                    for k, i in blocks.items()},
    }


def fly(args) -> int:
    todo = runs(args.gains, args.horizon, args.airframe)
    flights = ex.fly_all(todo, args.seed, "scenario 1 and 3", args.out)
    span = window(args.horizon)
    by_name, trajs = derived_flights(todo, flights, span)
    out = Path(args.out)
    ex.stage(f"writing figures and metrics.json to {out}")
    pl.write_figures(figures(), by_name, trajs, out, pl.scenario1_events(todo[0].params))
    measured_figure(by_name, trajs, span, out)
    doc = ex.report("scenario3", todo, flights, seed=args.seed, horizon_s=args.horizon,
                    gains=args.gains, airframe=ex.airframe_record(args.airframe))
    for run in todo:
        doc["runs"][run.name] |= field_metrics(flights[run.name].traj, run.params)
    doc["definitions"] |= {
        "saturated_fraction_*": "fraction of logged samples with a commanded rotor thrust "
                                "outside [0, thrust_max] (scenario 1 has no limit: what a "
                                "thrust-to-weight-2 quad could not have given)",
        "measured_minus_true_rms": "RMS of X_measured - X over the logged samples (held "
                                   "samples: noise and the change since the last sample)"}
    ex.write_json(out / "metrics.json", doc)
    return 0


# ---------------------------------------------------------------------------------- the grid

class Axes(NamedTuple):
    """The grid: control rates [Hz], noise factors, thrust-to-weight ratios."""

    rates: tuple
    noise: tuple
    twr: tuple


def cell_key(rate: float, noise: float, twr: float) -> str:
    return f"rate={rate:g}Hz,noise=x{noise:g},twr={twr:g}"


def fly_cell(cfg, nominal, gains, rate, noise, twr, n, seed) -> dict:
    """One grid cell: n flights of the sweep's machinery, reduced to the figures of the table."""
    from tuning import montecarlo, stats

    p = nominal._replace(noise_std=np.asarray(nominal.noise_std) * noise,
                         thrust_max=twr * float(nominal.m) * float(nominal.g) / 4)
    res = montecarlo.run(cfg, p, {"paper": gains}, (), n, seed=seed, chunk=n, batch=BATCH,
                         settle=SETTLE)
    m = res.metrics["paper"]
    div = m["diverged"].astype(bool)
    k, ok = int(div.sum()), ~div
    return dict(rate_hz=rate, noise_scale=noise, thrust_to_weight=twr, flights=n, diverged=k,
                divergence_rate=k / n, divergence_rate_ci95=list(stats.wilson_interval(k, n)),
                late_rms_pos_m=stats.describe(m["rms_pos_m"][ok]),
                max_tilt_deg=stats.describe(m["max_tilt_deg"][ok]),
                sat_frac=stats.describe(m["sat_frac"][ok]))


def grid(args) -> int:
    from dobjax.params import validate

    out = Path(args.out)
    gains = resolve_gains(args.gains, scenarios.scenario3()[2])
    base = ex.overrides(args.grid_horizon, args.airframe) | {"log_every": 10}
    axes = Axes(tuple(args.rates), tuple(args.noise), tuple(args.twr))
    settings = dict(seeds=args.seeds, seed=args.seed, horizon_s=args.grid_horizon,
                    settle_s=SETTLE, gains=args.gains, batch=BATCH,
                    airframe=ex.airframe_record(args.airframe), rates_hz=list(axes.rates),
                    noise_scales=list(axes.noise), thrust_to_weight=list(axes.twr))
    configs = {rate: scenarios.scenario3(control_rate=rate, **base) for rate in axes.rates}
    for cfg, nominal, _ in configs.values():
        for twr in axes.twr:
            validate(cfg, nominal._replace(thrust_max=twr * nominal.m * nominal.g / 4), gains)
    prepare_folder(out)
    cells = {}
    path = out / "grid.json"
    if args.resume and path.exists():
        old = json.loads(path.read_text())
        if old.get("settings") == json.loads(to_json(settings)):
            cells = old["cells"]
    for rate, (cfg, nominal, _) in configs.items():
        for noise in axes.noise:
            for twr in axes.twr:
                key = cell_key(rate, noise, twr)
                if key in cells:
                    continue
                start = time.perf_counter()
                cells[key] = fly_cell(cfg, nominal, gains, rate, noise, twr, args.seeds,
                                      args.seed) | {"wall_s": time.perf_counter() - start}
                ex.stage(f"{key}: {cells[key]['diverged']}/{args.seeds} diverged "
                         f"({cells[key]['wall_s']:.0f} s)")
                ex.write_json(path, {"settings": settings, "cells": cells})
    write_atomic(out / "grid.md", grid_table(cells, axes))
    write_atomic(out / "grid_heatmap.png", heatmap(cells, axes))
    return 0


def _cell(cells, rate, noise, twr):
    return cells[cell_key(rate, noise, twr)]


def _late_median_cm(c) -> float:
    return float("nan") if c["late_rms_pos_m"] is None else 100 * c["late_rms_pos_m"]["p50"]


def grid_table(cells: dict, axes: Axes) -> str:
    """Markdown: one table per thrust-to-weight ratio, rate × noise, 'divergence % · median late
    RMS cm'."""
    lines = ["# Paper gains in field conditions: divergence rate · median late RMS error", "",
             "Each entry: % of flights diverged (|roll| or |pitch| > 1.4 rad) · median over the "
             "others of the RMS position error for t ≥ 10 s [cm]; '—' where every flight diverged.",
             ""]
    for twr in axes.twr:
        lines += [f"## thrust-to-weight {twr:g}", "",
                  "| rate \\ noise | " + " | ".join(f"×{n:g}" for n in axes.noise) + " |",
                  "|---" * (len(axes.noise) + 1) + "|"]
        for rate in axes.rates:
            row = []
            for noise in axes.noise:
                c = _cell(cells, rate, noise, twr)
                late = _late_median_cm(c)
                row.append(f"{100 * c['divergence_rate']:.0f} % · "
                           + ("—" if np.isnan(late) else f"{late:.1f}"))
            lines.append(f"| {rate:g} Hz | " + " | ".join(row) + " |")
        lines.append("")
    return "\n".join(lines)


def heatmap(cells: dict, axes: Axes) -> bytes:
    """PNG: divergence rate (top) and median late RMS error (bottom), one column per TWR."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    rates, noise, twrs = axes
    fig = Figure(figsize=(4.2 * len(twrs) + 1, 7.5), layout="constrained", dpi=110)
    FigureCanvasAgg(fig)
    panels = fig.subplots(2, len(twrs), squeeze=False)
    rows = [("divergence rate [%]", lambda c: 100 * c["divergence_rate"], "Reds", (0, 100)),
            ("median late RMS position error [cm]", _late_median_cm, "viridis", None)]
    for r, (label, value, cmap, lim) in enumerate(rows):
        data = np.array([[[value(_cell(cells, rate, n, twr)) for n in noise] for rate in rates]
                         for twr in twrs])
        finite = data[np.isfinite(data)]
        lim = lim or ((finite.min(), finite.max()) if finite.size else (0, 1))
        for j, twr in enumerate(twrs):
            ax = panels[r, j]
            im = ax.imshow(data[j], cmap=cmap, vmin=lim[0], vmax=lim[1], aspect="auto")
            for (a, b), v in np.ndenumerate(data[j]):
                ax.text(b, a, "all\ndiverged" if np.isnan(v) else f"{v:.0f}" if r == 0
                        else f"{v:.1f}", ha="center", va="center", fontsize=8,
                        color="black" if np.isnan(v) or (r == 0 and v <= 50) else "white")
            ax.set_xticks(range(len(noise)), [f"×{n:g}" for n in noise])
            ax.set_yticks(range(len(rates)), [f"{x:g} Hz" for x in rates])
            ax.set_xlabel("sensor noise (× default std)")
            ax.set_ylabel("control rate")
            ax.set_title(f"thrust-to-weight {twr:g}", fontsize=10)
        fig.colorbar(im, ax=panels[r, :].tolist(), label=label, shrink=0.9)
    fig.suptitle("Paper gains in field conditions (scenario 3, 40 s: gusts and the failure)")
    buf = io.BytesIO()
    fig.savefig(buf, format="png")
    return buf.getvalue()


def main(argv=None) -> int:
    args = ex.parse(__doc__.splitlines()[0], "results/scenario3", argv, extra=_grid_flags)
    check_flags(args, positive=("seeds", "grid_horizon", "rates", "twr"),
                non_negative=("noise",))
    if args.grid:  # float32, as the sweep: 4800 flights
        return grid(args)
    ex.use_float64()
    return fly(args)


def _grid_flags(ap) -> None:
    ap.add_argument("--grid", action="store_true", help="fly the rate × noise × TWR grid")
    ap.add_argument("--seeds", type=int, default=64, help="flights per grid cell (default 64)")
    ap.add_argument("--grid-horizon", type=float, default=40.0,
                    help="grid flight length [s] (default 40: 10 s past the failure)")
    ap.add_argument("--resume", action="store_true", help="keep the cells grid.json has")
    ap.add_argument("--rates", type=float, nargs="+", default=list(RATES), help="[Hz]")
    ap.add_argument("--noise", type=float, nargs="+", default=list(NOISE),
                    help="factors on the default sensor-noise std")
    ap.add_argument("--twr", type=float, nargs="+", default=list(TWR),
                    help="thrust-to-weight ratios")


if __name__ == "__main__":
    sys.exit(cli_errors(main))
