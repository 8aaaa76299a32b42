"""Monte-Carlo robustness sweeps over turbulence seeds and model uncertainty (DESIGN.md §8).

    python -m tuning.sweep --gains paper --scenario scenario1 --seeds 4096 --horizon 50 --out DIR
        [--compare FILE] [--spec FILE] [--vary m=normal:5%] [--chunk 256] [--devices N]

Flight i draws its parameters (`tuning.uncertainty`) and its turbulence from
`fold_in(key(seed), i)` only, so its inputs do not depend on the chunk size, the device count or
the number of flights.
Flights are flown in chunks, one `jit` for all of them (the last chunk is padded with the flights
that follow, then dropped); a chunk's batch axis is split over a 1-D device mesh with `shard_map`,
and every flight is reduced on the fly (`dobjax.fold`), so a chunk returns ~30 numbers per flight
and memory stays bounded for any count. Every gains set is flown on the same draws.

Per-flight metrics (errors are desired − actual, as the paper's eqs 33, 67):
position error e = (x, y, z) − set-point; RMS / max of ‖e‖, RMS of ‖e_xy‖ and |e_z|, RMS / max of
the heading error, over t ≥ `settle` (the set-point step of the first seconds left out); max tilt
over the whole flight; max |d − d̂| per channel and the bound-condition margins l_j − ‖h_j e_j‖∞
(eqs 49, 65, 80) over t ≥ `constraints.T_SKIP`. Summary statistics leave out diverged flights;
the divergence rate comes with a Wilson 95 % interval.

Reproducibility. The same command gives a bitwise-identical flights.csv and summary.json (timings
go to run.json). Each device scans over groups of `--batch` flights, one vmap per group, so the
per-flight program does not depend on `--chunk`: any chunk size gives bitwise-identical results.
Device count: a mesh of several devices is compiled by XLA's SPMD pipeline, which fuses
differently from the single-device one, and FMA contraction inside a fusion changes the last bit
of a few operations (the DOB estimate z + L_d·x, eq 27, is one), which the closed loop then
carries: results agree to float64 rounding (~1e-15 relative over 2 s, tests/test_sweep.py), to
~1e-5 over 2 s in float32, not bitwise. Draws and turbulence are bitwise the same on any device
count, and 2 processes x 1 device give the bitwise result of 1 process x 2 devices.

Model uncertainty is a plant–model *mismatch*: every draw (m, I, C_d, λ, the onset, W6, the lag
pole) changes the plant only, while the controller and the DOB keep the nominal model of eq 26
(`dobjax.fold(..., model_params=nominal)`); the mismatch enters the lumped disturbance d of eq 23,
which the DOB has to estimate. The bound-condition margins use the nominal h_j.

Multi-host: start the same command on every host with `--distributed` (coordinator from
JAX_COORDINATOR_ADDRESS, Slurm or Open MPI, or --coordinator/--num-processes/--process-id); the
mesh then spans every host's devices, every process flies its share of each chunk, and process 0
writes the outputs. On CPU-only hosts the cross-host gather uses gloo collectives.
"""

from __future__ import annotations

import argparse
import functools
import io
import json
import math
import time
from pathlib import Path
from typing import NamedTuple

import jax
import jax.numpy as jnp
import numpy as np
from jax.sharding import Mesh, NamedSharding
from jax.sharding import PartitionSpec as P

from dobjax import fold
from dobjax.params import Config, Gains, Params, validate
from tuning import uncertainty
from tuning.constraints import T_SKIP, scaled_errors

DEFAULT_SPEC = Path(__file__).with_name("default_uncertainty.yaml")
DOB_COLS = ("dob_dx_N", "dob_dy_N", "dob_dp_Nm", "dob_dq_Nm", "dob_dz_N", "dob_dr_Nm")
MARGIN_COLS = ("margin_l2", "margin_l4", "margin_l6")
METRICS = ("rms_pos_m", "max_pos_m", "rms_xy_m", "rms_z_m", "rms_psi_deg", "max_psi_deg",
           "max_tilt_deg") + DOB_COLS + MARGIN_COLS
DEFINITIONS = {
    "rms_pos_m, max_pos_m": "RMS / max of the 3-D position error ||(x, y, z) - set-point|| "
                            "for t >= settle_s [m]",
    "rms_xy_m, rms_z_m": "RMS of the horizontal / altitude error for t >= settle_s [m]",
    "rms_psi_deg, max_psi_deg": "RMS / max |heading error| for t >= settle_s [deg]",
    "max_tilt_deg": "max |roll|, |pitch| over the whole flight [deg]",
    "dob_*": "max |d - dhat| of the DOB per channel for t >= T_SKIP [N, N m]",
    "margin_l*": "bound conditions (49, 65, 80): l_j - max ||h_j e_j||_inf for t >= T_SKIP; "
                 "> 0 holds",
    "statistics": "over the flights that did not diverge; percentiles by linear interpolation",
    "divergence_rate_ci95": "Wilson score interval, 95 %",
}
Z95 = 1.959963984540054  # two-sided 95 % standard-normal quantile


class Acc(NamedTuple):
    """Running per-flight reductions over the logged samples."""

    n: jnp.ndarray  # () samples in the metrics window
    ss: jnp.ndarray  # (4,) Σ ‖e‖², Σ ‖e_xy‖², Σ e_z², Σ e_ψ² over the window
    mx: jnp.ndarray  # (2,) max ‖e‖ [m], max |e_ψ| [rad] over the window
    tilt: jnp.ndarray  # () max |φ|, |θ| [rad]
    dob: jnp.ndarray  # (6,) max |d − d̂| after T_SKIP
    hmax: jnp.ndarray  # (3,) max ‖h_j e_j‖∞ after T_SKIP


def flight_metrics(cfg: Config, params: Params, gains: Gains, key, settle: float,
                   model: Params) -> dict:
    """Fly the plant `params` with a controller built on `model`, reduced on the fly to the
    per-flight metrics (module docstring)."""
    half = 0.5 * cfg.dt * cfg.log_every  # t = k·dt is inexact in float32: half a sample early

    def update(acc: Acc, smp):
        t, X = smp["t"], smp["X"]
        e = jnp.stack([params.x1d[0] - X[0], params.x1d[1] - X[1], params.x5d[0] - X[8]])
        epsi = (params.x5d[1] - X[9] + jnp.pi) % (2 * jnp.pi) - jnp.pi
        pos2, xy2 = e @ e, e[:2] @ e[:2]
        win = t >= settle - half
        ss = acc.ss + jnp.where(win, jnp.stack([pos2, xy2, e[2] ** 2, epsi**2]), 0.0)
        mx = jnp.maximum(acc.mx, jnp.where(win, jnp.stack([jnp.sqrt(pos2), jnp.abs(epsi)]), 0.0))
        late = t >= T_SKIP  # as in tuning.constraints.scaled_errors
        dob = jnp.maximum(acc.dob, jnp.where(late, jnp.abs(smp["d"] - smp["dhat"]), 0.0))
        h = scaled_errors(jnp.reshape(t, (1,)), smp["d"][None], smp["dhat"][None], model)
        return Acc(acc.n + win, ss, mx, jnp.maximum(acc.tilt, jnp.max(jnp.abs(X[4:6]))), dob,
                   jnp.maximum(acc.hmax, h.max(axis=1))), ()

    z = jnp.zeros(())
    acc0 = Acc(z, jnp.zeros(4), jnp.zeros(2), z, jnp.zeros(6), jnp.zeros(3))
    acc, _, diverged = fold(cfg, params, gains, key, update, acc0, model_params=model)
    rms = jnp.sqrt(acc.ss / acc.n)
    deg = 180.0 / jnp.pi
    out = dict(rms_pos_m=rms[0], max_pos_m=acc.mx[0], rms_xy_m=rms[1], rms_z_m=rms[2],
               rms_psi_deg=rms[3] * deg, max_psi_deg=acc.mx[1] * deg, max_tilt_deg=acc.tilt * deg)
    out.update(zip(DOB_COLS, acc.dob))
    out.update(zip(MARGIN_COLS, jnp.asarray(gains.l) - acc.hmax))
    return out | {"diverged": diverged}


def flight_keys(seed, i):
    """(parameter key, turbulence key) of flight i: a function of (seed, i) only."""
    k = jax.random.fold_in(jax.random.key(seed), i)
    return jax.random.fold_in(k, 0), jax.random.fold_in(k, 1)


def make_mesh(n_devices: int | None = None) -> Mesh:
    """A 1-D mesh ('batch') over the first n_devices of jax.devices() (all hosts' devices)."""
    devices = jax.devices()
    n = len(devices) if n_devices is None else n_devices
    if not 1 <= n <= len(devices):
        raise ValueError(f"--devices must be between 1 and {len(devices)}, got {n}")
    return Mesh(np.array(devices[:n]), ("batch",))


@functools.cache
def _chunk_fn(cfg: Config, spec, settle: float, mesh: Mesh, batch: int):
    """jit(shard_map(lax.map(vmap(flight)))): (idx (C,), seed, nominal, gains) → (draws, metrics).

    Each device scans over groups of `batch` flights, each group one vmap: the per-flight program
    is the same whatever the chunk size, so results are bitwise identical for any chunk. (A vmap
    of another width compiles to other fused loops, which changes the last bits.)
    """

    def one(i, seed, nominal, gains):
        kp, kt = flight_keys(seed, i)
        draws = uncertainty.sample(spec, kp, nominal)
        return draws, flight_metrics(cfg, nominal._replace(**draws), gains, kt, settle, nominal)

    def shard(idx, seed, nominal, gains):
        return jax.lax.map(lambda i: one(i, seed, nominal, gains), idx, batch_size=batch)

    return jax.jit(jax.shard_map(shard, mesh=mesh, in_specs=(P("batch"), P(), P(), P()),
                                 out_specs=P("batch"), check_vma=False))


def _global(x, sharding):
    """A global jax.Array from host data present on every process (works multi-host)."""
    x = np.asarray(x)
    return jax.make_array_from_callback(x.shape, sharding, lambda index: x[index])


def _host(tree):
    """Fetch a (possibly multi-host) result to NumPy on every process."""
    if jax.process_count() == 1:
        return jax.tree.map(np.asarray, tree)
    from jax.experimental import multihost_utils

    return jax.tree.map(np.asarray, multihost_utils.process_allgather(tree, tiled=True))


class Result(NamedTuple):
    draws: dict  # {field: (n,) or (n, 3)} sampled parameters
    metrics: dict  # {gains label: {metric: (n,)}}, METRICS + "diverged"
    chunk: int  # flights per jitted call, as used


def run(cfg: Config, nominal: Params, gains_sets: dict, spec, n: int, *, seed: int = 0,
        chunk: int = 256, batch: int = 16, settle: float = 10.0, mesh: Mesh | None = None,
        progress: bool = False) -> Result:
    """Fly n flights per gains set on the same draws; chunked, sharded over `mesh`'s batch axis.

    `batch` flights are vmapped together on a device (results depend on it in the last bits);
    `chunk` (rounded up to a multiple of batch × devices, down to what n needs) changes nothing
    but memory and speed.
    """
    from tqdm import tqdm

    mesh = make_mesh() if mesh is None else mesh
    unit = batch * mesh.devices.size
    chunk = -(-min(chunk, n) // unit) * unit
    fn = _chunk_fn(cfg, spec, float(settle), mesh, batch)
    dtype = jnp.zeros(()).dtype  # float32, or float64 under jax_enable_x64

    def put(tree):
        return jax.tree.map(lambda x: _global(np.asarray(x, dtype), NamedSharding(mesh, P())), tree)

    nominal_g, gains_g = put(nominal), {k: put(g) for k, g in gains_sets.items()}
    seed_g = _global(np.uint32(seed), NamedSharding(mesh, P()))
    parts = {k: [] for k in gains_sets}
    draws = []
    bar = tqdm(range(0, n, chunk), unit="chunk", disable=not progress or jax.process_index() != 0,
               desc=f"{n} flights x {len(gains_sets)} gains")
    for start in bar:
        idx = _global(np.arange(start, start + chunk, dtype=np.int32),
                      NamedSharding(mesh, P("batch")))
        for label, g in gains_g.items():
            d, m = _host(fn(idx, seed_g, nominal_g, g))
            parts[label].append(m)
        draws.append(d)
    def cat(chunks):  # drop the padding of the last chunk
        return {k: np.concatenate([c[k] for c in chunks])[:n] for k in chunks[0]}

    return Result(cat(draws) if spec else {}, {k: cat(v) for k, v in parts.items()}, chunk)


# ---------------------------------------------------------------- statistics and files

def wilson_interval(k: int, n: int, z: float = Z95) -> tuple[float, float]:
    """Wilson score interval for a binomial proportion k / n."""
    p = k / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z / (1 + z * z / n) * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return (0.0 if k == 0 else centre - half), (1.0 if k == n else centre + half)


def describe(x) -> dict | None:
    """mean, std, min, p50, p95, p99, max of a 1-D sample (None if empty)."""
    x = np.asarray(x, dtype=np.float64)
    if x.size == 0:
        return None
    q = np.percentile(x, [50, 95, 99])
    return dict(mean=float(x.mean()), std=float(x.std()), min=float(x.min()), p50=float(q[0]),
                p95=float(q[1]), p99=float(q[2]), max=float(x.max()))


def summarize(result: Result, meta: dict) -> dict:
    """The summary.json document: deterministic (no timings) for the same inputs."""
    out = dict(meta, definitions=DEFINITIONS, gains={})
    for label, m in result.metrics.items():
        n, div = len(m["diverged"]), m["diverged"].astype(bool)
        k = int(div.sum())
        ok = ~div
        margins = np.stack([m[c] for c in MARGIN_COLS], axis=1)[ok]
        out["gains"][label] = dict(
            flights=n, diverged=k, divergence_rate=k / n,
            divergence_rate_ci95=list(wilson_interval(k, n)),
            bound_conditions_hold=float(np.mean(np.all(margins > 0, axis=1))) if ok.any() else None,
            metrics={c: describe(m[c][ok]) for c in METRICS})
    labels = list(result.metrics)
    if len(labels) == 2:
        a, b = (result.metrics[x] for x in labels)
        ok = ~(a["diverged"].astype(bool) | b["diverged"].astype(bool))
        out["comparison"] = dict(
            a=labels[0], b=labels[1], flights_both_healthy=int(ok.sum()),
            paired={c: dict(describe(b[c][ok] - a[c][ok]) or {},
                            b_lower_fraction=float(np.mean(b[c][ok] < a[c][ok]))
                            if ok.any() else None)
                    for c in ("rms_pos_m", "max_pos_m", "rms_psi_deg")})
    return out


def _fmt(v) -> str:
    return str(bool(v)).lower() if isinstance(v, (bool, np.bool_)) else str(v)


def flights_csv(result: Result, spec) -> str:
    """One row per (flight, gains set): draws, then METRICS, then diverged."""
    cols = uncertainty.columns(spec)
    lines = [",".join(["flight", "gains"] + [c for c, _, _ in cols] + list(METRICS) + ["diverged"])]
    for label, m in result.metrics.items():
        for i in range(len(m["diverged"])):
            row = [str(i), label]
            row += [_fmt(result.draws[f][i] if ax is None else result.draws[f][i, ax])
                    for _, f, ax in cols]
            row += [_fmt(m[c][i]) for c in METRICS] + [_fmt(m["diverged"][i])]
            lines.append(",".join(row))
    return "\n".join(lines) + "\n"


def read_flights(path) -> Result:
    """A Result back from a flights.csv (values as written: float32 runs stay float32-exact)."""
    import csv

    with open(path) as fh:
        rows = list(csv.DictReader(fh))
    if not rows:
        raise ValueError(f"{path}: no flights")
    labels = list(dict.fromkeys(r["gains"] for r in rows))
    first = [r for r in rows if r["gains"] == labels[0]]
    draws = {}
    for col in rows[0]:
        field, _, ax = col.rpartition("_")
        if col in uncertainty.PARAMS:
            draws[col] = np.array([float(r[col]) for r in first])
        elif field in uncertainty.AXES and ax in uncertainty.AXES[field]:
            draws.setdefault(field, []).append([float(r[col]) for r in first])
    draws = {k: np.array(v).T if k in uncertainty.AXES else v for k, v in draws.items()}
    metrics = {}
    for label in labels:
        sel = [r for r in rows if r["gains"] == label]
        m = {c: np.array([float(r[c]) for r in sel]) for c in METRICS}
        metrics[label] = m | {"diverged": np.array([r["diverged"] == "true" for r in sel])}
    return Result(draws, metrics, 0)


def _png(fig) -> bytes:
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=110, bbox_inches="tight")
    return buf.getvalue()


def _binned_median(ax, x, y, color, bins: int = 10):
    if x.size < 5 * bins:
        return
    edges = np.quantile(x, np.linspace(0, 1, bins + 1))
    which = np.clip(np.searchsorted(edges, x, side="right") - 1, 0, bins - 1)
    mid = [np.median(x[which == b]) for b in range(bins)]
    import matplotlib.patheffects as pe

    ax.plot(mid, [np.median(y[which == b]) for b in range(bins)], color=color, lw=2,
            path_effects=[pe.Stroke(linewidth=4, foreground="k"), pe.Normal()])


def figures(result: Result, spec) -> dict[str, bytes]:
    """PNG bytes: hist_errors.png, error_vs_params.png, and compare.png for two gains sets."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figs, labels = {}, list(result.metrics)
    ok = {k: ~m["diverged"].astype(bool) for k, m in result.metrics.items()}
    fig, axes = plt.subplots(1, 3, figsize=(13, 3.6))
    for ax, col in zip(axes, ("rms_pos_m", "max_pos_m", "rms_psi_deg"), strict=True):
        vals = np.concatenate([m[col][ok[k]] for k, m in result.metrics.items()])
        bins = np.linspace(vals.min(), vals.max(), 50) if vals.size else 10
        for k, m in result.metrics.items():
            ax.hist(m[col][ok[k]], bins=bins, histtype="step", lw=1.5,
                    label=f"{k} ({int((~ok[k]).sum())} diverged)")
        ax.set_xlabel(col)
        ax.set_ylabel("flights")
    axes[0].legend(fontsize=8)
    figs["hist_errors.png"] = _png(fig)
    plt.close(fig)

    cols = uncertainty.columns(spec)
    if cols:
        nc = min(4, len(cols))
        nr = -(-len(cols) // nc)
        fig, axes = plt.subplots(nr, nc, figsize=(3.3 * nc, 2.8 * nr), squeeze=False)
        for ax, (name, f, i) in zip(axes.flat, cols, strict=False):
            x = result.draws[f] if i is None else result.draws[f][:, i]
            for k, m in result.metrics.items():
                pts = ax.scatter(x[ok[k]], m["rms_pos_m"][ok[k]], s=3, alpha=0.3, label=k)
                _binned_median(ax, x[ok[k]], m["rms_pos_m"][ok[k]], pts.get_facecolor()[0][:3])
                if (~ok[k]).any():
                    ax.plot(x[~ok[k]], np.full((~ok[k]).sum(), 1.0), "rx", ms=4,
                            transform=ax.get_xaxis_transform())
            ax.set_xlabel(f"{name} [{uncertainty.UNITS[f]}]")
            ax.set_ylabel("rms_pos_m")
        for ax in list(axes.flat)[len(cols):]:
            ax.set_visible(False)
        axes[0, 0].legend(fontsize=7, markerscale=3)
        fig.suptitle("RMS position error vs each uncertain parameter "
                     "(line: median in 10 quantile bins; red x at top: diverged)")
        fig.tight_layout()
        figs["error_vs_params.png"] = _png(fig)
        plt.close(fig)

    if len(labels) == 2:
        (a, ma), (b, mb) = result.metrics.items()
        both = ok[a] & ok[b]
        fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 4))
        ax1.scatter(ma["rms_pos_m"][both], mb["rms_pos_m"][both], s=3, alpha=0.4)
        top = max(ma["rms_pos_m"][both].max(), mb["rms_pos_m"][both].max()) if both.any() else 1
        lim = [0, top]
        ax1.plot(lim, lim, "k--", lw=1)
        ax1.set_xlabel(f"rms_pos_m, {a}")
        ax1.set_ylabel(f"rms_pos_m, {b}")
        ax1.set_title("same flights (draws and turbulence)")
        ax2.hist(1e3 * (mb["rms_pos_m"][both] - ma["rms_pos_m"][both]), bins=60)
        ax2.axvline(0, color="k", lw=1)
        ax2.set_xlabel(f"rms_pos_m: {b} − {a} [mm]")
        ax2.set_ylabel("flights")
        figs["compare.png"] = _png(fig)
        plt.close(fig)
    return figs


# ---------------------------------------------------------------- command line

def _parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="python -m tuning.sweep", description=__doc__.split("\n")[0])
    ap.add_argument("--gains", default="paper", help="'paper' or a gains YAML file")
    ap.add_argument("--compare", help="a second gains set ('paper' or YAML), same draws")
    ap.add_argument("--scenario", default="scenario1")
    ap.add_argument("--seeds", type=int, default=256, help="number of flights")
    ap.add_argument("--seed", type=int, default=0, help="base seed")
    ap.add_argument("--horizon", type=float, help="flight length [s] (scenario default: 50)")
    ap.add_argument("--spec", default=str(DEFAULT_SPEC), help="uncertainty YAML")
    ap.add_argument("--vary", action="append", metavar="NAME=KIND:VALUE",
                    help="override the spec: m=uniform:10%%, lam=uniform:0.5,0.8, W6=none")
    ap.add_argument("--settle", type=float,
                    help="error metrics from this time [s] (default 10, or horizon/2 if shorter)")
    ap.add_argument("--chunk", type=int, default=256, help="flights per jitted call")
    ap.add_argument("--batch", type=int, default=16,
                    help="flights vmapped together per device (fixes the last bits of results)")
    ap.add_argument("--devices", type=int, help="use the first N devices (default all)")
    ap.add_argument("--out", help="output folder (required unless --replot)")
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
    from tuning.io import write_atomic

    result = read_flights(folder / "flights.csv")
    spec = tuple((p, None) for p in uncertainty.PARAMS if p in result.draws)
    for name, data in figures(result, spec).items():
        write_atomic(folder / name, data)
    return 0


def main(argv=None) -> int:
    """Validate everything, fly, then write flights.csv, summary.json, run.json and figures."""
    args = _parser().parse_args(argv)
    if args.replot:
        return _replot(Path(args.replot))
    if args.out is None:
        raise ValueError("--out is required")
    if args.x64:
        jax.config.update("jax_enable_x64", True)
    if args.distributed:
        jax.config.update("jax_cpu_collectives_implementation", "gloo")  # CPU hosts only
        jax.distributed.initialize(args.coordinator, args.num_processes, args.process_id)
    from dobjax import scenarios
    from tuning.gains_io import resolve_gains
    from tuning.io import write_atomic

    for name in ("seeds", "chunk", "batch", "devices"):
        v = getattr(args, name)
        if v is not None and v < 1:
            raise ValueError(f"--{name} must be a positive integer, got {v}")
    if args.seed < 0:
        raise ValueError(f"--seed must be non-negative, got {args.seed}")
    overrides = {} if args.horizon is None else {"horizon": args.horizon}
    cfg, nominal, default_gains = scenarios.get(args.scenario, **overrides)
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
    out = Path(args.out)

    t0 = time.perf_counter()
    result = run(cfg, nominal, gains_sets, spec, args.seeds, seed=args.seed, chunk=args.chunk,
                 batch=args.batch, settle=settle, mesh=mesh, progress=not args.quiet)
    wall = time.perf_counter() - t0
    if jax.process_index() != 0:
        return 0
    meta = dict(scenario=args.scenario, flights=args.seeds, seed=args.seed, horizon_s=cfg.horizon,
                dt_s=cfg.dt, disc=cfg.disc, settle_s=settle, t_skip_s=T_SKIP, batch=args.batch,
                dtype=str(jnp.zeros(()).dtype), gains_sources={k: s for k, s in zip(
                    gains_sets, [args.gains] + ([args.compare] if args.compare else []))},
                uncertainty=uncertainty.spec_dict(spec), inactive=inactive)
    files = {"flights.csv": flights_csv(result, spec),
             "summary.json": json.dumps(summarize(result, meta), indent=2) + "\n"}
    flights = args.seeds * len(gains_sets)
    files["run.json"] = json.dumps(dict(
        wall_s=wall, flights_per_s=flights / wall, flights_flown=flights, chunk=result.chunk,
        devices=int(mesh.devices.size), processes=jax.process_count(),
        backend=jax.default_backend(), jax=jax.__version__,
        date=time.strftime("%Y-%m-%dT%H:%M:%S%z")), indent=2) + "\n"
    if not args.no_figures:
        files.update(figures(result, spec))
    for name, data in files.items():
        write_atomic(out / name, data)
    if not args.quiet:
        print(f"{flights} flights in {wall:.1f} s ({flights / wall:.1f} flights/s) -> {out}")
    return 0


if __name__ == "__main__":
    from tuning.io import cli_errors

    raise SystemExit(cli_errors(main))
