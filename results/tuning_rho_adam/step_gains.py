"""The gains of one optimizer step of this run's history, written as a gains file.

    python results/tuning_rho_adam/step_gains.py STEP OUT.yaml [--dir results/tuning_rho_adam]

The decision variables of step STEP (`history.json`), over the run's start gains (the headline,
results/tuning_rho/tuned_gains.yaml) for everything the run did not tune.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import jax.numpy as jnp

from tuning.gains_io import load_gains, save_gains
from tuning.optimize import to_gains


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("step", type=int)
    ap.add_argument("out")
    ap.add_argument("--dir", default="results/tuning_rho_adam")
    ap.add_argument("--start", default="results/tuning_rho/tuned_gains.yaml")
    args = ap.parse_args(argv)
    history = json.loads((Path(args.dir) / "history.json").read_text())
    theta = {n: jnp.asarray(v) for n, v in history[args.step]["theta"].items()}
    save_gains(args.out, to_gains(theta, load_gains(args.start)),
               {"from": f"{args.dir}/history.json", "step": args.step, "start": args.start})


if __name__ == "__main__":
    main()
