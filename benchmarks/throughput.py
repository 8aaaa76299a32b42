"""Closed-loop throughput: `simulate_batch` against a plain NumPy loop of the same flight.

    python -m benchmarks.throughput [--horizon 2] [--batches 1 64 1024] [--repeats 3] [--x64]
        [--numpy-horizon 0.5] [--platform cpu|cuda] [--out results/benchmarks/throughput.txt]

Scenario 1 (wind, gusts, Dryden, failure; `sat`), dt = 1 ms. Each figure is seed-steps/s (flights
× RK4 steps per wall second, logging included) and its ratio to `benchmarks/numpy_loop.py` (the
same flight as a float64 NumPy loop, one flight, timed in this run). simulate_batch is timed after
a compiling call (best of `--repeats`, `block_until_ready`); its compile_s is the first call minus
that, with no persistent cache. The batch is split over every local device; on CPU this benchmark
starts one device per core (`tuning.io.configure_jax`; JAX_NUM_CPU_DEVICES overrides), and the
"1 device" rows fly the same batch on the first device alone. The "scenario 3" rows fly field
conditions (rotor lag, motor saturation, sensor noise, 250 Hz control one sample late) at the same
batches; their ratio to scenario 1's rows is printed. The machine and its load average (other
processes share the cores) are printed with the table.
"""

from __future__ import annotations

import argparse
import os
import platform
import sys
import time

import jax
import jax.numpy as jnp

from benchmarks import numpy_loop
from tuning.io import check_flags, cli_errors, write_atomic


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


def load() -> str:
    one, five, fifteen = os.getloadavg()
    return f"load average {one:.2f} {five:.2f} {fifteen:.2f} on {os.cpu_count()} logical cores"


def machine() -> str:
    """One line per fact about where this ran."""
    kinds = sorted({d.device_kind for d in jax.devices()})
    return "\n".join([
        f"platform: {platform.platform()}",
        f"cpu: {cpu_model()} ({os.cpu_count()} logical cores)",
        f"python {platform.python_version()}, jax {jax.__version__}, backend "
        f"{jax.default_backend()}: {jax.device_count()} x {', '.join(kinds)}",
    ])


def timed(fn, repeats: int):
    """(seconds of the first call, compile included; best of `repeats` later calls)."""
    start = time.perf_counter()
    jax.block_until_ready(fn())
    first = time.perf_counter() - start
    best = float("inf")
    for _ in range(repeats):
        start = time.perf_counter()
        jax.block_until_ready(fn())
        best = min(best, time.perf_counter() - start)
    return first, best


def numpy_rate(horizon: float, repeats: int) -> float:
    """Steps per second of the NumPy loop over one `horizon`-second scenario-1 flight."""
    sim = numpy_loop.Scenario1()
    noise = numpy_loop.noise_samples(horizon)
    best = float("inf")
    for _ in range(repeats):
        start = time.perf_counter()
        sim.fly(horizon, noise)
        best = min(best, time.perf_counter() - start)
    return round(horizon / sim.p["dt"]) / best


HEADER = (f"{'method':<34} {'batch':>6} {'compile_s':>9} {'wall_s':>9} {'seed-steps/s':>12} "
          f"{'x numpy':>8}")


def row(name: str, batch: int, steps_per_s: float, base: float, compile_s=None, wall=None) -> str:
    c = "" if compile_s is None else f"{compile_s:.2f}"
    w = "" if wall is None else f"{wall:.4f}"
    return f"{name:<34} {batch:>6} {c:>9} {w:>9} {steps_per_s:>12.4g} {steps_per_s / base:>8.1f}"


def batch_row(name, cfg, params, gains, batch: int, base: float, repeats: int,
              devices=None) -> tuple[str, float]:
    """Time simulate_batch over `batch` seeds of (cfg, params, gains): (table row, seed-steps/s)."""
    from dobjax import simulate_batch

    keys = jax.random.split(jax.random.PRNGKey(0), batch)
    first, wall = timed(lambda: simulate_batch(cfg, params, gains, keys, devices=devices),
                        repeats)
    rate = batch * cfg.n_steps / wall
    return row(name, batch, rate, base, first - wall, wall), rate


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--horizon", type=float, default=2.0, help="flight length [s] (default 2)")
    ap.add_argument("--batches", type=int, nargs="+", default=[1, 64, 1024])
    ap.add_argument("--repeats", type=int, default=3, help="timed calls per size (default 3)")
    ap.add_argument("--numpy-horizon", type=float, default=0.5,
                    help="flight length of the NumPy baseline [s] (default 0.5)")
    ap.add_argument("--platform", help="jax platform, e.g. cpu or cuda (default: JAX's choice)")
    ap.add_argument("--x64", action="store_true", help="float64 (default float32)")
    ap.add_argument("--out", default="results/benchmarks/throughput.txt",
                    help="also write the report here ('' for stdout only)")
    args = ap.parse_args(argv)
    check_flags(args, positive=("horizon", "batches", "repeats", "numpy_horizon"))
    jax.config.update("jax_enable_compilation_cache", False)  # compile_s: a cold compile
    if args.platform:
        jax.config.update("jax_platforms", args.platform)
    jax.config.update("jax_enable_x64", args.x64)

    from dobjax import scenarios  # after the platform is chosen

    lines = []

    def say(line: str) -> None:
        print(line, flush=True)
        lines.append(line)

    cfg, params, gains = scenarios.scenario1(horizon=args.horizon)
    say(machine())
    say(f"before: {load()}")
    say(f"scenario 1 (sat), {args.horizon:g} s flights = {cfg.n_steps} RK4 steps of "
        f"{cfg.dt * 1e3:g} ms, dtype {jnp.zeros(()).dtype}, logged every {cfg.log_every} steps")
    base = numpy_rate(args.numpy_horizon, args.repeats)
    say(HEADER)
    say(row(f"numpy loop, float64 ({args.numpy_horizon:g} s)", 1, base, base))
    n_dev = jax.local_device_count()
    rates = {}
    for name, (c, p, g) in (("simulate_batch", (cfg, params, gains)),
                            ("scenario 3", scenarios.scenario3(horizon=args.horizon))):
        for batch in args.batches:
            line, rates[name, batch] = batch_row(f"{name}, {n_dev} device(s)", c, p, g, batch,
                                                 base, args.repeats)
            say(line)
    say("scenario 3 / scenario 1, seed-steps/s: " + ", ".join(
        f"batch {b}: {rates['scenario 3', b] / rates['simulate_batch', b]:.2f}"
        for b in args.batches))
    if n_dev > 1:
        say(batch_row("simulate_batch, 1 device", cfg, params, gains, max(args.batches), base,
                      args.repeats, devices=jax.local_devices()[:1])[0])
    say(f"after: {load()}")
    if args.out:
        write_atomic(args.out, "\n".join(lines) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(cli_errors(main))
