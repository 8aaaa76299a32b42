"""Monte-Carlo robustness sweeps over turbulence seeds and model uncertainty (docs/architecture.md).

    python -m tuning.sweep --gains paper --scenario scenario1 --seeds 4096 --horizon 50 --out DIR
        [--compare FILE] [--spec FILE] [--vary m=normal:5%] [--chunk 256] [--devices N]

Modules: `tuning.flight_metrics` (what is measured per flight), `tuning.montecarlo` (the chunked,
sharded driver), `tuning.stats` (summary.json), `tuning.sweep_io` (flights.csv),
`tuning.sweep_figures` (figures); this module is the command line only.

Flight i draws its parameters (`tuning.uncertainty`) and its turbulence from
`fold_in(key(seed), i)` only, so its inputs do not depend on the chunk size, the device count or
the number of flights. Every gains set is flown on the same draws. Summary statistics leave out
diverged flights; the divergence rate comes with a Wilson 95 % interval.

Reproducibility. The same command gives a bitwise-identical flights.csv and summary.json (timings
go to run.json). Each device scans over groups of `--batch` flights, one vmap per group, so the
per-flight program does not depend on `--chunk`: any chunk size gives bitwise-identical results
(a chunk holds at least two groups per device: XLA inlines a loop of one trip, fusing it with the
code around it, which changes last bits). The vmap width itself changes the last bits (other
fused loops): `--batch`, default 64, or fewer flights where the sweep has fewer than two groups
per device (`montecarlo.width`; summary.json records the width flown). 64 flies 1.6-1.7x as fast
as 16, the default before, with which the older sweeps in results/ were flown.
Device count: a mesh of several devices is compiled by XLA's SPMD pipeline, which fuses
differently from the single-device one, and FMA contraction inside a fusion changes the last bit
of a few operations (the DOB estimate z + L_d·x, eq 27, is one), which the closed loop then
carries: results agree to float64 rounding (~1e-15 relative over 2 s, tests/test_sweep.py), to
~1e-5 over 2 s in float32, not bitwise. Draws and turbulence are bitwise the same on any device
count, and 2 processes x 1 device give the bitwise result of 1 process x 2 devices.

Multi-host: start the same command on every host with `--distributed` (coordinator from
JAX_COORDINATOR_ADDRESS, Slurm or Open MPI, or --coordinator/--num-processes/--process-id); the
mesh then spans every host's devices, every process flies its share of each chunk, and process 0
writes the outputs. On CPU-only hosts the cross-host gather uses gloo collectives.
"""

from __future__ import annotations

import argparse
import dataclasses
import time
from pathlib import Path

import jax
import jax.numpy as jnp

from dobjax.metrics import T_SKIP
from dobjax.params import validate
from tuning import airframe, sweep_io, uncertainty
from tuning.io import check_flags, prepare_folder, to_json, write_atomic
from tuning.montecarlo import BATCH, chunk_size, make_mesh, run, width
from tuning.stats import summarize
from tuning.sweep_figures import figures


def _parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="python -m tuning.sweep", description=__doc__.split("\n")[0])
    ap.add_argument("--gains", default="paper", help="'paper' or a gains YAML file")
    ap.add_argument("--compare", help="a second gains set ('paper' or YAML), same draws")
    ap.add_argument("--scenario", default="scenario1")
    ap.add_argument("--airframe", metavar="FILE.yaml",
                    help="another quadrotor's Params (tuning/airframe.py); default the paper's")
    ap.add_argument("--seeds", type=int, default=256, help="number of flights")
    ap.add_argument("--seed", type=int, default=0, help="base seed")
    ap.add_argument("--horizon", type=float, help="flight length [s] (scenario default: 50)")
    ap.add_argument("--spec", default=str(uncertainty.DEFAULT_SPEC), help="uncertainty YAML")
    ap.add_argument("--vary", action="append", metavar="NAME=KIND:VALUE",
                    help="override the spec: m=uniform:10%%, lam=uniform:0.5,0.8, W6=none")
    ap.add_argument("--settle", type=float,
                    help="error metrics from this time [s] (default 10, or horizon/2 if shorter)")
    ap.add_argument("--chunk", type=int, default=256, help="flights per jitted call")
    ap.add_argument("--batch", type=int, default=BATCH,
                    help="flights vmapped together per device, at most (fixes the last bits of "
                         "results)")
    ap.add_argument("--devices", type=int, help="use the first N devices (default all)")
    ap.add_argument("--out", help="output folder (required unless --replot)")
    ap.add_argument("--resume", action="store_true",
                    help="keep the chunks an interrupted run of the same sweep left in --out")
    ap.add_argument("--replot", metavar="DIR", help="only redraw the figures of DIR/flights.csv")
    ap.add_argument("--no-figures", action="store_true")
    ap.add_argument("--quiet", action="store_true", help="no progress bar")
    ap.add_argument("--x64", action="store_true", help="fly in float64")
    ap.add_argument("--distributed", action="store_true", help="call jax.distributed.initialize()")
    ap.add_argument("--coordinator", help="HOST:PORT of process 0 (with --distributed)")
    ap.add_argument("--num-processes", type=int)
    ap.add_argument("--process-id", type=int)
    return ap


def _label(spec: str, taken=()) -> str:
    name = "paper" if spec == "paper" else Path(spec).stem
    return name + "_b" if name in taken else name


def _replot(folder: Path) -> int:
    result = sweep_io.read_flights(folder / "flights.csv")
    spec = tuple((p, None) for p in uncertainty.PARAMS if p in result.draws)
    for name, data in figures(result, spec).items():
        write_atomic(folder / name, data)
    return 0


def _check_args(args) -> None:
    """Every flag that needs no JAX: one-line ValueError naming the flag."""
    if args.out is None:
        raise ValueError("--out is required")
    check_flags(args, positive=("seeds", "chunk", "batch", "devices", "num_processes", "horizon"),
                non_negative=("seed",), finite=("settle",))
    if args.process_id is not None:
        if not args.distributed:
            raise ValueError("--process-id needs --distributed")
        n = args.num_processes
        if args.process_id < 0 or (n is not None and args.process_id >= n):
            top = "" if n is None else f" and below --num-processes {n}"
            raise ValueError(f"--process-id must be non-negative{top}, got {args.process_id}")
    if (args.num_processes is not None or args.coordinator) and not args.distributed:
        raise ValueError("--num-processes and --coordinator need --distributed")


def main(argv=None) -> int:
    """Validate everything, open --out, fly (each chunk saved as it finishes), then write
    flights.csv, summary.json, run.json and the figures."""
    args = _parser().parse_args(argv)
    if args.replot:
        return _replot(Path(args.replot))
    _check_args(args)
    if args.x64:
        jax.config.update("jax_enable_x64", True)
    if args.distributed:
        jax.config.update("jax_cpu_collectives_implementation", "gloo")  # CPU hosts only
        jax.distributed.initialize(args.coordinator, args.num_processes, args.process_id)
    from dobjax import scenarios
    from tuning.gains_io import resolve_gains

    overrides = {} if args.horizon is None else {"horizon": args.horizon}
    cfg, nominal, default_gains = scenarios.get(args.scenario, **overrides)
    if args.airframe:
        nominal = airframe.apply(nominal, args.airframe)
    settle = min(10.0, cfg.horizon / 2) if args.settle is None else args.settle
    if not 0 <= settle < cfg.horizon:
        raise ValueError(f"--settle must be in [0, horizon={cfg.horizon:g}), got {settle:g}")
    entries = uncertainty.apply_overrides(uncertainty.load_spec(args.spec), args.vary)
    spec, inactive = uncertainty.active(entries, cfg)
    gains_sets = {_label(args.gains): resolve_gains(args.gains, default=default_gains)}
    if args.compare:
        gains_sets[_label(args.compare, gains_sets)] = resolve_gains(args.compare,
                                                                     default=default_gains)
    for g in gains_sets.values():
        validate(cfg, nominal, g)
    mesh = make_mesh(args.devices)
    devices = int(mesh.devices.size)
    batch = width(args.seeds, args.batch, devices)
    chunk = chunk_size(args.seeds, args.chunk, batch, devices)
    meta = dict(scenario=args.scenario, flights=args.seeds, seed=args.seed, horizon_s=cfg.horizon,
                dt_s=cfg.dt, disc=cfg.disc, settle_s=settle, t_skip_s=T_SKIP, batch=batch,
                dtype=str(jnp.zeros(()).dtype), gains_sources={k: s for k, s in zip(
                    gains_sets, [args.gains] + ([args.compare] if args.compare else []))},
                uncertainty=uncertainty.spec_dict(spec), inactive=inactive,
                airframe=airframe.provenance(args.airframe) if args.airframe else None)
    # Everything a flight depends on (and the chunking and device count, which fix its last bits).
    identity = dict(meta, config=dataclasses.asdict(cfg), nominal=nominal._asdict(),
                    gains_values={k: g._asdict() for k, g in gains_sets.items()},
                    chunk=chunk, devices=devices)
    out, writer = Path(args.out), jax.process_index() == 0
    if writer:
        prepare_folder(out)
        sweep_io.start(out, identity, args.resume)
    if jax.process_count() > 1:  # the others look for stored chunks once process 0 has opened --out
        from jax.experimental import multihost_utils

        multihost_utils.sync_global_devices("tuning.sweep: --out opened")
    store = sweep_io.ChunkStore(out, reuse=args.resume, write=writer)

    t0 = time.perf_counter()
    result = run(cfg, nominal, gains_sets, spec, args.seeds, seed=args.seed, chunk=args.chunk,
                 batch=batch, settle=settle, mesh=mesh, progress=not args.quiet, store=store)
    wall = time.perf_counter() - t0
    if not writer:
        return 0
    files = {"flights.csv": sweep_io.flights_csv(result, spec),
             "summary.json": to_json(summarize(result, meta))}
    resumed = sum(min(chunk, args.seeds - c * chunk) for c in store.loaded)
    flown = (args.seeds - resumed) * len(gains_sets)
    files["run.json"] = to_json(dict(
        wall_s=wall, flights_per_s=flown / wall, flights_flown=flown,
        chunks_resumed=len(store.loaded), chunk=result.chunk, devices=devices,
        processes=jax.process_count(), backend=jax.default_backend(), jax=jax.__version__,
        date=time.strftime("%Y-%m-%dT%H:%M:%S%z")))
    if not args.no_figures:
        files.update(figures(result, spec))
    for name, data in files.items():
        write_atomic(out / name, data)
    if not args.quiet:
        print(f"{flown} flights in {wall:.1f} s ({flown / wall:.1f} flights/s) -> {out}")
    return 0


if __name__ == "__main__":
    from tuning.io import cli_errors

    raise SystemExit(cli_errors(main))
