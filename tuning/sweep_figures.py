"""Figures of a sweep: error histograms, error against each uncertain parameter, comparison."""

from __future__ import annotations

import io

import numpy as np

from tuning import uncertainty
from tuning.montecarlo import Result

FIGURE_FILES = ("hist_errors.png", "error_vs_params.png", "compare.png")  # what `figures` may draw


def _png(fig) -> bytes:
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=110, bbox_inches="tight")
    return buf.getvalue()


def _binned_median(ax, x, y, color, bins: int = 10):
    if x.size < 5 * bins:
        return
    edges = np.quantile(x, np.linspace(0, 1, bins + 1))
    which = np.clip(np.searchsorted(edges, x, side="right") - 1, 0, bins - 1)
    mid = [np.median(x[which == b]) for b in range(bins)]
    import matplotlib.patheffects as pe

    ax.plot(mid, [np.median(y[which == b]) for b in range(bins)], color=color, lw=2,
            path_effects=[pe.Stroke(linewidth=4, foreground="k"), pe.Normal()])


def figures(result: Result, spec) -> dict[str, bytes]:
    """PNG bytes: hist_errors.png, error_vs_params.png, and compare.png for two gains sets."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figs, labels = {}, list(result.metrics)
    ok = {k: ~m["diverged"].astype(bool) for k, m in result.metrics.items()}
    fig, axes = plt.subplots(1, 3, figsize=(13, 3.6))
    for ax, col in zip(axes, ("rms_pos_m", "max_pos_m", "rms_psi_deg"), strict=True):
        vals = np.concatenate([m[col][ok[k]] for k, m in result.metrics.items()])
        bins = np.linspace(vals.min(), vals.max(), 50) if vals.size else 10
        for k, m in result.metrics.items():
            ax.hist(m[col][ok[k]], bins=bins, histtype="step", lw=1.5,
                    label=f"{k} ({int((~ok[k]).sum())} diverged)")
        ax.set_xlabel(col)
        ax.set_ylabel("flights")
    axes[0].legend(fontsize=8)
    figs["hist_errors.png"] = _png(fig)
    plt.close(fig)

    cols = uncertainty.columns(spec)
    if cols:
        nc = min(4, len(cols))
        nr = -(-len(cols) // nc)
        fig, axes = plt.subplots(nr, nc, figsize=(3.3 * nc, 2.8 * nr), squeeze=False)
        for ax, (name, f, i) in zip(axes.flat, cols, strict=False):
            x = result.draws[f] if i is None else result.draws[f][:, i]
            for k, m in result.metrics.items():
                pts = ax.scatter(x[ok[k]], m["rms_pos_m"][ok[k]], s=3, alpha=0.3, label=k)
                _binned_median(ax, x[ok[k]], m["rms_pos_m"][ok[k]], pts.get_facecolor()[0][:3])
                if (~ok[k]).any():
                    ax.plot(x[~ok[k]], np.full((~ok[k]).sum(), 1.0), "rx", ms=4,
                            transform=ax.get_xaxis_transform())
            ax.set_xlabel(f"{name} [{uncertainty.UNITS[f]}]")
            ax.set_ylabel("rms_pos_m")
        for ax in list(axes.flat)[len(cols):]:
            ax.set_visible(False)
        axes[0, 0].legend(fontsize=7, markerscale=3)
        fig.suptitle("RMS position error vs each uncertain parameter "
                     "(line: median in 10 quantile bins; red x at top: diverged)")
        fig.tight_layout()
        figs["error_vs_params.png"] = _png(fig)
        plt.close(fig)

    if len(labels) == 2:
        (a, ma), (b, mb) = result.metrics.items()
        both = ok[a] & ok[b]
        fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 4))
        ax1.scatter(ma["rms_pos_m"][both], mb["rms_pos_m"][both], s=3, alpha=0.4)
        top = max(ma["rms_pos_m"][both].max(), mb["rms_pos_m"][both].max()) if both.any() else 1
        lim = [0, top]
        ax1.plot(lim, lim, "k--", lw=1)
        ax1.set_xlabel(f"rms_pos_m, {a}")
        ax1.set_ylabel(f"rms_pos_m, {b}")
        ax1.set_title("same flights (draws and turbulence)")
        ax2.hist(1e3 * (mb["rms_pos_m"][both] - ma["rms_pos_m"][both]), bins=60)
        ax2.axvline(0, color="k", lw=1)
        ax2.set_xlabel(f"rms_pos_m: {b} − {a} [mm]")
        ax2.set_ylabel("flights")
        figs["compare.png"] = _png(fig)
        plt.close(fig)
    return figs
