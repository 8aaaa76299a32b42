"""Issue 9's targets across the design space: a grid of gain sets, each judged as the gate judges.

    python -m experiments.frontier [--gains FILE] [--chain 1,1.15,1.3,1.45,1.6] [--lead 1,1.5]
                                   [--cross 1,0.5] [--seeds 128] [--horizon 50]
                                   [--out results/frontier]

Each set is `--gains` (default the headline tuned gains) with its H2–H4 chain scaled by F (each
filter's ω_n, same damping: `sensitivity.scaled`), its actuator lead (docs/lead.md) by L and its
weight of eq (56)'s cross term (docs/cross.md) by c: every F × L × c, so that `--chain 1 --lead 1
--cross 1` flies the file's gains as they are. (Before 2026-12-24 L and c replaced the file's own
values; the two agree for gains with lead and cross weight 1, such as the Adam run's.) The paper's
gains and every set fly the same `--seeds` flights of scenarios 1, 2 and 3 (the sweep's draws of the
default spec, sat law, through `tuning.montecarlo.run`). Each set is then judged in each scenario by
the validation gate's own checks at the tuner's default limits (`tuning.gate.checks`: divergence,
tilt, chattering, saturation, bound conditions), and by the issue's targets beside them: late RMS
position error in scenario 1, mean and p99, ≤ 0.5× the paper's; p95 of the max tilt ≤ 1.2× the
paper's in scenarios 1 and 3 (the issue's two sweeps), over the flights neither gain set lost.

Writes OUT/frontier.md (one row per set: its figures and every check it fails) and
OUT/frontier.png (scenario 1's late RMS p99 ratio against scenario 3's divergences as a ratio to
the paper's; filled: every gate check passes). A set in the lower-left box meets the tracking
target without losing more scenario-3 flights than the paper's gains.
"""

from __future__ import annotations

import argparse
import itertools
import sys
from pathlib import Path

import numpy as np

from dobjax import paper_gains, scenarios
from dobjax.params import Gains
from experiments.sensitivity import _factors, fly, scaled
from tuning import gate
from tuning.cost import CostConfig
from tuning.gains_io import resolve_gains
from tuning.io import cli_errors, write_atomic

SCENARIOS = ("scenario1", "scenario2", "scenario3")
TRACKING = 0.5  # late RMS mean and p99 in scenario 1, × the paper's (issue 9)
TILT_P95 = 1.2  # p95 of the max tilt, × the paper's, in the sweeps of scenarios 1 and 3 (issue 9)


def grid(g: Gains, chain, leads, crosses) -> dict:
    """{name: gains}: `g` with the H2–H4 chain × F, its lead × L and its cross weight × c, every
    combination."""
    return {f"chain x{f:g}, L x{L:g}, c x{c:g}":
            scaled(g, "a", slice(1, 4), f)._replace(lead=float(L) * g.lead,
                                                    cross=float(c) * g.cross)
            for f, L, c in itertools.product(chain, leads, crosses)}


def judge(name: str, m: dict, cfgs: dict, limits: CostConfig = CostConfig()) -> dict:
    """Set `name` against "paper", from {scenario: {set: per-flight metrics}} and {scenario:
    Config}: per scenario its figures (over the flights neither set lost), the gate's failed
    checks (`gate`) and the failed targets of issue 9 (`targets`)."""
    out, gate_fails, target_fails = {}, [], []
    for s, ms in m.items():
        mp, mt = ms["paper"], ms[name]
        pair = gate.paired(mp, mt, np.degrees(limits.max_tilt))
        report = {gate.GATED_LAW: {"paper": gate.figures(mp), "tuned": gate.figures(mt),
                                   "paired": pair}}
        gate_fails += [f"{s} {check}" for check, ok, _ in
                       gate.checks(report, cfgs[s], limits.max_chatter,
                                   limits.max_saturation) if not ok]
        if not pair["flights"]:
            continue
        both = gate.kept(mp, mt)

        def ratio(col, q):
            return float(q(np.asarray(mt[col])[both]) / q(np.asarray(mp[col])[both]))

        pp, pt = pair["paper"], pair["tuned"]
        out[s] = dict(lost=int(np.sum(mt["diverged"])), paper_lost=int(np.sum(mp["diverged"])),
                      rms_mean=ratio("rms_pos_m", np.mean),
                      rms_p99=ratio("rms_pos_m", lambda x: np.percentile(x, 99)),
                      tilt_p95=ratio("max_tilt_deg", lambda x: np.percentile(x, 95)),
                      chatter=[a / b for a, b in zip(pt["chatter"], pp["chatter"])],
                      sat=(pt["sat_frac"], pp["sat_frac"]))
        if s != "scenario2" and not out[s]["tilt_p95"] <= TILT_P95:  # NaN fails too
            target_fails.append(f"{s} tilt p95")
    for q in ("rms_mean", "rms_p99"):
        if not out.get("scenario1", {q: np.nan})[q] <= TRACKING:
            target_fails.append(f"scenario1 {q.replace('rms_', 'late RMS ')}")
    return dict(scenarios=out, gate=gate_fails, targets=target_fails)


def _cells(r: dict) -> list[str]:
    s = r["scenarios"]
    s1, s3 = s.get("scenario1"), s.get("scenario3")
    return [f"{s1['rms_mean']:.3f} / {s1['rms_p99']:.3f}" if s1 else "-",
            f"{s3['lost']} ({s3['paper_lost']})" if s3 else "-",
            " / ".join(f"{max(s[n]['chatter']):.2f}" if n in s else "-" for n in SCENARIOS),
            " / ".join(f"{c:.2f}" for c in s3["chatter"]) if s3 else "-",
            f"{s3['sat'][0]:.3f} ({s3['sat'][1]:.3f})" if s3 else "-",
            ", ".join(r["gate"]) or "none", ", ".join(r["targets"]) or "none"]


def table(rows: dict) -> str:
    """Markdown: one row per judged set."""
    head = ("| set | s1 late RMS mean / p99 | s3 lost (paper) | chattering s1 / s2 / s3 (largest "
            "of U2–U4) | s3 chattering U2 / U3 / U4 | s3 saturated time (paper) "
            "| gate checks failed | targets missed |")
    return "\n".join([head, "|---" * (head.count("|") - 1) + "|"]
                     + [f"| {k} | " + " | ".join(_cells(r)) + " |" for k, r in rows.items()])


def figure(rows: dict) -> bytes:
    """PNG: scenario 1's late RMS p99 ratio against scenario 3's lost flights / the paper's; one
    colour per (lead, cross) family, each point labelled with its chain factor, filled where every
    gate check passes."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from tuning.sweep_figures import _png

    fig, ax = plt.subplots(figsize=(7.5, 5))
    ax.fill_between([0, TRACKING], 0, 1, color="tab:green", alpha=0.12, label="the target")
    colours = {}
    for k, r in rows.items():
        s1, s3 = r["scenarios"].get("scenario1"), r["scenarios"].get("scenario3")
        if s1 is None or s3 is None:
            continue
        chain, family = k.split(", ", 1)
        if family not in colours:
            colours[family] = f"C{len(colours)}"
            ax.plot([], [], "s", color=colours[family], label=family)  # the legend's swatch
        xy = (s1["rms_p99"], s3["lost"] / max(s3["paper_lost"], 1))
        ax.plot(*xy, "o", ms=8, color=colours[family], mfc="none" if r["gate"] else None)
        offset = [(5, 4), (5, -10), (-30, 4), (-30, -10)][list(colours).index(family) % 4]
        ax.annotate(chain.removeprefix("chain "), xy, textcoords="offset points", xytext=offset,
                    fontsize=7, color=colours[family])  # one corner per family: labels apart
    ax.axvline(TRACKING, color="k", ls="--", lw=1)
    ax.axhline(1.0, color="k", ls="--", lw=1)
    ax.set_xlabel("scenario 1: late RMS position error p99, × the paper's")
    ax.set_ylabel("scenario 3: flights lost, × the paper's")
    ax.set_title("filled: every gate check passes (divergence, tilt, chattering, saturation, "
                 "bounds)", fontsize=9)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    return _png(fig)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m experiments.frontier",
                                 description=__doc__.splitlines()[0],
                                 formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    ap.add_argument("--gains", default="results/tuning/tuned_gains.yaml",
                    help="'paper' or a gains YAML file")
    ap.add_argument("--chain", type=_factors, default=[1, 1.15, 1.3, 1.45, 1.6],
                    metavar="F1,F2,...", help="factors of the H2-H4 filters' natural frequency")
    ap.add_argument("--lead", type=_factors, default=[1, 1.5], metavar="L1,...",
                    help="factors of the gains' actuator lead (docs/lead.md)")
    ap.add_argument("--cross", type=_factors, default=[1, 0.5], metavar="C1,...",
                    help="factors of the gains' weight of eq (56)'s cross term (docs/cross.md)")
    ap.add_argument("--seeds", type=int, default=128, help="flights per scenario")
    ap.add_argument("--horizon", type=float, default=50.0, help="flight length [s]")
    ap.add_argument("--out", default="results/frontier", help="folder")
    args = ap.parse_args(argv)
    if (not all(f > 0 and np.isfinite(f) for f in args.chain + args.lead)
            or not all(c >= 0 and np.isfinite(c) for c in args.cross) or args.seeds < 1):
        raise ValueError("--chain and --lead must be positive, --cross non-negative, all finite; "
                         "--seeds at least 1")
    sets = {"paper": None} | grid(resolve_gains(args.gains, paper_gains()), args.chain,
                                  args.lead, args.cross)
    m = {s: fly(s, sets, args.seeds, args.horizon) for s in SCENARIOS}
    cfgs = {s: scenarios.get(s, horizon=args.horizon, disc="sat")[0] for s in SCENARIOS}
    rows = {k: judge(k, m, cfgs) for k in sets if k != "paper"}
    command = " ".join(["python -m experiments.frontier", *(sys.argv[1:] if argv is None
                                                             else argv)])
    text = (f"`{command}`\n\nAround {args.gains}: {args.seeds} flights per scenario "
            f"({args.horizon:g} s, sat law), ratios to the paper's gains on the same flights "
            "(scenarios 2 and 3: on those neither set lost).\n\n" + table(rows) + "\n")
    out = Path(args.out)
    write_atomic(out / "frontier.md", text)
    write_atomic(out / "frontier.png", figure(rows))
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(cli_errors(main))
