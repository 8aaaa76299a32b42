"""A gain set on the segment between two others, in the log space the target search moves in.

    python -m experiments.blend A.yaml B.yaml --t 0.25 [--set Ld6=4 ...] [--chain F] --out FILE

Every tuned gain g (k, l, L_d, ε, the command filters, the actuator lead and eq (56)'s cross
weight) becomes exp((1 − t) · log g_A + t · log g_B): A at t = 0, B at t = 1, the geometric mean
at t = ½. A gain that a file leaves out is the paper's (lead and cross weight 1). The lead on
d̂ (docs/dhat_lead.md), whose τ may be 0, the rotor limits' weight in the DOB's input
(docs/dob_sat.md), the yaw moment's yield (docs/yaw_yield.md) and the thrust's effectiveness
estimate (docs/effectiveness.md) are not blended: they are A's. `--set NAME=VALUE` then sets
one scalar gain by its name (k1…k6, l2, l4, l6, Ld1…Ld6, eps, the actuator lead per channel
lead1…lead4 (thrust, roll, pitch, yaw moment), cross, the lead on d̂: dlead1…dlead6, dlead_w,
dlead_clip, dob_sat1…dob_sat4, yaw_yield and rho_w). `--chain F`
then scales the natural frequency of the horizontal chain's command filters H2–H4 by F, damping kept
(`experiments.sensitivity.scaled`, as its `--chain`). FILE's provenance names A, B, t and the
settings; judge it as any other gains file (the gate's one-step run, the sweeps).
"""

from __future__ import annotations

import argparse
import math
import sys

from dobjax.params import NON_NEGATIVE, Gains
from experiments.sensitivity import scaled
from experiments.target_search import to_gains, to_x
from tuning.gains_io import SCALAR_GAINS, resolve_gains, save_gains, with_gain
from tuning.io import cli_errors


def blend(a: Gains, b: Gains, t: float) -> Gains:
    """exp((1 − t) log a + t log b), gain by gain."""
    return to_gains((1.0 - t) * to_x(a) + t * to_x(b), a)


def setting(text: str) -> tuple[str, float]:
    """'NAME=VALUE' → (NAME, VALUE): a scalar gain's name and a finite value, positive (0 allowed
    where the gain may be 0: l, cross, the d̂ lead's τ; `NON_NEGATIVE`)."""
    name, _, value = text.partition("=")
    if name not in SCALAR_GAINS:
        raise ValueError(f"--set {text!r}: expected NAME=VALUE, NAME one of "
                         f"{', '.join(SCALAR_GAINS)}")
    try:
        v = float(value)
    except ValueError:
        v = math.nan
    zero_ok = SCALAR_GAINS[name][0] in NON_NEGATIVE
    if not (math.isfinite(v) and (v > 0 or zero_ok and v == 0)):
        raise ValueError(f"--set {text!r}: the value must be a "
                         f"{'non-negative' if zero_ok else 'positive'} number")
    return name, v


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m experiments.blend",
                                 description=__doc__.splitlines()[0])
    ap.add_argument("a", help="the gains at t = 0: 'paper' or a gains YAML file")
    ap.add_argument("b", help="the gains at t = 1: 'paper' or a gains YAML file")
    ap.add_argument("--t", type=float, required=True, help="where on the segment, in [0, 1]")
    ap.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                    help="then set this gain (e.g. Ld6=4; repeatable)")
    ap.add_argument("--chain", type=float, default=1.0, metavar="F",
                    help="then scale the H2-H4 command filters' natural frequency by F")
    ap.add_argument("--out", required=True, help="gains YAML to write")
    args = ap.parse_args(argv)
    if not 0.0 <= args.t <= 1.0:
        raise ValueError(f"--t must lie in [0, 1], got {args.t}")
    if not (math.isfinite(args.chain) and args.chain > 0):
        raise ValueError(f"--chain must be a positive number, got {args.chain}")
    settings = dict(map(setting, args.set))
    g = blend(resolve_gains(args.a), resolve_gains(args.b), args.t)
    for name, value in settings.items():
        g = with_gain(g, name, value)
    g = scaled(g, "a", slice(1, 4), args.chain)
    save_gains(args.out, g, dict(command="python -m experiments.blend " + " ".join(
        sys.argv[1:] if argv is None else argv), a=args.a, b=args.b, t=args.t,
        set=settings, chain=args.chain))
    print(f"wrote {args.out}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(cli_errors(main))
