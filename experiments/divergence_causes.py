"""Why do scenario-3 flights diverge? A sweep's divergences split by the failed rotor's authority.

    python -m experiments.divergence_causes [--flights results/sweep_scenario3/flights.csv]
                                            [--out results/sweep_scenario3/divergence_causes.md]
                                            [--room 1.2] [--spin 10] [--against B.csv]

After the failure (eq 17) the front rotor of the '+' quad gives at most λ T_max. Hovering without
spinning needs the pitch moment la (T1 − T3) = 0 and the yaw moment ∝ T1 − T2 + T3 − T4 = 0, so
T1 = T3 and T1 + T3 = T2 + T4: with T1 + … + T4 = m g, every rotor carries m g / 4. The flight
can hold its attitude and heading only if the authority

    ρ = λ T_max / (m g / 4) ≥ 1,

whatever the gains (wind and drag only add to what is needed). A sweep's flights.csv holds the
drawn m, λ and T_max of each flight; this bins its divergences by ρ for every gains set flown and,
among the flights with room to spare (ρ ≥ `--room`), by the sensor-noise scale, and then by the
rotor-lag pole and the noise scale together: the rotor lag is unmodeled (the controller's model,
eq 26, has none), and a slow one with noisy sensors is where flights with room to spare are lost.
Last, the flights kept whose heading was let go (RMS heading error past `--spin` degrees), by ρ:
with ρ < 1 a flight can be kept only by letting the yaw moment go (docs/yaw_yield.md), and the
airframe then turns. With `--against` another sweep of the same flights, each file's last gains
set (its tuned gains) is counted against the other's, flight by flight: kept with the heading held,
kept with it let go, or lost.
"""

from __future__ import annotations

import argparse
import sys

import numpy as np

from dobjax.params import Params
from tuning.io import cli_errors, write_atomic
from tuning.sweep_io import read_flights

RHO_EDGES = (0.0, 1.0, 1.1, 1.2, 1.4, np.inf)
NOISE_EDGES = (0.5, 1.0, 1.5, 2.0)
LAG_EDGES = (0.0, 15.0, 20.0, 30.0, np.inf)  # rotor-lag pole [rad/s]; the default spec: 10–40


def authority(draws: dict, g: float = Params().g) -> np.ndarray:
    """ρ = λ T_max / (m g / 4) per flight: ≥ 1 is needed to hover with the failed rotor."""
    return draws["lam"] * draws["thrust_max"] / (draws["m"] * g / 4.0)


def binned(diverged: np.ndarray, x: np.ndarray, edges) -> list[tuple[int, int]]:
    """(diverged, flights) in each bin [edges[i], edges[i+1]) of x; the last bin includes its end."""
    out = []
    for i, (lo, hi) in enumerate(zip(edges[:-1], edges[1:])):
        last = i == len(edges) - 2
        s = (x >= lo) & ((x <= hi) if last else (x < hi))
        out.append((int(diverged[s].sum()), int(s.sum())))
    return out


def _labels(edges) -> list[str]:
    """Bin names as `binned` counts them: half-open, the last closed (or unbounded)."""
    out = [f"[{lo:g}, {hi:g})" for lo, hi in zip(edges[:-2], edges[1:-1])]
    lo, hi = edges[-2], edges[-1]
    return out + [f"[{lo:g}, {hi:g}]" if np.isfinite(hi) else f"≥ {lo:g}"]


def table(result, room: float) -> str:
    draws = result.draws
    for need in ("m", "lam", "thrust_max", "noise_scale", "lag_pole"):
        if need not in draws:
            raise ValueError(f"flights.csv has no {need!r} column: fly a scenario with motor "
                             "limits, sensor noise and the failure (scenario3)")
    rho = authority(draws)
    spare = rho >= room
    head = ("| gains | diverged | " + " | ".join(f"ρ {b}" for b in _labels(RHO_EDGES)) + " | "
            + " | ".join(f"ρ ≥ {room:g}, noise × {b}" for b in _labels(NOISE_EDGES)) + " |")
    rows = []
    for label, m in result.metrics.items():
        d = np.asarray(m["diverged"], bool)
        cells = [f"{k} / {n}" for k, n in binned(d, rho, RHO_EDGES)]
        cells += [f"{k / n:.1%}" if n else "–"
                  for k, n in binned(d[spare], draws["noise_scale"][spare], NOISE_EDGES)]
        rows.append(f"| {label} | {d.sum()} / {d.size} | " + " | ".join(cells) + " |")
    return "\n".join([head, "|---" * (head.count("|") - 1) + "|", *rows])


def lag_table(result, room: float) -> str:
    """Flights with ρ ≥ room: diverged / flights (rate) by rotor-lag pole (rows) and noise scale."""
    draws = result.draws
    spare = authority(draws) >= room
    lag, noise = draws["lag_pole"][spare], draws["noise_scale"][spare]
    head = ("| gains | lag pole [rad/s] | "
            + " | ".join(f"noise × {b}" for b in _labels(NOISE_EDGES)) + " |")
    rows = []
    for label, m in result.metrics.items():
        d = np.asarray(m["diverged"], bool)[spare]
        for lo, hi, b in zip(LAG_EDGES[:-1], LAG_EDGES[1:], _labels(LAG_EDGES)):
            s = (lag >= lo) & (lag < hi)
            cells = [f"{k} / {n} ({k / n:.0%})" if n else "–"
                     for k, n in binned(d[s], noise[s], NOISE_EDGES)]
            rows.append(f"| {label} | {b} | " + " | ".join(cells) + " |")
    return "\n".join([head, "|---" * (head.count("|") - 1) + "|", *rows])


def spin_table(result, spin_deg: float) -> str:
    """Flights kept whose late RMS heading error passes spin_deg, over the flights kept, by ρ."""
    rho = authority(result.draws)
    head = "| gains | " + " | ".join(f"ρ {b}" for b in _labels(RHO_EDGES)) + " |"
    rows = []
    for label, m in result.metrics.items():
        o = outcome(m, spin_deg)
        kept = o < 2
        cells = [f"{k} / {n}" for k, n in binned(o[kept] == 1, rho[kept], RHO_EDGES)]
        rows.append(f"| {label} | " + " | ".join(cells) + " |")
    return "\n".join([head, "|---" * (head.count("|") - 1) + "|", *rows])


def outcome(m: dict, spin_deg: float) -> np.ndarray:
    """Per flight: 0 kept with the heading held, 1 kept with it let go (past spin_deg), 2 lost."""
    lost = np.asarray(m["diverged"], bool)
    return np.where(lost, 2, (np.asarray(m["rms_psi_deg"]) > spin_deg).astype(int))


def against_table(a, b, spin_deg: float) -> str:
    """Flights by the outcome of a's last gains set (rows) and b's (columns): the same flights."""
    for need in ("m", "lam", "thrust_max"):
        if not np.array_equal(a.draws[need], b.draws[need]):
            raise ValueError(f"--against: the two sweeps did not fly the same flights ({need})")
    ma, mb = (list(r.metrics.values())[-1] for r in (a, b))
    oa, ob = outcome(ma, spin_deg), outcome(mb, spin_deg)
    names = ("kept, heading held", f"kept, heading past {spin_deg:g}°", "lost")
    head = "| these flights (rows) against B (columns) | " + " | ".join(names) + " |"
    rows = [f"| {name} | " + " | ".join(str(int(np.sum((oa == i) & (ob == j)))) for j in range(3))
            + " |" for i, name in enumerate(names)]
    return "\n".join([head, "|---" * 4 + "|", *rows])


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m experiments.divergence_causes",
                                 description=__doc__.splitlines()[0],
                                 formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    ap.add_argument("--flights", default="results/sweep_scenario3/flights.csv",
                    help="a sweep's flights.csv")
    ap.add_argument("--room", type=float, default=1.2,
                    help="flights with authority ρ at least this are split by noise scale")
    ap.add_argument("--spin", type=float, default=10.0,
                    help="a kept flight whose late RMS heading error passes this [deg] let its "
                         "heading go")
    ap.add_argument("--against", metavar="B.csv",
                    help="another sweep of the same flights: its tuned gains against these")
    ap.add_argument("--out", default="results/sweep_scenario3/divergence_causes.md")
    args = ap.parse_args(argv)
    result = read_flights(args.flights)
    cmd = f"--flights {args.flights}" + (f" --against {args.against}" if args.against else "")
    text = (f"`python -m experiments.divergence_causes {cmd}`\n\n"
            f"Divergences (diverged / flights) by the failed rotor's authority "
            f"ρ = λ T_max / (m g / 4), and the divergence rate of the flights with ρ ≥ "
            f"{args.room:g} by sensor-noise scale.\n\n" + table(result, args.room) + "\n\n"
            f"The flights with ρ ≥ {args.room:g} by rotor-lag pole and sensor-noise scale "
            f"(diverged / flights):\n\n" + lag_table(result, args.room) + "\n\n"
            f"The flights kept whose late RMS heading error passes {args.spin:g}° (those / "
            f"flights kept), by ρ:\n\n" + spin_table(result, args.spin) + "\n")
    if args.against:
        text += (f"\nFlight by flight against {args.against} (its last gains set: columns):\n\n"
                 + against_table(result, read_flights(args.against), args.spin) + "\n")
    write_atomic(args.out, text)
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(cli_errors(main))
