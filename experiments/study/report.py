"""The study's outputs: table.md, results.json and the held-out-cost figures."""

from __future__ import annotations

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from experiments import plotting
from experiments.study import budget
from experiments.study.runners import CMARun


def _style(r, i: int) -> dict:
    if isinstance(r, CMARun):
        return dict(color="tab:orange", lw=1.2, ls=("-", "--", ":", "-.")[i % 4], marker=".", ms=3)
    colors = {"adam": "tab:blue", "lbfgs": "tab:green", "lm": "tab:purple"}
    color = "tab:cyan" if getattr(r, "draw", None) else colors.get(getattr(r, "kind", ""),
                                                                   "tab:gray")
    return dict(color=color, lw=2.0, marker="o", ms=3)


def plot(parts: dict, path, title: str) -> None:
    """Held-out cost vs flight-seconds (left) and vs optimiser wall time (right), a row per size."""
    fig = Figure(figsize=(12, 4.2 * len(parts)), layout="constrained", dpi=110)
    FigureCanvasAgg(fig)
    axes = np.atleast_2d(fig.subplots(len(parts), 2, squeeze=False))
    for row, (label, part) in zip(axes, parts.items()):
        runs, paper = part["runs"], part["paper"]
        for ax, key, xlabel in ((row[0], "flight_s", "budget spent [flight-seconds, charged]"),
                                (row[1], "wall_s", "optimiser wall time [s] (compiles excluded)")):
            ax.axhline(paper["loss"], color="gray", ls="--", lw=1, label="paper gains")
            for i, r in enumerate(runs):
                ax.plot([c[key] for c in r.checkpoints], [c["loss"] for c in r.checkpoints],
                        label=r.name, drawstyle="steps-post", **_style(r, i))
            ax.set_xlabel(xlabel)
            ax.set_yscale("log")  # the losses span 0.1 to 50: a held-out spike hides the rest
            ax.grid(True, alpha=0.3, which="both")
        row[0].set_ylabel(f"{label}: held-out loss")
        row[0].legend(fontsize=8)
    fig.suptitle(title, fontsize=11)
    plotting.save(fig, path)


def _gate_cell(g: dict) -> str:
    if g is None:
        return "—"
    f = g["figures"]
    rms = f["rms_late_mm"]
    return (f"{f['diverged']}/{f['flights']} | "
            + ("—" if rms is None else f"{rms['p95']:.1f} / {rms['p99']:.1f}") + " | "
            + ("—" if f["tilt_deg"] is None else f"{f['tilt_deg']['max']:.1f}") + " | "
            + ("pass" if g["passed"] else "FAIL: " + ", ".join(g["failed"])))


def part_table(label: str, part: dict) -> str:
    """Markdown of one problem size: final numbers per run, then flights to reach CMA-ES."""
    runs, paper, rho = part["runs"], part["paper"], part["rho"]
    lines = [f"### {label}", "",
             f"ρ_vg = {rho['vg']:.1f}, ρ_J = {rho['jac']:.1f} forward passes; one forward pass "
             f"= {part['F']:,.0f} flight-s.", "",
             "| run | held-out loss | vs paper | objective | penalty | steps | flight-s used "
             "| wall [s] | gate (sat): diverged | RMS p95 / p99 [mm] | max tilt [deg] | gate |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    pg = part["gate_paper"]
    lines.append(f"| paper gains | {paper['loss']:.4f} | — | {paper['objective']:.4f} | "
                 f"{paper['penalty']:.3g} | — | — | — | "
                 + (_gate_cell(dict(figures=pg, passed=True, failed=[])).rsplit(" | ", 1)[0]
                    if pg else "— | — | —") + " | — |")
    for r in runs:
        c = r.checkpoints[-1]
        rel = 100 * (c["loss"] / paper["loss"] - 1)
        lines.append(f"| {r.name} | {c['loss']:.4f} | {rel:+.1f} % | {c['objective']:.4f} | "
                     f"{c['penalty']:.3g} | {r.steps} | {r.spent:,.0f} | "
                     f"{r.wall:.0f} | {_gate_cell(part['gate'].get(r.name))} |")
    cmas = [r for r in runs if isinstance(r, CMARun)]
    target = float(np.median([r.checkpoints[-1]["loss"] for r in cmas])) if cmas else None
    if target is not None:
        cma_hits = [budget.to_reach(r.checkpoints, target) for r in cmas]
        cma_fs = np.median([h[0] for h in cma_hits if h is not None])
        lines += ["", f"Target: CMA-ES's final held-out loss (median of {len(cmas)} seeds) "
                  f"{target:.4f}, which CMA-ES reached at a median {cma_fs:,.0f} flight-s.", "",
                  "| run | reaches it at [flight-s] | fraction of CMA-ES's flights | wall [s] |",
                  "|---|---|---|---|"]
        for r in runs:
            if isinstance(r, CMARun):
                continue
            hit = budget.to_reach(r.checkpoints, target)
            lines.append(f"| {r.name} | " + ("not reached | — | —" if hit is None else
                         f"{hit[0]:,.0f} | {hit[0] / cma_fs:.2f} | {hit[1]:.0f}") + " |")
    d = part["diagnostics"]
    cond = ", ".join(f"{k}: κ = {v['kappa']:.3g}, {v['n_stiff']} of {len(v['eigenvalues'])} "
                     "directions above 10⁻⁶ λ_max" if v["kappa"] else f"{k}: singular"
                     for k, v in d["conditioning"].items())
    g = d["gradient_spread"]
    lines += ["", f"JᵀJ ({cond}). Gradient at the paper's gains over 3 draws of the training "
              f"flights: relative spread {g['rel_spread']:.2f}, smallest pairwise cosine "
              f"{g['min_cosine']:.2f}."]
    return "\n".join(lines)


def prestudy_table(pre: list) -> str:
    lines = ["| σ0 | λ | best training loss | flight-s |", "|---|---|---|---|"]
    lines += [f"| {c['sigma0']:g} | {c['popsize']} | {c['best_loss']:.4f} | {c['flight_s']:,.0f} |"
              for c in pre]
    return "\n".join(lines)
