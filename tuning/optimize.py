"""Gradient tuning of the controller gains: `python -m tuning.optimize --help`.

Decision variables (DESIGN.md §6): log k (6), log l (3), log L_d (6), log ε, and with
`--tune-filters` log a (6, 2): positive by construction. The loss is `tuning.cost.loss` over the
training seeds with the smooth tanh(z/ε) law; the bound conditions (49, 65, 80) enter as a penalty.
Held-out seeds (disjoint from the training ones) judge the result against the paper's gains.
"""

from __future__ import annotations

import argparse
import dataclasses
import io
import json
import sys
import time
from pathlib import Path

import jax
import jax.numpy as jnp
import numpy as np
import optax

from dobjax import scenarios
from dobjax.params import Gains, validate
from tuning import cost
from tuning.gains_io import resolve_gains, save_gains
from tuning.io import cli_errors, write_atomic

OPTIMIZERS = {"adam": optax.adam, "adamw": optax.adamw, "sgd": optax.sgd, "lion": optax.lion}
TUNED = ("k", "l", "Ld", "eps")
REJECT = 0.1  # a step from a point whose loss is > 10 % above the best seen is refused


# ----------------------------------------------------------------------------- parametrisation
def to_theta(gains: Gains, tune_filters: bool) -> dict:
    """Gains → unconstrained decision variables (logs of the positive gains)."""
    names = TUNED + (("a",) if tune_filters else ())
    return {n: jnp.log(jnp.asarray(getattr(gains, n), dtype=float)) for n in names}


def to_gains(theta: dict, base: Gains) -> Gains:
    """Decision variables → Gains; what is not tuned comes from `base`."""
    return base._replace(**{n: jnp.exp(v) for n, v in theta.items()})


def seed_keys(base_seed: int, start: int, count: int):
    """Keys fold_in(PRNGKey(base_seed), i), i in [start, start + count): disjoint index ranges."""
    base = jax.random.PRNGKey(base_seed)
    return jax.vmap(lambda i: jax.random.fold_in(base, i))(jnp.arange(start, start + count))


def _loss(theta, keys, cfg, cc, params, base):
    return cost.loss(cfg, cc, params, to_gains(theta, base), keys)


@jax.jit(static_argnums=(2, 3))
def _reverse(theta, keys, cfg, cc, params, base):
    return jax.value_and_grad(_loss, has_aux=True)(theta, keys, cfg, cc, params, base)


@jax.jit(static_argnums=(2, 3))
def _forward(theta, keys, cfg, cc, params, base):
    def with_value(th):
        val, aux = _loss(th, keys, cfg, cc, params, base)
        return val, (val, aux)

    grad, (val, aux) = jax.jacfwd(with_value, has_aux=True)(theta)
    return (val, aux), grad


_evaluate = jax.jit(cost.evaluate, static_argnums=(0, 1))


def make_value_and_grad(cfg, cc, params, base: Gains, mode: str):
    """θ, keys ↦ ((loss, aux), ∇θ loss) by reverse mode (checkpointed scans) or forward mode
    (`jax.jacfwd`: memory independent of T, cost ∝ number of decision variables).

    The jitted functions live at module level, so repeated runs in one process compile once.
    """
    fun = _reverse if mode == "reverse" else _forward
    return lambda theta, keys: fun(theta, keys, cfg, cc, params, base)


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
def summarize(ev: dict) -> dict:
    rms = np.asarray(ev["rms"])
    return dict(
        rms_mean=float(rms.mean()), rms_p95=float(np.percentile(rms, 95)),
        rms_late_mean=float(np.asarray(ev["rms_late"]).mean()),
        rms_late_p95=float(np.percentile(np.asarray(ev["rms_late"]), 95)),
        e_max=[float(x) for x in np.asarray(ev["e_max"])],
        margins=[float(x) for x in np.asarray(ev["margins"])],
        n_diverged=int(np.asarray(ev["diverged"]).sum()),
        cost=float(np.asarray(ev["J"]).mean()),
    )


def _fmt(v):
    return "[" + ", ".join(f"{x:.4g}" for x in np.ravel(v)) + "]"


def report_table(paper: Gains, tuned: Gains, ev_p: dict, ev_t: dict) -> str:
    rows = [(n, _fmt(getattr(paper, n)), _fmt(getattr(tuned, n)))
            for n in ("k", "l", "Ld", "eps", "a")]
    rows += [
        ("held-out RMS mean [m]", f"{ev_p['rms_mean']:.4f}", f"{ev_t['rms_mean']:.4f}"),
        ("held-out RMS p95 [m]", f"{ev_p['rms_p95']:.4f}", f"{ev_t['rms_p95']:.4f}"),
        (f"RMS t>={cost.T_LATE:g}s mean [m]", f"{ev_p['rms_late_mean']:.4f}",
         f"{ev_t['rms_late_mean']:.4f}"),
        (f"RMS t>={cost.T_LATE:g}s p95 [m]", f"{ev_p['rms_late_p95']:.4f}",
         f"{ev_t['rms_late_p95']:.4f}"),
        ("max |d-dhat| [N, N m]", _fmt(ev_p["e_max"]), _fmt(ev_t["e_max"])),
        ("margins l2, l4, l6", _fmt(ev_p["margins"]), _fmt(ev_t["margins"])),
        ("diverged", str(ev_p["n_diverged"]), str(ev_t["n_diverged"])),
        ("held-out cost", f"{ev_p['cost']:.5g}", f"{ev_t['cost']:.5g}"),
    ]
    w0 = max(len(r[0]) for r in rows)
    w1 = max(len(r[1]) for r in rows)
    lines = [f"{'':{w0}}  {'paper':{w1}}  tuned", "-" * (w0 + w1 + 40)]
    lines += [f"{a:{w0}}  {b:{w1}}  {c}" for a, b, c in rows]
    return "\n".join(lines)


# ----------------------------------------------------------------------------- CLI
def parse_args(argv=None) -> argparse.Namespace:
    p = argparse.ArgumentParser(prog="python -m tuning.optimize", description=__doc__,
                                formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    p.add_argument("--scenario", default="scenario1", help="scenario1 or scenario2")
    p.add_argument("--init", default="paper", help="starting gains: 'paper' or a gains YAML file")
    p.add_argument("--seeds", type=int, default=8, help="training Dryden seeds")
    p.add_argument("--holdout", type=int, default=32, help="held-out seeds (disjoint from train)")
    p.add_argument("--seed", type=int, default=0, help="base seed: flight i uses fold_in(seed, i)")
    p.add_argument("--horizon", type=float, default=35.0, help="flight length [s]")
    p.add_argument("--dt", type=float, default=1e-3, help="RK4 step [s]")
    p.add_argument("--steps", type=int, default=20, help="optimizer steps")
    p.add_argument("--lr", type=float, default=0.05, help="learning rate (on log-gains)")
    p.add_argument("--optimizer", default="adam", choices=sorted(OPTIMIZERS), help="optax method")
    p.add_argument("--clip", type=float, default=1.0, help="gradient clipping (global norm)")
    p.add_argument("--objective", default="mean", choices=("mean", "cvar"),
                   help="mean over seeds, or CVaR of the worst --alpha fraction")
    p.add_argument("--alpha", type=float, default=0.25, help="CVaR tail fraction")
    p.add_argument("--w-u", type=float, default=1e-3, help="control-effort weight")
    p.add_argument("--w-psi", type=float, default=1.0, help="heading-error weight [m²/rad²]")
    p.add_argument("--w-bound", type=float, default=10.0, help="bound-condition penalty weight")
    p.add_argument("--safety", type=float, default=0.1, help="required relative bound margin δ")
    p.add_argument("--tune-filters", action="store_true", help="also tune the filter a's")
    p.add_argument("--mode", default="reverse", choices=("reverse", "forward"),
                   help="gradient: reverse mode (checkpointed) or forward mode (jacfwd)")
    p.add_argument("--out", default="tuned_gains.yaml", help="output gains YAML")
    p.add_argument("--checkpoint-every", type=int, default=5, help="checkpoint every N steps")
    p.add_argument("--resume", action="store_true", help="resume from OUT.ckpt.npz")
    p.add_argument("--history", default=None, help="write the cost history JSON here")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    args = p.parse_args(argv)
    for name in ("seeds", "holdout", "steps", "checkpoint_every"):
        if getattr(args, name) < 1:
            flag = name.replace("_", "-")
            raise ValueError(f"--{flag} must be at least 1, got {getattr(args, name)}")
    for name in ("lr", "clip", "alpha", "dt", "horizon"):
        if not getattr(args, name) > 0:
            raise ValueError(f"--{name} must be positive, got {getattr(args, name)}")
    return args


def descent_step(tree, meta: dict, vg, update, keys):
    """One safeguarded descent step: evaluate at θ, then step or back off.

    A step is taken from θ only if its loss is no worse than (1 + REJECT) times the best loss seen
    and no more flights diverged there than at the best point; otherwise θ goes back to the best
    point and the step length is halved (`scale`). A NaN gradient is never stepped on.
    """
    theta, opt_state, best_theta = tree
    (val, aux), grad = vg(theta, keys)
    val, n_div = float(val), int(aux["n_diverged"])
    finite = np.isfinite(val) and all(bool(jnp.all(jnp.isfinite(g)))
                                      for g in jax.tree.leaves(grad))
    best = meta["best"]
    ok = finite and (best is None
                     or (val <= (1 + REJECT) * best["loss"] and n_div <= best["n_div"]))
    meta["history"].append(dict(
        step=meta["step"], loss=val, objective=float(aux["objective"]),
        penalty=float(aux["penalty"]), rel_margin=[float(x) for x in aux["rel_margin"]],
        n_diverged=n_div, accepted=ok, scale=meta["scale"],
        theta={k: np.asarray(v).tolist() for k, v in theta.items()}))
    if not ok:
        meta["scale"] *= 0.5
        return (best_theta, opt_state, best_theta), meta
    if best is None or val < best["loss"]:
        meta["best"], best_theta = dict(loss=val, n_div=n_div), theta
    updates, opt_state = update(grad, opt_state, theta)
    updates = jax.tree.map(lambda u: meta["scale"] * u, updates)
    return (optax.apply_updates(theta, updates), opt_state, best_theta), meta


def run_id(args) -> dict:
    """What a checkpoint must agree on to be resumed."""
    keep = ("scenario", "init", "seeds", "seed", "horizon", "dt", "lr", "optimizer", "clip",
            "objective", "alpha", "w_u", "w_psi", "w_bound", "safety", "tune_filters", "mode")
    return {k: getattr(args, k) for k in keep}


def main(argv=None) -> dict:
    args = parse_args(argv)
    cfg, params, default = scenarios.get(args.scenario, horizon=args.horizon, dt=args.dt,
                                         disc="tanh")
    base = resolve_gains(args.init, default)
    validate(cfg, params, base)
    cc = cost.CostConfig(w_psi=args.w_psi, w_u=args.w_u, objective=args.objective,
                         alpha=args.alpha, w_bound=args.w_bound, safety=args.safety)
    train = seed_keys(args.seed, 0, args.seeds)
    held = seed_keys(args.seed, args.seeds, args.holdout)
    out = Path(args.out)
    ckpt = out.with_name(out.name + ".ckpt.npz")

    theta = to_theta(base, args.tune_filters)
    opt = optax.chain(optax.clip_by_global_norm(args.clip), OPTIMIZERS[args.optimizer](args.lr))
    tree = (theta, opt.init(theta), theta)  # decision variables, optimizer state, best point
    meta = dict(step=0, history=[], best=None, scale=1.0, run=run_id(args))
    if args.resume:
        if not ckpt.exists():
            raise ValueError(f"--resume: no checkpoint {ckpt}")
        tree, meta = load_checkpoint(ckpt, tree, run_id(args))
    vg = make_value_and_grad(cfg, cc, params, base, args.mode)
    update = jax.jit(opt.update)

    from tqdm import tqdm

    bar = tqdm(range(meta["step"], args.steps), initial=meta["step"], total=args.steps,
               desc="tuning", disable=args.no_progress, file=sys.stderr)
    t0 = time.perf_counter()
    for step in bar:
        tree, meta = descent_step(tree, meta, vg, update, train)
        h = meta["history"][-1]
        bar.set_postfix(cost=f"{h['objective']:.4g}", pen=f"{h['penalty']:.2g}",
                        margin=_fmt(h["rel_margin"]), scale=f"{meta['scale']:.2g}")
        meta["step"] = step + 1
        if (step + 1) % args.checkpoint_every == 0 or step + 1 == args.steps:
            save_checkpoint(ckpt, tree, meta)
    theta, history = tree[2], meta["history"]  # the best point evaluated
    wall = time.perf_counter() - t0

    tuned = jax.tree.map(np.asarray, to_gains(theta, base))
    ev_paper = summarize(_evaluate(cfg, cc, params, base, held))
    ev_tuned = summarize(_evaluate(cfg, cc, params, tuned, held))
    print(report_table(base, tuned, ev_paper, ev_tuned))
    provenance = dict(
        scenario=args.scenario, init=args.init, horizon=args.horizon, dt=args.dt,
        disc="tanh", train_seeds=[args.seed, 0, args.seeds],
        holdout_seeds=[args.seed, args.seeds, args.seeds + args.holdout],
        steps=args.steps, optimizer=args.optimizer, lr=args.lr, objective=args.objective,
        cost=dataclasses.asdict(cc) | {"u_scale": list(cc.u_scale)},
        cost_before=ev_paper["cost"], cost_after=ev_tuned["cost"],
        heldout_paper=ev_paper, heldout_tuned=ev_tuned, wall_s=round(wall, 1),
    )
    save_gains(out, tuned, provenance)
    if args.history:
        write_atomic(args.history, json.dumps(history, indent=1))
    print(f"wrote {out}", file=sys.stderr)
    return dict(gains=tuned, history=history, paper=ev_paper, tuned=ev_tuned)


if __name__ == "__main__":
    cli_errors(main)
