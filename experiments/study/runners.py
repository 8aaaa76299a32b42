"""The runs: a tuner optimizer through `optimize.descent_step`, CMA-ES, and the race between them.

`TunerRun` is what `python -m tuning.optimize --optimizer NAME` does, step for step: the method of
`optimize.make_method` (Adam after clipping, L-BFGS, LM) inside the safeguard `descent_step`, from
the paper's gains in log-gain space. `CMARun` is pycma's CMA-ES on the same loss, one jitted vmap
call per generation. `race` steps the run that has spent the least budget next, so a change in
machine load hits every run alike, and checks each run's incumbent on the held-out flights
every `eval_every` flight-seconds (not charged).
"""

from __future__ import annotations

import dataclasses
import math
import time
import types

import jax
import jax.numpy as jnp
import numpy as np
from jax.flatten_util import ravel_pytree

from experiments.study import budget
from tuning import optimize

BAD_LOSS = 1e6  # what CMA-ES is told for a non-finite loss (counted, never hidden)


def _finite(v):
    return float(v) if math.isfinite(v) else None  # strict JSON


@dataclasses.dataclass
class Run:
    """What a run has spent and the best point it has seen."""

    name: str
    x0: np.ndarray
    spent: float = 0.0  # charged budget [flight-s]
    wall: float = 0.0  # optimiser wall time [s]
    steps: int = 0
    done: bool = False
    next_cost: float = 0.0  # expected charge of the next step [flight-s]
    best_loss: float = math.inf
    best_x: np.ndarray | None = None
    trace: list = dataclasses.field(default_factory=list)  # per step
    checkpoints: list = dataclasses.field(default_factory=list)  # held-out, per eval_every

    def __post_init__(self):
        self.best_x = np.array(self.x0)

    def _record(self, charge: float, dt: float, loss: float, **extra) -> None:
        self.spent += charge
        self.wall += dt
        self.steps += 1
        self.trace.append(dict(flight_s=self.spent, wall_s=self.wall, loss=_finite(loss),
                               best_loss=_finite(self.best_loss), charge=charge, **extra))


class TunerRun(Run):
    """`optimize.descent_step` with `optimize.make_method(optimizer)`: the tuner's code path.
    With `resample`, as `tuning.optimize --resample`: fresh training flights at every step, on
    which the best point is flown again (`optimize.step_problems`); each step after the first is
    charged two forward passes more (that one and the paper's reference on the new flights), and
    the incumbent is the safeguard's best point, judged on the latest flights."""

    def __init__(self, name, p, optimizer: str, rho: dict, lr=0.05, clip=1.0, x0=None,
                 resample: bool = False):
        super().__init__(name, p.x0 if x0 is None else np.asarray(x0))
        self.kind, self.rho, self.F, self.problems = optimizer, rho, p.forward_flight_s, p.train
        self.p, self.draw = p, optimize.resampler(
            types.SimpleNamespace(**{**vars(p.args), "resample": resample}), p.scen, p.cc, p.paper)
        args = types.SimpleNamespace(optimizer=optimizer, lr=lr, clip=clip, mode="reverse")
        self.method = optimize.make_method(args, p.cfgs, p.cc, p.base, p.train)
        self.tree = optimize.start(self.method, p.unravel(jnp.asarray(self.x0)), p.args.seeds)
        self.meta = dict(step=0, history=[], best=None, scale=1.0)
        first = {"lbfgs": 1 + rho["vg"], "lm": 1 + rho["jac"]}.get(optimizer, rho["vg"])
        self.next_cost = first * self.F  # then: what its last step cost

    def step(self, timer=time.perf_counter) -> None:
        before, p, fresh = self.tree[1], self.p, self.draw is not None and self.meta["step"] > 0
        t0 = timer()
        self.problems = optimize.step_problems(self.draw, self.meta["step"], self.problems,
                                               self.meta, self.tree[2], p.cfgs, p.cc, p.base)
        self.tree, self.meta = optimize.descent_step(self.tree, self.meta, self.method.vg,
                                                     self.method.update, self.problems)
        jax.block_until_ready(self.tree)
        dt = timer() - t0
        self.meta["step"] += 1
        h = self.meta["history"][-1]
        charge = budget.step_cost(self.kind, before, self.tree[1], self.rho, self.F) \
            + 2 * self.F * fresh
        best = self.meta["best"]  # resampled: losses on other flights, the safeguard's best
        if best is not None and (self.draw is not None or best["loss"] < self.best_loss):
            self.best_loss = best["loss"]
            self.best_x = np.asarray(ravel_pytree(self.tree[2])[0])
        self._record(charge, dt, h["loss"], accepted=h["accepted"], scale=h["scale"],
                     n_diverged=h["n_diverged"])
        self.next_cost = charge


class CMARun(Run):
    """pycma's CMA-ES from x0 with step σ0 (log space), its own numpy Generator, so interleaved
    runs neither share nor reseed numpy's global state. Step 0 evaluates x0 itself."""

    def __init__(self, name, p, population, single, seed: int, sigma0: float, popsize: int = 0,
                 x0=None):
        import cma

        super().__init__(name, p.x0 if x0 is None else np.asarray(x0))
        rng = np.random.default_rng(seed)
        opts = {"seed": np.nan, "randn": lambda lam, n: rng.standard_normal((lam, n)),
                "verbose": -9, "tolfun": 0.0, "tolx": 0.0, "tolstagnation": 10**9}
        if popsize:
            opts["popsize"] = popsize
        self.es = cma.CMAEvolutionStrategy(np.asarray(self.x0, float), sigma0, opts)
        self.popsize, self.F = self.es.popsize, p.forward_flight_s
        self.population, self.single = population, single  # X (λ, n) → (λ,); x (n,) → ()
        self.n_nonfinite = 0
        self.next_cost = self.F

    def step(self, timer=time.perf_counter) -> None:
        t0 = timer()
        if self.steps == 0:
            X = np.asarray(self.x0)[None, :]
            f = np.atleast_1d(np.asarray(self.single(jnp.asarray(self.x0)), float))
        else:
            X = np.asarray(self.es.ask())
            f = np.asarray(self.population(jnp.asarray(X)), float)
            bad = ~np.isfinite(f)
            self.n_nonfinite += int(bad.sum())
            f = np.where(bad, BAD_LOSS, f)
            self.es.tell(list(X), f.tolist())
        dt = timer() - t0
        i = int(np.argmin(f))
        if np.isfinite(f[i]) and f[i] < self.best_loss:
            self.best_loss, self.best_x = float(f[i]), np.array(X[i])
        self._record(len(X) * self.F, dt, float(f[i]))
        self.next_cost = self.popsize * self.F
        self.done = bool(self.es.stop())


class HandoffRun(Run):
    """`first` (e.g. CMA-ES) until its next step would pass `switch` flight-s, then
    `then(best x of first)` (e.g. the tuner's Adam) from there: a global search, then a gradient
    polish. Charges, wall time and the incumbent carry over; the incumbent is the better of the
    two runs' best points."""

    def __init__(self, name, first: Run, then, switch: float):
        super().__init__(name, first.x0)
        self.first, self.then, self.switch, self.second = first, then, switch, None
        self.next_cost = first.next_cost

    def step(self, timer=time.perf_counter) -> None:
        if self.second is None and (self.first.done
                                    or self.first.spent + self.first.next_cost > self.switch):
            self.second = self.then(self.first.best_x)
        run = self.first if self.second is None else self.second
        spent, wall = run.spent, run.wall
        run.step(timer)
        if run.best_loss < self.best_loss:
            self.best_loss, self.best_x = run.best_loss, np.array(run.best_x)
        loss = run.trace[-1]["loss"]  # None where not finite (strict JSON)
        self._record(run.spent - spent, run.wall - wall, math.nan if loss is None else loss,
                     stage="first" if run is self.first else "then")
        self.next_cost = run.next_cost
        self.done = self.second is not None and self.second.done


def race(runs, total: float, evaluate, eval_every: float, timer=time.perf_counter,
         progress=None) -> None:
    """Step the run with the least budget spent while its next step fits `total` (its expected
    charge `next_cost`: exact for Adam and CMA-ES, whose steps have fixed prices; the last step's
    charge for L-BFGS and LM, whose last step can therefore overrun `total`); a held-out
    checkpoint of each run's incumbent at 0, after each `eval_every` flight-s crossed, and at
    its end. `evaluate(x)` is cached on x: a point is evaluated once, whoever reached it."""
    cache = {}

    def checkpoint(r: Run) -> None:
        key = r.best_x.tobytes()
        if key not in cache:
            cache[key] = evaluate(r.best_x)
        r.checkpoints.append(dict(flight_s=r.spent, wall_s=r.wall, step=r.steps,
                                  train_loss=_finite(r.best_loss), **cache[key]))

    for r in runs:
        checkpoint(r)
    while True:
        ready = [r for r in runs if not r.done and r.spent + r.next_cost <= total * (1 + 1e-9)]
        if not ready:
            break
        r = min(ready, key=lambda r: r.spent)
        before = r.spent
        r.step(timer)
        if math.floor(r.spent / eval_every) > math.floor(before / eval_every):
            checkpoint(r)
        if progress:
            progress(r)
    for r in runs:
        if r.checkpoints[-1]["step"] != r.steps:
            checkpoint(r)
