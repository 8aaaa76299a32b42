"""Atomic file writes, strict JSON, the one-line-error convention and the JAX set-up of the CLIs."""

from __future__ import annotations

import contextlib
import json
import math
import os
import sys
import tempfile
from pathlib import Path

import numpy as np


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def write_atomic(path, data: str | bytes) -> None:
    """Write `data` to `path` via a temporary file in the same folder and a rename."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    mode = "wb" if isinstance(data, bytes) else "w"
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, mode) as fh:
            fh.write(data)
        os.chmod(tmp, 0o666 & ~_umask())  # mkstemp makes it private; give it the usual mode
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
        raise


def plain(obj):
    """`obj` as JSON-ready Python: mappings → dicts, arrays and sequences → lists, NumPy scalars →
    Python numbers, and every non-finite float → None (JSON has no NaN; the document that holds a
    None says why it is missing)."""
    if isinstance(obj, dict):
        return {str(k): plain(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [plain(v) for v in obj]
    if hasattr(obj, "__array__") and not isinstance(obj, np.generic):  # NumPy or JAX array
        return plain(np.asarray(obj).tolist())
    if isinstance(obj, (bool, np.bool_)):
        return bool(obj)
    if isinstance(obj, (int, np.integer)):
        return int(obj)
    if isinstance(obj, (float, np.floating)):
        return float(obj) if math.isfinite(obj) else None
    return obj


def to_json(obj) -> str:
    """Strict JSON text of `plain(obj)` (indent 2, trailing newline): never NaN or Infinity."""
    return json.dumps(plain(obj), indent=2, allow_nan=False) + "\n"


FLAG_RULES = {  # rule: (test on one finite value, what the message asks for)
    "positive": (lambda v: v > 0, "a positive number"),
    "non_negative": (lambda v: v >= 0, "a non-negative number"),
    "finite": (lambda v: True, "a finite number"),
    "fraction": (lambda v: 0 < v <= 1, "in (0, 1]"),
}


def check_flags(args, **rules) -> None:
    """ValueError naming the first flag out of range: `check_flags(args, positive=("seeds",),
    fraction=("alpha",))`. Every rule also asks for a finite value; a list (nargs) is checked
    element-wise, and None (flag not given, no default) passes."""
    for rule, names in rules.items():
        ok, wanted = FLAG_RULES[rule]
        for name in names:
            value = getattr(args, name)
            for v in value if isinstance(value, list) else [value]:
                if v is not None and not (math.isfinite(v) and ok(v)):
                    flag = "--" + name.replace("_", "-")
                    raise ValueError(f"{flag} must be {wanted}, got {value}")


def prepare_folder(path, flag: str = "--out") -> Path:
    """`path` as a folder this process can write into, created if missing; a file, or a folder
    that cannot be created or written → one-line ValueError naming `flag`. Call it once every
    other flag is checked (it creates the folder) and before the first flight."""
    path = Path(path)
    if path.exists() and not path.is_dir():
        raise ValueError(f"{flag} {path} is a file, not a folder")
    try:
        path.mkdir(parents=True, exist_ok=True)
        fd, probe = tempfile.mkstemp(dir=path, prefix=".probe.")
        os.close(fd)
        os.unlink(probe)
    except OSError as exc:
        raise ValueError(f"{flag} {path} is not writable ({exc.strerror})") from None
    return path


def portable(path) -> str:
    """`path` as a record names it: relative to the working directory when it lies inside it
    (a clone elsewhere reads the record from its own root), else absolute."""
    path = Path(path).absolute()
    return str(path.relative_to(Path.cwd())) if path.is_relative_to(Path.cwd()) else str(path)


def read_yaml(path, error: type[ValueError]):
    """Parse a YAML file; unreadable or malformed → `error` with one line naming the file."""
    import yaml

    path = Path(path)
    try:
        return yaml.safe_load(path.read_text())
    except OSError as exc:
        raise error(f"{path}: cannot read ({exc.strerror})") from None
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        line = f" at line {mark.line + 1}" if mark is not None else ""
        raise error(f"{path}: not valid YAML{line}") from None


CACHE_ENV = "DOBJAX_CACHE_DIR"  # persistent compilation cache folder; empty: no cache
DEFAULT_CACHE = "~/.cache/dobjax/jax"


# XLA:CPU flags the command lines start JAX with. The newer fusion emitters compile this simulator
# (hundreds of small fusions per RK4 step) more slowly and run it more slowly than the classic
# ones: on the 2-core machine, a 2 s flight × 512 seeds ran 1.2× faster with them off, and a 10 s
# × 64 value_and_grad compiled in 9.8 s instead of 13.8 s (benchmarks/, docs/speed.md).
XLA_CPU_FLAGS = ("--xla_cpu_use_fusion_emitters=false",)


def xla_flags() -> None:
    """Add each of `XLA_CPU_FLAGS` to $XLA_FLAGS unless the user set that flag there. XLA reads
    the variable when JAX starts its first backend, so this acts only before then."""
    flags = os.environ.get("XLA_FLAGS", "")
    extra = [f for f in XLA_CPU_FLAGS if f.split("=")[0] not in flags]
    if extra:
        os.environ["XLA_FLAGS"] = " ".join([flags, *extra]).strip()


def configure_jax() -> None:
    """JAX's persistent compilation cache, one CPU device per core, and `XLA_CPU_FLAGS`.

    The cache lives in $DOBJAX_CACHE_DIR (default ~/.cache/dobjax/jax; set it empty to turn it
    off): a second run of the same command loads its programs instead of compiling them.
    Several CPU devices let `simulate_batch` and the sweep split their batch over the cores; a
    device count already chosen (jax_num_cpu_devices, JAX_NUM_CPU_DEVICES, or XLA_FLAGS'
    --xla_force_host_platform_device_count) is kept, and so is a JAX already started.
    """
    import jax

    xla_flags()
    folder = os.environ.get(CACHE_ENV, DEFAULT_CACHE)
    if folder:
        jax.config.update("jax_compilation_cache_dir", str(Path(folder).expanduser()))
    chosen = (jax.config.jax_num_cpu_devices != -1  # set in code, or by JAX_NUM_CPU_DEVICES
              or "xla_force_host_platform_device_count" in os.environ.get("XLA_FLAGS", ""))
    if not chosen:
        with contextlib.suppress(RuntimeError):  # JAX already started: its devices stay
            jax.config.update("jax_num_cpu_devices", _cores())


def _cores() -> int:
    """CPU cores this process may run on."""
    if hasattr(os, "sched_getaffinity"):
        return len(os.sched_getaffinity(0))
    return os.cpu_count() or 1


def cli_errors(main):
    """Set up JAX (`configure_jax`), run `main()`; a ValueError / OSError becomes `error: …` on
    one line and exit status 2."""
    configure_jax()
    try:
        return main()
    except (ValueError, OSError) as exc:
        msg = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        print(f"error: {msg}", file=sys.stderr)
        raise SystemExit(2) from None
