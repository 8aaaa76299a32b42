"""Closed-loop throughput: `simulate_batch` (one jitted, vmapped `lax.scan`) vs a Python loop.

    python -m benchmarks.throughput [--horizon S] [--batches 1 64 1024] [--repeats N] [--x64]

Scenario 1 (wind, gusts, Dryden, failure; `sat`), dt = 1 ms. Every timing excludes compilation: each
function is called once to compile, then timed on later calls (best of `--repeats`) with
`block_until_ready`. The baseline is the same flight stepped by a plain Python loop over one jitted
RK4 step built from `dobjax.sim` internals, as `sim.rollout` builds it (without logging).
"""

from __future__ import annotations

import argparse
import os
import platform
import sys
import time

import jax
import jax.numpy as jnp
import numpy as np

from tuning.io import check_flags, cli_errors


def cpu_model() -> str:
    """The CPU's model name where the OS says it (Linux), else `platform.processor()`."""
    try:
        with open("/proc/cpuinfo") as fh:
            for line in fh:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def machine() -> str:
    """One line per fact about where this ran."""
    devices = ", ".join(str(d) for d in jax.devices())
    return "\n".join([
        f"platform: {platform.platform()}",
        f"cpu: {cpu_model()} ({os.cpu_count()} logical cores)",
        f"python {platform.python_version()}, jax {jax.__version__}, "
        f"backend {jax.default_backend()} [{devices}]",
    ])


def timed(fn, repeats: int):
    """(seconds of the first call, compile included; best of `repeats` later calls, result)."""
    start = time.perf_counter()
    out = jax.block_until_ready(fn())
    first = time.perf_counter() - start
    best = float("inf")
    for _ in range(repeats):
        start = time.perf_counter()
        out = jax.block_until_ready(fn())
        best = min(best, time.perf_counter() - start)
    return first, best, out


def rk4_step(cfg, params, gains, key):
    """One jitted closed-loop RK4 step (s, k) -> s, noise and failure held as in `sim.rollout`."""
    from dobjax import sim, wind

    def step(s, k):
        n = wind.noise(key, k, cfg.noise_every) if cfg.dryden else jnp.zeros(3)

        def field(t, state):
            return sim.vector_field(t, state, n, k * cfg.dt, cfg, params, gains)[0]

        return sim.rk4(field, k * cfg.dt, s, cfg.dt)

    return jax.jit(step)


def python_loop(step, s0, n_steps: int):
    """Step `n_steps` times from s0, one dispatch per step."""
    s = s0
    for k in range(n_steps):
        s = step(s, k)
    return s


def row(name, batch, n_steps, horizon, compile_s, wall) -> str:
    steps = batch * n_steps / wall
    return (f"{name:<22} {batch:>6} {compile_s:>10.2f} {wall:>10.4f} {steps:>14.4g} "
            f"{n_steps / wall:>14.4g} {batch * horizon / wall:>12.4g}")


HEADER = (f"{'method':<22} {'batch':>6} {'compile_s':>10} {'wall_s':>10} {'flight-steps/s':>14} "
          f"{'steps/s/flight':>14} {'sim-s/wall-s':>12}")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--horizon", type=float, default=2.0, help="flight length [s] (default 2)")
    ap.add_argument("--batches", type=int, nargs="+", default=[1, 64, 1024])
    ap.add_argument("--repeats", type=int, default=3, help="timed calls per size (default 3)")
    ap.add_argument("--platform", default="cpu", help="jax platform (default cpu)")
    ap.add_argument("--x64", action="store_true", help="float64 (default float32)")
    args = ap.parse_args(argv)
    check_flags(args, positive=("horizon", "batches", "repeats"))
    jax.config.update("jax_platforms", args.platform)
    jax.config.update("jax_enable_x64", args.x64)

    from dobjax import scenarios, sim, simulate_batch  # after the platform is chosen

    cfg, params, gains = scenarios.scenario1(horizon=args.horizon)
    key = jax.random.PRNGKey(0)
    n = cfg.n_steps
    print(machine())
    print(f"scenario 1 (sat), horizon {args.horizon:g} s = {n} RK4 steps of {cfg.dt * 1e3:g} ms, "
          f"dtype {jnp.zeros(()).dtype}, logged every {cfg.log_every} steps; "
          f"wall_s = best of {args.repeats} calls after a compiling call, "
          f"compile_s = first call − wall_s")
    print(HEADER)
    results = {}
    for batch in args.batches:
        keys = jax.random.split(key, batch)
        first, wall, traj = timed(lambda k=keys: simulate_batch(cfg, params, gains, k),
                                  args.repeats)
        results[batch] = (wall, traj)
        print(row("simulate_batch", batch, n, args.horizon, first - wall, wall), flush=True)

    step = rk4_step(cfg, params, gains, jax.random.split(key, 1)[0])  # = flight 0 of batch 1
    s0 = sim.initial_state(cfg, params, gains)
    start = time.perf_counter()
    jax.block_until_ready(step(s0, 0))
    compile_s = time.perf_counter() - start
    _, loop_wall, s_end = timed(lambda: python_loop(step, s0, n), args.repeats)
    print(row("python loop, jit step", 1, n, args.horizon, compile_s, loop_wall))

    if 1 in results:
        wall1, traj1 = results[1]
        diff = float(np.max(np.abs(np.asarray(traj1.X[0, -1]) - np.asarray(s_end.X))))
        print(f"loop vs simulate_batch(1), final state: max |ΔX| = {diff:.2e}")
        print(f"speed-up of simulate_batch over the loop, per flight (batch 1): "
              f"{loop_wall / wall1:.1f}x")
    for batch, (wall, _) in results.items():
        if batch > 1:
            print(f"speed-up in flight-steps/s, batch {batch} vs loop: "
                  f"{batch * loop_wall / wall:.1f}x")
    return 0


if __name__ == "__main__":
    sys.exit(cli_errors(main))
