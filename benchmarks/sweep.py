"""Throughput of `tuning.sweep`: flights/s against vmap width (batch), chunk size and device count.

    python -m benchmarks.sweep [--flights 256] [--horizon 2] [--max-devices 4] [--batches 8 16 32 64]

Forces `--max-devices` host CPU devices (`jax_num_cpu_devices`, set before JAX starts its
backend) so that the 1-device figure and the sharded ones come from the same process. Each
configuration is compiled on one chunk first (time reported as `compile_s`), then timed on
`--flights` other flights.
On a CPU, one device runs one XLA computation at a time, so extra (forced) devices are the way
a sweep uses extra cores.
"""

from __future__ import annotations

import argparse
import os
import time

from tuning.io import check_flags, cli_errors


def _grid(max_devices: int, batches):
    """(devices, batch, chunk): batch sweep, chunk sweep (batch 16), then each batch on more
    devices."""
    rows = [(1, b, 64) for b in batches]
    rows += [(1, 16, c) for c in (16, 256)]
    rows += [(d, b, 64) for d in (2, 4, 8) if d <= max_devices for b in batches]
    return rows


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--flights", type=int, default=256)
    ap.add_argument("--horizon", type=float, default=2.0, help="flight length [s]")
    ap.add_argument("--max-devices", type=int, default=4)
    ap.add_argument("--scenario", default="scenario1")
    ap.add_argument("--batches", type=int, nargs="+", default=[8, 16, 32, 64],
                    help="vmap widths of the batch sweep")
    args = ap.parse_args(argv)
    check_flags(args, positive=("flights", "horizon", "max_devices", "batches"))
    import jax

    try:
        jax.config.update("jax_num_cpu_devices", args.max_devices)
    except RuntimeError:
        raise ValueError("benchmarks.sweep must set the device count before JAX starts") from None

    from dobjax import scenarios
    from tuning import montecarlo, sweep, uncertainty

    cfg, nominal, gains = scenarios.get(args.scenario, horizon=args.horizon)
    spec, _ = uncertainty.active(uncertainty.load_spec(uncertainty.DEFAULT_SPEC), cfg)
    settle = args.horizon / 2
    print(f"# {jax.devices()[0].device_kind} x{jax.device_count()} ({os.cpu_count()} cores), "
          f"jax {jax.__version__}, {args.scenario}, {args.horizon:g} s flights, dt {cfg.dt:g} s, "
          f"{args.flights} flights per timing")
    print(f"{'devices':>7} {'batch':>5} {'chunk':>5} {'compile_s':>9} {'run_s':>7} "
          f"{'flights/s':>9} {'sim-s/s':>8}")
    for devices, batch, chunk in _grid(args.max_devices, args.batches):
        batch = montecarlo.width(args.flights, batch, devices)  # as flown (and printed)
        mesh = montecarlo.make_mesh(devices)
        kw = dict(chunk=chunk, batch=batch, settle=settle, mesh=mesh)
        t0 = time.perf_counter()
        first = montecarlo.chunk_size(args.flights, chunk, batch, devices)  # the timed chunks'
        montecarlo.run(cfg, nominal, {"paper": gains}, spec, first, seed=1, **kw)
        compile_s = time.perf_counter() - t0
        t0 = time.perf_counter()
        montecarlo.run(cfg, nominal, {"paper": gains}, spec, args.flights, seed=2, **kw)
        run_s = time.perf_counter() - t0
        rate = args.flights / run_s
        print(f"{devices:>7} {batch:>5} {chunk:>5} {compile_s:>9.1f} {run_s:>7.2f} "
              f"{rate:>9.1f} {rate * args.horizon:>8.0f}", flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(cli_errors(main))
