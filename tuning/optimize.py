"""Robust gradient tuning of the controller gains: `python -m tuning.optimize --help`.

Decision variables (docs/tuning.md): log k (6), log l (3), log L_d (6), log ε, with
`--tune-filters` log a (6, 2), with `--tune-lead` the log of the actuator lead ratio of each
wrench channel (docs/lead.md), with `--tune-cross` the log of eq (56)'s cross-term weight
(docs/cross.md), with `--tune-dlead` the log of the lead τ on each channel of the DOB's
estimate that the start gains give a τ > 0 (docs/dhat_lead.md; a channel at τ = 0 stays off):
positive by construction. The loss
(`tuning.cost.loss`) spans every `--scenario`; each scenario's training flights draw their plant
from the uncertainty spec (plant–model mismatch, the failure inside the horizon:
`tuning.training`), flown with the smooth tanh(z/ε) law (or, with `--law sat`, the sat(z/ε) law
the gate judges).
Safety (tilt, chattering, saturation, bound conditions 49/65/80) enters as penalties. The result
is written only if it passes the validation gate (`tuning.gate`) on fresh flights; otherwise
OUT.rejected.yaml is written and the exit status is 1.
"""

from __future__ import annotations

import argparse
import dataclasses
import functools
import io
import json
import math
import sys
import time
from pathlib import Path

import jax
import jax.numpy as jnp
import numpy as np
import optax

from dobjax.params import Gains, paper_gains, validate
from dobjax.sim import whole_on
from tuning import airframe, cost, curvature, gate, programs, training, uncertainty
from tuning.gains_io import resolve_gains, save_gains
from tuning.io import cli_errors, portable, write_atomic

OPTIMIZERS = {"adam": optax.adam, "adamw": optax.adamw, "sgd": optax.sgd, "lion": optax.lion}
TUNED = ("k", "l", "Ld", "eps")
REJECT = 0.1  # a step from a point whose loss is > 10 % above the best seen is refused


# ----------------------------------------------------------------------------- parametrisation
def to_theta(gains: Gains, tune_filters: bool, tune_lead: bool = False,
             tune_cross: bool = False, tune_dlead: bool = False) -> dict:
    """Gains → unconstrained decision variables (logs of the positive gains; for `dlead`, log 1
    on the channels at τ = 0, which `to_gains` keeps at 0)."""
    extra = (("a", tune_filters), ("lead", tune_lead), ("cross", tune_cross),
             ("dlead", tune_dlead))
    names = TUNED + tuple(n for n, tuned in extra if tuned)
    values = {n: jnp.asarray(getattr(gains, n), dtype=float) for n in names}
    if "dlead" in values:
        values["dlead"] = jnp.where(values["dlead"] > 0, values["dlead"], 1.0)
    return {n: jnp.log(v) for n, v in values.items()}


def start_theta(gains: Gains, args) -> dict:
    """`to_theta` with the variables a tuner command line `args` asks for."""
    return to_theta(gains, args.tune_filters, args.tune_lead, args.tune_cross, args.tune_dlead)


def to_gains(theta: dict, base: Gains) -> Gains:
    """Decision variables → Gains; what is not tuned comes from `base`, and the d̂ lead's
    channels at τ = 0 in `base` stay at 0."""
    gains = {n: jnp.exp(v) for n, v in theta.items()}
    if "dlead" in gains:
        gains["dlead"] = jnp.where(jnp.asarray(base.dlead) > 0, gains["dlead"], 0.0)
    return base._replace(**gains)


def _loss(theta, problems, cfgs, cc, base):
    return cost.loss(cfgs, cc, problems, to_gains(theta, base))


@functools.partial(programs.cached_jit, static_argnums=(2, 3))
def _reverse(theta, problems, cfgs, cc, base):
    return jax.value_and_grad(_loss, has_aux=True)(theta, problems, cfgs, cc, base)


@functools.partial(programs.cached_jit, static_argnums=(2, 3))
def _forward(theta, problems, cfgs, cc, base):
    def with_value(th):
        val, aux = _loss(th, problems, cfgs, cc, base)
        return val, (val, aux)

    grad, (val, aux) = jax.jacfwd(with_value, has_aux=True)(theta)
    return (val, aux), grad


def make_value_and_grad(cfgs: tuple, cc, base: Gains, mode: str):
    """θ, problems ↦ ((loss, aux), ∇θ loss) by reverse mode (checkpointed scans) or forward mode
    (`jax.jacfwd`: memory independent of T, cost ∝ number of decision variables).

    The jitted functions live at module level, so repeated runs in one process compile once.
    """
    fun = _reverse if mode == "reverse" else _forward
    return lambda theta, problems: fun(theta, problems, cfgs, cc, base)


# ----------------------------------------------------------------------------- checkpoints
def save_checkpoint(path: Path, tree, meta: dict) -> None:
    """The optimizer's pytree (decision variables, optimizer state, best point) and JSON meta."""
    arrays = {f"leaf{i}": np.asarray(x) for i, x in enumerate(jax.tree.leaves(tree))}
    buf = io.BytesIO()
    np.savez(buf, meta=np.array(json.dumps(meta)), **arrays)
    write_atomic(path, buf.getvalue())


def load_checkpoint(path: Path, like, run: dict):
    """(tree shaped like `like`, meta) from `save_checkpoint`, refused if from another run."""
    with np.load(path) as z:
        meta = json.loads(str(z["meta"]))
        leaves = [z[f"leaf{i}"] for i in range(len(z.files) - 1)]
    if meta["run"] != run:
        diff = sorted(k for k in run if meta["run"].get(k) != run[k])
        raise ValueError(f"{path}: checkpoint is from a different run (differs in "
                         f"{', '.join(diff)})")
    treedef = jax.tree.structure(like)
    if treedef.num_leaves != len(leaves):
        raise ValueError(f"{path}: checkpoint does not match this optimizer state")
    return jax.tree.unflatten(treedef, [jnp.asarray(x) for x in leaves]), meta


# ----------------------------------------------------------------------------- reporting
def _fmt(v):
    return "[" + ", ".join(f"{x:.4g}" for x in np.ravel(v)) + "]"


def gains_table(paper: Gains, tuned: Gains) -> str:
    rows = [(n, _fmt(getattr(paper, n)), _fmt(getattr(tuned, n)))
            for n in ("k", "l", "Ld", "eps", "a", "lead", "cross", "dlead", "dob_sat",
                      "yaw_yield", "rho_w")]
    w0, w1 = (max(len(r[i]) for r in rows) for i in (0, 1))
    return "\n".join([f"{'gains':{w0}}  {'paper':{w1}}  tuned"]
                     + [f"{a:{w0}}  {b:{w1}}  {c}" for a, b, c in rows])


# ----------------------------------------------------------------------------- CLI
def parse_args(argv=None) -> argparse.Namespace:
    cc = cost.CostConfig()  # the cost flags' defaults are the cost's own
    p = argparse.ArgumentParser(prog="python -m tuning.optimize", description=__doc__,
                                formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    p.add_argument("--scenario", action="append", default=None,
                   help="scenario to train and validate on; repeat for several "
                        "(default: scenario1)")
    p.add_argument("--gate-scenario", action="append", default=[], metavar="SCENARIO",
                   help="a scenario not trained on that the gate also flies: the tuned gains "
                        "must diverge there no more often than the paper's (repeatable)")
    p.add_argument("--spec", default=str(uncertainty.DEFAULT_SPEC), help="uncertainty spec YAML")
    p.add_argument("--vary", action="append", default=[], metavar="NAME=KIND:VALUE",
                   help="override one spec entry (as in tuning.sweep)")
    p.add_argument("--init", default="paper", help="starting gains: 'paper' or a gains YAML file")
    p.add_argument("--airframe", metavar="FILE.yaml", default=None,
                   help="another quadrotor's Params (tuning/airframe.py); default the paper's")
    p.add_argument("--seeds", type=int, default=8, help="training flights per scenario")
    p.add_argument("--validate", type=int, default=512,
                   help="validation flights per scenario and law (disjoint from training)")
    p.add_argument("--validate-horizon", type=float, default=None, metavar="H",
                   help="length of the gate's flights [s] (default --horizon: the training "
                        "flights' length and failure window); another H flies the spec's own "
                        "failure onsets inside H, as tuning.sweep does: with the sweep's 50 the "
                        "gate's flights are the sweep's flights 0 ... N-1")
    p.add_argument("--monitor", type=int, default=0,
                   help="monitor flights per scenario, disjoint from training and validation: "
                        "the result is the accepted step of lowest loss on them (an early stop); "
                        "0: the step of lowest training loss")
    p.add_argument("--resample", action="store_true",
                   help="fresh training flights at every step (the next --seeds of the scheme; "
                        "the best point is judged again on them) instead of one fixed set; "
                        "first-order optimizers only")
    p.add_argument("--seed", type=int, default=0, help="base seed of the sweep's seed scheme")
    p.add_argument("--horizon", type=float, default=25.0, help="flight length [s]")
    p.add_argument("--settle", type=float, default=10.0, help="start of the late window [s]")
    p.add_argument("--dt", type=float, default=1e-3, help="RK4 step [s]")
    p.add_argument("--steps", type=int, default=20, help="optimizer steps")
    p.add_argument("--lr", type=float, default=0.05, help="learning rate (on log-gains)")
    p.add_argument("--optimizer", default="adam",
                   choices=sorted(OPTIMIZERS) + list(curvature.METHODS),
                   help="optax first-order method (with --lr, --clip), or lbfgs (strong-Wolfe "
                        "line search) or lm (Levenberg-Marquardt): tuning.curvature")
    p.add_argument("--clip", type=float, default=1.0, help="gradient clipping (global norm)")
    p.add_argument("--regrow", type=float, default=1.0,
                   help="the safeguard multiplies the step length by this at each new best "
                        "point, up to the full step (1: a halved step stays halved)")
    p.add_argument("--objective", default=cc.objective, choices=cost.OBJECTIVES,
                   help="over flights: mean, CVaR of the worst --alpha, or their average")
    p.add_argument("--alpha", type=float, default=cc.alpha, help="CVaR tail fraction, in (0, 1]")
    p.add_argument("--combine", default=cc.combine, choices=cost.COMBINES,
                   help="over scenarios: the mean of each one's objective, or of its log (each "
                        "scenario counts by its ratio to the paper: docs/tuning.md)")
    p.add_argument("--w-u", type=float, default=cc.w_u, help="control-effort weight")
    p.add_argument("--w-psi", type=float, default=cc.w_psi, help="heading-error weight [m²/rad²]")
    p.add_argument("--w-bound", type=float, default=cc.w_bound,
                   help="bound-condition penalty weight")
    p.add_argument("--safety", type=float, default=cc.safety,
                   help="required relative bound margin δ")
    p.add_argument("--max-tilt", type=float, default=math.degrees(cc.max_tilt),
                   help="limit of max |roll|, |pitch| [deg]: training penalises every flight "
                        "past it; the gate fails gains past it on more flights than the paper's, "
                        "beyond chance (a sign test)")
    p.add_argument("--w-tilt", type=float, default=cc.w_tilt, help="tilt penalty weight")
    p.add_argument("--max-chatter", type=float, default=cc.max_chatter,
                   help="limit of chattering (TV/s of U2..U4), x the paper gains' on the same "
                        "flights")
    p.add_argument("--chatter-margin", type=float, default=cc.chatter_margin,
                   help="training penalises chattering above (1 - this) x --max-chatter; the gate "
                        "checks --max-chatter")
    p.add_argument("--w-chatter", type=float, default=cc.w_chatter,
                   help="chattering penalty weight")
    p.add_argument("--max-saturation", type=float, default=cc.max_saturation,
                   help="limit of the mean fraction of time a rotor is saturated, above the "
                        "paper gains' on the same flights (motor limits on)")
    p.add_argument("--saturation-margin", type=float, default=cc.saturation_margin,
                   help="training penalises saturated time above the paper's + (1 - this) x "
                        "--max-saturation; the gate checks --max-saturation")
    p.add_argument("--w-saturation", type=float, default=cc.w_saturation,
                   help="saturation penalty weight")
    p.add_argument("--tune-filters", action="store_true", help="also tune the filter a's")
    p.add_argument("--tune-lead", action="store_true",
                   help="also tune the actuator lead ratio (docs/lead.md; 1: the paper's law)")
    p.add_argument("--tune-cross", action="store_true",
                   help="also tune the weight of eq (56)'s cross term (docs/cross.md; 1: the "
                        "paper's law)")
    p.add_argument("--tune-dlead", action="store_true",
                   help="also tune the lead tau on each channel of the DOB's estimate that the "
                        "start gains lead (docs/dhat_lead.md; 0: the paper's law)")
    p.add_argument("--law", default="tanh", choices=("tanh", "sat"),
                   help="law flown while tuning: tanh(z/eps) (smooth) or sat(z/eps), the one the "
                        "gate judges (docs/tuning.md)")
    p.add_argument("--mode", default="reverse", choices=("reverse", "forward"),
                   help="gradient: reverse mode (checkpointed) or forward mode (jacfwd)")
    p.add_argument("--out", default="tuned_gains.yaml", help="output gains YAML")
    p.add_argument("--checkpoint-every", type=int, default=5, help="checkpoint every N steps")
    p.add_argument("--resume", action="store_true", help="resume from OUT.ckpt.npz")
    p.add_argument("--history", default=None, help="write the cost history JSON here")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    args = p.parse_args(argv)
    args.scenario = args.scenario or ["scenario1"]
    args.spec = portable(args.spec)
    check_args(args)
    return args


def check_args(args) -> None:
    """One-line ValueError for every bad value (before anything is flown or written)."""
    def flag(name):
        return "--" + name.replace("_", "-")

    for name in ("seeds", "validate", "steps", "checkpoint_every"):
        if getattr(args, name) < 1:
            raise ValueError(f"{flag(name)} must be at least 1, got {getattr(args, name)}")
    if not (math.isfinite(args.regrow) and args.regrow >= 1):
        raise ValueError(f"--regrow must be a finite number of at least 1, got {args.regrow}")
    for name in ("lr", "clip", "dt", "horizon", "max_tilt", "max_chatter", "max_saturation"):
        v = getattr(args, name)
        if not (math.isfinite(v) and v > 0):
            raise ValueError(f"{flag(name)} must be a positive finite number, got {v}")
    for name in ("w_u", "w_psi", "w_bound", "safety", "w_tilt", "chatter_margin",
                 "saturation_margin", "w_chatter",
                 "w_saturation", "settle"):
        v = getattr(args, name)
        if not (math.isfinite(v) and v >= 0):
            raise ValueError(f"{flag(name)} must be a non-negative finite number, got {v}")
    if not (0 < args.alpha <= 1):
        raise ValueError(f"--alpha must be in (0, 1], got {args.alpha}")
    for name in ("safety", "chatter_margin", "saturation_margin"):
        if not getattr(args, name) < 1:
            raise ValueError(f"{flag(name)} must be below 1 (a relative margin), got "
                             f"{getattr(args, name)}")
    if args.seed < 0:
        raise ValueError(f"--seed must be non-negative, got {args.seed}")
    vh = args.validate_horizon
    if vh is not None and not (math.isfinite(vh) and vh > args.settle):
        raise ValueError(f"--validate-horizon must be a finite number above --settle "
                         f"{args.settle:g}, got {vh}")
    if args.monitor < 0:
        raise ValueError(f"--monitor must be non-negative, got {args.monitor}")
    for name in ("seeds", "monitor"):
        if getattr(args, name) > training.MAX_FLIGHTS:
            raise ValueError(f"{flag(name)} must be at most {training.MAX_FLIGHTS}, got "
                             f"{getattr(args, name)}")
    if args.combine == "log" and args.optimizer == "lm":
        raise ValueError("--combine log needs an --optimizer other than lm: Levenberg-Marquardt "
                         "minimises a sum of squares")
    if args.resample and args.optimizer in curvature.METHODS:
        raise ValueError(f"--resample needs a first-order --optimizer ({', '.join(OPTIMIZERS)}), "
                         f"not {args.optimizer}: its curvature would mix the flights of two steps")
    if args.resample and args.steps * args.seeds > training.MAX_FLIGHTS:
        raise ValueError(f"--resample: --steps x --seeds must be at most {training.MAX_FLIGHTS}, "
                         f"got {args.steps * args.seeds}")
    if args.validate >= training.TRAIN_OFFSET:
        raise ValueError(f"--validate must be below {training.TRAIN_OFFSET} (training flights "
                         f"start there)")
    if len(set(args.scenario)) != len(args.scenario):
        raise ValueError(f"--scenario given twice: {args.scenario}")
    both = sorted(set(args.scenario) & set(args.gate_scenario))
    if both or len(set(args.gate_scenario)) != len(args.gate_scenario):
        raise ValueError(f"--gate-scenario given twice or also trained on: "
                         f"{both or args.gate_scenario}")
    if args.init != "paper" and not Path(args.init).is_file():
        raise ValueError(f"--init {args.init}: no such gains file")
    out = Path(args.out)
    if out.is_dir():
        raise ValueError(f"--out {out} is a folder; give a file name")
    ckpt = out.with_name(out.name + ".ckpt.npz")
    if args.resume and not ckpt.exists():
        raise ValueError(f"--resume: no checkpoint {ckpt}")


def descent_step(tree, meta: dict, vg, update, problems, grow: float = 1.0,
                 log_loss: bool = False):
    """One safeguarded descent step: evaluate at θ, then step or back off.

    A step is taken from θ only if its loss is no worse than (1 + REJECT) times the best loss seen
    and no more flights diverged there than at the best point (with `log_loss`, a mean of logs as
    `--combine log` makes, the loss may be ≤ 0: no worse than the best + log(1 + REJECT), the same
    10 % on the objectives' geometric mean); otherwise θ goes back to the best
    point and the step length is halved (`scale`). A NaN gradient is never stepped on. Each new
    best point multiplies the step length by `grow`, up to the full step (`--regrow`; 1: never
    regrown), so that one refused step need not slow the rest of the run.
    """
    theta, opt_state, best_theta = tree
    (val, aux), grad = vg(theta, problems)
    val, n_div = float(val), int(aux["n_diverged"])
    finite = np.isfinite(val) and all(bool(jnp.all(jnp.isfinite(g)))
                                      for g in jax.tree.leaves(grad))
    best = meta["best"]
    if best is not None:
        limit = (best["loss"] + math.log1p(REJECT)) if log_loss else (1 + REJECT) * best["loss"]
    ok = finite and (best is None or (val <= limit and n_div <= best["n_div"]))
    meta["history"].append(dict(
        step=meta["step"], loss=val, n_diverged=n_div, accepted=ok, scale=meta["scale"],
        best_loss=None if best is None else best["loss"],  # what the step was compared with
        rel_margin=[float(x) for x in aux["rel_margin"]],
        **{k: float(v) for k, v in aux.items() if k not in ("rel_margin", "n_diverged")},
        theta={k: np.asarray(v).tolist() for k, v in theta.items()}))
    if not ok:
        meta["scale"] *= 0.5
        return (best_theta, opt_state, best_theta), meta
    if best is None or val < best["loss"]:
        meta["best"], best_theta = dict(loss=val, n_div=n_div, step=meta["step"]), theta
        meta["scale"] = min(1.0, meta["scale"] * grow)
    updates, opt_state = update(grad, opt_state, theta)
    updates = jax.tree.map(lambda u: meta["scale"] * u, updates)
    return (optax.apply_updates(theta, updates), opt_state, best_theta), meta


RUN_KEYS = ("scenario", "spec", "vary", "init", "airframe", "seeds", "seed", "horizon", "settle",
            "dt", "lr", "optimizer", "clip", "regrow", "objective", "alpha", "combine", "w_u",
            "w_psi", "w_bound", "safety", "max_tilt", "w_tilt", "max_chatter", "chatter_margin",
            "w_chatter", "max_saturation", "saturation_margin", "w_saturation", "tune_filters",
            "tune_lead", "tune_cross", "tune_dlead", "law", "mode", "monitor", "resample")


def run_id(args) -> dict:
    """What a checkpoint must agree on to be resumed."""
    return {k: getattr(args, k) for k in RUN_KEYS}


def cost_config(args) -> cost.CostConfig:
    return cost.CostConfig(
        w_psi=args.w_psi, w_u=args.w_u, objective=args.objective, alpha=args.alpha,
        combine=args.combine, w_bound=args.w_bound, safety=args.safety,
        max_tilt=math.radians(args.max_tilt), w_tilt=args.w_tilt, max_chatter=args.max_chatter,
        chatter_margin=args.chatter_margin, w_chatter=args.w_chatter,
        saturation_margin=args.saturation_margin,
        max_saturation=args.max_saturation, w_saturation=args.w_saturation)


def setup(args):
    """Scenarios (cfg, nominal, spec), the training problems and the starting gains."""
    cc = cost_config(args)
    paper = paper_gains()
    if not args.settle < args.horizon:
        raise ValueError(f"--settle must be below --horizon {args.horizon:g}, got {args.settle}")
    scen = scenarios_of(args, args.horizon)
    base = resolve_gains(args.init, paper)
    if args.tune_dlead and not np.any(np.asarray(base.dlead) > 0):
        raise ValueError(f"--tune-dlead: --init {args.init} leads no channel of the DOB's estimate "
                         "(every dlead is 0; give the channels to tune a tau > 0)")
    for cfg, nominal, _, _ in scen.values():
        validate(cfg, nominal, base)
    problems = _problems(args, scen, cc, paper, args.seeds, training.TRAIN_OFFSET)
    cfgs = tuple(scen[name][0] for name in args.scenario)
    return scen, cc, cfgs, problems, paper, base


def scenarios_of(args, horizon: float, span: float = training.ONSET_SPAN) -> dict:
    """{name: (cfg, nominal, spec, settle)} of every `--scenario` and `--gate-scenario`, flown
    `horizon` s with the failure onsets within the first `span` of the late window."""
    entries = uncertainty.apply_overrides(uncertainty.load_spec(args.spec), args.vary)
    frame = airframe.overrides(args.airframe)
    return {name: training.scenario_spec(name, entries, horizon, args.dt, args.settle, frame,
                                         args.law, span)
            for name in args.scenario + args.gate_scenario}


def gate_scenarios(args, scen: dict) -> dict:
    """The scenarios the gate flies: the training ones, or with `--validate-horizon` H flights
    of H s whose failure onsets are the spec's wherever they fall inside the flight's late window
    (as `tuning.sweep` draws them); H = `--horizon` is the default."""
    if args.validate_horizon in (None, args.horizon):
        return scen
    return scenarios_of(args, args.validate_horizon, span=1.0)


def _problems(args, scen, cc, paper, count: int, start: int) -> tuple:
    """Flights start … start + count − 1 of each trained scenario, one `cost.Problem` each."""
    return tuple(training.problem(cfg, cc, nominal, spec, settle, args.seed, count, paper, start)
                 for cfg, nominal, spec, settle in (scen[name] for name in args.scenario))


def monitor_problems(args, scen, cc, paper) -> tuple:
    """The `--monitor` flights of each trained scenario (flights `training.MONITOR_OFFSET` + i);
    () without `--monitor`."""
    return _problems(args, scen, cc, paper, args.monitor, training.MONITOR_OFFSET) \
        if args.monitor else ()


def make_method(args, cfgs, cc, base, problems) -> curvature.Method:
    """The optimizer `descent_step` runs: a curvature method of `tuning.curvature` (`lbfgs`, `lm`),
    or an optax first-order one (after gradient clipping) on `make_value_and_grad`."""
    vg = make_value_and_grad(cfgs, cc, base, args.mode)
    if args.optimizer in curvature.METHODS:
        return curvature.make(args.optimizer, curvature.Objective(cfgs, cc, to_gains), base,
                              problems, vg)
    opt = optax.chain(optax.clip_by_global_norm(args.clip), OPTIMIZERS[args.optimizer](args.lr))
    return curvature.Method(opt.init, vg, jax.jit(opt.update))


def start(method: curvature.Method, theta, flights: int) -> tuple:
    """`descent_step`'s tree at θ: (decision variables, optimizer state, best point), placed
    where each step returns them for problems of `flights` flights (`dobjax.sim.whole_on`), so
    that no jitted step compiles twice."""
    return whole_on((theta, method.init(theta), theta), flights)


def resampler(args, scen, cc, paper):
    """`--resample`: step → that step's training problems (`training.train_start`); None
    without it."""
    if not args.resample:
        return None
    return lambda step: _problems(args, scen, cc, paper, args.seeds,
                                  training.train_start(step, args.seeds))


def step_problems(draw, step: int, problems, meta: dict, best_theta, cfgs, cc, base):
    """The problems step `step` trains on: `problems` without resampling (`draw` None) and at
    step 0; else the step's own flights, `draw(step)`, with the best point's loss and
    divergences in `meta` flown again on them (a forward pass), so that the safeguard compares
    the step with it on common flights."""
    if draw is None or step == 0:
        return problems
    problems = draw(step)
    if meta["best"] is not None:
        (val, aux), _ = curvature.value(best_theta, problems,
                                        curvature.Objective(cfgs, cc, to_gains), base)
        meta["best"].update(loss=float(val), n_div=int(aux["n_diverged"]))
    return problems


def tune(args, cfgs, cc, problems, base, monitor=(), draw=None):
    """The safeguarded descent; returns (θ, meta, wall time [s]): the best point, or with
    `monitor` problems the accepted point of lowest loss on them (`meta["early"]`, an early stop:
    each accepted step's point is also flown on the monitor flights, `monitor_loss` in its
    history entry). `draw` (`resampler`), where given, gives each step its own problems."""
    out = Path(args.out)
    ckpt = out.with_name(out.name + ".ckpt.npz")
    method = make_method(args, cfgs, cc, base, problems)
    tree = start(method, start_theta(base, args), args.seeds)
    meta = dict(step=0, history=[], best=None, early=None, scale=1.0, run=run_id(args))
    if args.resume:
        tree, meta = load_checkpoint(ckpt, tree, run_id(args))
        tree = whole_on(tree, args.seeds)
    vg, update = method.vg, method.update

    from tqdm import tqdm

    bar = tqdm(range(meta["step"], args.steps), initial=meta["step"], total=args.steps,
               desc="tuning", disable=args.no_progress, file=sys.stderr)
    t0 = time.perf_counter()
    for step in bar:
        theta = tree[0]
        problems = step_problems(draw, step, problems, meta, tree[2], cfgs, cc, base)
        tree, meta = descent_step(tree, meta, vg, update, problems, args.regrow,
                                  args.combine == "log")
        h = meta["history"][-1]
        if monitor and h["accepted"]:
            h["monitor_loss"] = monitor_loss(theta, monitor, cfgs, cc, base)
            if meta["early"] is None or h["monitor_loss"] < meta["early"]["loss"]:
                meta["early"] = dict(loss=h["monitor_loss"], step=h["step"])
        bar.set_postfix(loss=f"{h['loss']:.4g}", obj=f"{h['objective']:.4g}",
                        pen=f"{h['penalty']:.2g}", div=h["n_diverged"],
                        scale=f"{meta['scale']:.2g}")
        meta["step"] = step + 1
        if (step + 1) % args.checkpoint_every == 0 or step + 1 == args.steps:
            save_checkpoint(ckpt, tree, meta)
    if not monitor:
        return tree[2], meta, time.perf_counter() - t0
    chosen = meta["history"][meta["early"]["step"]]["theta"]
    theta = jax.tree.map(lambda like, v: jnp.asarray(v, like.dtype), tree[0], chosen)
    return theta, meta, time.perf_counter() - t0


def monitor_loss(theta, monitor, cfgs, cc, base) -> float:
    """The training loss (`cost.loss`) of θ on the monitor flights: a forward pass."""
    host = jax.tree.map(np.asarray, theta)  # off the training flights' devices
    return float(curvature.value(host, monitor, curvature.Objective(cfgs, cc, to_gains),
                                 base)[0][0])


def chosen_step(meta) -> dict:
    """{loss, step} of the point the run returns: the early stop's, else the best one."""
    return meta["early"] or meta["best"]


def validation(args, scen, paper, tuned, cc):
    """Gate report {scenario: {law: {paper, tuned}}} and the checks of every scenario: all of
    them where the gains were trained, divergence only on a `--gate-scenario`."""
    report, checks = {}, []
    for name, (cfg, nominal, spec, settle) in scen.items():
        report[name] = gate.fly(cfg, nominal, spec, paper, tuned, args.validate, args.seed, settle,
                                args.max_tilt, progress=not args.no_progress)
        found = gate.checks(report[name], cfg, args.max_chatter, args.max_saturation)
        if name in args.gate_scenario:
            found = [c for c in found if c[0] == "divergence"]
        checks += [(f"{name}: {c}", ok, d) for c, ok, d in found]
    return report, checks


def main(argv=None) -> int:
    args = parse_args(argv)
    scen, cc, cfgs, problems, paper, base = setup(args)
    monitor = monitor_problems(args, scen, cc, paper)
    theta, meta, wall = tune(args, cfgs, cc, problems, base, monitor,
                             resampler(args, scen, cc, paper))
    out = Path(args.out)
    if args.history:
        write_atomic(args.history, json.dumps(meta["history"], indent=1))
    chosen = chosen_step(meta)
    if chosen["step"] == 0 and meta["step"] > 1:
        what = "no step beat the start on the monitor flights" if monitor else \
            "every step was rejected or worse than the start"
        print(f"error: {what} (best loss {chosen['loss']:.5g} at step 0); nothing written",
              file=sys.stderr)
        return 1
    tuned = jax.tree.map(np.asarray, to_gains(theta, base))
    gated = gate_scenarios(args, scen)
    report, checks = validation(args, gated, paper, tuned, cc)
    print(gains_table(paper, tuned))
    for name in gated:
        print()
        print(gate.table(name, report[name]))
    print()
    for name, ok, detail in checks:
        print(f"{'PASS' if ok else 'FAIL'}  {name}: {detail}")
    passed = all(ok for _, ok, _ in checks)
    h0, hb = meta["history"][0], meta["history"][chosen["step"]]
    provenance = dict(
        run_id(args), validate=args.validate,
        validate_horizon=gated[args.scenario[0]][0].horizon,
        gate_scenario=list(args.gate_scenario),
        train_flights=[training.TRAIN_OFFSET, training.TRAIN_OFFSET
                       + args.seeds * (meta["step"] if args.resample else 1)],
        validation_flights=[0, args.validate], steps=meta["step"], best_step=chosen["step"],
        loss_start=h0["loss"], loss_best=hb["loss"],
        monitor_flights=[training.MONITOR_OFFSET, training.MONITOR_OFFSET + args.monitor],
        monitor_loss_start=h0.get("monitor_loss"), monitor_loss_best=hb.get("monitor_loss"),
        airframe=airframe.provenance(args.airframe) if args.airframe else None,
        uncertainty={n: uncertainty.spec_dict(s) for n, (_, _, s, _) in scen.items()},
        late_window_s={n: w for n, (_, _, _, w) in scen.items()},
        validation_uncertainty={n: uncertainty.spec_dict(s) for n, (_, _, s, _) in gated.items()},
        cost=dataclasses.asdict(cc), wall_s=round(wall, 1), validation=report,
        gate={name: dict(passed=ok, detail=d) for name, ok, d in checks}, gate_passed=passed)
    target = out if passed else out.with_name(out.stem + ".rejected" + out.suffix)
    save_gains(target, tuned, provenance)
    if not passed:
        failed = "; ".join(f"{n} ({d})" for n, ok, d in checks if not ok)
        print(f"error: validation gate failed: {failed}; wrote {target}, not {out}",
              file=sys.stderr)
        return 1
    print(f"wrote {out}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    raise SystemExit(cli_errors(main))
