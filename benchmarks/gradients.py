"""Gradient cost: value_and_grad of a fold-reduced tracking loss against its forward pass.

    python -m benchmarks.gradients [--sizes 10x64 50x64] [--memory 50x256] [--repeat 2]
        [--no-checkpoint] [--forward-mode] [--per-block 16 64 256 1024] [--kernels 32]
        [--out results/benchmarks/gradients.txt]

The loss (`loss`) is the mean over seeds of one flight's mean squared position error (x, y, z against the
set-point), reduced on the fly by `dobjax.fold`: scenario 1, `tanh`, float32, differentiated with
respect to every gain (k, l, L_d, a, ε). For each size (horizon [s] x seeds) both programs are
lowered (`jax.jit(f).lower`, tracing and autodiff) and compiled (`.compile()`, XLA) ahead of time:
cold into an empty persistent compilation cache, then warm (`jax.clear_caches()`, lowered and
compiled again, so XLA's part is read from that cache), then "kept": through
`tuning.programs.cached_jit`, as the tuner's value_and_grad is, which also keeps the traced
program on disk; after one export the time is that of a second run of the same command (load the
program, lower the call to it, XLA from the cache). Run time is the best of `--repeat` calls of
the compiled program, the programs of one size called in turn (forward, value_and_grad, forward,
…), so that the shared machine's slow phases fall on both alike; the value_and_grad figures are
also given as a ratio to the forward pass of the same size in this run. `--no-checkpoint` adds
value_and_grad with `Config.checkpoint` off (the reverse pass stores every step instead of
recomputing each logged block): what checkpointing costs or saves at each size. `--forward-mode`
adds value_and_grad in forward mode (`jax.jacfwd`, one tangent per gain: what the tuner's
`--mode forward` does). Memory is XLA's analysis of the
compiled program (arguments + outputs + temporaries: the peak it allocates); the `--memory` sizes
are compiled, not run.
`--per-block B …` times one logged block of scenario 1's closed loop (10 RK4 steps as a scan,
vmapped over B flights, 30 blocks, one device): the forward block against `jax.vjp` of it (primal,
linearise, transpose: what the reverse pass runs per block), with each stage's intermediates stored
(`rk4(remat=False)`) and recomputed (`remat=True`). Where that ratio falls as B grows, the reverse
pass pays per kernel launched, not per flop. `--kernels B` counts the kernels XLA:CPU launches in
each loop body of that block's forward program and of its vjp (stages recomputed) at batch B, by
the op at each fusion's root (`kernel_census` of the optimised HLO): where the reverse pass's
kernels come from.
"""

from __future__ import annotations

import argparse
import collections
import dataclasses
import re
import tempfile
import time

import jax
import jax.numpy as jnp

from benchmarks.throughput import load, machine
from tuning.io import check_flags, cli_errors, write_atomic


@dataclasses.dataclass
class Program:
    lower_s: float  # tracing, autodiff, lowering to StableHLO [s]
    compile_s: float  # XLA compile, empty persistent cache [s]
    warm_s: float  # lower + compile again with the persistent cache filled [s]
    kept_s: float  # the traced program kept too (tuning.programs): load + compile [s]
    peak_mb: float  # arguments + outputs + temporaries [MiB]
    exe: object


def loss(g, keys, horizon: float, checkpoint: bool = True):
    """Scenario 1 with tanh: the mean over seeds of one flight's mean squared position error."""
    from dobjax import fold, scenarios, sim

    cfg, params, _ = scenarios.scenario1(horizon=horizon, disc="tanh", checkpoint=checkpoint)
    cfg = sim.batch_budget(cfg, keys.shape[0])  # as the tuner's flights (tuning.cost.batch_stats)
    target = jnp.concatenate([jnp.asarray(params.x1d), jnp.asarray(params.x5d)[:1]])

    def update(acc, smp):
        e = smp["X"][jnp.array([0, 1, 8])] - target
        return acc + e @ e, None

    def one(key, g_):
        return fold(cfg, params, g_, key, update, jnp.zeros(()))[0] / cfg.n_log

    return jnp.mean(jax.vmap(one)(keys, sim.per_flight(g, keys.shape[0])))  # as the tuner's


def loss_and_grad(g, keys, horizon: float, checkpoint: bool = True):
    return jax.value_and_grad(loss)(g, keys, horizon, checkpoint)


def loss_and_grad_forward(g, keys, horizon: float, checkpoint: bool = True):
    """The same in forward mode: `jax.jacfwd` over every gain, the loss carried as aux."""
    def with_value(g_):
        value = loss(g_, keys, horizon, checkpoint)
        return value, value

    grad, value = jax.jacfwd(with_value, has_aux=True)(g)
    return value, grad


STATIC = (2, 3)  # horizon, checkpoint


def build(fn, *args) -> Program:
    """Lower and compile `fn` cold, again warm from the persistent cache, then with its traced
    program kept as well (exported and stored first, then loaded by a fresh `cached_jit`)."""
    from tuning import programs

    jitted = jax.jit(fn, static_argnums=STATIC)
    t0 = time.perf_counter()
    lowered = jitted.lower(*args)
    t1 = time.perf_counter()
    exe = lowered.compile()
    t2 = time.perf_counter()
    jax.clear_caches()
    jitted.lower(*args).compile()
    t3 = time.perf_counter()
    programs.cached_jit(fn, STATIC).compile(*args)  # export, store, compile: a first run
    jax.clear_caches()
    t4 = time.perf_counter()
    programs.cached_jit(fn, STATIC).compile(*args)  # a second run of the same command
    t5 = time.perf_counter()
    mem = exe.memory_analysis()
    peak = (mem.argument_size_in_bytes + mem.output_size_in_bytes
            + mem.temp_size_in_bytes) / 2**20
    return Program(t1 - t0, t2 - t1, t3 - t2, t5 - t4, peak, exe)


def best_times(exes, *args, repeat: int) -> list[float]:
    """Best of `repeat` calls of each compiled program, called in turn (one call of each per
    round), so that a slow phase of the shared machine falls on every program alike."""
    best = [float("inf")] * len(exes)
    for _ in range(repeat):
        for i, exe in enumerate(exes):
            t0 = time.perf_counter()
            jax.block_until_ready(exe(*args))
            best[i] = min(best[i], time.perf_counter() - t0)
    return best


def block_programs(batch: int, blocks: int):
    """One logged block of scenario 1's closed loop (`log_every` RK4 steps as a scan, as in
    `fold`) over `batch` flights, scanned `blocks` times, as functions of (gains, start states):
    {"forward", "vjp", "vjp remat"}, `jax.vjp` of each block with each stage's intermediates
    stored (`rk4(remat=False)`) or recomputed (`remat=True`); and the arguments to call them
    with."""
    from dobjax import scenarios, sim

    cfg, params, gains = scenarios.scenario1(horizon=1.0, disc="tanh")
    s0 = sim.per_flight(sim.initial_state(cfg, params, gains, params), batch)
    gains = sim.per_flight(gains, batch)  # as the tuner's flights
    noise = jnp.zeros(3)

    def block(g, s, remat=False):
        def one(x, g_):
            def field(t, y):
                return sim.vector_field(t, y, noise, 0.0, cfg, params, g_, params)

            def step(y, _):
                return sim.rk4(field, 0.0, y, cfg.dt, has_aux=True, remat=remat)[0], None
            return jax.lax.scan(step, x, None, length=cfg.log_every)[0]
        return jax.vmap(one)(s, g)

    def forward(g, s):
        return jax.lax.scan(lambda c, _: (block(g, c), None), s, None, length=blocks)[0]

    def reverse(g, s, remat):
        def body(carry, _):
            x, acc = carry
            out, pull = jax.vjp(lambda g_, x_: block(g_, x_, remat), g, x)
            dg, dx = pull(out)  # the block's own output as cotangent: any full one will do
            return (jax.tree.map(lambda a: 1e-3 * a, dx), jax.tree.map(jnp.add, acc, dg)), None
        return jax.lax.scan(body, (s, jax.tree.map(jnp.zeros_like, g)), None, length=blocks)[0]

    return {"forward": forward, "vjp": lambda g, s: reverse(g, s, False),
            "vjp remat": lambda g, s: reverse(g, s, True)}, (gains, s0)


def block_costs(batch: int, blocks: int, repeat: int) -> tuple[float, float, float]:
    """Seconds per logged block over `batch` flights: forward, vjp with each stage's
    intermediates stored, vjp with them recomputed; best of `repeat` scans of `blocks` blocks."""
    programs, args = block_programs(batch, blocks)
    exes = [jax.jit(fn).lower(*args).compile() for fn in programs.values()]
    for exe in exes:
        jax.block_until_ready(exe(*args))
    return tuple(t / blocks for t in best_times(exes, *args, repeat=repeat))


NOT_KERNELS = {"parameter", "get-tuple-element", "tuple", "constant", "bitcast"}


def kernel_census(hlo: str) -> list[collections.Counter]:
    """The kernels XLA:CPU launches in each loop body of an optimised HLO module
    (`compiled.as_text()`), largest body first: per body, a count of each kernel's op, a fusion
    counted by the op at its root ("fusion:pad"); tuple plumbing, constants and bitcasts are not
    kernels."""
    bodies = {name: text for name, text in
              re.findall(r"^(?:ENTRY )?%?([\w.\-]+) [^\n]*\{\n(.*?)\n\}", hlo, re.S | re.M)}
    op = re.compile(r"^\s*(?:ROOT )?%?[\w.\-]+ = \S+ ([\w\-]+)\(")
    root = re.compile(r"^\s*ROOT %?[\w.\-]+ = \S+ ([\w\-]+)\(", re.M)
    census = []
    for name in dict.fromkeys(re.findall(r"body=%?([\w.\-]+)", hlo)):
        kernels = collections.Counter()
        for instr in bodies.get(name, "").splitlines():
            m = op.match(instr)
            if not m or m.group(1) in NOT_KERNELS:
                continue
            if m.group(1) == "fusion":
                called = re.search(r"calls=%?([\w.\-]+)", instr).group(1)
                kernels["fusion:" + root.search(bodies[called]).group(1)] += 1
            else:
                kernels[m.group(1)] += 1
        census.append(kernels)
    return sorted(census, key=lambda c: -c.total())


def parse_sizes(flag: str, texts) -> list[tuple[float, int]]:
    """['10x64', …] → [(10.0, 64), …]: horizon [s] x seeds, both positive; else ValueError."""
    sizes = []
    for text in texts:
        try:
            horizon, seeds = text.lower().split("x")
            size = float(horizon), int(seeds)
        except ValueError:
            size = (0.0, 0)
        if not (0 < size[0] < float("inf") and size[1] > 0):
            raise ValueError(f"{flag} must be sizes like 10x64 (horizon s x seeds), got {text!r}")
        sizes.append(size)
    return sizes


HEADER = (f"{'T [s]':>5} {'seeds':>5} {'program':<14} | {'lower':>6} {'compile':>7} {'warm':>6} "
          f"{'kept':>5} | {'run [s]':>8} {'x fwd':>6} | {'peak MiB':>8}")


def line(horizon, seeds, name, p: Program, run=None, fwd=None) -> str:
    timing = f"{run:8.3f} {run / fwd:6.2f}" if run is not None else f"{'':8} {'':6}"
    return (f"{horizon:5g} {seeds:5d} {name:<14} | {p.lower_s:6.2f} {p.compile_s:7.2f} "
            f"{p.warm_s:6.2f} {p.kept_s:5.2f} | {timing} | {p.peak_mb:8.1f}")


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", nargs="*", default=["10x64", "50x64"],
                    help="horizon x seeds to time (default 10x64 50x64)")
    ap.add_argument("--memory", nargs="*", default=["50x256"],
                    help="horizon x seeds to compile for memory only (default 50x256)")
    ap.add_argument("--repeat", type=int, default=2, help="timed calls per program (best kept)")
    ap.add_argument("--no-checkpoint", action="store_true",
                    help="also time value_and_grad without checkpointing")
    ap.add_argument("--forward-mode", action="store_true",
                    help="also time value_and_grad in forward mode (jax.jacfwd over every gain)")
    ap.add_argument("--per-block", type=int, nargs="*", default=[], metavar="B",
                    help="also time one logged block's forward and vjp at these batches")
    ap.add_argument("--kernels", type=int, default=0, metavar="B",
                    help="also count the XLA:CPU kernels in each loop body of one logged block's "
                         "forward and vjp (stages recomputed) at batch B")
    ap.add_argument("--out", default="results/benchmarks/gradients.txt",
                    help="also write the report here ('' for stdout only)")
    args = ap.parse_args(argv)
    check_flags(args, positive=("repeat", "per_block"), non_negative=("kernels",))
    sizes, memory = parse_sizes("--sizes", args.sizes), parse_sizes("--memory", args.memory)
    cache = tempfile.TemporaryDirectory(prefix="dobjax-cache-")  # cold, then warm, in this run
    jax.config.update("jax_compilation_cache_dir", cache.name)
    lines = []

    def say(text: str) -> None:
        print(text, flush=True)
        lines.append(text)

    say(machine())
    say(f"before: {load()}")
    if sizes or memory:
        say("scenario 1, tanh, float32; times in seconds: lower = trace + autodiff, compile = "
            "XLA (cold cache), warm = both again from the persistent cache, kept = the traced "
            "program kept too (tuning.programs: load + compile); run = best of "
            f"{args.repeat}, called in turn; x fwd = run / forward run of the same size")
        say(HEADER)
    from dobjax import paper_gains

    gains = jax.tree.map(jnp.asarray, paper_gains())
    for horizon, seeds in sizes:
        keys = jax.random.split(jax.random.PRNGKey(0), seeds)
        built = {"forward": build(loss, gains, keys, horizon, True),
                 "value_and_grad": build(loss_and_grad, gains, keys, horizon, True)}
        if args.no_checkpoint:
            built["v&g no ckpt"] = build(loss_and_grad, gains, keys, horizon, False)
        if args.forward_mode:
            built["v&g jacfwd"] = build(loss_and_grad_forward, gains, keys, horizon, True)
        runs = best_times([p.exe for p in built.values()], gains, keys, repeat=args.repeat)
        for (name, p), run in zip(built.items(), runs, strict=True):
            say(line(horizon, seeds, name, p, run, runs[0]))
    for horizon, seeds in memory:
        keys = jax.random.split(jax.random.PRNGKey(0), seeds)
        say(line(horizon, seeds, "value_and_grad", build(loss_and_grad, gains, keys, horizon,
                                                         True)) + "  (compiled, not run)")
    if args.per_block:
        say("one logged block (10 RK4 steps), vmapped, 1 device [us]; vjp = primal + linearise "
            "+ transpose, stages stored | recomputed")
        say(f"{'batch':>5} | {'forward':>8} {'vjp':>8} {'x fwd':>6} | {'vjp remat':>9} {'x fwd':>6}")
    for batch in args.per_block:
        fwd, stored, remat = block_costs(batch, blocks=30, repeat=args.repeat)
        say(f"{batch:5d} | {fwd * 1e6:8.1f} {stored * 1e6:8.1f} {stored / fwd:6.2f} | "
            f"{remat * 1e6:9.1f} {remat / fwd:6.2f}")
    if args.kernels:
        say(f"XLA:CPU kernels per loop body of one logged block, {args.kernels} flights, 1 device "
            "(largest bodies first; a fusion is named by the op at its root)")
        programs, block_args = block_programs(args.kernels, blocks=1)
        for name in ("forward", "vjp remat"):
            hlo = jax.jit(programs[name]).lower(*block_args).compile().as_text()
            for kernels in kernel_census(hlo)[:4]:
                top = ", ".join(f"{k} {n}" for k, n in kernels.most_common(6))
                say(f"{name:>9} | {kernels.total():4d} | {top}")
    say(f"after: {load()}")
    cache.cleanup()
    if args.out:
        write_atomic(args.out, "\n".join(lines) + "\n")


if __name__ == "__main__":
    raise SystemExit(cli_errors(main))
