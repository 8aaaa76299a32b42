"""Sweep files: flights.csv (one row per flight and gains set) and reading it back."""

from __future__ import annotations

import numpy as np

from tuning import uncertainty
from tuning.flight_metrics import METRICS
from tuning.montecarlo import Result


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
