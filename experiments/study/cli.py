"""`python -m experiments.gradient_vs_cmaes`: the tuner's optimizers vs CMA-ES at equal flights.

For each problem size (16 variables: log k, l, L_d, ε; 28: also the filter a's, `--tune-filters`)
on the robust problem (`problem`), in one process:
1. compile, then measure ρ_vg and ρ_J on the training flights (`budget.measure`);
2. a small CMA-ES pre-study (first size only, unless `--sigma0` is given): σ0 ∈ `--pre-sigma`
   at pycma's default λ, and the middle σ0 at 2λ, each for `--pre-budget` flight-s, seed 0; the
   lowest training loss picks σ0 and the λ factor for every size;
3. the race at `--budget` flight-s per run: Adam (the tuner's default, lr 0.05), L-BFGS and LM
   (deterministic given the flights: one run each), CMA-ES with `--repeats` seeds, and each
   CMA-ES seed handing over to Adam after `--handoff` of the budget (`cma+adam`), and Adam on
   fresh training flights at every step (`adam-resample`, `tuning.optimize --resample`; not in
   the default set);
4. the judge: each run's final incumbent flies the validation gate (`tuning.gate.fly`, the sat and
   tanh laws, the held-out flights), and the diagnostics (conditioning of JᵀJ at the start and at
   the best point found, the gradient's spread over flight draws).
Writes `--out`/table.md, results.json, heldout_cost.png.
"""

from __future__ import annotations

import argparse
import math
import os
import platform
import sys
import time
from pathlib import Path

import jax
import jax.numpy as jnp
import numpy as np

import experiments as ex
from experiments.study import budget, diagnostics, problem, report
from experiments.study.runners import CMARun, HandoffRun, TunerRun, race
from tuning import curvature, gate, optimize
from tuning.io import write_atomic

METHODS = ("adam", "lbfgs", "lm", "cma", "cma+adam", "adam-resample")
NAMES = {"adam": "Adam (lr 0.05)", "lbfgs": "L-BFGS", "lm": "Levenberg-Marquardt",
         "adam-resample": "Adam, fresh flights per step"}


def parse_args(argv=None) -> argparse.Namespace:
    ap = argparse.ArgumentParser(prog="python -m experiments.gradient_vs_cmaes",
                                 description=__doc__.splitlines()[0],
                                 formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    ap.add_argument("--out", default="results/gradient_vs_cmaes", help="output folder")
    ap.add_argument("--scenario", action="append", default=None, help="(default: scenario1)")
    ap.add_argument("--horizon", type=float, default=30.0, help="flight length [s]")
    ap.add_argument("--settle", type=float, default=10.0, help="start of the late window [s]")
    ap.add_argument("--seeds", type=int, default=8, help="training flights per scenario")
    ap.add_argument("--holdout", type=int, default=32, help="held-out (gate) flights per scenario")
    ap.add_argument("--seed", type=int, default=0, help="base seed of the flights")
    ap.add_argument("--sizes", type=int, nargs="+", default=[16, 28], choices=(16, 28),
                    help="problem sizes: 16 variables, 28 with --tune-filters")
    ap.add_argument("--methods", nargs="+", default=list(METHODS[:-1]), choices=METHODS)
    ap.add_argument("--budget", type=float, default=38400.0, help="budget per run [flight-s]")
    ap.add_argument("--repeats", type=int, default=3, help="CMA-ES seeds 0..N-1")
    ap.add_argument("--handoff", type=float, default=0.5,
                    help="cma+adam: fraction of the budget CMA-ES spends before Adam takes over")
    ap.add_argument("--sigma0", type=float, default=None,
                    help="CMA-ES σ0 (log space); default: chosen by the pre-study")
    ap.add_argument("--pre-sigma", type=float, nargs="+", default=[0.1, 0.3, 0.6])
    ap.add_argument("--pre-budget", type=float, default=12800.0,
                    help="flight-s per pre-study run")
    ap.add_argument("--eval-every", type=float, default=6400.0,
                    help="held-out check every this many flight-s (not charged)")
    ap.add_argument("--ratio-reps", type=int, default=2, help="timed calls per price ρ")
    args = ap.parse_args(argv)
    args.scenario = args.scenario or ["scenario1"]
    for name in ("seeds", "holdout", "repeats", "ratio_reps"):
        if getattr(args, name) < 1:
            raise ValueError(f"--{name.replace('_', '-')} must be at least 1")
    for name in ("horizon", "budget", "pre_budget", "eval_every"):
        v = getattr(args, name)
        if not (math.isfinite(v) and v > 0):
            raise ValueError(f"--{name.replace('_', '-')} must be a positive finite number")
    if not 0 < args.handoff < 1:
        raise ValueError("--handoff must be in (0, 1)")
    if args.sigma0 is not None and not args.sigma0 > 0:
        raise ValueError("--sigma0 must be positive")
    return args


def _machine() -> dict:
    model = platform.processor()
    try:
        with open("/proc/cpuinfo") as fh:
            model = next(ln.split(":", 1)[1].strip() for ln in fh if ln.startswith("model name"))
    except (OSError, StopIteration):
        pass
    return dict(cpu=model, cores=os.cpu_count(), python=platform.python_version(),
                jax=jax.__version__, dtype=str(jnp.zeros(()).dtype))


class Fns:
    """The jitted calls of one problem, timed at their first (compiling) call."""

    def __init__(self, p):
        self.p = p
        self.theta0 = p.theta(p.x0)
        self.vg = optimize.make_value_and_grad(p.cfgs, p.cc, p.base, "reverse")
        self._pop = jax.jit(jax.vmap(lambda x: p.obj.loss(p.unravel(x), p.train, p.base)[0]))
        self.compile_s = {}

    def forward(self, x, held: bool = False):
        p = self.p
        return curvature.value(p.theta(x, held), p.held if held else p.train, p.obj, p.base)[0]

    def population(self, X):
        return self._pop(X)

    def heldout(self, x) -> dict:
        val, aux = self.forward(x, held=True)
        return dict(loss=float(val), objective=float(aux["objective"]),
                    penalty=float(aux["penalty"]), n_diverged=int(aux["n_diverged"]))

    def timed(self, name, call):
        t0 = time.perf_counter()
        out = jax.block_until_ready(call())
        self.compile_s[name] = round(time.perf_counter() - t0, 1)
        return out


def prestudy(p, fns, args) -> tuple[list, float, float]:
    """[(σ0, λ, best training loss, flight-s)], chosen σ0, chosen λ factor (1 or 2)."""
    lam = CMARun("probe", p, fns.population, fns.forward, 0, 0.3).popsize
    mid = args.pre_sigma[len(args.pre_sigma) // 2]
    cands = [(s, lam) for s in args.pre_sigma] + [(mid, 2 * lam)]
    runs = [CMARun(f"σ0={s:g} λ={k}", p, fns.population, lambda x: fns.forward(x)[0], 0, s, k)
            for s, k in cands]
    race(runs, args.pre_budget, lambda x: dict(loss=math.nan), math.inf)
    out = [dict(sigma0=s, popsize=k, best_loss=r.best_loss, flight_s=r.spent)
           for (s, k), r in zip(cands, runs)]
    best = min(out, key=lambda c: c["best_loss"])
    return out, best["sigma0"], best["popsize"] / lam


def judge(p, x) -> dict:
    """The validation gate on the held-out flights for the gains at x (every scenario)."""
    tuned = jax.tree.map(np.asarray, optimize.to_gains(p.unravel(jnp.asarray(x)), p.base))
    a = p.args
    out = {}
    for name, (cfg, nominal, spec, settle) in p.scen.items():
        rep = gate.fly(cfg, nominal, spec, p.paper, tuned, a.validate, a.seed, settle, a.max_tilt)
        checks = gate.checks(rep, cfg, a.max_chatter, a.max_saturation)
        out[name] = dict(report=rep, passed=all(ok for _, ok, _ in checks),
                         failed=[c for c, ok, _ in checks if not ok])
    return out


def run_size(args, n_vars: int, cma_choice) -> dict:
    targs = problem.tuner_args(args.scenario, args.horizon, args.settle, args.seeds, args.holdout,
                               args.seed, tune_filters=n_vars == 28)
    ex.stage(f"[{n_vars}] building the problem")
    p = problem.make(targs)
    fns = Fns(p)
    ex.stage(f"[{n_vars}] compiling")
    fns.timed("forward", lambda: fns.forward(p.x0))
    fns.timed("value_and_grad", lambda: fns.vg(fns.theta0, p.train))
    fns.timed("jacobian", lambda: diagnostics.normal_equations(p, p.x0))
    rho = budget.measure({"vg": lambda: fns.vg(fns.theta0, p.train),
                          "jac": lambda: diagnostics.normal_equations(p, p.x0)},
                         lambda: fns.forward(p.x0), args.ratio_reps)
    ex.stage(f"[{n_vars}] rho_vg = {rho['rho']['vg']:.1f}, rho_J = {rho['rho']['jac']:.1f}")
    pre = None
    if cma_choice is None:
        ex.stage(f"[{n_vars}] CMA-ES pre-study")
        pre, sigma0, lam_factor = prestudy(p, fns, args)
        cma_choice = (sigma0, lam_factor)
    sigma0, lam_factor = cma_choice
    lam = int(round(lam_factor * CMARun("probe", p, fns.population, None, 0, 0.3).popsize))
    single = lambda x: fns.forward(x)[0]  # noqa: E731
    runs = [TunerRun(NAMES[m], p, m, rho["rho"]) for m in ("adam", "lbfgs", "lm")
            if m in args.methods]
    if "adam-resample" in args.methods:
        runs += [TunerRun(NAMES["adam-resample"], p, "adam", rho["rho"], resample=True)]
    if "cma" in args.methods:
        runs += [CMARun(f"CMA-ES seed {s}", p, fns.population, single, s, sigma0, lam)
                 for s in range(args.repeats)]
    if "cma+adam" in args.methods:
        runs += [HandoffRun(f"CMA-ES seed {s} then Adam",
                            CMARun("", p, fns.population, single, s, sigma0, lam),
                            lambda x: TunerRun("", p, "adam", rho["rho"], x0=x),
                            args.handoff * args.budget)
                 for s in range(args.repeats)]

    def progress(r):
        ex.stage(f"[{n_vars}] {r.name:22s} step {r.steps:3d} {r.spent:9,.0f} flight-s "
                 f"{r.wall:6.0f} s  best training loss {r.best_loss:.5f}")

    race(runs, args.budget, fns.heldout, args.eval_every, progress=progress)
    ex.stage(f"[{n_vars}] the gate and the diagnostics")
    gates = {r.name: judge(p, r.best_x) for r in runs}
    first = args.scenario[0]
    best = min(runs, key=lambda r: r.checkpoints[-1]["loss"])
    diag = dict(conditioning={"at the paper's gains": diagnostics.conditioning(p, p.x0),
                              f"at the best point ({best.name})":
                                  diagnostics.conditioning(p, best.best_x)},
                gradient_spread=diagnostics.gradient_spread(p))
    gp = next(iter(gates.values()))[first]["report"]["sat"]["paper"] if gates else None
    return dict(runs=runs, paper=runs[0].checkpoints[0], rho=rho["rho"], rho_seconds=rho["seconds"],
                F=p.forward_flight_s, compile_s=fns.compile_s, prestudy=pre, sigma0=sigma0,
                popsize=lam, gate_paper=gp,
                gate={n: dict(figures=g[first]["report"]["sat"]["tuned"],
                              passed=all(v["passed"] for v in g.values()),
                              failed=[f for v in g.values() for f in v["failed"]])
                      for n, g in gates.items()},
                gates_full={n: {s: v["report"] for s, v in g.items()} for n, g in gates.items()},
                diagnostics=diag, n_vars=p.n, cma_choice=cma_choice)


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    args = parse_args(argv)
    load0, t0 = os.getloadavg(), time.perf_counter()
    parts, choice = {}, ((args.sigma0, 1.0) if args.sigma0 is not None else None)
    for n in args.sizes:
        part = run_size(args, n, choice)
        choice = part["cma_choice"]
        parts[f"{n} variables"] = part
        md = write(args, argv, parts, load0, t0)  # after each size: a crash keeps what ran
    print(md)
    return 0


def write(args, argv, parts: dict, load0, t0) -> str:
    """table.md, results.json and heldout_cost.png of the sizes run so far; the table's text."""
    out = Path(args.out)
    command = " ".join(["python -m experiments.gradient_vs_cmaes", *argv])
    what = (f"{'+'.join(args.scenario)}, robust problem (plant draws, failure inside the horizon, "
            f"safety penalties), T = {args.horizon:g} s, {args.seeds} training / "
            f"{args.holdout} held-out flights per scenario, {args.budget:,.0f} flight-s per run")
    report.plot(parts, out / "heldout_cost.png", f"Tuner optimizers vs CMA-ES\n{what}")
    machine = _machine() | dict(load_average_start=load0, load_average_end=os.getloadavg(),
                                total_wall_s=round(time.perf_counter() - t0))
    pre = next((p["prestudy"] for p in parts.values() if p["prestudy"]), None)
    md = [f"# Tuner optimizers vs CMA-ES at equal flight budget\n\n`{command}`\n\n{what}.\n",
          f"Machine: {machine['cpu']}, {machine['cores']} cores, {machine['dtype']}, load "
          f"average {load0[0]:.1f} at start, {machine['load_average_end'][0]:.1f} at end.\n"]
    if pre:
        md += ["CMA-ES pre-study (seed 0, training loss, "
               f"{args.pre_budget:,.0f} flight-s each):\n", report.prestudy_table(pre), ""]
    first = next(iter(parts.values()))
    md.append(f"CMA-ES: σ0 = {first['sigma0']:g}, λ = " + ", ".join(
        f"{p['popsize']} ({k})" for k, p in parts.items()) + ".\n")
    md += [report.part_table(k, p) + "\n" for k, p in parts.items()]
    write_atomic(out / "table.md", "\n".join(md))
    doc = dict(command=command, settings=vars(args), machine=machine,
               parts={k: dict({q: v for q, v in p.items() if q not in ("runs", "cma_choice")},
                              runs={r.name: dict(steps=r.steps, flight_s=r.spent, wall_s=r.wall,
                                                 best_x=r.best_x.tolist(), trace=r.trace,
                                                 checkpoints=r.checkpoints) for r in p["runs"]})
                      for k, p in parts.items()})
    ex.write_json(out / "results.json", doc)
    return "\n".join(md)
