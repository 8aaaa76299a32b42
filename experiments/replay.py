"""Fly one flight of a gains file's gate, or of a sweep, again: both gain sets, side by side.

    python -m experiments.replay GAINS.yaml --scenario scenario3 --flight 173 [--seed 7]
                                 [--horizon 25 27 30] [--out DIR]
    python -m experiments.replay --sweep results/sweep --flight 2757 [--horizon 50 60] [--out DIR]

The flight is drawn as the gate that wrote GAINS.yaml drew its validation flights (the file's
provenance: spec, overrides, horizon, dt and base seed; `--seed` picks another base seed of the
scheme, as `tuning.optimize --seed` does). It is flown with the `sat` law, the controller on the
nominal model, for each `--horizon` (default the gate's), on the same draws and turbulence: a
longer horizon shows what a flight does after the gate stopped looking. With `--sweep DIR`, the
flight is the sweep's: its record (DIR/sweep.json) gives the config, the nominal plant, the spec,
the base seed and the values of the gain sets it flew, and those gain sets fly it again. For each
horizon it prints each gain set's largest tilt, when it came, and whether the flight diverged.
With `--out`, the figures of the longest horizon (position errors, attitude, controls) go to
DIR/SCENARIO_flightN_{position, attitude, controls}.png.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import math
import sys
from pathlib import Path

import numpy as np
import yaml

from dobjax.params import Config, Gains, Params
from experiments.tune_robust import draw_flight, fly, fly_both, validation_flight
from tuning import montecarlo, sweep_io, uncertainty
from tuning.gains_io import load_gains, resolve_gains
from tuning.io import cli_errors


def summary(traj) -> dict:
    """Largest tilt [deg], its time and whether the flight diverged (a diverged flight's state is
    frozen at its last safe sample, `dobjax.sim.fold`: its largest tilt is there)."""
    tilt = np.degrees(np.max(np.abs(traj.X[:, 4:6]), axis=1))
    i = int(np.argmax(tilt))
    return dict(max_tilt_deg=float(tilt[i]), at_s=float(traj.t[i]), diverged=bool(traj.diverged))


def _arrays(record: dict) -> dict:
    """A record's lists as arrays, its numbers as they are."""
    return {k: np.asarray(v) if isinstance(v, list) else v for k, v in record.items()}


def sweep_record(folder) -> dict:
    """The record (sweep.json) of a `tuning.sweep` output folder."""
    path = Path(folder) / sweep_io.RECORD
    rec = json.loads(path.read_text()) if path.is_file() else {}
    if "config" not in rec:
        raise ValueError(f"--sweep {folder}: no {sweep_io.RECORD} of a tuning.sweep run")
    return rec


def sweep_flight(folder, index: int, horizon: float | None = None):
    """(cfg, nominal, plant, turbulence key, {label: gains}) of flight `index` of the sweep in
    `folder`, from its record: the config, nominal plant, spec, base seed and gain values it
    flew (`tuning.sweep`), for `horizon` seconds (default the sweep's; the draws stay its)."""
    rec = sweep_record(folder)
    if not 0 <= index < rec["flights"]:
        raise ValueError(f"--flight {index}: the sweep flew flights 0 to {rec['flights'] - 1}")
    cfg = Config(**rec["config"])
    cfg = dataclasses.replace(cfg, horizon=cfg.horizon if horizon is None else horizon)
    nominal = Params(**_arrays(rec["nominal"]))
    entries = uncertainty.apply_overrides({}, [f"{k}={v}" for k, v in rec["uncertainty"].items()])
    spec, _ = uncertainty.active(entries, cfg)
    _, plant, key = montecarlo.flight_inputs(spec, rec["seed"], index, nominal)
    gains = {label: Gains(**_arrays(g)) for label, g in rec["gains_values"].items()}
    return cfg, nominal, plant, key, gains


def _gate_flights(args):
    """(scenario, what the flight is, its horizon, h → (cfg, nominal, trajectories)) of a gate's
    validation flight, from the gains file's provenance."""
    prov = yaml.safe_load(Path(args.gains).read_text()).get("provenance") or {}
    if "validation" not in prov:
        raise ValueError(f"{args.gains}: no gate provenance (not written by tuning.optimize)")
    if prov.get("airframe"):
        raise ValueError(f"{args.gains}: flown on another airframe; replay flies the paper's")
    if args.scenario is None:
        raise ValueError("--scenario is required with a gains file")
    if args.scenario not in prov["scenario"] + prov.get("gate_scenario", []):
        raise ValueError(f"--scenario {args.scenario}: the gate flew {prov['scenario']}")
    paper, tuned = resolve_gains("paper"), load_gains(args.gains)

    def flights(h):
        cfg, nominal, plant, key = validation_flight(prov, args.scenario, args.flight, args.seed, h)
        return cfg, nominal, fly_both(cfg, nominal, plant, key, paper, tuned)

    return args.scenario, "validation flight", prov["horizon"], flights


def _sweep_flights(args):
    """The same for flight `--flight` of the sweep in `--sweep`, with the gain sets it flew."""
    if args.seed is not None or args.scenario is not None:
        raise ValueError("--sweep: the sweep's record sets the scenario and the seed")
    record = sweep_record(args.sweep)

    def flights(h):
        cfg, nominal, plant, key, gains = sweep_flight(args.sweep, args.flight, h)
        return cfg, nominal, fly(cfg, nominal, plant, key, gains)

    return record["scenario"], "sweep flight", record["horizon_s"], flights


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m experiments.replay", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("gains", nargs="?",
                    help="a gains YAML written by tuning.optimize (its gate's provenance)")
    ap.add_argument("--sweep", help="a tuning.sweep output folder: fly one of its flights instead")
    ap.add_argument("--scenario", help="one of the scenarios the gate flew")
    ap.add_argument("--flight", type=int, required=True, help="validation or sweep flight index")
    ap.add_argument("--seed", type=int, help="base seed (default the file's)")
    ap.add_argument("--horizon", type=float, nargs="+", help="flight lengths [s]")
    ap.add_argument("--out", help="folder for the figures of the longest horizon")
    args = ap.parse_args(argv)
    if (args.gains is None) == (args.sweep is None):
        raise ValueError("give either a gains file or --sweep DIR")
    if args.flight < 0 or (args.seed is not None and args.seed < 0):
        raise ValueError("--flight and --seed must be non-negative")
    scenario, what, default, flights = (_sweep_flights if args.sweep else _gate_flights)(args)
    horizons = args.horizon or [default]
    if not all(math.isfinite(h) and h > 0 for h in horizons):
        raise ValueError(f"--horizon must be positive and finite, got {horizons}")
    for h in sorted(horizons):
        cfg, nominal, trajs = flights(h)
        for who, traj in trajs.items():
            s = summary(traj)
            print(f"{scenario} flight {args.flight} ({h:g} s), {who}: largest tilt "
                  f"{s['max_tilt_deg']:.1f}° at {s['at_s']:.2f} s; "
                  f"{'diverged' if s['diverged'] else 'kept'}")
    if args.out:
        draw_flight(trajs, nominal, f"{scenario}, {what} {args.flight} (sat, {cfg.horizon:g} s)",
                    Path(args.out), f"{scenario}_flight{args.flight}")
    return 0


if __name__ == "__main__":
    sys.exit(cli_errors(main))
