"""The paper's experiments (scenarios 1 and 2, Figs 1–10): command-line scripts and their plumbing.

`python -m experiments.scenario1` and `python -m experiments.scenario2` fly the closed loop, write
the figures and a `metrics.json`. Flights run in float64. What both scripts share lives here (flying
and timing a set of runs, the command line, the JSON report), in `metrics` and in `plotting`.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path
from typing import NamedTuple

import jax
import numpy as np
from tqdm import tqdm

from dobjax import __version__, simulate
from dobjax.params import validate
from experiments import metrics, plotting
from tuning import airframe
from tuning.io import check_flags, prepare_folder, to_json, write_atomic

LOG_EVERY = 1  # log every RK4 step: `sgn` chatters at the step rate, coarser logs alias it to DC


class Run(NamedTuple):
    """One flight to make: a name, the scenario's (Config, Params, Gains)."""

    name: str
    cfg: object
    params: object
    gains: object


class Flight(NamedTuple):
    traj: object  # numpy Trajectory
    timings: dict  # wall_time_s (first call, JIT compile included), wall_time_cached_s


def parse(description: str, out: str, argv=None, seed: bool = True,
          extra=None) -> argparse.Namespace:
    """The command line the scripts share, parsed and checked (one-line ValueError); `extra(ap)`
    adds a script's own flags (it checks them)."""
    ap = argparse.ArgumentParser(description=description)
    ap.add_argument("--out", default=out, help=f"output folder (default {out})")
    ap.add_argument("--gains", default="paper",
                    help="gains YAML for the paper controller (default: 'paper', Table 4)")
    if seed:
        ap.add_argument("--seed", type=int, default=0, help="turbulence seed (default 0)")
    ap.add_argument("--horizon", type=float, default=50.0, help="flight length [s] (default 50)")
    ap.add_argument("--airframe", metavar="FILE.yaml",
                    help="another quadrotor's Params (tuning/airframe.py); default the paper's")
    if extra is not None:
        extra(ap)
    args = ap.parse_args(argv)
    check_flags(args, positive=("horizon",), non_negative=("seed",) if seed else ())
    return args


def overrides(horizon: float, airframe_file=None) -> dict:
    """Scenario keywords every experiment flight shares: horizon, log stride, the airframe."""
    return {"horizon": horizon, "log_every": LOG_EVERY} | airframe.overrides(airframe_file)


def airframe_record(path) -> dict | None:
    """What metrics.json records of the airframe flown (None: the paper's)."""
    return None if path is None else airframe.provenance(path)


def to_numpy(traj):
    """A `Trajectory` of jax arrays → the same NamedTuple of numpy arrays."""
    return jax.tree.map(np.asarray, traj)


def fly(run: Run, seed: int) -> Flight:
    """Fly one run, twice: the first call's time includes the JIT compile, the second's does not."""
    key = jax.random.PRNGKey(seed)
    timings = {}
    for name in ("wall_time_s", "wall_time_cached_s"):
        start = time.perf_counter()
        traj = jax.block_until_ready(simulate(run.cfg, run.params, run.gains, key))
        timings[name] = time.perf_counter() - start
    return Flight(to_numpy(traj), timings)


def use_float64() -> None:
    """The experiments fly in float64 (call before any jax array is made)."""
    jax.config.update("jax_enable_x64", True)


def fly_all(runs: list[Run], seed: int, desc: str, out) -> dict[str, Flight]:
    """Fly every run with a progress bar on stderr; every input, and that `out` can be written
    into, checked before the first."""
    for run in runs:
        validate(run.cfg, run.params, run.gains)
    prepare_folder(out)
    flights = {}
    with tqdm(runs, desc=desc, unit="flight", file=sys.stderr) as bar:
        for run in bar:
            bar.set_postfix_str(run.name)
            flights[run.name] = fly(run, seed)
    return flights


def report(scenario: str, runs: list[Run], flights: dict[str, Flight], **header) -> dict:
    """metrics.json: a header (versions, dtype, the caller's settings), definitions, run metrics."""
    cfg = runs[0].cfg
    doc = {"scenario": scenario, **header, "log_interval_s": cfg.dt * cfg.log_every,
           "dtype": str(next(iter(flights.values())).traj.X.dtype),
           "jax_version": jax.__version__, "dobjax_version": __version__,
           "definitions": metrics.definitions(), "runs": {}}
    for run in runs:
        flight = flights[run.name]
        x1d, x5d = np.asarray(run.params.x1d), np.asarray(run.params.x5d)
        doc["runs"][run.name] = metrics.flight_metrics(flight.traj, x1d, x5d) | flight.timings
    return doc


def publish(out, scenario: str, specs, runs: list[Run], flights: dict[str, Flight],
            events: plotting.Events = plotting.Events(), t_max: float | None = None,
            **header) -> None:
    """Write the figures of `specs` (time axis up to `t_max`) and metrics.json into `out`."""
    stage(f"writing figures and metrics.json to {out}")
    plotting.write_figures(specs, {run.name: run for run in runs},
                           {name: f.traj for name, f in flights.items()}, out, events, t_max)
    write_json(Path(out) / "metrics.json", report(scenario, runs, flights, **header))


def stage(message: str) -> None:
    """A progress line on stderr."""
    print(message, file=sys.stderr, flush=True)


def write_json(path, doc: dict) -> None:
    """Strict JSON (a non-finite value → null, see `metrics.definitions`), atomically."""
    write_atomic(path, to_json(doc))
