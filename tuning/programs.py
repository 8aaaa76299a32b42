"""Traced programs kept on disk: a second run of the same command skips tracing, not only XLA.

JAX's persistent compilation cache (`tuning.io.configure_jax`) is keyed by the lowered program,
so a warm run still traces, differentiates and lowers the Python (5–7 s for the value_and_grad
of benchmarks/gradients.py on the 2-core Xeon). `cached_jit(fun, static_argnums)` is
`jax.jit` that also stores the lowered program (`jax.export`, serialized) in the `programs`
folder of the compilation cache, under a key of everything that determines it:
- the source of the `dobjax` and `tuning` packages (any edit makes a new key),
- the versions of JAX, jaxlib and optax, the backend and its devices, the x64 flag,
- the function's name, the repr of its static arguments,
- the tree structure, shapes and dtypes of its array arguments.
A hit deserializes the program (milliseconds) and XLA's part comes from the compilation cache.
A program must depend on nothing but its arguments (module-level functions of static configs
and arrays, as the tuner's are). With the compilation cache off (as in the
tests) it is `jax.jit` itself; a file that cannot be read is traced again and rewritten, and
a folder that cannot be written to only stops the keeping.
The stored program is the one traced: results equal `jax.jit`'s bit for bit
(tests/test_programs.py).
"""

from __future__ import annotations

import contextlib
import functools
import hashlib
import pickle
from pathlib import Path

import jax
import jax.numpy as jnp
import jaxlib
import numpy as np
import optax
from jax import export
from jax.sharding import Mesh, NamedSharding, PartitionSpec

from tuning.io import write_atomic

FOLDER = "programs"  # inside jax_compilation_cache_dir


@functools.cache
def source_hash() -> str:
    """SHA-256 of every .py file of the dobjax and tuning packages, by relative path."""
    import dobjax
    import tuning

    h = hashlib.sha256()
    for pkg in (dobjax, tuning):
        root = Path(pkg.__file__).parent
        for path in sorted(root.rglob("*.py")):
            h.update(str(path.relative_to(root.parent)).encode())
            h.update(path.read_bytes())
    return h.hexdigest()


def folder() -> Path | None:
    """Where programs are kept: None while JAX's compilation cache is off."""
    cache = jax.config.jax_compilation_cache_dir
    return Path(cache) / FOLDER if cache else None


def _impls(leaves) -> list:
    """Each leaf's PRNG implementation name if it is a typed key, else None."""
    return [str(jax.random.key_impl(x))
            if jnp.issubdtype(jnp.result_type(x), jax.dtypes.prng_key) else None for x in leaves]


def _key_data(leaves, impls) -> list:
    """The leaves with each typed key replaced by its raw data (what `jax.export` takes)."""
    return [jax.random.key_data(x) if impl else x for x, impl in zip(leaves, impls)]


def program_key(name: str, static: tuple, treedef, leaves) -> str:
    """The hex key of one program (see the module docstring for what it covers)."""
    dev = jax.devices()[0]
    avals = [(impl, jnp.shape(x), str(jnp.result_type(x)))
             for x, impl in zip(leaves, _impls(leaves))]
    parts = (source_hash(), jax.__version__, jaxlib.__version__, optax.__version__, dev.platform,
             dev.device_kind, jax.device_count(), jax.config.jax_enable_x64, name,
             repr(static), str(treedef), repr(avals))
    return hashlib.sha256(repr(parts).encode()).hexdigest()[:32]


class _Program:
    """A deserialized (or just exported) program and how to call it on the original arguments."""

    def __init__(self, exported, out_tree, key_impls):
        self.call, self.dtypes = jax.jit(exported.call), [a.dtype for a in exported.in_avals]
        self.out_tree, self.key_impls = out_tree, key_impls
        devices = np.array(jax.devices()[:exported.nr_devices])  # one, or those it is split over
        self.place = NamedSharding(Mesh(devices, ("batch",)), PartitionSpec())  # each takes all

    def flat(self, leaves) -> list:
        """The exported program's arguments: key data for keys, strongly typed, on its device(s),
        so that neither a weakly typed argument (a Python float) nor one not yet placed on a
        device compiles a second program."""
        flat = [jax.lax.convert_element_type(x, dtype)
                for x, dtype in zip(_key_data(leaves, self.key_impls), self.dtypes)]
        return jax.device_put(flat, self.place)

    def __call__(self, leaves):
        return jax.tree.unflatten(self.out_tree, self.call(*self.flat(leaves)))


def _export(fun, static_argnums, args, static, treedef, leaves) -> tuple:
    """(exported program, output tree, key impls) of fun at these arguments."""
    impls = _impls(leaves)
    out_tree = []

    def flat_fun(*flat):
        dyn = iter(jax.tree.unflatten(treedef, [jax.random.wrap_key_data(x, impl=impl) if impl
                                                else x for x, impl in zip(flat, impls)]))
        full = [static[static_argnums.index(i)] if i in static_argnums else next(dyn)
                for i in range(len(args))]
        out, tree = jax.tree.flatten(fun(*full))
        out_tree.append(tree)
        return out

    exported = export.export(jax.jit(flat_fun))(*_key_data(leaves, impls))
    return exported, out_tree[0], impls


def cached_jit(fun, static_argnums: tuple = ()):
    """`jax.jit(fun, static_argnums)`, with the traced program kept on disk (module docstring).
    Positional arguments only; static ones must be hashable with a faithful repr. `fun` must be
    a module-level function: what a closure captures would not be in the key.
    `.compile(*args)` gives the kept program compiled (XLA) for these arguments, not run."""
    if getattr(fun, "__closure__", None):
        raise TypeError(f"cached_jit: {fun.__qualname__} is a closure; pass what it captures "
                        "as arguments")
    static_argnums = tuple(static_argnums)
    jitted = jax.jit(fun, static_argnums=static_argnums)
    name = f"{fun.__module__}.{fun.__qualname__}"
    memo = {}

    def program(args) -> tuple[_Program, list]:
        static = tuple(args[i] for i in static_argnums)
        leaves, treedef = jax.tree.flatten([a for i, a in enumerate(args)
                                            if i not in static_argnums])
        key = program_key(name, static, treedef, leaves)
        if key not in memo:
            path = folder() / f"{key}.bin"
            memo[key] = _load(path) or _store(
                path, *_export(fun, static_argnums, args, static, treedef, leaves))
        return memo[key], leaves

    @functools.wraps(fun)
    def call(*args):
        if folder() is None:
            return jitted(*args)
        prog, leaves = program(args)
        return prog(leaves)

    def compile_(*args):
        prog, leaves = program(args)
        return prog.call.lower(*prog.flat(leaves)).compile()

    call.jitted, call.compile = jitted, compile_
    return call


def _load(path: Path) -> _Program | None:
    try:
        blob, out_tree, impls = pickle.loads(path.read_bytes())
        return _Program(export.deserialize(bytearray(blob)), out_tree, impls)
    except Exception:  # absent, truncated, or from another writer: trace again
        return None


def _store(path: Path, exported, out_tree, impls) -> _Program:
    """Keep the program if the folder takes it (a full or read-only disk costs only the keeping)."""
    with contextlib.suppress(OSError):
        write_atomic(path, pickle.dumps((bytes(exported.serialize()), out_tree, impls)))
    return _Program(exported, out_tree, impls)
