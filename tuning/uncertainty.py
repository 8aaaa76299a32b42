"""Model-uncertainty specs for Monte-Carlo sweeps: parse, validate, sample.

A spec maps a `Params` field to a distribution, in YAML or on the command line:

    m:      {uniform: 10%}          # nominal · U(0.9, 1.1)
    I:      {normal: 5%}            # nominal · N(1, 0.05²), truncated at ±3σ, per axis
    lam:    {uniform: [0.5, 0.8]}   # absolute bounds [lo, hi]
    t_fail: {normal: [30, 4]}       # absolute mean, std [s], truncated at ±3σ

CLI form (`--vary`, applied on top of the file): `NAME=KIND:R%`, `NAME=KIND:A,B`, or `NAME=none`
to keep the scenario's value. Relative spreads scale the scenario's nominal value. The support
(uniform bounds, or mean ± 3σ) must lie in the field's domain (m, I, lag pole > 0; C_d, onset,
W6 ≥ 0; 0 ≤ λ ≤ 1), checked when the spec is read. Vector fields (I, Cd) draw every axis
independently. Each flight draws parameter `p` from `fold_in(key, PARAMS.index(p))`, so adding or
removing one parameter never changes another's draws.

Field conditions (scenario 3): `thrust_max` (per-rotor limit, acts with `Config.actuator_limits`)
and `noise_scale`, a factor on all four `Params.noise_std` channels at once (nominal 1, acts with
`Config.sensor_noise`; `noise_scale: {uniform: [0.5, 2]}` flies sensors from twice as good to
twice as noisy). Not drawable: the control rate and `control_delay` are `Config` fields, static
integers of the compiled program (the delay is the length of the command queue, the rate the
number of steps per sample), so they cannot differ between the flights of one vmapped batch;
sweep them with one run per value, as `experiments/scenario3.py` does for the rate.
"""

from __future__ import annotations

import dataclasses
import math
import re
from pathlib import Path

import jax
import jax.numpy as jnp
import numpy as np

from dobjax.params import Config, Params
from tuning.io import read_yaml

DEFAULT_SPEC = Path(__file__).with_name("default_uncertainty.yaml")  # the sweep's and tuner's

# Sweepable fields, in the (fixed) order that names their random streams, and their domains.
PARAMS = ("m", "I", "Cd", "lam", "t_fail", "W6", "lag_pole", "thrust_max", "noise_scale")
DOMAIN = {  # (lowest allowed, whether the bound itself is allowed)
    "m": (0.0, False), "I": (0.0, False), "Cd": (0.0, True), "lam": (0.0, True),
    "t_fail": (0.0, True), "W6": (0.0, True), "lag_pole": (0.0, False),
    "thrust_max": (0.0, False), "noise_scale": (0.0, True),
}
UPPER = {"lam": 1.0}  # λ is an effectiveness: at most 1
UNITS = {"m": "kg", "I": "kg m2", "Cd": "-", "lam": "-", "t_fail": "s", "W6": "m/s",
         "lag_pole": "rad/s", "thrust_max": "N", "noise_scale": "-"}
FACTORS = {"noise_scale": "noise_std"}  # a draw that multiplies this Params field (nominal 1)
STATIC = ("control_rate", "control_delay")  # Config fields: one run per value (module docstring)
AXES = {"I": ("x", "y", "z"), "Cd": ("x", "y", "z")}
KINDS = ("uniform", "normal")
TRUNCATE = 3.0  # normal draws are truncated at ±3σ, so a spec's support is finite and checkable


class SpecError(ValueError):
    """A malformed uncertainty spec; the message is one line naming the source and the field."""


@dataclasses.dataclass(frozen=True)
class Dist:
    """One parameter's distribution. `a, b` = (lo, hi) for uniform, (mean, std) for normal;
    with `relative` they are factors of the nominal value (10 % → uniform (0.9, 1.1))."""

    kind: str
    a: float
    b: float
    relative: bool

    def support(self) -> tuple[float, float]:
        """Smallest and largest value (factor if relative) a draw can take."""
        if self.kind == "uniform":
            return self.a, self.b
        return self.a - TRUNCATE * self.b, self.a + TRUNCATE * self.b

    def describe(self) -> str:
        if self.relative:
            r = (self.b - self.a) / 2 if self.kind == "uniform" else self.b
            return f"{self.kind}:{100 * r:g}%"
        return f"{self.kind}:{self.a:g},{self.b:g}"


Spec = tuple  # tuple[tuple[str, Dist], ...] in PARAMS order: hashable, so a static jit argument


def _number(x, where):
    if isinstance(x, bool) or not isinstance(x, (int, float)) or not math.isfinite(x):
        raise SpecError(f"{where}: expected a finite number, got {x!r}")
    return float(x)


def parse_dist(name: str, kind, value, where: str) -> Dist:
    """A `Dist` from a kind and either 'R%' or a pair of numbers; SpecError if malformed."""
    where = f"{where}: {name}"
    if name in STATIC:
        raise SpecError(f"{where}: a static Config field, the same for every flight of a batch "
                        "(run one sweep per value)")
    if name not in PARAMS:
        raise SpecError(f"{where}: unknown parameter (sweepable: {', '.join(PARAMS)})")
    if kind not in KINDS:
        raise SpecError(f"{where}: unknown distribution {kind!r} (choose from {', '.join(KINDS)})")
    if isinstance(value, str) and re.fullmatch(r"\s*[-+0-9.eE]+\s*%\s*", value):
        r = float(value.strip().rstrip("%")) / 100.0
        if not (math.isfinite(r) and r >= 0):
            raise SpecError(f"{where}: relative spread must be a non-negative percentage, "
                            f"got {value!r}")
        dist = Dist(kind, 1 - r, 1 + r, True) if kind == "uniform" else Dist(kind, 1.0, r, True)
    elif isinstance(value, (list, tuple)) and len(value) == 2:
        a, b = (_number(v, where) for v in value)
        if kind == "uniform" and a > b:
            raise SpecError(f"{where}: range lo > hi ({a:g} > {b:g})")
        if kind == "normal" and b < 0:
            raise SpecError(f"{where}: standard deviation must be non-negative, got {b:g}")
        dist = Dist(kind, a, b, False)
    else:
        shape = "[lo, hi]" if kind == "uniform" else "[mean, std]"
        raise SpecError(f"{where}: expected 'R%' or {shape}, got {value!r}")
    _check_domain(name, dist, where)
    return dist


def _nominal(params: Params, name: str):
    """The value a draw of `name` replaces: the Params field, or 1 for a factor (FACTORS)."""
    if name in FACTORS:
        return jnp.ones((), jnp.asarray(getattr(params, FACTORS[name])).dtype)
    return jnp.asarray(getattr(params, name))


def _check_domain(name: str, dist: Dist, where: str) -> None:
    nominal = np.atleast_1d(np.asarray(_nominal(Params(), name), dtype=float))
    lo, hi = dist.support()
    if dist.relative:  # nominal values are positive for every sweepable field
        lo, hi = lo * nominal.min(), hi * nominal.max()
    floor, closed = DOMAIN[name]
    if lo < floor or (lo == floor and not closed):
        op = ">=" if closed else ">"
        raise SpecError(f"{where}: draws must be {op} {floor:g}, but the support reaches {lo:g}")
    if name in UPPER and hi > UPPER[name]:
        raise SpecError(f"{where}: draws must be <= {UPPER[name]:g}, "
                        f"but the support reaches {hi:g}")


def canonical(entries: dict) -> Spec:
    return tuple((p, entries[p]) for p in PARAMS if p in entries)


def parse_mapping(doc, where: str) -> dict:
    """{name: Dist} from a YAML mapping `name: {kind: value}`."""
    if not isinstance(doc, dict):
        raise SpecError(f"{where}: expected a mapping 'parameter: {{distribution: value}}', "
                        f"got {type(doc).__name__}")
    out = {}
    for name, entry in doc.items():
        if not (isinstance(entry, dict) and len(entry) == 1):
            raise SpecError(f"{where}: {name}: expected one '{{uniform|normal: value}}', "
                            f"got {entry!r}")
        (kind, value), = entry.items()
        out[str(name)] = parse_dist(str(name), kind, value, where)
    return out


def load_spec(path) -> dict:
    """{name: Dist} from a YAML file; SpecError (one line) if unreadable or malformed."""
    return parse_mapping(read_yaml(path, SpecError), str(path))


def apply_overrides(entries: dict, overrides) -> dict:
    """Apply CLI overrides `NAME=KIND:R%`, `NAME=KIND:A,B`, `NAME=none` to a parsed spec."""
    entries = dict(entries)
    for text in overrides or ():
        where = f"--vary {text!r}"
        name, sep, rest = text.partition("=")
        name = name.strip()
        if not sep:
            raise SpecError(f"{where}: expected NAME=KIND:VALUE or NAME=none")
        if rest.strip() == "none":
            if name not in PARAMS:
                raise SpecError(f"{where}: {name}: unknown parameter "
                                f"(sweepable: {', '.join(PARAMS)})")
            entries.pop(name, None)
            continue
        kind, sep, value = rest.partition(":")
        if not sep:
            raise SpecError(f"{where}: expected NAME=KIND:VALUE or NAME=none")
        if "," in value:
            try:
                value = [float(v) for v in value.split(",")]
            except ValueError:
                raise SpecError(f"{where}: expected two numbers A,B, got {value!r}") from None
        entries[name] = parse_dist(name, kind.strip(), value, "--vary")
    return entries


def active(entries: dict, cfg: Config) -> tuple[Spec, list[str]]:
    """(spec of the parameters that act in this scenario, names left out because they do not).

    λ and onset only act with `cfg.failure`, W6 with `cfg.dryden`, the lag pole with
    `cfg.rotor_lag`, C_d with wind or turbulence, thrust_max with `cfg.actuator_limits`, the
    noise scale with `cfg.sensor_noise`.
    """
    acts = {"lam": cfg.failure, "t_fail": cfg.failure, "W6": cfg.dryden,
            "lag_pole": cfg.rotor_lag, "Cd": cfg.wind or cfg.dryden,
            "thrust_max": cfg.actuator_limits, "noise_scale": cfg.sensor_noise}
    keep = {p: d for p, d in entries.items() if acts.get(p, True)}
    return canonical(keep), [p for p in PARAMS if p in entries and p not in keep]


def spec_dict(spec: Spec) -> dict:
    return {name: dist.describe() for name, dist in spec}


def sample(spec: Spec, key, nominal: Params) -> dict:
    """One flight's draws {name: value (shape of the field)}; traceable, vmap over keys.
    `perturb` turns them into the flight's Params."""
    out = {}
    for name, dist in spec:
        base = _nominal(nominal, name)
        k = jax.random.fold_in(key, PARAMS.index(name))
        if dist.kind == "uniform":
            x = dist.a + (dist.b - dist.a) * jax.random.uniform(k, base.shape, base.dtype)
        else:
            z = jax.random.truncated_normal(k, -TRUNCATE, TRUNCATE, base.shape, base.dtype)
            x = dist.a + dist.b * z
        out[name] = base * x if dist.relative else x
    return out


def perturb(nominal: Params, draws: dict) -> Params:
    """`nominal` with the draws of `sample` in place (a factor multiplies its field)."""
    fields = {name: value for name, value in draws.items() if name not in FACTORS}
    fields |= {FACTORS[name]: jnp.asarray(getattr(nominal, FACTORS[name])) * value
               for name, value in draws.items() if name in FACTORS}
    return nominal._replace(**fields)


def columns(spec: Spec) -> list[tuple[str, str, int | None]]:
    """CSV columns of the draws: (column name, field, axis index or None)."""
    cols = []
    for name, _ in spec:
        if name in AXES:
            cols += [(f"{name}_{ax}", name, i) for i, ax in enumerate(AXES[name])]
        else:
            cols.append((name, name, None))
    return cols
