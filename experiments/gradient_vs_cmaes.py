"""Does the gradient pay? Adam on value_and_grad vs CMA-ES, at equal flight budget, in one process.

    python -m experiments.gradient_vs_cmaes [--out DIR] [--horizon S] [--seeds N] [--holdout N]
                                            [--budget FLIGHT_S] [--repeats N] [--sigma0 S] ...

Both methods tune the same 16 decision variables (log k, log l, log L_d, log ε; the filter a's stay
at Table 4) of scenario 1 with the tanh law, minimise the same `tuning.cost.loss` (tracking + effort
+ the bound-condition penalty of eqs 49/65/80) on the same training seeds, start from the paper's
gains and are judged on the same held-out seeds (`optimize.seed_keys`, disjoint index ranges).

Budget, per run, in simulated flight-seconds (flights × horizon): a forward loss over n seeds costs
n·T; a value_and_grad costs ρ·n·T, with ρ = t(value_and_grad) / t(forward loss) *measured* in this
process on the training batch after compiling. CMA-ES (pycma) evaluates a whole population as one
jitted `vmap` call. Wall time is the optimiser's own (compiles and held-out evaluations excluded).
The runs are interleaved (the one with the least budget spent steps next), so a change in machine
load hits all of them alike. Held-out evaluations of each run's incumbent (its lowest training loss
so far) are made every `--eval-every` flight-seconds and are not charged to the budget.

Writes into `--out` (default results/gradient_vs_cmaes): heldout_cost.png, tail_margins.png,
table.md and results.json.
"""

from __future__ import annotations

import argparse
import dataclasses
import math
import os
import platform
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import NamedTuple

import jax
import jax.numpy as jnp
import numpy as np
import optax
from jax.flatten_util import ravel_pytree
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

import experiments as ex
from dobjax import scenarios
from dobjax.params import validate
from experiments import plotting
from tuning import cost, optimize
from tuning.io import check_flags, cli_errors, write_atomic

BAD_LOSS = 1e6  # what CMA-ES is told for a non-finite loss (counted, never hidden)


# ----------------------------------------------------------------------------- the shared problem
class Problem(NamedTuple):
    """Everything both methods share: scenario, cost, data and the starting point."""

    cfg: object  # dobjax Config (static)
    cc: cost.CostConfig  # static cost weights
    params: object  # dobjax Params
    base: object  # paper Gains (Table 4, ε = 0.3): the start, and the filter a's
    train: jax.Array  # (n_train, 2) training keys
    held: jax.Array  # (n_held, 2) held-out keys, disjoint from `train`
    x0: np.ndarray  # (16,) the paper's log-gains, flattened
    unravel: Callable  # (16,) → θ dict of `optimize.to_theta`

    @property
    def horizon(self) -> float:
        return self.cfg.horizon


def make_problem(horizon: float, n_train: int, n_held: int, seed: int = 0,
                 dt: float = 1e-3) -> Problem:
    cfg, params, gains = scenarios.scenario1(horizon=horizon, dt=dt, disc="tanh")
    validate(cfg, params, gains)
    x0, unravel = ravel_pytree(optimize.to_theta(gains, tune_filters=False))
    return Problem(cfg, cost.CostConfig(), params, gains, optimize.seed_keys(seed, 0, n_train),
                   optimize.seed_keys(seed, n_train, n_held), np.asarray(x0), unravel)


def forward_flight_s(n_flights: int, horizon: float) -> float:
    """Budget of one forward evaluation: flights × horizon [flight-s]."""
    return n_flights * horizon


def gradient_flight_s(ratio: float, n_seeds: int, horizon: float) -> float:
    """Budget of one value_and_grad over n seeds, charged at the measured cost ratio ρ."""
    return ratio * forward_flight_s(n_seeds, horizon)


class Fns(NamedTuple):
    """The jitted functions, each compiled once."""

    value_and_grad: Callable  # θ, keys → ((loss, aux), ∇θ)
    loss: Callable  # θ, keys → loss
    population: Callable  # X (λ, 16), keys → (λ,) losses: one jitted vmap call
    evaluate: Callable  # x (16,), keys → held-out summary dict (see `heldout_summary`)


def make_fns(p: Problem, mode: str = "reverse") -> Fns:
    def loss(theta, keys):
        return optimize._loss(theta, keys, p.cfg, p.cc, p.params, p.base)[0]

    population = jax.jit(jax.vmap(lambda x, keys: loss(p.unravel(x), keys), in_axes=(0, None)))

    def evaluate(x, keys):
        gains = optimize.to_gains(p.unravel(jnp.asarray(x)), p.base)
        ev = optimize._evaluate(p.cfg, p.cc, p.params, gains, keys)
        return heldout_summary(p.cc, np.asarray(gains.l), jax.tree.map(np.asarray, ev))

    return Fns(optimize.make_value_and_grad(p.cfg, p.cc, p.params, p.base, mode), jax.jit(loss),
               population, evaluate)


def heldout_summary(cc: cost.CostConfig, l_gains, ev: dict) -> dict:
    """`optimize.summarize` plus the training loss's bound penalty on the *exact* held-out margins:
    loss = mean J + w_b Σ relu(δ − m_j / l_j)², m_j = l_j − max ‖h_j e_j‖ (eqs 49, 65, 80)."""
    s = optimize.summarize(ev)
    rel = np.asarray(s["margins"]) / np.asarray(l_gains)
    s["rel_margins"] = rel.tolist()
    s["penalty"] = float(cc.w_bound * np.sum(np.maximum(cc.safety - rel, 0.0) ** 2))
    s["loss"] = s["cost"] + s["penalty"]
    return s


def measure_ratio(vg, loss, theta, keys, reps: int = 3, timer=time.perf_counter) -> dict:
    """ρ = median t(value_and_grad) / median t(forward loss), same batch, interleaved, compiled."""
    t_vg, t_fwd = [], []
    for _ in range(reps):
        for fun, times in ((vg, t_vg), (loss, t_fwd)):
            t0 = timer()
            jax.block_until_ready(fun(theta, keys))
            times.append(timer() - t0)
    return dict(ratio=float(np.median(t_vg) / np.median(t_fwd)), value_and_grad_s=t_vg,
                forward_s=t_fwd)


# ----------------------------------------------------------------------------- the two methods
@dataclasses.dataclass
class Run:
    """One optimiser run: what it has spent and the best point it has seen."""

    name: str
    x0: np.ndarray
    spent: float = 0.0  # charged budget [flight-s]
    wall: float = 0.0  # optimiser wall time [s]
    steps: int = 0
    n_nonfinite: int = 0
    done: bool = False
    best_loss: float = math.inf  # lowest training loss seen
    best_x: np.ndarray | None = None  # its point (x0 until a point has been evaluated)
    trace: list = dataclasses.field(default_factory=list)  # per step
    checkpoints: list = dataclasses.field(default_factory=list)  # held-out, per --eval-every

    def __post_init__(self):
        self.best_x = np.array(self.x0)

    def _offer(self, x, loss: float) -> None:
        if np.isfinite(loss) and loss < self.best_loss:
            self.best_loss, self.best_x = float(loss), np.array(x)

    def _record(self, cost_fs: float, dt: float, loss: float) -> None:
        self.spent += cost_fs
        self.wall += dt
        self.steps += 1
        self.trace.append(dict(flight_s=self.spent, wall_s=self.wall, loss=_finite(loss),
                               best_loss=_finite(self.best_loss)))


class AdamRun(Run):
    """optax adam after clip_by_global_norm, as `tuning.optimize`; deterministic given x0, keys."""

    def __init__(self, name, fns: Fns, p: Problem, step_cost: float, lr=0.05, clip=1.0):
        super().__init__(name, p.x0)
        self.vg, self.keys, self.next_cost = fns.value_and_grad, p.train, step_cost
        self.theta = p.unravel(jnp.asarray(p.x0))
        self.opt = optax.chain(optax.clip_by_global_norm(clip), optax.adam(lr))
        self.state = self.opt.init(self.theta)
        self.update = jax.jit(self.opt.update)

    def step(self, timer=time.perf_counter) -> None:
        t0 = timer()
        (val, _), grad = jax.block_until_ready(self.vg(self.theta, self.keys))
        if not all(bool(jnp.all(jnp.isfinite(g))) for g in jax.tree.leaves(grad)):
            self.n_nonfinite += 1  # never step on a NaN: count it, stay put
            grad = jax.tree.map(jnp.zeros_like, grad)
        x = np.asarray(ravel_pytree(self.theta)[0])
        updates, self.state = self.update(grad, self.state, self.theta)
        self.theta = jax.block_until_ready(optax.apply_updates(self.theta, updates))
        dt = timer() - t0
        self._offer(x, float(val))  # the loss belongs to θ before the update
        self._record(self.next_cost, dt, float(val))


class CMARun(Run):
    """pycma's CMA-ES from x0 with step size σ0 (log space), its own numpy Generator (`randn`), so
    interleaved runs neither share nor reseed the global numpy state. Step 0 evaluates x0 itself."""

    def __init__(self, name, fns: Fns, p: Problem, seed: int, sigma0=0.3, popsize=None):
        import cma

        super().__init__(name, p.x0)
        rng = np.random.default_rng(seed)
        opts = {"seed": np.nan, "randn": lambda lam, n: rng.standard_normal((lam, n)),
                "verbose": -9, "tolfun": 0.0, "tolx": 0.0, "tolstagnation": 10**9}
        if popsize:
            opts["popsize"] = popsize
        self.es = cma.CMAEvolutionStrategy(np.asarray(p.x0, float), sigma0, opts)
        self.popsize = self.es.popsize
        self.loss, self.population, self.keys = fns.loss, fns.population, p.train
        self.unravel, self.n, self.T = p.unravel, p.train.shape[0], p.horizon
        self.next_cost = forward_flight_s(self.n, self.T)

    def step(self, timer=time.perf_counter) -> None:
        t0 = timer()
        if self.steps == 0:
            X = np.asarray(self.x0)[None, :]
            f = np.atleast_1d(np.asarray(self.loss(self.unravel(jnp.asarray(self.x0)), self.keys)))
        else:
            X = np.asarray(self.es.ask())
            f = np.asarray(self.population(jnp.asarray(X), self.keys), float)
            bad = ~np.isfinite(f)
            self.n_nonfinite += int(bad.sum())
            f = np.where(bad, BAD_LOSS, f)
            self.es.tell(list(X), f.tolist())
        dt = timer() - t0
        i = int(np.argmin(f))
        self._offer(X[i], float(f[i]))
        self._record(self.next_cost, dt, float(f[i]))
        self.next_cost = forward_flight_s(self.popsize * self.n, self.T)
        self.done = bool(self.es.stop())


def race(runs, budget: float, evaluate, eval_every: float, timer=time.perf_counter,
         progress=None) -> None:
    """Step the run with the least budget spent while its next step fits the budget; a held-out
    checkpoint of a run's incumbent at 0, after each `eval_every` flight-s crossed, and at its end.
    `evaluate(x)` is cached on x: a point is evaluated once, whichever run reached it."""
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
        ready = [r for r in runs if not r.done and r.spent + r.next_cost <= budget * (1 + 1e-12)]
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


def _finite(v: float):
    return float(v) if math.isfinite(v) else None  # strict JSON: nothing evaluated yet → null


def break_even_ratio(adam: Run, cma: Run, n_seeds: int, horizon: float):
    """The ρ at which Adam would have reached its final held-out cost with no more budget than
    `cma` needed for it: (CMA-ES flight-s to reach it) / (Adam's steps to reach it · seeds · T)."""
    final = adam.checkpoints[-1]["loss"]
    steps = next(c["step"] for c in adam.checkpoints if c["loss"] <= final)
    hit = to_reach(cma.checkpoints, final)
    return None if hit is None or steps == 0 else hit[0] / (steps * n_seeds * horizon)


def to_reach(checkpoints, target: float):
    """(flight-s, wall s) of the first held-out checkpoint with loss ≤ target; None if never."""
    for c in checkpoints:
        if c["loss"] <= target:
            return c["flight_s"], c["wall_s"]
    return None


# ----------------------------------------------------------------------------- reporting
def _machine() -> dict:
    model = platform.processor()
    try:
        with open("/proc/cpuinfo") as fh:
            model = next(ln.split(":", 1)[1].strip() for ln in fh if ln.startswith("model name"))
    except (OSError, StopIteration):
        pass
    return dict(cpu=model, cores=os.cpu_count(), platform=platform.platform(),
                python=platform.python_version(), jax=jax.__version__,
                device=str(jax.devices()[0].device_kind), dtype=str(jnp.zeros(()).dtype))


def _reach_str(hit) -> str:
    return "not reached" if hit is None else f"{hit[0]:,.0f} flight-s, {hit[1]:.0f} s"


def table(runs, paper: dict, budget: float, n_seeds: int, horizon: float) -> str:
    """Markdown: final held-out numbers per run, then who reaches whose final cost, and when."""
    head = ("| run | held-out cost | vs paper | RMS mean [cm] | RMS p95 [cm] | margins l2, l4, l6 "
            "(rel.) | diverged | steps | flight-s used | wall [s] |")
    lines = [head, "|" + "---|" * (head.count("|") - 1)]
    rows = [("paper gains (Table 4)", paper, None)] + [(r.name, r.checkpoints[-1], r) for r in runs]
    for name, c, r in rows:
        rel = 100 * (c["loss"] / paper["loss"] - 1)
        marg = ", ".join(f"{m:.3g} ({q:+.0%})" for m, q in zip(c["margins"], c["rel_margins"],
                                                             strict=True))
        used = ("—",) * 3 if r is None else (f"{r.steps}", f"{r.spent:,.0f}", f"{r.wall:.0f}")
        lines.append(f"| {name} | {c['loss']:.5f} | {rel:+.1f} % | {100 * c['rms_mean']:.2f} | "
                     f"{100 * c['rms_p95']:.2f} | {marg} | {c['n_diverged']} | "
                     + " | ".join(used) + " |")
    adam = [r for r in runs if isinstance(r, AdamRun)]
    cmas = [r for r in runs if isinstance(r, CMARun)]
    walls = step_walls(runs)
    lines += ["", "Margins: l_j − max ‖h_j e_j‖ over the held-out flights (eqs 49, 65, 80), "
              "in brackets relative to l_j; the penalty acts below +10 %.", "",
              f"Budget {budget:,.0f} flight-s per run. Time to reach the other's *final* held-out "
              "cost (first held-out checkpoint at or below it; wall = optimiser time):", "",
              "| Adam run | CMA-ES run (final cost) | Adam reaches CMA-ES's final at "
              "| CMA-ES reaches Adam's final at | break-even ρ |", "|---|---|---|---|---|"]
    for g in adam:
        for c in cmas:
            rho = break_even_ratio(g, c, n_seeds, horizon)
            lines.append(f"| {g.name} ({g.checkpoints[-1]['loss']:.5f}) | "
                         f"{c.name} ({c.checkpoints[-1]['loss']:.5f}) | "
                         f"{_reach_str(to_reach(g.checkpoints, c.checkpoints[-1]['loss']))} | "
                         f"{_reach_str(to_reach(c.checkpoints, g.checkpoints[-1]['loss']))} | "
                         + ("—" if rho is None else f"{rho:.1f}") + " |")
    lines += ["", "Break-even ρ: the cost of a value_and_grad, in forward passes, below which "
              "Adam would have reached its own final cost with no more flight-seconds than that "
              "CMA-ES run needed for it."]
    lines += ["", "Median wall time of one step: " + ", ".join(
        f"{name} {w:.2f} s" for name, w in walls.items()) + "."]
    return "\n".join(lines) + "\n"


def step_walls(runs) -> dict:
    """Median optimiser wall time of one step per run [s] (CMA-ES: generations, not the x0 step)."""
    out = {}
    for r in runs:
        w = np.diff([0.0] + [t["wall_s"] for t in r.trace])
        out[r.name] = float(np.median(w[1:] if isinstance(r, CMARun) else w))
    return out


def _style(r: Run, i: int) -> dict:
    if isinstance(r, AdamRun):
        return dict(color=("tab:blue", "tab:green", "tab:purple")[i % 3], lw=2.0, marker="o", ms=3)
    return dict(color="tab:orange", lw=1.2, ls=("-", "--", ":", "-.")[i % 4], marker=".", ms=3)


def plot_cost(runs, paper: dict, path, title: str) -> None:
    fig = Figure(figsize=(12, 4.6), layout="constrained", dpi=110)
    FigureCanvasAgg(fig)
    axes = fig.subplots(1, 2, sharey=True)
    for ax, key, xlabel in ((axes[0], "flight_s", "budget spent [flight-seconds, charged]"),
                            (axes[1], "wall_s", "optimiser wall time [s] (compiles excluded)")):
        ax.axhline(paper["loss"], color="gray", ls="--", lw=1, label="paper gains (Table 4)")
        for i, r in enumerate(runs):
            ax.plot([c[key] for c in r.checkpoints], [c["loss"] for c in r.checkpoints],
                    label=r.name, drawstyle="steps-post", **_style(r, i))
        ax.set_xlabel(xlabel)
        ax.grid(True, alpha=0.3)
    axes[0].set_ylabel("held-out cost (mean J + bound penalty)")
    axes[0].legend(fontsize=8)
    fig.suptitle(title, fontsize=11)
    plotting.save(fig, path)


def plot_tail(runs, paper: dict, path, title: str) -> None:
    fig = Figure(figsize=(15, 4.4), layout="constrained", dpi=110)
    FigureCanvasAgg(fig)
    axes = fig.subplots(1, 3)
    panels = ((axes[0], lambda c: 100 * c["rms_p95"], "held-out RMS p95 [cm]", "checkpoints"),
              (axes[1], lambda c: min(c["rel_margins"]),
               "smallest held-out relative bound margin m_j / l_j", "checkpoints"),
              (axes[2], lambda t: t["best_loss"], "training loss, best so far", "trace"))
    for ax, get, ylabel, src in panels:
        if src == "checkpoints":
            ax.axhline(get(paper), color="gray", ls="--", lw=1, label="paper gains")
        for i, r in enumerate(runs):
            pts = getattr(r, src)
            ax.plot([c["flight_s"] for c in pts], [get(c) for c in pts], label=r.name,
                    drawstyle="steps-post", **_style(r, i))
        ax.set_xlabel("budget spent [flight-seconds, charged]")
        ax.set_ylabel(ylabel)
        ax.grid(True, alpha=0.3)
    axes[1].axhline(cost.CostConfig().safety, color="tab:red", ls=":", lw=1, label="δ (penalty)")
    axes[1].legend(fontsize=8)
    fig.suptitle(title, fontsize=11)
    plotting.save(fig, path)


# ----------------------------------------------------------------------------- CLI
def parse_args(argv=None) -> argparse.Namespace:
    ap = argparse.ArgumentParser(prog="python -m experiments.gradient_vs_cmaes",
                                 description=__doc__.splitlines()[0],
                                 formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    ap.add_argument("--out", default="results/gradient_vs_cmaes", help="output folder")
    ap.add_argument("--horizon", type=float, default=10.0, help="flight length [s]")
    ap.add_argument("--seeds", type=int, default=8, help="training seeds (both methods)")
    ap.add_argument("--holdout", type=int, default=32, help="held-out seeds (both methods)")
    ap.add_argument("--seed", type=int, default=0, help="data seed: flight i uses fold_in(seed, i)")
    ap.add_argument("--budget", type=float, default=30000.0, help="budget per run [flight-s]")
    ap.add_argument("--repeats", type=int, default=3, help="CMA-ES runs (optimizer seeds 0..N-1)")
    ap.add_argument("--sigma0", type=float, default=0.3, help="CMA-ES initial step (log space)")
    ap.add_argument("--popsize", type=int, default=0, help="CMA-ES λ (0: pycma's 4 + 3 ln n)")
    ap.add_argument("--lr", type=float, nargs="+", default=[0.05, 0.2],
                    help="Adam learning rates (log space), one run each: 0.05 is tuning.optimize's")
    ap.add_argument("--clip", type=float, default=1.0, help="gradient clipping (global norm)")
    ap.add_argument("--mode", default="reverse", choices=("reverse", "forward"),
                    help="value_and_grad by reverse mode (checkpointed) or jacfwd")
    ap.add_argument("--eval-every", type=float, default=1000.0,
                    help="held-out checkpoint every this many flight-s (not charged)")
    ap.add_argument("--ratio-reps", type=int, default=3, help="timed reps for the cost ratio ρ")
    args = ap.parse_args(argv)
    check_flags(args, positive=("seeds", "holdout", "repeats", "ratio_reps", "horizon", "budget",
                                "sigma0", "clip", "eval_every", "lr"), non_negative=("seed",))
    if args.popsize != 0 and args.popsize < 2:
        raise ValueError(f"--popsize must be 0 (pycma's default) or at least 2, got {args.popsize}")
    return args


def _compile(fns: Fns, p: Problem, popsize: int) -> dict:
    theta = p.unravel(jnp.asarray(p.x0))
    calls = (("loss", lambda: fns.loss(theta, p.train)),
             ("population", lambda: fns.population(jnp.tile(p.x0, (popsize, 1)), p.train)),
             ("evaluate", lambda: fns.evaluate(p.x0, p.held)),
             ("value_and_grad", lambda: fns.value_and_grad(theta, p.train)))
    out = {}
    for name, call in calls:
        ex.stage(f"compiling {name}")
        t0 = time.perf_counter()
        jax.block_until_ready(call())
        out[name] = round(time.perf_counter() - t0, 1)
    return out


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    args = parse_args(argv)
    load0 = os.getloadavg()
    p = make_problem(args.horizon, args.seeds, args.holdout, args.seed)
    fns = make_fns(p, args.mode)
    cmas = [CMARun(f"CMA-ES seed {s}", fns, p, s, args.sigma0, args.popsize or None)
            for s in range(args.repeats)]
    compile_s = _compile(fns, p, cmas[0].popsize)
    ex.stage("measuring the value_and_grad / forward cost ratio")
    ratio = measure_ratio(fns.value_and_grad, fns.loss, p.unravel(jnp.asarray(p.x0)), p.train,
                          args.ratio_reps)
    step_cost = gradient_flight_s(ratio["ratio"], args.seeds, args.horizon)
    ex.stage(f"ρ = {ratio['ratio']:.1f}: an Adam step costs {step_cost:,.0f} flight-s, a CMA-ES "
             f"generation {forward_flight_s(cmas[0].popsize * args.seeds, args.horizon):,.0f}")
    runs = [AdamRun(f"Adam lr={lr:g}", fns, p, step_cost, lr, args.clip) for lr in args.lr] + cmas

    def progress(r):
        ex.stage(f"  {r.name:22s} step {r.steps:3d}  {r.spent:9,.0f} flight-s  {r.wall:6.0f} s  "
                 f"best training loss {r.best_loss:.5f}")

    race(runs, args.budget, lambda x: fns.evaluate(x, p.held), args.eval_every, progress=progress)
    paper = runs[0].checkpoints[0]
    out = Path(args.out)
    what = (f"scenario 1, tanh, T = {args.horizon:g} s, {args.seeds} training / {args.holdout} "
            f"held-out seeds, budget {args.budget:,.0f} flight-s per run, ρ = {ratio['ratio']:.1f}")
    plot_cost(runs, paper, out / "heldout_cost.png",
              f"Gradient (Adam) vs CMA-ES from the paper's gains — held-out cost\n{what}")
    plot_tail(runs, paper, out / "tail_margins.png",
              f"Tail, bound-condition margins and training loss\n{what}")
    machine = _machine() | dict(load_average_start=load0, load_average_end=os.getloadavg())
    command = " ".join(["python -m experiments.gradient_vs_cmaes", *argv])
    md = (f"# Gradient vs CMA-ES at equal flight budget\n\n`{command}`\n\n{what}.\n\n"
          f"Machine: {machine['cpu']}, {machine['cores']} cores ({machine['device']}, "
          f"{machine['dtype']}), load average {load0[0]:.1f} at start, "
          f"{machine['load_average_end'][0]:.1f} at end. ρ = t(value_and_grad) / t(forward) = "
          f"{ratio['ratio']:.1f} (medians of {args.ratio_reps}), so one Adam step is charged "
          f"{step_cost:,.0f} flight-s and one CMA-ES generation (λ = {cmas[0].popsize}) "
          f"{forward_flight_s(cmas[0].popsize * args.seeds, args.horizon):,.0f}. Compile times "
          "(s, not counted): " + ", ".join(f"{k} {v:g}" for k, v in compile_s.items()) + ".\n\n"
          + table(runs, paper, args.budget, args.seeds, args.horizon))
    write_atomic(out / "table.md", md)
    doc = dict(command=command, settings=vars(args), machine=machine, compile_s=compile_s,
               cost_ratio=ratio, adam_step_flight_s=step_cost, step_wall_s=step_walls(runs),
               cma=dict(library="cma (pycma)", popsize=cmas[0].popsize, sigma0=args.sigma0),
               paper=paper,
               runs={r.name: dict(steps=r.steps, flight_s=r.spent, wall_s=r.wall,
                                  n_nonfinite=r.n_nonfinite, best_x=r.best_x.tolist(),
                                  best_gains=_gains_dict(p, r.best_x), trace=r.trace,
                                  checkpoints=r.checkpoints) for r in runs})
    ex.write_json(out / "results.json", doc)
    print(md)
    return 0


def _gains_dict(p: Problem, x) -> dict:
    return {k: np.exp(np.asarray(v)).tolist() for k, v in p.unravel(jnp.asarray(x)).items()}


if __name__ == "__main__":
    sys.exit(cli_errors(main))
