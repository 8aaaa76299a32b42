"""The validation gate: tuned gains are written only if they fly at least as safely as the paper's.

After tuning, the paper's and the tuned gains fly the same fresh validation flights (flights
0 … N−1 of the sweep's seed scheme, `tuning.training`) through the sweep's own driver
(`tuning.montecarlo.run`, one code path), with the law that flies (`sat`) and with the tuned law
(`tanh`). The gate reads the `sat` flights of every scenario:

- divergence: no more diverged flights than the paper's gains;
- tilt: the tuned gains tilt past max_tilt (max |φ|, |θ|) on no more of the flights both gain
  sets survive than the paper's gains, beyond chance: a one-sided exact sign test on the flights
  where only one of them does (`TILT_ALPHA`). The largest tilt of a set of flights is one
  flight's, and a limit on it gives the draw's verdict, not the gains' (docs/tuning.md);
- chattering: the mean total variation per second of each of U2, U3, U4 ≤ max_chatter × the
  paper's on the same flights (those neither gain set diverged on: `paired`);
- saturation (with motor limits): the mean saturated time ≤ the paper's + max_saturation (the
  same flights);
- bound conditions (49, 65, 80): hold on every healthy flight, where they apply
  (`tuning.cost.bounds_apply`: not with sensor noise; reported either way).
Tracking (late RMS p50/p95/p99) and the heading (RMS heading error p50/p95) are reported beside
them, not gated: the gate is about safety.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from tuning import cost, montecarlo
from tuning.flight_metrics import CHATTER_COLS, MARGIN_COLS
from tuning.stats import describe, sign_test, wilson_interval

LAWS = ("sat", "tanh")
GATED_LAW = "sat"
TILT_ALPHA = 0.05  # the tilt check fails where more flights past max_tilt are this unlikely


def figures(m: dict) -> dict:
    """The gate's figures of one gains set from the per-flight metrics of `montecarlo.run`."""
    div = np.asarray(m["diverged"], bool)
    ok = ~div
    n, k = len(div), int(div.sum())

    def d(col):
        return describe(np.asarray(m[col])[ok]) or {}

    rms, tilt, sat, psi = d("rms_pos_m"), d("max_tilt_deg"), d("sat_frac"), d("rms_psi_deg")
    margins = np.stack([np.asarray(m[c]) for c in MARGIN_COLS], axis=1)[ok]
    return dict(
        flights=n, diverged=k, divergence_ci95=list(wilson_interval(k, n)),
        rms_late_mm={q: 1e3 * rms[q] for q in ("mean", "p50", "p95", "p99")} if rms else None,
        tilt_deg=dict(p95=tilt["p95"], max=tilt["max"]) if tilt else None,
        heading_deg=dict(p50=psi["p50"], p95=psi["p95"]) if psi else None,
        chatter=[d(c).get("mean") for c in CHATTER_COLS],
        sat_frac=dict(mean=sat["mean"], max=sat["max"]) if sat else None,
        margin_min=[float(x) for x in margins.min(axis=0)] if ok.any() else None,
        bounds_hold=float(np.mean(np.all(margins > 0, axis=1))) if ok.any() else None,
    )


def kept(*ms: dict) -> np.ndarray:
    """The flights that none of these per-flight metrics (gain sets on the same flights) lost."""
    return ~np.any([np.asarray(m["diverged"], bool) for m in ms], axis=0)


def paired(mp: dict, mt: dict, max_tilt_deg: float) -> dict:
    """Mean chattering (U2…U4), saturated time and largest tilt of both gain sets over the
    flights that neither diverged on: what the checks compare (a flight only the tuned gains
    survive is flown at the edge and would count against them); and `tilted`, how many of those
    flights each set tilts past max_tilt_deg, alone and in all."""
    both = kept(mp, mt)

    def over(m, col, reduce):
        return float(reduce(np.asarray(m[col])[both])) if both.any() else None

    past = {who: np.asarray(m["max_tilt_deg"])[both] > max_tilt_deg
            for who, m in (("paper", mp), ("tuned", mt))}
    return dict(flights=int(both.sum()),
                **{who: dict(chatter=[over(m, c, np.mean) for c in CHATTER_COLS],
                             sat_frac=over(m, "sat_frac", np.mean),
                             max_tilt_deg=over(m, "max_tilt_deg", np.max))
                   for who, m in (("paper", mp), ("tuned", mt))},
                tilted=dict(limit_deg=float(max_tilt_deg),
                            paper=int(past["paper"].sum()), tuned=int(past["tuned"].sum()),
                            only_paper=int((past["paper"] & ~past["tuned"]).sum()),
                            only_tuned=int((past["tuned"] & ~past["paper"]).sum())))


def tilt_chance(tilted: dict) -> float:
    """The chance of the tuned gains' flights past the tilt limit (`paired`'s `tilted`) were
    they no more likely than the paper's to tilt past it: the sign test's p-value."""
    return sign_test(tilted["only_tuned"], tilted["only_paper"])


def fly(cfg, nominal, spec, paper, tuned, n: int, seed: int, settle: float, max_tilt_deg: float,
        progress=False):
    """{law: {"paper": figures, "tuned": figures, "paired": `paired`}} over flights 0 … n−1."""
    out = {}
    for law in LAWS:
        res = montecarlo.run(dataclasses.replace(cfg, disc=law), nominal,
                             {"paper": paper, "tuned": tuned}, spec, n, seed=seed, settle=settle,
                             progress=progress)
        m = res.metrics
        out[law] = {k: figures(v) for k, v in m.items()} | {
            "paired": paired(m["paper"], m["tuned"], max_tilt_deg)}
    return out


def checks(report: dict, cfg, max_chatter: float,
           max_saturation: float) -> list[tuple[str, bool, str]]:
    """(name, passed, detail) for every check of one scenario's `sat` flights (saturation where
    `cfg` has motor limits, the bound conditions where `cost.bounds_apply`); the tilt limit is
    the one `fly` counted the tilted flights at."""
    p, t = report[GATED_LAW]["paper"], report[GATED_LAW]["tuned"]
    if t["tilt_deg"] is None:  # every flight diverged
        return [("divergence", False, f"tuned {t['diverged']}/{t['flights']} diverged")]
    out = [("divergence", t["diverged"] <= p["diverged"],
            f"tuned {t['diverged']} vs paper {p['diverged']} of {t['flights']}")]
    pair = report[GATED_LAW]["paired"]
    if not pair["flights"]:
        return out + [("chattering", False, "no flight that both gain sets survive")]
    pp, pt, n = pair["paper"], pair["tuned"], pair["tilted"]
    chance = tilt_chance(n)
    out.append(("tilt", chance > TILT_ALPHA,
                f"{n['tuned']} flights past {n['limit_deg']:g} deg vs the paper's {n['paper']} "
                f"(only tuned {n['only_tuned']}, only paper {n['only_paper']}: sign test "
                f"p = {chance:.3g}, fails at <= {TILT_ALPHA:g}); largest "
                f"{pt['max_tilt_deg']:.2f} vs {pp['max_tilt_deg']:.2f} deg"))
    ratio = [a / b if b else math.inf for a, b in zip(pt["chatter"], pp["chatter"])]
    out.append(("chattering", max(ratio) <= max_chatter,
                "U2..U4 " + ", ".join(f"{r:.2f}x" for r in ratio) + f" the paper's, "
                f"limit {max_chatter:g}x"))
    if getattr(cfg, "actuator_limits", False):
        limit = pp["sat_frac"] + max_saturation
        out.append(("saturation", pt["sat_frac"] <= limit,
                    f"mean {pt['sat_frac']:.4f} vs paper {pp['sat_frac']:.4f} "
                    f"+ {max_saturation:g}"))
    if cost.bounds_apply(cfg):
        out.append(("bounds", t["bounds_hold"] == 1.0,
                    f"hold on {100 * t['bounds_hold']:.2f} % of flights"))
    return out


def _cell(f: dict, row: str) -> str:
    if row == "diverged":
        lo, hi = f["divergence_ci95"]
        return f"{f['diverged']}/{f['flights']} [{100 * lo:.2f}, {100 * hi:.2f}] %"
    if f["rms_late_mm"] is None:
        return "-"
    if row == "late RMS p50/p95/p99 [mm]":
        r = f["rms_late_mm"]
        return f"{r['p50']:.2f} / {r['p95']:.2f} / {r['p99']:.2f}"
    if row == "max tilt p95 / max [deg]":
        return f"{f['tilt_deg']['p95']:.1f} / {f['tilt_deg']['max']:.1f}"
    if row == "RMS heading p50/p95 [deg]":
        return f"{f['heading_deg']['p50']:.2f} / {f['heading_deg']['p95']:.2f}"
    if row == "chattering U2/U3/U4 [N m/s]":
        return " / ".join(f"{c:.3g}" for c in f["chatter"])
    if row == "min margin l2/l4/l6":
        return " / ".join(f"{c:.3g}" for c in f["margin_min"])
    if row == "bounds hold [%]":
        return f"{100 * f['bounds_hold']:.1f}"
    return f"{f['sat_frac']['mean']:.4f} / {f['sat_frac']['max']:.4f}"  # saturation


ROWS = ("diverged", "late RMS p50/p95/p99 [mm]", "max tilt p95 / max [deg]",
        "RMS heading p50/p95 [deg]", "chattering U2/U3/U4 [N m/s]", "min margin l2/l4/l6",
        "bounds hold [%]", "saturated time mean / max")


def table(name: str, report: dict) -> str:
    """Side-by-side text table of one scenario: paper and tuned, with each law."""
    cols = [(law, who) for law in LAWS for who in ("paper", "tuned")]
    cells = [[_cell(report[law][who], row) for law, who in cols] for row in ROWS]
    heads = [f"{who} ({law})" for law, who in cols]
    w0 = max(len(r) for r in ROWS + (name,))
    ws = [max(len(h), *(len(c[i]) for c in cells)) for i, h in enumerate(heads)]
    lines = [f"{name:{w0}}  " + "  ".join(f"{h:{w}}" for h, w in zip(heads, ws))]
    lines.append("-" * len(lines[0]))
    lines += [f"{row:{w0}}  " + "  ".join(f"{c:{w}}" for c, w in zip(cs, ws))
              for row, cs in zip(ROWS, cells)]
    return "\n".join(lines)
