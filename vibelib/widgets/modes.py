"""Figures and the mode explorer of notebook 02 (report, section 3).

Section 3 finds the six natural frequencies and mode shapes of the chain, plots the shapes
(Figures 3-9) and, in Table 1, gives each frequency to one mass. Every mode in fact moves every
mass; this module shows how much. It holds:

``plot_mode_panels(modal)``
    one panel per mode (the report's Figures 4-9; together they are Figure 3);
``plot_participation(modal)``
    a heat map of each mass's share of each mode's kinetic energy, with Table 1's allocation
    outlined;
``participation_table(modal)``, ``table1_comparison(modal)``
    the same numbers as tables (text for nbval, HTML in JupyterLab);
``mode_explorer(system)``
    sliders: mode number, which mass or spring to change and its value; the six frequencies,
    the chosen shape and its kinetic-energy shares move in place.
"""

import html
import math

import ipywidgets as widgets
import numpy as np
from matplotlib.lines import Line2D
from matplotlib.patches import Rectangle

from ..core.modal import kinetic_energy_fractions, modal_analysis
from ..presentation.plotting import COLORS, SHAPE_LABEL, legend_outside, new_figure, plot_mode_shapes, style
from ..core.systems import chain, report_system
from ..presentation.tables import Table
from .base import LiveFigure, int_slider, slider
from .limits import follow_limits, set_limits

__all__ = ["REPORT_TABLE1_MASS", "plot_mode_panels", "plot_participation",
           "participation_table", "table1_comparison", "rigid_body_note", "ModeExplorer",
           "mode_explorer"]

#: The mass that the report's Table 1 gives to modes 1..6 (ascending frequency): 1.4514 rad/s to
#: m5, 2.6591 to m6, 4.2858 to m4, 5.0976 to m3, 6.4541 to m2, 7.1167 to m1. It is the position
#: of each frequency in MATLAB's unsorted ``eig(inv(M)*K)`` output, not a property of the system.
REPORT_TABLE1_MASS = (5, 6, 4, 3, 2, 1)

_GREY = "#777777"
_SHARE_LABEL = "share of the mode's kinetic energy (-)"
_OMEGA_LABEL = r"natural frequency $\omega_n$ (rad/s)"
_MASS_LABEL = "mass number"
_NOTE_COLOR = "#444444"          # the neutral note (not an error): dark grey, not bold


def _modal(modal):
    if not (hasattr(modal, "shapes") and hasattr(modal, "omega_n") and hasattr(modal, "system")):
        raise ValueError("modal must be the result of vl.modal_analysis(system), "
                         f"got {type(modal).__name__}")
    return modal


# --------------------------------------------------------------------------------------------
# Static figures and tables
# --------------------------------------------------------------------------------------------

def plot_mode_panels(modal, ncols=3, figsize=None):
    """One panel per mode shape: the report's Figures 4-9 (all of them together: Figure 3).

    Each panel is :func:`vibelib.plotting.plot_mode_shapes` of one mode (mass-normalised
    shape, ``phi.T M phi = 1``, against mass number), titled with its natural frequency.

    Parameters
    ----------
    modal : result of :func:`vibelib.modal_analysis`
    ncols : int
        Panels per row.
    figsize : (float, float), optional
        Default: 3.3 inches per panel column and 2.6 per row.

    Returns
    -------
    Figure
        Its axes hold the curves with gid ``"mode1"``... (one per panel).
    """
    modal = _modal(modal)
    n_modes = np.asarray(modal.omega_n).size
    if isinstance(ncols, bool) or not isinstance(ncols, (int, np.integer)) or ncols < 1:
        raise ValueError(f"ncols must be a positive integer, got {ncols!r}")
    ncols = min(int(ncols), n_modes)
    nrows = math.ceil(n_modes / ncols)
    if figsize is None:
        figsize = (3.3 * ncols + 0.6, 2.6 * nrows + 0.4)
    fig, axes = new_figure(nrows, ncols, figsize=figsize, sharex=True, sharey=True,
                           squeeze=False)
    for j, ax in enumerate(axes.flat, start=1):
        if j > n_modes:
            ax.set_visible(False)
            continue
        plot_mode_shapes(modal, ax=ax, modes=j)
        ax.get_legend().remove()
        ax.set_title(f"mode {j}: {modal.omega_n[j - 1]:.4f} rad/s")
        ax.set_ylabel("")
        ax.set_xlabel("")
    fig.supxlabel(_MASS_LABEL)
    fig.supylabel(SHAPE_LABEL)
    return fig


def _shares(modal):
    return kinetic_energy_fractions(_modal(modal))


def plot_participation(modal, ax=None, table1=REPORT_TABLE1_MASS):
    """Heat map of each mass's share of each mode's kinetic energy (row mass, column mode).

    Mass i holds ``m_i phi_ij^2`` of mode j's kinetic energy (each column sums to 1). The
    largest share of each mode is outlined with a solid line; the mass that the report's Table 1
    gives to the mode with a dashed one (omit with ``table1=None``).

    Parameters
    ----------
    modal : result of :func:`vibelib.modal_analysis`
    ax : Axes, optional
        A new figure if omitted.
    table1 : sequence of int, optional
        One mass number (1-based) per mode, outlined as Table 1's allocation.

    Returns
    -------
    Axes
        The image has gid ``"shares"``; the outlines ``"largest-<mode>"`` and ``"table1-<mode>"``.
    """
    E = _shares(modal)
    n, n_modes = E.shape
    if table1 is not None:
        table1 = [int(i) for i in table1]
        if len(table1) != n_modes or not all(1 <= i <= n for i in table1):
            raise ValueError(f"table1 must hold one mass number (1 to {n}) per mode "
                             f"({n_modes} of them), got {table1!r}")
    if ax is None:
        _, ax = new_figure(figsize=(8, 5.2))
    vmax = max(float(E.max()), 1e-12)
    im = ax.imshow(E, cmap="cividis", vmin=0.0, vmax=vmax, aspect="auto", origin="upper",
                   extent=(0.5, n_modes + 0.5, n + 0.5, 0.5), gid="shares")
    ax.grid(False)
    for i in range(n):
        for j in range(n_modes):
            ax.text(j + 1, i + 1, f"{E[i, j]:.2f}", ha="center", va="center", fontsize=9,
                    color="black" if E[i, j] > 0.55 * vmax else "white")
    big = np.argmax(E, axis=0)
    handles = []
    for j in range(n_modes):
        ax.add_patch(Rectangle((j + 0.56, big[j] + 0.56), 0.88, 0.88, fill=False,
                               edgecolor=COLORS[0], linewidth=2.5, linestyle="-",
                               gid=f"largest-{j + 1}"))
        if table1 is not None:
            ax.add_patch(Rectangle((j + 0.52, table1[j] - 0.48), 0.96, 0.96, fill=False,
                                   edgecolor=COLORS[1], linewidth=2.5, linestyle="--",
                                   gid=f"table1-{j + 1}"))
    handles.append(Line2D([], [], color=COLORS[0], linewidth=2.5, linestyle="-",
                          label="largest share of the mode"))
    if table1 is not None:
        handles.append(Line2D([], [], color=COLORS[1], linewidth=2.5, linestyle="--",
                              label="the report's Table 1"))
    ax.set_xticks(np.arange(1, n_modes + 1),
                  [f"{j}\n{w:.2f}" for j, w in enumerate(modal.omega_n, start=1)])
    ax.set_yticks(np.arange(1, n + 1), [f"m{i}" for i in range(1, n + 1)])
    ax.set_xlabel(r"mode (and $\omega_n$ in rad/s)")
    ax.set_ylabel(_MASS_LABEL)
    ax.figure.colorbar(im, ax=ax, label=_SHARE_LABEL, shrink=0.9)
    ax.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, -0.2), ncols=2)
    return ax


def participation_table(modal, digits=3):
    """Each mass's share of each mode's kinetic energy, ``m_i phi_ij^2`` (dimensionless).

    >>> import vibelib as vl
    >>> t = participation_table(vl.modal_analysis(vl.chain([1.0, 1.0], [1.0, 1.0, 1.0])))
    >>> print(t)
    mass  mode 1 (-)  mode 2 (-)
       1       0.500       0.500
       2       0.500       0.500
    """
    E = _shares(modal)
    cols = {"mass": list(range(1, E.shape[0] + 1))}
    for j in range(E.shape[1]):
        cols[f"mode {j + 1} (-)"] = E[:, j]
    return Table(cols, digits=digits)


def table1_comparison(modal, table1=REPORT_TABLE1_MASS, digits=3):
    """The report's Table 1 against the kinetic-energy shares, mode by mode.

    Columns: mode, omega_n (rad/s), the mass Table 1 gives the mode and that mass's share of the
    mode's kinetic energy, and the mass with the largest share and its share (dimensionless).
    """
    E = _shares(modal)
    n, n_modes = E.shape
    table1 = [int(i) for i in table1]
    if len(table1) != n_modes or not all(1 <= i <= n for i in table1):
        raise ValueError(f"table1 must hold one mass number (1 to {n}) per mode, got {table1!r}")
    big = np.argmax(E, axis=0)
    return Table({"mode": list(range(1, n_modes + 1)),
                  "omega_n (rad/s)": [f"{w:.4f}" for w in modal.omega_n],
                  "Table 1 mass": [f"m{i}" for i in table1],
                  "its share (-)": [E[i - 1, j] for j, i in enumerate(table1)],
                  "largest share: mass": [f"m{i + 1}" for i in big],
                  "largest share (-)": E[big, np.arange(n_modes)]}, digits=digits)


# --------------------------------------------------------------------------------------------
# The mode explorer
# --------------------------------------------------------------------------------------------

def _nice_ceil(x):
    """Round ``x`` > 0 up to two significant digits (150, 1000, 2.5...)."""
    e = 10.0 ** (math.floor(math.log10(x)) - 1)
    return math.ceil(x / e - 1e-9) * e


def _nice_step(x):
    """A 1-2-5 step near ``x`` > 0."""
    e = 10.0 ** math.floor(math.log10(x))
    return min((1, 2, 5, 10), key=lambda f: abs(math.log(f * e / x))) * e


def _axis_top(x):
    """A round upper limit a little above ``x`` > 0: 7.1 -> 9, 89 -> 120 (rad/s)."""
    x = 1.15 * float(x)
    if not x > 0:
        return 1.0
    step = _nice_step(x / 6.0)
    return math.ceil(x / step - 1e-9) * step


def _label_levels(x, span, gap=0.025, n_levels=3):
    """Stagger labels at ascending positions ``x`` so that neighbours do not overlap.

    Each label goes on the first level (0 = nearest the markers) whose last label is at least
    ``gap * span`` to its left; when none is, on the level whose last label is furthest left.

    >>> _label_levels([1.0, 1.1, 1.2, 5.0, 9.0], span=10.0, gap=0.05)
    [0, 1, 2, 0, 0]
    """
    ends = [-math.inf] * n_levels
    levels = []
    for xi in np.asarray(x, dtype=float) / float(span):
        level = next((k for k in range(n_levels) if xi - ends[k] >= gap),
                     int(np.argmin(ends)))
        ends[level] = xi
        levels.append(level)
    return levels


def rigid_body_note(omega):
    """The neutral note for natural frequencies ``omega`` (rad/s) holding rigid-body modes.

    A mode at 0 rad/s appears when a spring of 0 N/m leaves part of the chain joined to no
    wall: that part can move as a whole without stretching a spring. Returns ``""`` if there
    is none.

    >>> rigid_body_note([0.0, 2.0, 3.5])
    'rigid-body mode at 0 rad/s: part of the chain is joined to no wall and moves without stretching a spring'
    >>> rigid_body_note([1.0, 2.0])
    ''
    """
    w = np.asarray(omega, dtype=float)
    top = float(np.max(w)) if w.size else 0.0
    count = int(np.count_nonzero(w <= 1e-6 * max(top, 1e-300)))
    if count == 0:
        return ""
    head = "rigid-body mode at 0 rad/s" if count == 1 else f"{count} rigid-body modes at 0 rad/s"
    return (f"{head}: part of the chain is joined to no wall and moves without stretching a "
            "spring")


class ModeExplorer(LiveFigure):
    """Change one mass or spring of a chain and watch its frequencies and a mode shape move.

    Build it with :func:`mode_explorer`. Top: the natural frequencies of the changed chain
    (filled markers, the chosen mode ringed) under those of the original chain (hollow grey),
    joined mode by mode. Bottom left: the chosen mode shape, changed (coloured) and original
    (grey dashed), the changed element shaded. Bottom right: each mass's share of that mode's
    kinetic energy, changed (bars) and original (grey diamonds).

    Attributes
    ----------
    base : Chain
        The original chain.
    system, modal :
        The changed chain and its modal analysis, after the last valid move.
    freq_line, base_freq_line, selected, links, mode_labels : artists of the frequency axis
    shape_line, base_shape_line, element_patch : artists of the shape axes
    bars, base_share_line : artists of the energy axes
    note : str
        The neutral note shown under the sliders (``""``, or "rigid-body mode at 0 rad/s..."
        when a spring of 0 N/m leaves part of the chain joined to no wall).
    """

    #: Heights (data units of the frequency axis) of the mode-number labels, staggered when
    #: two frequencies are too close for their labels to sit side by side.
    LABEL_Y = (-0.42, -0.7, -0.98)

    def __init__(self, system, sliders):
        self.base = system
        self.base_modal = modal_analysis(system)
        self.base_shares = kinetic_energy_fractions(self.base_modal)
        n = system.n
        self.elements = [f"m{i}" for i in range(1, n + 1)] + \
                        [f"k{j}" for j in range(1, len(system.springs) + 1)]
        self._ranges = {}
        for kind, values, unit in (("m", system.masses, "kg"), ("k", system.springs, "N/m")):
            hi = _nice_ceil(2.5 * max(float(np.max(values)), 1e-12))
            self._ranges[kind] = (0.0, hi, _nice_step(hi / 250.0), unit)
        self._switching = False
        self.note = ""
        self.system, self.modal = system, self.base_modal
        super().__init__(sliders, nrows=2, ncols=2, figsize=(10, 6.4),
                         gridspec_kw={"height_ratios": [1.0, 2.2]})

    # -- helpers ------------------------------------------------------------------------------
    def base_value(self, element):
        """The original value of ``element`` ("m3": kg, "k4": N/m)."""
        kind, i = element[0], int(element[1:]) - 1
        return float((self.base.masses if kind == "m" else self.base.springs)[i])

    def _on_element(self, change):
        """A new element: the value slider takes its unit, range and original value."""
        element = change["new"]
        kind = element[0]
        lo, hi, step, unit = self._ranges[kind]
        v = self.sliders["value"]
        self._switching = True
        try:
            v.max = max(hi, v.max)
            v.min = min(lo, v.min)
            v.value = self.base_value(element)
            v.min, v.max, v.step = lo, hi, step
            v.description = f"{element} ({unit})"
        finally:
            self._switching = False

    def _on_change(self, change):
        if not self._switching:
            super()._on_change(change)

    def update(self):
        """Redraw; after a valid move, show the rigid-body note (neutral, not an error)."""
        ok = super().update()
        if ok and self.note:
            self.message.value = (f'<span style="color:{_NOTE_COLOR}">'
                                  f"{html.escape(self.note)}</span>")
        return ok

    # -- LiveFigure ---------------------------------------------------------------------------
    def setup(self):
        fig = self.fig
        gs = self.axes[0, 0].get_gridspec()
        for a in self.axes[0]:
            a.remove()
        self.ax_freq = fig.add_subplot(gs[0, :])
        self.ax_shape, self.ax_share = self.axes[1]
        n = self.base.n
        w0 = self.base_modal.omega_n
        mass = np.arange(1, n + 1)

        ax = self.ax_freq
        self.links, = ax.plot([], [], color=_GREY, linewidth=1.0, linestyle=":", gid="links")
        self.base_freq_line, = ax.plot(w0, np.ones(n), linestyle="none", marker="o",
                                       markersize=8, markerfacecolor="white",
                                       markeredgecolor=_GREY, markeredgewidth=1.5,
                                       gid="base-frequencies", label="original chain")
        self.freq_line, = ax.plot(w0, np.zeros(n), linestyle="none", marker="s", markersize=8,
                                  color=COLORS[0], gid="frequencies", label="changed chain")
        self.selected, = ax.plot([w0[0]], [0.0], linestyle="none", marker="o", markersize=17,
                                 markerfacecolor="none", markeredgecolor=COLORS[1],
                                 markeredgewidth=2.5, gid="selected", label="chosen mode")
        # clipped to the frame they live in, so a move redraws only that frame (blitting)
        self.mode_labels = [ax.text(w, self.LABEL_Y[0], str(j), ha="center", va="center",
                                    fontsize=9, gid=f"label{j}", clip_on=True)
                            for j, w in enumerate(w0, start=1)]
        ax.set_xlim(0.0, _axis_top(w0.max()))
        ax.set_ylim(-1.15, 1.5)
        ax.set_yticks([0, 1], ["changed", "original"])
        ax.set_xlabel(_OMEGA_LABEL)
        ax.legend(loc="center left", bbox_to_anchor=(1.01, 0.5), borderaxespad=0.0)

        ax = self.ax_shape
        ax.axhline(0.0, color=_GREY, linewidth=1.0, zorder=1)
        self.element_patch = Rectangle((0, 0), 0, 1, transform=ax.get_xaxis_transform(),
                                       facecolor=COLORS[4], alpha=0.25, linewidth=0,
                                       zorder=1.6, gid="element")   # above the grid: it moves,
                                                                     # and the grid can stay put
        ax.add_patch(self.element_patch)
        self.base_shape_line, = ax.plot(mass, np.zeros(n), color=_GREY, linestyle="--",
                                        marker="o", markerfacecolor="white",
                                        gid="base-shape", label="original")
        self.shape_line, = ax.plot(mass, np.zeros(n), **style(0), gid="shape",
                                   label="changed")
        ax.set_xlim(0.4, n + 0.6)
        ax.set_xticks(mass)
        ax.set_xlabel(_MASS_LABEL)
        ax.set_ylabel(SHAPE_LABEL)
        self._shape_legend = legend_outside(ax)
        self._styled_mode = None         # the mode whose style the shape line and key have

        ax = self.ax_share
        self.bars = list(ax.bar(mass, np.zeros(n), width=0.6, color=COLORS[2], zorder=1.6,
                                edgecolor="#222222", label="changed", gid="shares"))
        self.base_share_line, = ax.plot(mass, np.zeros(n), linestyle="none", marker="D",
                                        markerfacecolor="white", markeredgecolor=_GREY,
                                        markeredgewidth=1.5, gid="base-shares",
                                        label="original")
        ax.set_xlim(0.4, n + 0.6)
        ax.set_ylim(0.0, 1.0)
        ax.set_xticks(mass)
        ax.set_xlabel(_MASS_LABEL)
        ax.set_ylabel(_SHARE_LABEL)
        legend_outside(ax)

        self.sliders["element"].observe(self._on_element, names="value")

    def redraw(self, mode, element, value):
        base = self.base
        if element not in self.elements:
            raise ValueError(f"element must be one of {', '.join(self.elements)}")
        kind, i = element[0], int(element[1:]) - 1
        unit = self._ranges[kind][3]
        masses = np.array(base.masses, dtype=float)
        springs = np.array(base.springs, dtype=float)
        if kind == "m":
            if not value > 0:
                raise ValueError(f"{element} must be more than 0 kg: a mass of 0 kg has no "
                                 f"inertia, so the chain has one degree of freedom less")
            masses[i] = value
        else:
            if value < 0:
                raise ValueError(f"{element} must be at least 0 N/m")
            springs[i] = value
        s = chain(masses, springs, left=base.left, right=base.right)
        m = modal_analysis(s)
        self.system, self.modal = s, m
        n = s.n
        j = int(mode) - 1
        if not 0 <= j < n:
            raise ValueError(f"mode must be from 1 to {n}")
        w, w0 = m.omega_n, self.base_modal.omega_n

        # Frequencies.
        self.freq_line.set_xdata(w)
        self.selected.set_xdata([w[j]])
        links = np.full(3 * n, np.nan)
        links[0::3], links[1::3] = w0, w
        ys = np.full(3 * n, np.nan)
        ys[0::3], ys[1::3] = 1.0, 0.0
        self.links.set_data(links, ys)
        # The axis fits this move's frequencies (it shrinks back when a change is undone).
        top = _axis_top(max(float(w.max()), float(w0.max())))
        set_limits(self.ax_freq, x=(0.0, top))
        for k, (t, level) in enumerate(zip(self.mode_labels, _label_levels(w, top))):
            t.set_position((w[k], self.LABEL_Y[level]))
            t.set_fontweight("bold" if k == j else "normal")
        self.note = rigid_body_note(w)
        self.ax_freq.set_title(f"{element} = {value:g} {unit} (original {self.base_value(element):g}"
                               f" {unit})", fontsize=11)

        # Shape of mode j, signed like the original one so that it moves continuously.
        phi, phi0 = m.shapes[:, j].copy(), self.base_modal.shapes[:, j]
        if phi @ (base.M @ phi0) < 0:
            phi = -phi
        st = style(j)
        self.shape_line.set_ydata(phi)
        if j != self._styled_mode:                          # a new mode: restyle line and key
            self._styled_mode = j
            self.shape_line.set(color=st["color"], linestyle=st["linestyle"], marker=st["marker"])
            self._shape_legend.legend_handles[1].set(color=st["color"],
                                                     linestyle=st["linestyle"],
                                                     marker=st["marker"])
        self.base_shape_line.set_ydata(phi0)
        lim = max(np.abs(phi).max(), np.abs(phi0).max())
        follow_limits(self.ax_shape, -lim, lim, margin=0.06)
        self.ax_shape.set_title(f"mode {j + 1}: {w[j]:.4f} rad/s (original {w0[j]:.4f})",
                                fontsize=11)
        if kind == "m":
            self.element_patch.set_bounds(i + 1 - 0.3, 0.0, 0.6, 1.0)
        else:
            # Spring k_{i+1} joins mass i (0 = left wall) and mass i+1 (n+1 = right wall).
            first = i if base.left == "fixed" else i + 1
            a, b = max(first, 0.4), min(first + 1, n + 0.6)
            self.element_patch.set_bounds(a, 0.0, b - a, 1.0)

        # Kinetic energy shares of mode j.
        E = kinetic_energy_fractions(m)[:, j]
        for k, bar in enumerate(self.bars):
            bar.set_height(E[k])
            bar.set_hatch("//" if kind == "m" and k == i else None)
        self.base_share_line.set_ydata(self.base_shares[:, j])
        self.ax_share.set_title(f"mode {j + 1}: kinetic energy by mass", fontsize=11)


def mode_explorer(system=None, mode=1, element="m5", value=None):
    """Sliders: mode, which element to change and its value; frequencies and shape move.

    Parameters
    ----------
    system : Chain, optional
        The chain to start from (default: the report's, Figure 1).
    mode : int
        The mode shown first (1 = lowest frequency).
    element : str
        The element changed first: ``"m1"``.. (a mass, kg) or ``"k1"``.. (a spring, N/m).
    value : float, optional
        Its starting value (default: its value in ``system``).

    Returns
    -------
    ModeExplorer
        Displays as its panel. ``.sliders["mode"]``, ``["element"]`` (a Dropdown) and
        ``["value"]`` drive it; a mass of 0 kg shows a message instead of a figure update,
        and a rigid-body mode (a spring of 0 N/m leaving part of the chain joined to no wall)
        a neutral note. The frequency axis is refitted on every move.
    """
    if system is None:
        system = report_system()
    if not all(hasattr(system, a) for a in ("masses", "springs", "left", "right")):
        raise ValueError("system must be a chain built by vl.chain(...) (the explorer changes "
                         f"one of its masses or springs); got {system!r}")
    n = system.n
    if n < 2:
        raise ValueError("system must have at least two masses for the mode explorer")
    if isinstance(mode, bool) or not isinstance(mode, (int, np.integer)) or not 1 <= mode <= n:
        raise ValueError(f"mode must be a whole number from 1 to {n}, got {mode!r}")
    elements = [f"m{i}" for i in range(1, n + 1)] + \
               [f"k{j}" for j in range(1, len(system.springs) + 1)]
    if element not in elements:
        raise ValueError(f"element must be one of {', '.join(elements)}; got {element!r}")
    kind, i = element[0], int(element[1:]) - 1
    values = system.masses if kind == "m" else system.springs
    hi = _nice_ceil(2.5 * max(float(np.max(values)), 1e-12))
    unit = "kg" if kind == "m" else "N/m"
    if value is None:
        value = float(values[i])
    if isinstance(value, bool) or not isinstance(value, (int, float, np.number)) \
            or not 0 <= float(value) <= hi:
        raise ValueError(f"value must be a number from 0 to {hi:g} {unit}, got {value!r}")
    sliders = {
        "mode": int_slider("mode", mode, 1, n),
        "element": widgets.Dropdown(options=elements, value=element, description="change",
                                    layout=widgets.Layout(width="12em")),
        "value": slider(element, float(value), 0.0, hi, _nice_step(hi / 250.0), unit=unit),
    }
    return ModeExplorer(system, sliders)
