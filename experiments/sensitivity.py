"""Which gain limits the tracking? One-at-a-time scaling of a gains set, flown on sweep flights.

    python -m experiments.sensitivity [--gains FILE] [--factor 1.5] [--seeds 16] [--horizon 50]
                                      [--only NAME,...] [--chain F1,F2,...] [--scenario3]
                                      [--lead L]

Around `--gains` (default the headline tuned gains), each variant multiplies one gain by
`--factor`: each k_i, l_i, L_d,i, ε, each channel's actuator lead ratio (docs/lead.md), the
cross weight (docs/cross.md), where the lead on d̂ is on (docs/dhat_lead.md) each channel's τ and
its ω and clip, and the natural frequency ω_n of each command filter H1…H6 (a = (ω_n², 2ζω_n)
scaled by (f², f): same damping), plus the three filters of the horizontal chain H2–H4 together.
Every variant flies the same `--seeds` flights of scenario 1 (the sweep's draws of the default
spec, `--horizon` s, sat law) and of scenario 2 (rotor lag 10–40 rad/s), through the sweep's
driver (`tuning.montecarlo.run`).
Printed, as ratios to the paper's gains on the same flights: scenario 1's late RMS position error
(mean, p99, horizontal part), the largest chattering ratio of U2…U4 in each scenario, and the
divergences. Writes `--out` (markdown).

`--only k5,Ld5` keeps the one-at-a-time variants of those gains (names as in the table).
`--chain F1,F2,…` flies, instead of the one-at-a-time variants, the H2–H4 chain scaled by each
factor: a line through the gains along the direction that buys scenario 1 the most. `--scenario3`
also flies scenario 3 (field conditions) and adds its divergences, late RMS error and chattering:
what the direction costs where the motors are limited and the sensors noisy. `--lead L` first sets
the actuator lead of `--gains` to L on all four channels (docs/lead.md): every variant then flies
behind that lead.

A local map, not an optimizer: it shows where the loop's bandwidth is bounded (a variant that
diverges or chatters marks a cliff) and which way a tuner has room to go.
"""

from __future__ import annotations

import argparse
import sys

import numpy as np

from dobjax import paper_gains, scenarios
from dobjax.params import Gains
from tuning import gate, montecarlo, training, uncertainty
from tuning.flight_metrics import CHATTER_COLS
from tuning.gains_io import SCALAR_GAINS, resolve_gains
from tuning.io import cli_errors, write_atomic

SETTLE = 10.0  # late window [s], as the sweep's


def scaled(g: Gains, field: str, index, f: float) -> Gains:
    """`g` with `field`[index] scaled by f; for the filters ("a", rows) each row's ω_n (a → (f² a₀,
    f a₁): same damping)."""
    if index is None:  # a scalar field (SCALAR_GAINS)
        return g._replace(**{field: getattr(g, field) * f})
    v = np.array(getattr(g, field), dtype=float)
    v[index] *= (f * f, f) if field == "a" else f
    return g._replace(**{field: v})


def variants(g: Gains, f: float) -> dict:
    """{name: gains}: the paper's (None: taken per scenario), `g`, and each one-gain change (a
    gain at 0, e.g. the lead τ of an off channel, has none; the d̂ lead's ω and clip only where
    some τ is on)."""
    lead_on = np.any(np.asarray(g.dlead) > 0)
    which = ([(name, field, i) for name, (field, i) in SCALAR_GAINS.items()
              if np.ravel(getattr(g, field))[i or 0] != 0
              and (lead_on or field not in ("dlead_w", "dlead_clip"))]
             + [(f"H{i + 1} w_n", "a", slice(i, i + 1)) for i in range(6)]
             + [("H2-H4 w_n", "a", slice(1, 4))])
    return {"paper": None, "as given": g} | {f"{n} x{f:g}": scaled(g, field, idx, f)
                                             for n, field, idx in which}


def chain(g: Gains, factors) -> dict:
    """{name: gains}: the paper's, `g`, and the H2–H4 chain of `g` scaled by each factor."""
    return {"paper": None, "as given": g} | {f"H2-H4 w_n x{f:g}": scaled(g, "a", slice(1, 4), f)
                                             for f in factors}


def fly(name: str, gains_sets: dict, seeds: int, horizon: float, seed: int = 0,
        vary=(), **overrides) -> dict:
    """{variant: per-flight metrics} of `seeds` sweep flights of scenario `name` (sat law), of
    the seed scheme's base seed `seed` (the sweep's: 0); `vary` changes the default spec as the
    sweep's `--vary` does (e.g. ["lam=uniform:1,1"]), `overrides` go to the scenario (e.g.
    control_delay=0)."""
    cfg, nominal, paper = scenarios.get(name, horizon=horizon, disc="sat", **overrides)
    entries = uncertainty.apply_overrides(uncertainty.load_spec(uncertainty.DEFAULT_SPEC), vary)
    spec, _ = uncertainty.active(entries, cfg)
    sets = {k: (paper if v is None else v) for k, v in gains_sets.items()}
    return montecarlo.run(cfg, nominal, sets, spec, seeds, seed=seed,
                          settle=training.late_window(cfg, SETTLE)).metrics


def _healthy(m: dict, col: str) -> np.ndarray:
    return np.asarray(m[col])[~np.asarray(m["diverged"], bool)]


def row(name: str, s1: dict, s2: dict, s3: dict | None = None) -> dict:
    """Ratios to the paper's gains (the "paper" entry) on the same flights; with `s3`, its
    divergences, and its late RMS error and largest chattering ratio on the flights neither gain
    set lost."""
    def rel(m, col, q):
        x = _healthy(m[name], col)
        return q(x) / q(_healthy(m["paper"], col)) if x.size else float("nan")

    p99 = lambda x: np.percentile(x, 99)  # noqa: E731
    out = dict(rms_mean=rel(s1, "rms_pos_m", np.mean), rms_p99=rel(s1, "rms_pos_m", p99),
               rms_xy=rel(s1, "rms_xy_m", np.mean),
               chatter_s1=max(rel(s1, c, np.mean) for c in CHATTER_COLS),
               chatter_s2=max(rel(s2, c, np.mean) for c in CHATTER_COLS),
               diverged=int(np.sum(s1[name]["diverged"]) + np.sum(s2[name]["diverged"])))
    if s3 is None:
        return out
    both = gate.kept(s3[name], s3["paper"])
    out["s3_diverged"] = int(np.sum(s3[name]["diverged"]))
    if not both.any():
        return out | dict(s3_rms=float("nan"), s3_chatter=float("nan"))

    def paired(col):  # mean over the flights neither lost, as a ratio to the paper's
        x, ref = (np.asarray(s3[k][col])[both].mean() for k in (name, "paper"))
        return x / ref

    return out | dict(s3_rms=paired("rms_pos_m"), s3_chatter=max(map(paired, CHATTER_COLS)))


def table(rows: dict, s3_paper: int | None = None) -> str:
    """Markdown; with `s3_paper` (the paper gains' scenario-3 divergences) three scenario-3
    columns."""
    s3 = s3_paper is not None
    head = ("| variant | late RMS mean | late RMS p99 | horizontal RMS | chatter s1 | chatter s2 "
            "| diverged s1 + s2 |" + (f" s3 diverged (paper {s3_paper}) | s3 late RMS mean | "
                                      "s3 chatter |" if s3 else ""))
    out = [head, "|---" * (head.count("|") - 1) + "|"]
    out += [f"| {k} | {r['rms_mean']:.3f} | {r['rms_p99']:.3f} | {r['rms_xy']:.3f} | "
            f"{r['chatter_s1']:.2f} | {r['chatter_s2']:.2f} | {r['diverged']} |"
            + (f" {r['s3_diverged']} | {r['s3_rms']:.3f} | {r['s3_chatter']:.2f} |"
               if s3 else "")
            for k, r in rows.items()]
    return "\n".join(out)


def _factors(text: str) -> list[float]:
    try:
        return [float(f) for f in text.split(",")]
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a comma-separated list of numbers: {text!r}")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m experiments.sensitivity",
                                 description=__doc__.splitlines()[0],
                                 formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    ap.add_argument("--gains", default="results/tuning/tuned_gains.yaml",
                    help="'paper' or a gains YAML file")
    ap.add_argument("--factor", type=float, default=1.5, help="scale of each variant")
    ap.add_argument("--seeds", type=int, default=16, help="flights per scenario")
    ap.add_argument("--horizon", type=float, default=50.0, help="flight length [s]")
    ap.add_argument("--only", type=lambda t: t.split(","), default=None, metavar="NAME,...",
                    help="keep only these one-at-a-time variants (e.g. k5,Ld5,H2-H4 w_n)")
    ap.add_argument("--chain", type=_factors, default=None, metavar="F1,F2,...",
                    help="fly the H2-H4 chain scaled by each factor instead of one-at-a-time")
    ap.add_argument("--scenario3", action="store_true", help="also fly scenario 3")
    ap.add_argument("--lead", type=float, default=None,
                    help="set the actuator lead ratio of --gains (docs/lead.md) before the "
                         "variants are made; the paper's gains keep theirs (1)")
    ap.add_argument("--out", default="results/sensitivity.md", help="markdown table")
    args = ap.parse_args(argv)
    factors = [args.factor] + (args.chain or []) + ([] if args.lead is None else [args.lead])
    if not all(f > 0 and np.isfinite(f) for f in factors) or args.seeds < 1:
        raise ValueError("--factor, --chain and --lead must be positive and finite, --seeds at "
                         "least 1")
    gains = resolve_gains(args.gains, paper_gains())
    gains = gains if args.lead is None else gains._replace(lead=np.full(4, args.lead))
    sets = chain(gains, args.chain) if args.chain else variants(gains, args.factor)
    if args.only:
        if args.chain:
            raise ValueError("--only picks one-at-a-time variants; --chain has none")
        keep = {f"{n} x{args.factor:g}" for n in args.only}
        if missing := keep - set(sets):
            names = ", ".join(k.rsplit(" x", 1)[0] for k in list(sets)[2:])
            raise ValueError(f"--only: no variant {sorted(missing)[0]!r} (names: {names})")
        sets = {k: v for k, v in sets.items() if k in ("paper", "as given") or k in keep}
    m1 = fly("scenario1", sets, args.seeds, args.horizon)
    m2 = fly("scenario2", sets, args.seeds, args.horizon)
    m3 = fly("scenario3", sets, args.seeds, args.horizon) if args.scenario3 else None
    command = " ".join(["python -m experiments.sensitivity", *(sys.argv[1:] if argv is None
                                                                else argv)])
    text = (f"`{command}`\n\nAround {args.gains}; ratios to the paper's gains on the same "
            f"{args.seeds} flights per scenario ({args.horizon:g} s, sat law).\n\n"
            + table({k: row(k, m1, m2, m3) for k in sets if k != "paper"},
                    None if m3 is None else int(np.sum(m3["paper"]["diverged"]))) + "\n")
    write_atomic(args.out, text)
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(cli_errors(main))
