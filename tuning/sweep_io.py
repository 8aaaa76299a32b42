"""Sweep files: flights.csv (one row per flight and gains set) and reading it back; the output
folder, its sweep record and the chunk files that make a sweep resumable.

Layout of `--out`:

    sweep.json        what the sweep is (scenario, config, nominal plant, gains values, spec,
                      seed, flights, batch, chunk, devices, dtype), written before the first flight
    chunks/NNNNN.npz  draws and metrics of chunk NNNNN, written atomically as soon as it is flown
    flights.csv, summary.json, run.json, *.png     the results, written at the end

A fresh run removes the sweep record, the chunk files and the results an earlier run left in the
folder before it writes its own record, so nothing of another sweep can pass for this one's;
`--resume` keeps the chunks whose record matches this sweep's exactly and flies the others.
"""

from __future__ import annotations

import contextlib
import io
import json
from pathlib import Path

import numpy as np

from tuning import uncertainty
from tuning.flight_metrics import METRICS
from tuning.io import plain, to_json, write_atomic
from tuning.montecarlo import Result
from tuning.sweep_figures import FIGURE_FILES

RECORD = "sweep.json"
RESULTS = ("flights.csv", "summary.json", "run.json") + FIGURE_FILES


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


# ---------------------------------------------------------------- output folder and resume

def start(out: Path, identity: dict, resume: bool) -> None:
    """Open `out` for the sweep `identity`: with `resume` and a record of the same sweep, keep its
    chunks; a record of another sweep → ValueError naming what differs; otherwise start afresh."""
    identity = plain(identity)
    path = out / RECORD
    if resume and path.exists():
        try:
            old = json.loads(path.read_text())
        except (OSError, ValueError):
            raise ValueError(f"--resume: {path} is not a sweep record") from None
        diff = _differences(old, identity)
        if diff:
            raise ValueError(f"--resume: {out} holds a different sweep ({'; '.join(diff[:3])}); "
                             "use another --out, or drop --resume to start afresh")
        return
    with contextlib.suppress(FileNotFoundError):
        path.unlink()  # first: an interrupted clean-up must not leave a record of old chunks
    for f in [*ChunkStore(out).files(), *(out / name for name in RESULTS)]:
        with contextlib.suppress(FileNotFoundError):
            f.unlink()
    write_atomic(path, to_json(identity))


def _flat(tree, prefix: str = "") -> dict:
    if not isinstance(tree, dict):
        return {prefix: tree}
    return {k: v for key, sub in tree.items()
            for k, v in _flat(sub, f"{prefix}.{key}" if prefix else key).items()}


def _differences(old: dict, new: dict) -> list[str]:
    """`key: X there, Y now` for each leaf that differs (long values by name only)."""
    a, b = _flat(old), _flat(new)
    out = []
    for key in [*b, *(k for k in a if k not in b)]:
        x, y = a.get(key, "absent"), b.get(key, "absent")
        if x != y:
            short = len(repr(x)) + len(repr(y)) <= 60
            out.append(f"{key}: {x!r} there, {y!r} now" if short else f"{key} differs")
    return out


class ChunkStore:
    """One .npz per finished chunk in OUT/chunks/, for `montecarlo.run(..., store=)`.

    `reuse`: existing chunk files count as done (a resumed sweep); `write`: this process saves
    the chunks it flies (process 0 only in a multi-process run).
    """

    def __init__(self, out: Path, reuse: bool = False, write: bool = True):
        self.folder, self.reuse, self.write = Path(out) / "chunks", reuse, write
        self.loaded: list[int] = []  # chunks taken from files, in order

    def path(self, c: int) -> Path:
        return self.folder / f"{c:05d}.npz"

    def files(self) -> list[Path]:
        return sorted(self.folder.glob("[0-9][0-9][0-9][0-9][0-9].npz"))

    def has(self, c: int) -> bool:
        return self.reuse and self.path(c).exists()

    def save(self, c: int, draws: dict, metrics: dict) -> None:
        if not self.write:
            return
        arrays = {f"draws/{k}": v for k, v in draws.items()}
        arrays |= {f"metrics/{label}/{k}": v for label, m in metrics.items() for k, v in m.items()}
        buf = io.BytesIO()
        np.savez(buf, **arrays)
        write_atomic(self.path(c), buf.getvalue())

    def load(self, c: int) -> tuple[dict, dict]:
        """(draws, {gains label: metrics}) of chunk c, as `save` got them (bitwise)."""
        draws, metrics = {}, {}
        self.loaded.append(c)
        with np.load(self.path(c)) as z:
            for key in z.files:
                kind, _, rest = key.partition("/")
                if kind == "draws":
                    draws[rest] = z[key]
                else:
                    label, _, name = rest.rpartition("/")
                    metrics.setdefault(label, {})[name] = z[key]
        return draws, metrics
