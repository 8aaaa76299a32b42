"""CMA-ES on issue 9's own criterion: the gate's checks and the scenario-1 target, no smooth loss.

    python -m experiments.target_search [--gains FILE] [--seeds 48,16,96] [--horizon 50]
                                        [--sigma0 0.1] [--popsize 12] [--generations 18]
                                        [--search-seed 1] [--lost-budget paper|FILE]
                                        [--lost-margin 0] [--light N2,N3]
                                        [--aim scenario1|scenario3] [--ceiling 0.5]
                                        [--out results/target_search]

The tuner descends a smooth surrogate on a few training flights; this asks the question the issue
asks, directly. Each candidate is `--gains` with every tuned gain (k, l, L_d, ε, the command
filters, the actuator lead and eq (56)'s cross weight: 30 log-variables) moved by CMA-ES, flown
beside the paper's gains on the same `--seeds` flights of scenarios 1, 2 and 3 (50 s, sat law,
the sweep's driver), and scored as `experiments.frontier.judge` judges a set:

    score = max(late RMS mean, late RMS p99 in scenario 1, × the paper's) + 10 · violation,

the violation summing every shortfall against the gate's checks at the tuner's limits and the
issue's targets: each flight lost in scenario 1, each flight lost beyond the paper's in
scenarios 2 and 3 (0.05 each), each chattering ratio above 2×, the saturated time above the
paper's + 0.02 (per 0.02), the p95 tilt above 1.2× the paper's, a tilt or bound check failed.
A score below 0.5 meets the target on the search flights and passes every check there.

`--aim scenario3` searches the other way along the frontier: for the fewest flights lost in
scenario 3 while scenario 1 holds its target,

    score = lost in scenario 3 / the paper's lost there
            + 10 · (violation + max(0, max(late RMS mean, p99 in scenario 1) − ceiling)),

with `--ceiling` (default 0.5, the target) the tracking ratio scenario 1 may reach: the
derivative-free counterpart of the tuner's runs that trade scenario 1's room for scenario 3's
flights (docs/candidates.md).

`--lost-budget FILE` prices the flights lost in scenarios 2 and 3 beyond those FILE's gains lose
instead of the paper's, less `--lost-margin` flights: a search for a point that beats FILE (the
headline, say) in scenario 1 without losing more flights elsewhere. The margin stands against
the selection: among some hundred candidates the best one's count on the search flights is low
partly by chance.

`--light N2,N3` adds N2 and N3 flights of scenarios 2 and 3 on light airframes (mass 15–25 %
below the model's, `LIGHT`; the other draws the spec's), outside the spec, where a fast x, y
velocity loop loses flights (docs/sweeps.md, "Outside the spec: the light airframe"). Only their
lost flights count, priced as those of scenarios 2 and 3 against the same budget.

The search flies flights 0 … N−1 of the seed scheme's base seed `--search-seed` (default 1): none
of them is a flight of the sweeps, the gate or the frontier (base seed 0), so that the best point
can be judged again on flights it was not chosen on (`python -m experiments.frontier --gains
OUT/best.yaml --chain 1 --lead 1 --cross 1`, then the gate). Each generation is appended to
OUT/log.jsonl; OUT/state.pkl lets an interrupted run go on (`--resume`, the same flags but
`--generations`); OUT/best.yaml holds the lowest-scoring point so far, its search figures in its
provenance.
"""

from __future__ import annotations

import argparse
import json
import math
import pickle
import sys
import time
from pathlib import Path

import numpy as np

from dobjax import paper_gains, scenarios
from dobjax.params import Gains
from experiments.frontier import SCENARIOS, TILT_P95, TRACKING, judge
from experiments.sensitivity import _factors, fly
from tuning import optimize
from tuning.cost import CostConfig
from tuning.gains_io import resolve_gains, save_gains
from tuning.io import cli_errors, write_atomic

FIELDS = optimize.TUNED + ("a", "lead", "cross")  # the searched gains, in log space
LOST_PRICE = 0.05  # violation per flight lost beyond the paper's (scenarios 2 and 3)
PENALTY = 10.0  # score per unit of violation: any infeasible point scores worse than the paper
WORST = 1e3  # the score of a point whose figures are not finite
AIMS = ("scenario1", "scenario3")  # what the score minimises (`score`)
LIGHT = (0.75, 0.85)  # the light airframes' mass, x the model's (results/sweep_wide/light)


def to_x(g: Gains) -> np.ndarray:
    return np.concatenate([np.log(np.ravel(np.asarray(getattr(g, f), float))) for f in FIELDS])


def to_gains(x, base: Gains) -> Gains:
    out, i = {}, 0
    for f in FIELDS:
        shape = np.shape(getattr(base, f))
        n = int(np.prod(shape))
        v = np.exp(np.asarray(x[i:i + n], float)).reshape(shape)
        out[f], i = (float(v) if shape == () else v), i + n
    return base._replace(**out)


def violation(r: dict, limits: CostConfig = CostConfig(), allowed: dict | None = None) -> float:
    """How far a `judge` result is from passing every gate check at `limits` (the tuner's
    defaults, as `judge` checks) and the issue's non-tracking targets (0: all pass); `allowed`
    {scenario: flights} replaces the paper's lost flights as the budget of scenarios 2 and 3."""
    def beyond(s, f):  # the price of the flights lost beyond the budget
        budget = f["paper_lost"] if allowed is None else allowed[s]
        return LOST_PRICE * max(0, f["lost"] - budget)

    v = sum(beyond(s, f) for s, f in r.get("light", {}).items())
    for s, f in r["scenarios"].items():
        v += f["lost"] if s == "scenario1" else beyond(s, f)
        v += sum(max(0.0, c / limits.max_chatter - 1.0) for c in f["chatter"])
        if f["sat"][0] is not None and s == "scenario3":  # the scenario with motor limits
            excess = f["sat"][0] - f["sat"][1] - limits.max_saturation
            v += max(0.0, excess / limits.max_saturation)
        if s != "scenario2" and np.isfinite(f["tilt_p95"]):
            v += max(0.0, f["tilt_p95"] / TILT_P95 - 1.0)
    v += 0.5 * sum(1 for fail in r["gate"] if fail.endswith(("tilt", "bounds")))
    return v + (1.0 if "scenario1" not in r["scenarios"] else 0.0)


def score(r: dict, allowed: dict | None = None, aim: str = "scenario1",
          ceiling: float = TRACKING) -> float:
    """A `judge` result's score (the module's docstring): scenario 1's tracking ratio, or with
    `aim` "scenario3" scenario 3's lost flights over the paper's with that ratio above `ceiling`
    priced as a violation; plus PENALTY × the violation. WORST where a figure is missing."""
    s = r["scenarios"]
    s1, s3 = s.get("scenario1"), s.get("scenario3")
    track = max(s1["rms_mean"], s1["rms_p99"]) if s1 else math.nan
    v = violation(r, allowed=allowed)
    if aim == "scenario3":
        lost = s3["lost"] / max(s3["paper_lost"], 1) if s3 else math.nan
        value = lost + PENALTY * (v + max(track - ceiling, 0.0))  # max keeps a NaN
    else:
        value = track + PENALTY * v
    return float(value) if math.isfinite(value) else WORST


def allowance(ref: dict, margin: int) -> dict:
    """{scenario: flights it may lose} for scenarios 2 and 3 (scenario 1 may lose none): those the
    reference per-flight metrics {scenario: metrics} lose, less `margin`, and never below none."""
    return {s: max(0, int(np.sum(m["diverged"])) - margin) for s, m in ref.items()
            if s != "scenario1"}


def light_vary(name: str) -> list[str]:
    """The sweep's `--vary` that makes scenario `name`'s airframes light (mass in `LIGHT`)."""
    m = scenarios.get(name)[1].m
    return [f"m=uniform:{LIGHT[0] * m:.10g},{LIGHT[1] * m:.10g}"]


class Flights:
    """The search flights of each scenario, and the `light` ones {scenario: flights} (keyed
    "SCENARIO light"), with the paper's metrics on them flown once, and the flights each may lose
    (`allowed`; scenario 1 none): those the paper's gains, or `budget` gains, lose there, less
    `margin` (and none fewer than none)."""

    def __init__(self, seeds: dict, horizon: float, seed: int, budget: Gains | None = None,
                 margin: int = 0, light: dict | None = None):
        self.horizon, self.seed = horizon, seed
        self.runs = {s: (s, n, []) for s, n in seeds.items()} | {
            f"{s} light": (s, n, light_vary(s)) for s, n in (light or {}).items()}
        self.cfgs = {s: scenarios.get(s, horizon=horizon, disc="sat")[0] for s in SCENARIOS}
        self.paper = self._fly({"paper": None})
        ref = self.paper if budget is None else self._fly({"budget": budget})
        self.allowed = allowance({k: m[next(iter(m))] for k, m in ref.items()}, margin)

    def _fly(self, sets: dict) -> dict:
        """{run: {set: per-flight metrics}} of gain sets {name: Gains or None (the paper's)}."""
        return {k: fly(s, sets, n, self.horizon, self.seed, vary)
                for k, (s, n, vary) in self.runs.items()}

    def judge(self, sets: dict) -> dict:
        """{name: judge result} of gain sets {name: Gains}; the light runs' lost flights (and the
        paper's) under "light"."""
        m = {k: self.paper[k] | ms for k, ms in self._fly(sets).items()}
        spec = {k: ms for k, ms in m.items() if k in SCENARIOS}

        def lost(ms, name):
            return {key: int(np.sum(ms[k]["diverged"])) for key, k in
                    (("lost", name), ("paper_lost", "paper"))}

        return {name: judge(name, spec, self.cfgs) | {"light": {
            k: lost(ms, name) for k, ms in m.items() if k not in SCENARIOS}} for name in sets}


def summary(r: dict) -> dict:
    """The figures one log line keeps of a judge result."""
    s = r["scenarios"]
    return dict(gate=r["gate"], targets=r["targets"], **{
        name: dict(lost=f["lost"], paper_lost=f["paper_lost"],
                   rms=[round(f["rms_mean"], 4), round(f["rms_p99"], 4)],
                   chatter=[round(c, 3) for c in f["chatter"]],
                   sat=[None if x is None else round(x, 4) for x in f["sat"]],
                   tilt_p95=round(f["tilt_p95"], 3)) for name, f in s.items()},
                **r.get("light", {}))


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m experiments.target_search",
                                 description=__doc__.splitlines()[0],
                                 formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    ap.add_argument("--gains", default="results/tuning/tuned_gains.yaml",
                    help="the start: 'paper' or a gains YAML file")
    ap.add_argument("--seeds", type=_factors, default=[48, 16, 96], metavar="N1,N2,N3",
                    help="search flights of scenarios 1, 2, 3")
    ap.add_argument("--horizon", type=float, default=50.0, help="flight length [s]")
    ap.add_argument("--sigma0", type=float, default=0.1, help="CMA-ES's initial step (log)")
    ap.add_argument("--popsize", type=int, default=12, help="candidates per generation")
    ap.add_argument("--generations", type=int, default=18, help="generations after the start")
    ap.add_argument("--search-seed", type=int, default=1,
                    help="base seed of the search flights (the sweeps and the gate use 0)")
    ap.add_argument("--lost-budget", default="paper",
                    help="'paper' or a gains file: whose lost flights bound those of scenarios 2 "
                         "and 3")
    ap.add_argument("--lost-margin", type=int, default=0,
                    help="flights fewer than the budget's that each of them may lose")
    ap.add_argument("--light", type=_factors, default=[], metavar="N2,N3",
                    help="flights of scenarios 2 and 3 on light airframes (none: none flown)")
    ap.add_argument("--aim", choices=AIMS, default="scenario1",
                    help="what the score minimises: scenario 1's tracking ratio, or scenario 3's "
                         "lost flights with scenario 1 held under --ceiling")
    ap.add_argument("--ceiling", type=float, default=TRACKING,
                    help="with --aim scenario3: scenario 1's largest tracking ratio, x the paper's")
    ap.add_argument("--out", default="results/target_search", help="folder")
    ap.add_argument("--resume", action="store_true", help="go on from OUT/state.pkl")
    args = ap.parse_args(argv)
    seeds, light = ([int(n) for n in v] for v in (args.seeds, args.light))
    if (len(seeds) != 3 or min(seeds) < 1 or any(n != f for n, f in zip(seeds, args.seeds))
            or len(light) not in (0, 2) or min(light, default=1) < 1
            or any(n != f for n, f in zip(light, args.light))
            or not args.sigma0 > 0 or args.popsize < 2 or args.generations < 0
            or args.search_seed == 0 or args.lost_margin < 0 or not args.ceiling > 0):
        raise ValueError("--seeds takes three positive integers, --light two, --sigma0 > 0, "
                         "--popsize >= 2, --generations >= 0, --search-seed not 0 (the sweeps' "
                         "seed), --lost-margin >= 0, --ceiling > 0")
    import cma

    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    base = resolve_gains(args.gains, paper_gains())
    budget = None if args.lost_budget == "paper" else resolve_gains(args.lost_budget)
    state = out / "state.pkl"
    run = dict(gains=args.gains, seeds=seeds, horizon=args.horizon, sigma0=args.sigma0,
               popsize=args.popsize, search_seed=args.search_seed, lost_budget=args.lost_budget,
               lost_margin=args.lost_margin, light=light, aim=args.aim, ceiling=args.ceiling)
    if args.resume:
        with open(state, "rb") as fh:
            es, best, done, was = pickle.load(fh)
        if was != run:
            raise ValueError(f"{state} is a run of other flags ({was}); resume it with those")
    else:
        es = cma.CMAEvolutionStrategy(to_x(base), args.sigma0,
                                      {"seed": 1, "popsize": args.popsize, "verbose": -9})
        best, done = None, -1
    flights = Flights(dict(zip(SCENARIOS, seeds)), args.horizon, args.search_seed,
                      budget, args.lost_margin, dict(zip(SCENARIOS[1:], light)))
    for gen in range(done + 1, args.generations + 1):
        t0 = time.time()
        X = [to_x(base)] if gen == 0 else es.ask()
        results = flights.judge({str(i): to_gains(x, base) for i, x in enumerate(X)})
        f = [score(results[str(i)], flights.allowed, args.aim, args.ceiling)
             for i in range(len(X))]
        if gen:
            es.tell(X, f)
        i = int(np.argmin(f))
        line = dict(generation=gen, wall_s=round(time.time() - t0, 1), best=f[i],
                    scores=[round(v, 4) for v in f], **summary(results[str(i)]))
        if best is None or f[i] < best["score"]:
            best = dict(line, score=f[i], x=np.asarray(X[i]).tolist())
            save_gains(out / "best.yaml", to_gains(X[i], base), provenance=dict(
                command="python -m experiments.target_search " + " ".join(
                    sys.argv[1:] if argv is None else argv),
                start=args.gains, lost_budget=args.lost_budget, lost_margin=args.lost_margin,
                aim=args.aim, ceiling=args.ceiling,
                search_seed=args.search_seed, seeds=seeds,
                horizon=args.horizon, allowed=flights.allowed, score=f[i], generation=gen,
                search=summary(results[str(i)])))
        with open(out / "log.jsonl", "a") as fh:
            fh.write(json.dumps(line) + "\n")
        write_atomic(state, pickle.dumps((es, best, gen, run)))
        print(f"generation {gen}: best {f[i]:.4f} (so far {best['score']:.4f}), "
              f"{line['wall_s']} s", flush=True)
    print(json.dumps({k: v for k, v in best.items() if k != "x"}, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(cli_errors(main))
