"""Gradient cost: forward pass vs value_and_grad (reverse + checkpoint, forward mode), and memory.

    python -m benchmarks.gradients [--horizons 5 10 20 50] [--seeds 16 64 256] [--repeat 2]

For each (horizon, seeds) it times, after a compiling call, the tuning loss forward only, the
reverse-mode value_and_grad (nested checkpointed scans) and the forward-mode gradient (jacfwd over
the 16 decision variables k, l, L_d, ε), and reads each compiled program's temporary memory from
XLA (`memory_analysis().temp_size_in_bytes`: what the program needs beyond its inputs and
outputs). Times and memory are printed as ratios to the forward pass of the same row. The last
table compiles (without running) reverse mode *without* checkpointing, as the memory baseline.
"""

from __future__ import annotations

import argparse
import dataclasses
import os
import platform
import time

import jax
import numpy as np

from dobjax import scenarios
from tuning import cost, optimize
from tuning.io import check_flags, cli_errors


def compiled(fn, theta, keys, cfg, cc, params, gains):
    """Ahead-of-time compile once: the same executable is timed and its memory read."""
    return fn.lower(theta, keys, cfg, cc, params, gains).compile()


def best_time(exe, *dynamic, repeat: int) -> float:
    jax.block_until_ready(exe(*dynamic))  # warm
    best = float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        jax.block_until_ready(exe(*dynamic))
        best = min(best, time.perf_counter() - t0)
    return best


def temp_mb(exe) -> float:
    return exe.memory_analysis().temp_size_in_bytes / 2**20


def problem(horizon: float, seeds: int, checkpoint: bool = True):
    cfg, params, gains = scenarios.scenario1(horizon=horizon, disc="tanh", checkpoint=checkpoint)
    theta = optimize.to_theta(gains, tune_filters=False)
    return cfg, cost.CostConfig(), params, gains, theta, optimize.seed_keys(0, 0, seeds)


def row(horizon: float, seeds: int, repeat: int) -> dict:
    cfg, cc, params, gains, theta, keys = problem(horizon, seeds)
    fwd = jax.jit(optimize._loss, static_argnums=(2, 3))
    r = dict(horizon=horizon, seeds=seeds)
    for name, fn in (("forward", fwd), ("reverse", optimize._reverse),
                     ("jacfwd", optimize._forward)):
        exe = compiled(fn, theta, keys, cfg, cc, params, gains)
        r[f"{name}_s"] = best_time(exe, theta, keys, params, gains, repeat=repeat)
        r[f"{name}_mb"] = temp_mb(exe)
    return r


def memory_table(horizons, seeds: int) -> None:
    """Reverse-mode XLA temp memory against horizon, with and without checkpointing."""
    print(f"reverse mode, {seeds} seeds: XLA temp memory [MB] (compiled, not run)")
    print(f"{'T [s]':>6} {'checkpointed':>12} {'plain':>10} {'plain/ckpt':>10}")
    mem = []
    for h in horizons:
        row = []
        for ckpt in (True, False):
            cfg, cc, params, gains, theta, keys = problem(h, seeds, checkpoint=ckpt)
            row.append(temp_mb(compiled(optimize._reverse, theta, keys, cfg, cc, params, gains)))
        mem.append(row[0])
        print(f"{h:6g} {row[0]:12.2f} {row[1]:10.1f} {row[1] / row[0]:10.0f}", flush=True)
    slope = np.polyfit(np.log(horizons), np.log(mem), 1)[0]
    print(f"checkpointed memory ∝ T^{slope:.2f} (√T: 0.50; storing every step: 1.00)")


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--horizons", type=float, nargs="+", default=[5, 10, 20, 50])
    ap.add_argument("--seeds", type=int, nargs="+", default=[16, 64, 256])
    ap.add_argument("--repeat", type=int, default=2, help="timed calls per entry (best kept)")
    ap.add_argument("--memory-only", action="store_true",
                    help="only compile reverse mode and print its memory against horizon")
    ap.add_argument("--grid", action="store_true",
                    help="every (horizon, seeds) pair; default: horizons at the first seed count, "
                         "seed counts at the first horizon")
    args = ap.parse_args(argv)
    check_flags(args, positive=("horizons", "seeds", "repeat"))
    print(f"machine: {platform.platform()}, {os.cpu_count()} CPUs, jax {jax.__version__}, "
          f"backend {jax.default_backend()}, dtype float32")
    if args.memory_only:
        return memory_table(args.horizons, args.seeds[0])
    pairs = ([(h, s) for h in args.horizons for s in args.seeds] if args.grid else
             [(h, args.seeds[0]) for h in args.horizons] +
             [(args.horizons[0], s) for s in args.seeds[1:]])
    print("time: best of --repeat calls after a compiling call; memory: XLA temp buffers")
    head = (f"{'T [s]':>6} {'seeds':>5} | {'fwd [s]':>8} {'rev/fwd':>7} {'jacfwd/fwd':>10} | "
            f"{'fwd MB':>7} {'rev MB':>7} {'rev/fwd':>7} {'jacfwd MB':>9}")
    print(head)
    print("-" * len(head))
    rows = []
    for h, s in pairs:
        r = row(h, s, args.repeat)
        rows.append(r)
        print(f"{h:6g} {s:5d} | {r['forward_s']:8.3f} {r['reverse_s'] / r['forward_s']:7.2f} "
              f"{r['jacfwd_s'] / r['forward_s']:10.2f} | {r['forward_mb']:7.1f} "
              f"{r['reverse_mb']:7.1f} {r['reverse_mb'] / max(r['forward_mb'], 1e-9):7.1f} "
              f"{r['jacfwd_mb']:9.1f}", flush=True)
    by_h = [r for r in rows if r["seeds"] == args.seeds[0]]
    if len(by_h) > 1:
        T = np.array([r["horizon"] for r in by_h])
        mem = np.array([r["reverse_mb"] for r in by_h])
        slope = np.polyfit(np.log(T), np.log(mem), 1)[0]
        print(f"reverse-mode memory ∝ T^{slope:.2f} over T = {T.tolist()} s "
              f"(√T would be 0.50, storing every step 1.00)")
    print("\nbaseline: reverse mode without checkpointing (compiled, not run)")
    for h in args.horizons[:2]:
        cfg, cc, params, gains, theta, keys = problem(h, args.seeds[0], checkpoint=False)
        plain = temp_mb(compiled(optimize._reverse, theta, keys, cfg, cc, params, gains))
        cfg = dataclasses.replace(cfg, checkpoint=True)
        ckpt = temp_mb(compiled(optimize._reverse, theta, keys, cfg, cc, params, gains))
        print(f"T = {h:g} s, {args.seeds[0]} seeds: {plain:9.1f} MB without checkpointing, "
              f"{ckpt:7.1f} MB with ({plain / ckpt:.0f}x less)", flush=True)


if __name__ == "__main__":
    raise SystemExit(cli_errors(main))
