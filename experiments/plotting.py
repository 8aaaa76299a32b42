"""Matplotlib figures of flights: grids of time-series panels, written atomically as PNG.

Uses matplotlib's object-oriented API (`Figure` rendered by the Agg canvas), never pyplot, so no
window, no global state and no backend selection is involved. A figure is a `Kind` (panel titles,
y-labels, layout and the function that extracts one column per panel from a flight) filled with
one or more `Curve`s.
"""

from __future__ import annotations

import io
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import NamedTuple

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Patch

from experiments import metrics
from tuning.io import write_atomic


class Line(NamedTuple):
    """How one run appears in a figure."""

    run: str  # name of the run in the flights dict
    label: str
    style: dict = {}  # matplotlib line keywords
    scale: bool = True  # False: does not widen the y-limits (drawn clipped, e.g. a diverging run)


class Curve(NamedTuple):
    """One flight drawn in every panel of a figure."""

    line: Line
    traj: object  # numpy Trajectory
    x1d: np.ndarray  # (2,) set-point x, y [m]
    x5d: np.ndarray  # (2,) set-point z [m], ψ [rad]


class Kind(NamedTuple):
    """A figure layout: one panel per column of `extract(curve)`."""

    panels: Sequence[tuple[str, str]]  # (panel title, y-label with units)
    shape: tuple[int, int]  # rows, columns
    extract: Callable  # Curve -> (N, len(panels)) in the y-label's units
    floor: float = 0.0  # smallest y half-span shown: round-off (1e-17 N m) reads as zero, not noise


def _errors(c: Curve):
    e = metrics.tracking_errors(c.traj.X, c.x1d, c.x5d)
    return np.column_stack([e[:, :3], np.degrees(e[:, 3])])


_FORCES_MOMENTS = [0, 1, 4, 2, 3, 5]  # eq (23) order → forces (x, y, z) then moments (X, Y, Z)
_D_PANELS = [("force along $X_I$", "N"), ("force along $Y_I$", "N"), ("force along $Z_I$", "N"),
             ("moment about $X_I$", "N m"), ("moment about $Y_I$", "N m"),
             ("moment about $Z_I$", "N m")]
_D_SYMBOLS = ["x", "y", "z", "p", "q", "r"]

DISTURBANCES = Kind(
    [(title, f"$d_{s}$ [{u}]") for (title, u), s in zip(_D_PANELS, _D_SYMBOLS, strict=True)],
    (2, 3), lambda c: c.traj.d[:, _FORCES_MOMENTS], floor=0.01)
DOB_ERRORS = Kind(
    [(title, rf"$d_{s} - \hat d_{s}$ [{u}]")
     for (title, u), s in zip(_D_PANELS, _D_SYMBOLS, strict=True)],
    (2, 3), lambda c: (c.traj.d - c.traj.dhat)[:, _FORCES_MOMENTS], floor=0.01)
POSITION_ERRORS = Kind(
    [("x error", "$x_d - x$ [m]"), ("y error", "$y_d - y$ [m]"), ("z error", "$z_d - z$ [m]")],
    (3, 1), lambda c: _errors(c)[:, :3])
ATTITUDE = Kind(
    [("roll", r"$\phi$ [deg]"), ("pitch", r"$\theta$ [deg]"),
     ("heading error", r"$\psi_d - \psi$ [deg]")],
    (3, 1), lambda c: np.column_stack([np.degrees(c.traj.X[:, 4:6]), _errors(c)[:, 3]]))
OUTPUT_ERRORS = Kind(POSITION_ERRORS.panels + [ATTITUDE.panels[2]], (2, 2), _errors)
CONTROLS = Kind(
    [("thrust $U_1$", "$U_1$ [N]"), ("roll moment $U_2$", "$U_2$ [N m]"),
     ("pitch moment $U_3$", "$U_3$ [N m]"), ("yaw moment $U_4$", "$U_4$ [N m]")],
    (2, 2), lambda c: c.traj.U)


class Spec(NamedTuple):
    """One output figure: file name, layout, title and the runs it overlays."""

    file: str
    kind: Kind
    title: str
    lines: Sequence[Line]
    note: str = ""  # a second, smaller title line: a caveat the reader needs


class Events(NamedTuple):
    """Scenario-1 disturbance timeline drawn behind the curves."""

    spans: Sequence[tuple[float, float]] = ()  # gust ramps [s]
    lines: Sequence[float] = ()  # rotor failure onsets [s]


def scenario1_events(params) -> Events:
    """Gust ramps (Tables 2–3) and the rotor failure of scenario 1, from its Params."""
    g = [float(v) for v in np.asarray(params.gust_t)]
    return Events(spans=[(g[0], g[1]), (g[2], g[3])], lines=[float(params.t_fail)])


def _draw_events(ax, events: Events, t_max):
    for t0, t1 in events.spans:
        if t0 < t_max:
            ax.axvspan(t0, t1, color="tab:orange", alpha=0.12, lw=0)
    for t0 in events.lines:
        if t0 < t_max:
            ax.axvline(t0, color="tab:red", ls=":", lw=1.0)


def _event_handles(events: Events, t_max):
    handles = []
    if any(t0 < t_max for t0, _ in events.spans):
        handles.append(Patch(color="tab:orange", alpha=0.25, label="wind-gust ramps"))
    if any(t0 < t_max for t0 in events.lines):
        handles.append(Line2D([], [], color="tab:red", ls=":", label="front-rotor failure"))
    return handles


def _plot_curve(ax, c: Curve, y, n):
    cut = n < len(y)  # a diverged flight, cut where it was frozen
    label = c.line.label + (f" — diverged at t = {c.traj.t[n - 1]:.2f} s (✕)" if cut else "")
    (line,) = ax.plot(c.traj.t[:n], y[:n], label=label, **({"lw": 1.0} | c.line.style))
    if cut:
        ax.plot(c.traj.t[n - 1], np.clip(y[n - 1], *ax.get_ylim()), marker="X", ms=8,
                color=line.get_color(), ls="none", clip_on=False)
    return line


def figure(kind: Kind, curves: Sequence[Curve], title: str, events: Events = Events(),
           t_max: float | None = None, note: str = "") -> Figure:
    """One panel per quantity of `kind`, every curve in each panel, shared time axis [s]."""
    rows, cols = kind.shape
    fig = Figure(figsize=(max(5.0 * cols + 1.0, 8.0), 2.3 * rows + 1.2), layout="constrained",
                 dpi=110)
    FigureCanvasAgg(fig)
    axes = fig.subplots(rows, cols, sharex=True, squeeze=False).ravel()
    t_max = max(float(c.traj.t[-1]) for c in curves) if t_max is None else t_max
    data = [(c, kind.extract(c), metrics.healthy_length(c.traj.X, bool(c.traj.diverged)))
            for c in curves]
    for i, (ax, (panel, ylabel)) in enumerate(zip(axes, kind.panels, strict=True)):
        _draw_events(ax, events, t_max)
        for c, y, n in sorted(data, key=lambda item: not item[0].line.scale):
            if not c.line.scale:
                ax.set_ylim(ax.get_ylim())  # freeze the limits set by the scaling curves
            _plot_curve(ax, c, y[:, i], n)
        _widen(ax, kind.floor)
        ax.set_title(panel, fontsize=10)
        ax.set_ylabel(ylabel)
        ax.grid(True, alpha=0.3)
        ax.set_xlim(0.0, t_max)
    for ax in axes[-cols:]:
        ax.set_xlabel("time t [s]")
    handles = [Line2D([], [], **_legend_style(ax_line)) for ax_line in axes[0].get_lines()
               if not ax_line.get_label().startswith("_")]
    handles += _event_handles(events, t_max)
    if len(handles) > 1:
        fig.legend(handles=handles, loc="outside lower center", ncols=min(len(handles), 2 * cols),
                   fontsize=9, frameon=False)
    fig.suptitle(f"{title}\n{note}" if note else title, fontsize=11 if note else 12)
    return fig


def _widen(ax, half_span):
    lo, hi = ax.get_ylim()
    if hi - lo < 2 * half_span:
        mid = 0.5 * (lo + hi)
        ax.set_ylim(mid - half_span, mid + half_span)


def _legend_style(line) -> dict:
    return dict(color=line.get_color(), ls=line.get_linestyle(), lw=max(line.get_linewidth(), 1.5),
                label=line.get_label(), marker=line.get_marker(), alpha=line.get_alpha())


def write_figures(specs: Sequence[Spec], runs: dict, flights: dict, out, events: Events = Events(),
                  t_max: float | None = None) -> list[Path]:
    """Draw and save every spec; `runs` maps names to Run (for the set-point), `flights` to trajs.

    Returns the paths written."""
    paths = []
    for spec in specs:
        curves = [Curve(ln, flights[ln.run], np.asarray(runs[ln.run].params.x1d),
                        np.asarray(runs[ln.run].params.x5d)) for ln in spec.lines]
        paths.append(save(figure(spec.kind, curves, spec.title, events, t_max, spec.note),
                          Path(out) / spec.file))
    return paths


def save(fig: Figure, path) -> Path:
    """Write `fig` as PNG to `path`, atomically (temporary file in the same folder, rename)."""
    buf = io.BytesIO()
    fig.savefig(buf, format="png")
    write_atomic(path, buf.getvalue())
    return Path(path)
