"""Fly one validation flight of a gains file's gate again, the paper's gains beside them.

    python -m experiments.replay GAINS.yaml --scenario scenario3 --flight 173 [--seed 7]
                                 [--horizon 25 27 30] [--out DIR]

The flight is drawn as the gate that wrote GAINS.yaml drew its validation flights (the file's
provenance: spec, overrides, horizon, dt and base seed; `--seed` picks another base seed of the
scheme, as `tuning.optimize --seed` does). It is flown with the `sat` law, the controller on the
nominal model, for each `--horizon` (default the gate's), on the same draws and turbulence: a
longer horizon shows what a flight does after the gate stopped looking. For each it prints each
gain set's largest tilt, when it came, and whether the flight diverged. With `--out`,
the figures of the longest horizon (position errors, attitude, controls) go to
DIR/SCENARIO_flightN_{position, attitude, controls}.png.
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import numpy as np
import yaml

from experiments.tune_robust import draw_flight, fly_both, validation_flight
from tuning.gains_io import load_gains, resolve_gains
from tuning.io import cli_errors


def summary(traj) -> dict:
    """Largest tilt [deg], its time and whether the flight diverged (a diverged flight's state is
    frozen at its last safe sample, `dobjax.sim.fold`: its largest tilt is there)."""
    tilt = np.degrees(np.max(np.abs(traj.X[:, 4:6]), axis=1))
    i = int(np.argmax(tilt))
    return dict(max_tilt_deg=float(tilt[i]), at_s=float(traj.t[i]), diverged=bool(traj.diverged))


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m experiments.replay", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("gains", help="a gains YAML written by tuning.optimize (its gate's provenance)")
    ap.add_argument("--scenario", required=True, help="one of the scenarios the gate flew")
    ap.add_argument("--flight", type=int, required=True, help="validation flight index")
    ap.add_argument("--seed", type=int, help="base seed (default the file's)")
    ap.add_argument("--horizon", type=float, nargs="+", help="flight lengths [s]")
    ap.add_argument("--out", help="folder for the figures of the longest horizon")
    args = ap.parse_args(argv)
    prov = yaml.safe_load(Path(args.gains).read_text()).get("provenance") or {}
    if "validation" not in prov:
        raise ValueError(f"{args.gains}: no gate provenance (not written by tuning.optimize)")
    if prov.get("airframe"):
        raise ValueError(f"{args.gains}: flown on another airframe; replay flies the paper's")
    if args.scenario not in prov["scenario"] + prov.get("gate_scenario", []):
        raise ValueError(f"--scenario {args.scenario}: the gate flew {prov['scenario']}")
    if args.flight < 0 or (args.seed is not None and args.seed < 0):
        raise ValueError("--flight and --seed must be non-negative")
    horizons = args.horizon or [prov["horizon"]]
    if not all(math.isfinite(h) and h > 0 for h in horizons):
        raise ValueError(f"--horizon must be positive and finite, got {horizons}")
    paper, tuned = resolve_gains("paper"), load_gains(args.gains)
    for h in sorted(horizons):
        cfg, nominal, plant, key = validation_flight(prov, args.scenario, args.flight, args.seed, h)
        trajs = fly_both(cfg, nominal, plant, key, paper, tuned)
        for who, traj in trajs.items():
            s = summary(traj)
            print(f"{args.scenario} flight {args.flight} ({h:g} s), {who}: largest tilt "
                  f"{s['max_tilt_deg']:.1f}° at {s['at_s']:.2f} s; "
                  f"{'diverged' if s['diverged'] else 'kept'}")
    if args.out:
        stem = f"{args.scenario}_flight{args.flight}"
        draw_flight(trajs, nominal, f"{args.scenario}, validation flight {args.flight} (sat, "
                    f"{cfg.horizon:g} s)", Path(args.out), stem)
    return 0


if __name__ == "__main__":
    sys.exit(cli_errors(main))
