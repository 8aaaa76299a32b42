"""Sweep statistics: Wilson intervals, sign tests, sample descriptions, summary.json."""

from __future__ import annotations

import math

import numpy as np

from tuning.flight_metrics import DEFINITIONS, MARGIN_COLS, METRICS
from tuning.montecarlo import Result

Z95 = 1.959963984540054  # two-sided 95 % standard-normal quantile
NULL = ("no value: every flight of that gains set (or pair) diverged, leaving nothing to "
        "describe (see diverged, flights_both_healthy), or the value is not finite")


def wilson_interval(k: int, n: int, z: float = Z95) -> tuple[float, float]:
    """Wilson score interval for a binomial proportion k / n."""
    p = k / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z / (1 + z * z / n) * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return (0.0 if k == 0 else centre - half), (1.0 if k == n else centre + half)


def sign_test(b: int, c: int) -> float:
    """One-sided exact sign test (McNemar's, exact) of paired yes/no outcomes: b pairs where only
    the first set says yes, c where only the second does. Returns P(B ≥ b) for B ~ Binomial(b + c,
    1/2), the chance of b or more under "both say yes equally often"; pairs where both agree carry
    no information and are left out."""
    n = b + c
    return math.fsum(math.comb(n, k) for k in range(b, n + 1)) / 2.0**n


def describe(x) -> dict | None:
    """mean, std, min, p50, p95, p99, max of a 1-D sample (None if empty)."""
    x = np.asarray(x, dtype=np.float64)
    if x.size == 0:
        return None
    q = np.percentile(x, [50, 95, 99])
    return dict(mean=float(x.mean()), std=float(x.std()), min=float(x.min()), p50=float(q[0]),
                p95=float(q[1]), p99=float(q[2]), max=float(x.max()))


def bounds_hold(m: dict) -> float | None:
    """Fraction of a gain set's flights not lost whose bound margins (49, 65, 80) are all
    positive; None if every flight was lost."""
    ok = ~np.asarray(m["diverged"], bool)
    margins = np.stack([np.asarray(m[c]) for c in MARGIN_COLS], axis=1)[ok]
    return float(np.mean(np.all(margins > 0, axis=1))) if ok.any() else None


def summarize(result: Result, meta: dict) -> dict:
    """The summary.json document: deterministic (no timings) for the same inputs; write it with
    `tuning.io.to_json` (a missing value is null, and `definitions.null` says why)."""
    out = dict(meta, definitions=DEFINITIONS | {"null": NULL}, gains={})
    for label, m in result.metrics.items():
        n, div = len(m["diverged"]), m["diverged"].astype(bool)
        k = int(div.sum())
        ok = ~div
        out["gains"][label] = dict(
            flights=n, diverged=k, divergence_rate=k / n,
            divergence_rate_ci95=list(wilson_interval(k, n)),
            bound_conditions_hold=bounds_hold(m),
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
