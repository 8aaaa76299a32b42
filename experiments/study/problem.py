"""The robust problem both methods tune, built by the tuner's own code.

The study's settings become a `tuning.optimize` command line (`optimize.parse_args`), so the
problem is `optimize.setup`'s: each scenario's training flights are sweep flights 2³⁰ + i with
their plants drawn from the uncertainty spec and the failure inside the horizon
(`tuning.training`), the loss is `tuning.cost.loss` (tail-aware objective, bound, tilt, chattering
and saturation penalties). The held-out flights are the validation gate's: flights 0 … N−1 of the
same seed scheme, disjoint from training, with the paper gains' reference figures on them.
"""

from __future__ import annotations

from typing import NamedTuple

import jax.numpy as jnp
import numpy as np
from jax.flatten_util import ravel_pytree

from dobjax.sim import whole_on
from tuning import cost, curvature, optimize, training


class Problem(NamedTuple):
    args: object  # the tuner's argparse Namespace (optimize.parse_args)
    scen: dict  # {scenario: (cfg, nominal, spec, settle)}
    cc: cost.CostConfig
    cfgs: tuple
    train: tuple  # training cost.Problem per scenario
    held: tuple  # held-out cost.Problem per scenario (flights 0 … N−1)
    paper: object  # paper Gains
    base: object  # starting Gains (= paper)
    obj: curvature.Objective  # the tuner's loss as a function of θ
    x0: np.ndarray  # (n,) the start, flattened θ
    unravel: object  # (n,) → θ

    @property
    def n(self) -> int:
        return self.x0.shape[0]

    def theta(self, x, held: bool = False):
        """θ at the flat point x, placed where the descent's steps leave theirs on the training
        (or held-out) flights (`optimize.start`), so that no program compiles twice."""
        flights = self.args.validate if held else self.args.seeds
        return whole_on(self.unravel(jnp.asarray(x)), flights)

    @property
    def forward_flight_s(self) -> float:
        """Flight-seconds of one forward loss over the training flights of every scenario."""
        return len(self.train) * self.args.seeds * self.args.horizon


def tuner_args(scenarios, horizon: float, settle: float, seeds: int, holdout: int, seed: int,
               tune_filters: bool, extra=()):
    """The `tuning.optimize` command line of this problem (its defaults otherwise)."""
    argv = [a for s in scenarios for a in ("--scenario", s)]
    argv += ["--horizon", str(horizon), "--settle", str(settle), "--seeds", str(seeds),
             "--validate", str(holdout), "--seed", str(seed), "--no-progress", *extra]
    return optimize.parse_args(argv + (["--tune-filters"] if tune_filters else []))


def heldout(cfg, cc, nominal, spec, settle, seed: int, count: int, paper) -> cost.Problem:
    """Flights 0 … count−1 (the gate's) as a `cost.Problem`."""
    return training.problem(cfg, cc, nominal, spec, settle, seed, count, paper, start=0)


def make(args) -> Problem:
    """The problem of a tuner Namespace `args` (from `tuner_args`)."""
    scen, cc, cfgs, train, paper, base = optimize.setup(args)
    held = tuple(heldout(cfg, cc, nominal, spec, settle, args.seed, args.validate, paper)
                 for cfg, nominal, spec, settle in scen.values())
    x0, unravel = ravel_pytree(optimize.start_theta(base, args))
    return Problem(args, scen, cc, cfgs, train, held, paper, base,
                   curvature.Objective(cfgs, cc, optimize.to_gains), np.asarray(x0), unravel)
