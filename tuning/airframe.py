"""Airframe files: the Params of another quadrotor, validated like a gains file.

    # airframes/small_quad_1kg.yaml
    name: small quad, 1.0 kg, 0.15 m arms
    m: 1.0                       # [kg]
    I: [4.2e-3, 4.2e-3, 8.0e-3]  # [kg m²]
    thrust_max: 6.0              # per rotor [N]

Keys: `name` (free text) and the airframe's own Params fields (`FIELDS`: mass, inertia, arm,
rotor coefficients, thrust limit, drag coefficients and areas, rotor-lag pole, sensor noise);
the scenario keeps its wind, failure and set-point. Each value must be numbers of the field's
shape, finite, and positive (`noise_std` non-negative): anything else — or an unknown key — is an
`AirframeError` (a ValueError: the command lines exit 2) with one line naming the file and the
field. A file that gives `m` but not `thrust_max` gets m g / 2 per rotor (thrust-to-weight 2, as
the default airframe); four rotors at thrust_max must lift the vehicle.

`apply(params, path)` is the Params to fly, `provenance(path)` what a results file records.
"""

from __future__ import annotations

import hashlib
from pathlib import Path

import numpy as np

from dobjax.params import Params
from tuning.io import read_yaml

FIELDS = ("m", "I", "la", "b", "kd", "thrust_max", "Cd", "Ab", "lag_pole", "noise_std")
KEYS = ("name",) + FIELDS
NON_NEGATIVE = ("noise_std",)


class AirframeError(ValueError):
    """A malformed airframe file; the message is one line naming the file and the field."""


def load(path) -> dict:
    """{field: value} of an airframe file (floats, or float arrays of the field's shape)."""
    path = Path(path)
    doc = read_yaml(path, AirframeError)
    if not isinstance(doc, dict):
        raise AirframeError(f"{path}: expected a mapping of Params fields, got "
                            f"{type(doc).__name__}")
    for key in doc:
        if key not in KEYS:
            raise AirframeError(f"{path}: unknown key {key!r} (allowed: {', '.join(KEYS)})")
    if not isinstance(doc.get("name", ""), str):
        raise AirframeError(f"{path}: field 'name' must be text")
    out = {}
    for name in FIELDS:
        if name in doc:
            out[name] = _field(path, name, doc[name])
    if "m" in out and "thrust_max" not in out:
        out["thrust_max"] = out["m"] * Params().g / 2
    return out


def _field(path: Path, name: str, value):
    shape = np.shape(Params._field_defaults[name])
    try:
        if isinstance(value, bool) or value is None:
            raise TypeError
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise AirframeError(f"{path}: field {name!r} must be numbers of shape {shape}") from None
    if arr.shape != shape:
        raise AirframeError(f"{path}: field {name!r} must have shape {shape}, got {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise AirframeError(f"{path}: field {name!r} must be finite, got {arr.tolist()}")
    bad, sign = (arr < 0, "non-negative") if name in NON_NEGATIVE else (arr <= 0, "positive")
    if np.any(bad):
        raise AirframeError(f"{path}: field {name!r} must be {sign}, got {arr.tolist()}")
    return float(arr) if arr.ndim == 0 else arr


def apply(params: Params, path) -> Params:
    """`params` with the airframe of `path` in place; it must hover on four rotors."""
    out = params._replace(**load(path))
    m, g, tm = (float(np.asarray(v)) for v in (out.m, out.g, out.thrust_max))
    if not 4 * tm > m * g:
        raise AirframeError(f"{path}: field 'thrust_max' = {tm:g} N cannot hover {m:g} kg: "
                            f"4 thrust_max must exceed m g = {m * g:g} N")
    return out


def overrides(path) -> dict:
    """The airframe as scenario keywords (`dobjax.scenarios.get(name, **overrides(path))`),
    checked as `apply` checks it; {} for no file (None)."""
    if path is None:
        return {}
    apply(Params(), path)
    return load(path)


def provenance(path) -> dict:
    """What a results or gains file records of the airframe: path, sha256, name, the values
    and the thrust-to-weight ratio they give."""
    path = Path(path)
    fields = load(path)
    flown = Params()._replace(**fields)
    doc = read_yaml(path, AirframeError)
    return {"file": str(path), "sha256": hashlib.sha256(path.read_bytes()).hexdigest(),
            "name": doc.get("name", ""),
            "params": {k: np.asarray(v).tolist() for k, v in fields.items()},
            "thrust_to_weight": 4 * flown.thrust_max / (flown.m * flown.g)}
