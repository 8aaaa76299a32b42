"""Gains YAML: `save_gains` / `load_gains`, validated field by field (docs/architecture.md).

File layout:
    k: [6 floats]      # backstepping gains k1..k6
    l: [3 floats]      # l2, l4, l6
    Ld: [6 floats]     # DOB gains (diagonal of L_d) [1/s]
    a: [[a_i0, a_i1] x 6]   # command filters H1..H6
    eps: float         # sat / tanh width
    lead: [4 floats]   # actuator lead ratio per wrench channel U1..U4 (docs/lead.md); one float
                       # means all four; optional, default 1: the paper's law
    cross: float       # weight of eq (56)'s cross term (docs/cross.md); optional, default 1
    dlead: [6 floats]  # lead τ on each channel of the DOB's estimate [s] (docs/dhat_lead.md);
                       # optional, default 0: the paper's law
    dlead_w: float     # that lead's low-pass [rad/s]; optional, default 20
    dlead_clip: float  # bound on that lead's correction [N, N m]; optional, default 0.3
    dob_sat: [4 floats]  # weight of the rotor limits in the DOB's input per wrench channel U1..U4
                         # (docs/dob_sat.md); one float means all four; optional, default 0
    yaw_yield: float   # weight of the yaw moment's yield at the rotor limits (docs/yaw_yield.md);
                       # optional, default 0: the paper's law
    rho_w: float       # rate of the thrust-effectiveness estimate [rad/s]
                       # (docs/effectiveness.md); optional, default 0: the paper's law
    provenance: {...}  # free-form: scenario, seeds, cost before/after, date, version
Floats are written with `repr`, so a round trip is exact.
"""

from __future__ import annotations

import datetime
from pathlib import Path

import numpy as np
import yaml

from dobjax.params import GAIN_SHAPES, Gains, check_gains, paper_gains
from tuning.io import read_yaml, write_atomic

KEYS = tuple(GAIN_SHAPES) + ("provenance",)
# Each scalar gain by the name the docs and tables give it, {name: (field, index; None: a scalar
# field)}: k1…k6, l2, l4, l6 (eqs 49, 65, 80), the DOB's L_d1…L_d6 (x, y, roll, pitch, z, yaw), ε,
# the actuator lead lead1…lead4 (thrust, roll, pitch, yaw moment; docs/lead.md), eq (56)'s cross
# weight (docs/cross.md), the lead on the DOB's estimate: τ per channel dlead1…dlead6,
# dlead_w, dlead_clip (docs/dhat_lead.md), and the rotor limits' weight in the DOB's input per
# wrench channel dob_sat1…dob_sat4 (docs/dob_sat.md), yaw_yield (docs/yaw_yield.md) and rho_w
# (docs/effectiveness.md).
SCALAR_GAINS = ({f"k{i + 1}": ("k", i) for i in range(6)}
                | {f"l{2 * i + 2}": ("l", i) for i in range(3)}
                | {f"Ld{i + 1}": ("Ld", i) for i in range(6)}
                | {name: (name, None) for name in ("eps", "cross")}
                | {f"lead{i + 1}": ("lead", i) for i in range(4)}
                | {f"dlead{i + 1}": ("dlead", i) for i in range(6)}
                | {name: (name, None) for name in ("dlead_w", "dlead_clip")}
                | {f"dob_sat{i + 1}": ("dob_sat", i) for i in range(4)}
                | {name: (name, None) for name in ("yaw_yield", "rho_w")})
BROADCAST = ("lead", "dob_sat")  # a file may give one value for every channel of these


class GainsError(ValueError):
    """A malformed gains file; the message is one line naming the file and the field."""


def _plain(x):
    """Arrays and numpy scalars → nested lists of Python floats (YAML-safe)."""
    if isinstance(x, dict):
        return {str(k): _plain(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_plain(v) for v in x]
    if isinstance(x, (np.ndarray, np.generic)) or hasattr(x, "__array__"):
        arr = np.asarray(x)
        return arr.tolist() if arr.ndim else arr.item()
    return x


def gains_dict(gains: Gains) -> dict:
    return {name: _plain(np.asarray(getattr(gains, name), dtype=float)) for name in GAIN_SHAPES}


def with_gain(gains: Gains, name: str, value: float) -> Gains:
    """`gains` with the scalar gain `name` (a key of SCALAR_GAINS) set to `value`."""
    field, index = SCALAR_GAINS[name]
    if index is None:
        return gains._replace(**{field: float(value)})
    v = np.array(getattr(gains, field), dtype=float)
    v[index] = value
    return gains._replace(**{field: v})


def save_gains(path, gains: Gains, provenance: dict | None = None) -> None:
    """Write gains (and a provenance block) to YAML, atomically."""
    from dobjax import __version__

    check_gains(gains)
    prov = {"date": datetime.datetime.now(datetime.UTC).isoformat(timespec="seconds"),
            "version": __version__}
    prov.update(provenance or {})
    doc = gains_dict(gains) | {"provenance": _plain(prov)}
    write_atomic(path, yaml.safe_dump(doc, sort_keys=False, default_flow_style=None, width=100))


def load_gains(path) -> Gains:
    """Read and validate a gains YAML file; raise GainsError (one line) naming the field."""
    path = Path(path)
    doc = read_yaml(path, GainsError)
    if not isinstance(doc, dict):
        raise GainsError(f"{path}: expected a mapping of gains, got {type(doc).__name__}")
    unknown = sorted(set(doc) - set(KEYS))
    if unknown:
        raise GainsError(f"{path}: unknown key {unknown[0]!r} (allowed: {', '.join(KEYS)})")
    fields = {}
    for name, shape in GAIN_SHAPES.items():
        if name not in doc and name in Gains._field_defaults:
            continue
        if name not in doc:
            raise GainsError(f"{path}: missing key {name!r}")
        try:
            arr = np.asarray(doc[name], dtype=float)
        except (TypeError, ValueError):
            raise GainsError(f"{path}: field {name!r} must be numbers of shape {shape}") from None
        if name in BROADCAST and arr.shape == ():
            arr = np.full(shape, float(arr))
        fields[name] = arr if shape else float(arr) if arr.shape == () else arr
    gains = Gains(**fields)
    try:
        check_gains(gains, where=str(path))
    except ValueError as exc:
        raise GainsError(str(exc)) from None
    return gains


def resolve_gains(spec: str, default: Gains | None = None) -> Gains:
    """'paper' → Table 4 (or the scenario's own `default`); anything else is a gains file path."""
    if spec == "paper":
        return default if default is not None else paper_gains()
    return load_gains(spec)
