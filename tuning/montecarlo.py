"""Monte-Carlo driver: fly n flights per gains set on the same draws, chunked and sharded.

Flight i draws its parameters (`tuning.uncertainty`) and its turbulence from
`fold_in(key(seed), i)` only, so its inputs do not depend on the chunk size, the device count or
the number of flights. Flights are flown in chunks, one `jit` for all of them (the last chunk is
padded with the flights that follow, then dropped); a chunk's batch axis is split over a 1-D
device mesh with `shard_map`, and every flight is reduced on the fly
(`tuning.flight_metrics`), so a chunk returns ~30 numbers per flight and memory stays bounded.
"""

from __future__ import annotations

import functools
from typing import NamedTuple

import jax
import jax.numpy as jnp
import numpy as np
from jax.sharding import Mesh, NamedSharding
from jax.sharding import PartitionSpec as P

from dobjax.params import Config, Params
from tuning import uncertainty
from tuning.flight_metrics import flight_metrics


def flight_keys(seed, i):
    """(parameter key, turbulence key) of flight i: a function of (seed, i) only."""
    k = jax.random.fold_in(jax.random.key(seed), i)
    return jax.random.fold_in(k, 0), jax.random.fold_in(k, 1)


def flight_inputs(spec, seed, i, nominal: Params):
    """(draws, plant, turbulence key) of flight i: the plant is `nominal` with the draws."""
    kp, kt = flight_keys(seed, i)
    draws = uncertainty.sample(spec, kp, nominal)
    return draws, uncertainty.perturb(nominal, draws), kt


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
        draws, plant, kt = flight_inputs(spec, seed, i, nominal)
        return draws, flight_metrics(cfg, plant, gains, kt, settle, nominal)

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


BATCH = 64  # flights vmapped together per device, by default (README, Monte-Carlo sweeps)


def width(n: int, batch: int, devices: int) -> int:
    """Flights vmapped together per device: `batch`, or fewer where n flights do not fill two
    groups of it on every device (`chunk_size`), so that a short sweep is not padded to
    2 × batch × devices flights. The width fixes the last bits of every flight's metrics."""
    return max(1, min(batch, -(-n // (2 * devices))))


def chunk_size(n: int, chunk: int, batch: int, devices: int) -> int:
    """Flights per jitted call: `chunk` rounded up to a multiple of batch × devices, and down to
    what n flights need, but at least two groups per device: XLA inlines a loop of one trip into
    the code around it and fuses them together, which changes the last bits (FMA contraction)."""
    unit = batch * devices
    return max(2, -(-min(chunk, n) // unit)) * unit


def run(cfg: Config, nominal: Params, gains_sets: dict, spec, n: int, *, seed: int = 0,
        chunk: int = 256, batch: int = BATCH, settle: float = 10.0, mesh: Mesh | None = None,
        progress: bool = False, store=None) -> Result:
    """Fly n flights per gains set on the same draws; chunked, sharded over `mesh`'s batch axis.

    `batch` flights (`width`: fewer for a short sweep) are vmapped together on a device (results
    depend on it in the last bits); `chunk` (see `chunk_size`) changes nothing but memory and
    speed.

    `store` (e.g. `tuning.sweep_io.ChunkStore`) makes a run resumable: chunk c is loaded with
    `store.load(c)` when `store.has(c)`, otherwise flown and handed to `store.save(c, draws,
    metrics)` as soon as it is done; every process must see the same stored chunks.
    """
    from tqdm import tqdm

    mesh = make_mesh() if mesh is None else mesh
    batch = width(n, batch, mesh.devices.size)
    chunk = chunk_size(n, chunk, batch, mesh.devices.size)
    starts = range(0, n, chunk)
    done = np.array([store is not None and store.has(c) for c in range(len(starts))])
    if store is not None and jax.process_count() > 1:
        from jax.experimental import multihost_utils

        if np.any(multihost_utils.process_allgather(done) != done):
            raise ValueError("the processes see different stored chunks (--out must be one "
                             "folder shared by every process)")
    fn = _chunk_fn(cfg, spec, float(settle), mesh, batch)
    dtype = jnp.zeros(()).dtype  # float32, or float64 under jax_enable_x64

    def put(tree):
        return jax.tree.map(lambda x: _global(np.asarray(x, dtype), NamedSharding(mesh, P())), tree)

    nominal_g, gains_g = put(nominal), {k: put(g) for k, g in gains_sets.items()}
    seed_g = _global(np.uint32(seed), NamedSharding(mesh, P()))
    parts = {k: [] for k in gains_sets}
    draws = []
    bar = tqdm(total=len(starts), initial=int(done.sum()), unit="chunk",
               disable=not progress or jax.process_index() != 0,
               desc=f"{n} flights x {len(gains_sets)} gains")
    for c, start in enumerate(starts):
        if done[c]:
            d, ms = store.load(c)
        else:
            idx = _global(np.arange(start, start + chunk, dtype=np.int32),
                          NamedSharding(mesh, P("batch")))
            ms = {}
            for label, g in gains_g.items():
                d, ms[label] = _host(fn(idx, seed_g, nominal_g, g))
            if store is not None:
                store.save(c, d, ms)
            bar.update()
        draws.append(d)
        for label in gains_sets:
            parts[label].append(ms[label])
    bar.close()

    def cat(chunks):  # drop the padding of the last chunk
        return {k: np.concatenate([c[k] for c in chunks])[:n] for k in chunks[0]}

    return Result(cat(draws) if spec else {}, {k: cat(v) for k, v in parts.items()}, chunk)
