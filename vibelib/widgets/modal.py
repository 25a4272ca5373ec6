"""Figures and the Rayleigh-damping explorer of notebook 03 (report, section 4).

Section 4 damps the chain with ``C = alpha M + beta K``, transforms twice (``q = M^1/2 x``,
``q = P r``) and obtains six decoupled equations

    r_i'' + 2 zeta_i omega_i r_i' + omega_i^2 r_i = 0,    2 zeta_i omega_i = alpha + beta omega_i^2,

so that ``zeta(omega) = alpha / (2 omega) + beta omega / 2``. This module holds:

``modal_free_vibration(system, t, x0)``
    each decoupled equation solved on its own, and ``x = S r`` (4.4);
``plot_graph_1(modal)``
    the report's Graph 1 (omega_n and omega_d against zeta), with a dimensionless zeta axis;
``plot_modal_contributions(free, mass)``
    r_i(t) of every mode, and the parts ``S[j, i] r_i(t)`` that add up to x_j(t);
``rayleigh_explorer(system)``
    sliders alpha, beta, mass, x0 updating Table 2 (HTML), the curve zeta(omega) with the modes
    on it, and the free vibration of the chosen mass, all in place.
"""

import dataclasses

import ipywidgets as widgets
import numpy as np

from ..core import checks
from ..core.damping import rayleigh
from ..core.modal import modal_analysis
from ..presentation.plotting import (COLORS, DISPLACEMENT_LABEL, TIME_LABEL, legend_outside, new_figure,
                        style)
from ..core.response import response
from ..core.systems import System
from ..presentation.tables import modal_table
from .base import LiveFigure, int_slider, show_message, slider
from .limits import follow_limits, set_limits

__all__ = ["ModalFreeVibration", "modal_free_vibration", "plot_graph_1",
           "plot_modal_contributions", "RayleighExplorer", "rayleigh_explorer",
           "NO_OSCILLATION_ZETA", "NEAR_CRITICAL"]

#: A mode with zeta at or above this (1 - rounding) does not oscillate: omega_d = 0.
NO_OSCILLATION_ZETA = 1.0 - 1e-9

#: The explorer's table marks a mode "(near critical)" when |zeta - 1| is below this but the mode
#: is not exactly critical: a slider can only get close to zeta = 1, never onto it.
NEAR_CRITICAL = 5e-3

_REPORT_ALPHA, _REPORT_BETA = 0.1, 0.2        # 1/s and s, report section 4
_ZETA_LABEL = r"damping ratio $\zeta$ (-)"
_MODAL_LABEL = r"modal coordinate $r_i$ (kg$^{1/2}$ m)"
_GREY = "#777777"


def _system(system):
    if not isinstance(system, System):
        raise ValueError(f"system must be a vibelib System (vl.chain, vl.report_system or "
                         f"vl.System), got {type(system).__name__}")
    return system


def _mass_number(mass, n):
    if isinstance(mass, bool) or not isinstance(mass, (int, np.integer)) or not 1 <= mass <= n:
        raise ValueError(f"mass must be a whole number from 1 to {n} (masses are numbered from "
                         f"1), got {mass!r}")
    return int(mass)


# --------------------------------------------------------------------------------------------
# Free vibration, one mode at a time
# --------------------------------------------------------------------------------------------

@dataclasses.dataclass
class ModalFreeVibration:
    """Free vibration solved mode by mode (report, 4.3 and 4.4).

    Attributes
    ----------
    t : ndarray, shape (nt,)
        Times (s).
    r : ndarray, shape (n, nt)
        Modal coordinates r_i(t) (kg^1/2 m), one row per mode, ascending frequency.
    r0, rdot0 : ndarray, shape (n,)
        Their initial values ``S^T M x0`` (kg^1/2 m) and ``S^T M v0`` (kg^1/2 m/s).
    S : ndarray, shape (n, n)
        ``M^-1/2 P``, the mass-normalised mode shapes as columns (kg^-1/2).
    modal : ModalAnalysis
    """
    t: np.ndarray
    r: np.ndarray
    r0: np.ndarray
    rdot0: np.ndarray
    S: np.ndarray
    modal: object

    @property
    def x(self):
        """``x = S r`` (4.4): displacements (m), shape (n, nt); row 0 is mass 1."""
        return self.S @ self.r

    def contributions(self, mass):
        """The part of mass ``mass``'s displacement carried by each mode (m).

        Row i is ``S[mass-1, i] r_i(t)``; the rows add up to ``x[mass-1]``.
        """
        j = _mass_number(mass, self.S.shape[0]) - 1
        return self.S[j][:, None] * self.r


def modal_free_vibration(system, t, x0, v0=None):
    """Free vibration from ``x0``, ``v0`` obtained by solving each modal equation separately.

    Each mode obeys its own one-degree-of-freedom equation (4.3)

    .. math:: \\ddot r_i + 2\\zeta_i\\omega_i \\dot r_i + \\omega_i^2 r_i = 0,
              \\qquad r_i(0) = (S^T M x_0)_i, \\quad \\dot r_i(0) = (S^T M v_0)_i

    (``S^T M S = I`` gives the initial modal coordinates), solved here as a 1-mass system with
    :func:`vibelib.response`; then ``x = S r`` (4.4). Under-, critically and over-damped modes
    alike.

    Parameters
    ----------
    system : System
        With proportional damping (e.g. ``vl.rayleigh(...)``), so that the modes decouple.
    t : array_like
        Times (s), strictly increasing, starting at the initial time.
    x0 : array_like
        Initial displacements (m), one per mass.
    v0 : array_like, optional
        Initial velocities (m/s); zero if omitted.

    Returns
    -------
    ModalFreeVibration

    Examples
    --------
    Pull mass 1 of the report's chain by 1 cm: each mode carries ``m1 S[0, i]^2`` of it, and the
    parts add up to the 1 cm.

    >>> import numpy as np, vibelib as vl
    >>> d = vl.rayleigh(vl.report_system(), 0.1, 0.2)
    >>> fv = modal_free_vibration(d, [0.0, 1.0], [0.01, 0, 0, 0, 0, 0])
    >>> fv.contributions(1)[:, 0].round(4)
    array([0.0002, 0.0004, 0.0008, 0.0017, 0.0016, 0.0054])
    >>> float(fv.x[0, 0])
    0.01
    """
    system = _system(system)
    m = modal_analysis(system)
    if not m.proportional:
        raise ValueError("system must have proportional damping (C M^-1 K = K M^-1 C, e.g. "
                         "vl.rayleigh(...)): otherwise the modal equations do not decouple")
    t = checks.time_vector(t)
    n = system.n
    x0 = checks.finite_array("x0", x0, ndim=1)
    if x0.size != n:
        raise ValueError(f"x0 must have one displacement per mass ({n}), got {x0.size}")
    v0 = np.zeros(n) if v0 is None else checks.finite_array("v0", v0, ndim=1)
    if v0.size != n:
        raise ValueError(f"v0 must have one velocity per mass ({n}), got {v0.size}")
    S = m.S
    r0 = S.T @ system.M @ x0
    rdot0 = S.T @ system.M @ v0
    r = np.empty((n, t.size))
    for i in range(n):
        one_mode = System([[1.0]], [[m.omega_n[i] ** 2]], [[m.damping_factor[i]]])
        r[i] = response(one_mode, t=t, x0=[r0[i]], v0=[rdot0[i]]).x[0]
    return ModalFreeVibration(t, r, r0, rdot0, S, m)


# --------------------------------------------------------------------------------------------
# Static figures
# --------------------------------------------------------------------------------------------

def _oscillates(zeta):
    return np.asarray(zeta) < NO_OSCILLATION_ZETA


def _near_critical(kind, zeta):
    """``kind`` (a motion label of modal_table) with " (near critical)" when |zeta - 1| is small.

    >>> _near_critical("under-damped", 0.9998), _near_critical("under-damped", 0.9)
    ('under-damped (near critical)', 'under-damped')
    """
    if kind in ("under-damped", "over-damped") and abs(zeta - 1.0) < NEAR_CRITICAL:
        return f"{kind} (near critical)"
    return kind


def plot_graph_1(modal, ax=None):
    """The report's Graph 1: natural and damped frequencies of each mode against its zeta.

    ``omega_d = omega_n sqrt(1 - zeta^2)`` (4.5). The report labelled the zeta axis "Nm/s"; zeta
    is dimensionless. Modes with zeta >= 1 (no oscillation, omega_d = 0) get their own marker,
    and their legend entry only when there is such a mode.

    Parameters
    ----------
    modal : ModalAnalysis
        From :func:`vibelib.modal_analysis`.
    ax : Axes, optional
        A new 9 x 4 inch figure if omitted (the legend goes to the right of the axes).

    Returns
    -------
    Axes
        Lines with gid ``"omega_n"``, ``"omega_d"`` and (markers only) ``"no_oscillation"``.
    """
    for attr in ("zeta", "omega_n", "omega_d"):
        if not hasattr(modal, attr):
            raise ValueError("modal must be a ModalAnalysis (from vl.modal_analysis)")
    zeta = np.asarray(modal.zeta, dtype=float)
    if not np.all(np.isfinite(zeta)):
        raise ValueError("modal has a damped rigid-body mode (zeta = inf), which Graph 1 cannot "
                         "place on a zeta axis")
    wn = np.asarray(modal.omega_n, dtype=float)
    wd = np.asarray(modal.omega_d, dtype=float)
    if ax is None:
        _, ax = new_figure(figsize=(9, 4))
    osc = _oscillates(zeta)
    s0, s1 = style(0), style(1)
    ax.plot(zeta, wn, **s0, gid="omega_n", label=r"natural frequency $\omega_n$")
    ax.plot(zeta[osc], wd[osc], **s1, gid="omega_d",
            label=r"damped frequency $\omega_d = \omega_n\sqrt{1-\zeta^2}$")
    # The artist always exists (gid "no_oscillation"), its legend entry only when it has points.
    ax.plot(zeta[~osc], wd[~osc], linestyle="none", marker="X", markersize=9,
            color=COLORS[1], gid="no_oscillation", clip_on=False,
            label=(r"$\zeta \geq 1$: no oscillation, $\omega_d = 0$" if np.any(~osc)
                   else "_no_oscillation"))
    for i, (z, w) in enumerate(zip(zeta, wn), start=1):
        ax.annotate(f"{i}", (z, w), textcoords="offset points", xytext=(-4, 7), fontsize=9)
    if np.any(~osc):
        ax.axvline(1.0, color=_GREY, linestyle="--", linewidth=1.0)
    ax.set_xlabel(_ZETA_LABEL)
    ax.set_ylabel("frequency (rad/s)")
    ax.set_ylim(0, 1.12 * max(wn.max(), 1e-12))
    ax.set_title("Graph 1: the modes' frequencies against their damping ratios", fontsize=11)
    legend_outside(ax)          # inside, it would hide over-damped modes' crosses
    return ax


def plot_modal_contributions(free, mass=1):
    """Two panels: the modal coordinates r_i(t), and what each mode adds to x_mass(t).

    Parameters
    ----------
    free : ModalFreeVibration
        From :func:`modal_free_vibration`.
    mass : int
        The mass (1-based) whose displacement is split into modal parts ``S[j, i] r_i(t)``.

    Returns
    -------
    Figure
        Lines with gid ``"r1"``.. (top), ``"part1"``.. and ``"sum"`` (bottom).
    """
    if not isinstance(free, ModalFreeVibration):
        raise ValueError("free must be the result of modal_free_vibration(...)")
    n = free.S.shape[0]
    mass = _mass_number(mass, n)
    fig, (top, bottom) = new_figure(2, 1, figsize=(9, 6.2), sharex=True)
    t = free.t
    step = max(1, t.size // 20)
    parts = free.contributions(mass)
    for i in range(n):
        st = style(i)
        kw = dict(color=st["color"], linestyle=st["linestyle"], marker=st["marker"],
                  markevery=((i * step) // n, step), markersize=5, linewidth=1.6)
        top.plot(t, free.r[i], gid=f"r{i + 1}", label=f"mode {i + 1}", **kw)
        bottom.plot(t, parts[i], gid=f"part{i + 1}", label=f"mode {i + 1}", **kw)
    bottom.plot(t, free.x[mass - 1], color="#000000", linestyle="-", linewidth=2.6,
                gid="sum", label=f"sum = $x_{{{mass}}}(t)$", zorder=5)
    top.set_ylabel(_MODAL_LABEL)
    top.set_title("each decoupled equation solved on its own", fontsize=11)
    bottom.set_ylabel(f"part of $x_{{{mass}}}$ (m)")
    bottom.set_title(f"$x_{{{mass}}}(t) = \\sum_i S_{{{mass} i}}\\, r_i(t)$", fontsize=11)
    bottom.set_xlabel(TIME_LABEL)
    bottom.set_xlim(t[0], t[-1])
    legend_outside(top)
    legend_outside(bottom)
    return fig


# --------------------------------------------------------------------------------------------
# The explorer: alpha, beta -> Table 2, zeta(omega), free vibration
# --------------------------------------------------------------------------------------------

class RayleighExplorer(LiveFigure):
    """Sliders alpha, beta, mass and x0 over Table 2, zeta(omega) and a free vibration.

    Build it with :func:`rayleigh_explorer`. On every move: ``C = alpha M + beta K``, its modes
    (the undamped ones do not change), Table 2 in :attr:`table` (an HTML widget, value replaced),
    the curve ``zeta(omega) = alpha/(2 omega) + beta omega/2`` and the modes on it (circles when
    they oscillate, crosses when zeta >= 1), and the displacement of the chosen mass after a
    steady force on it, which held it at x0, is removed at t = 0 (the initial shape is the static
    deflection ``K^-1 f``; dotted: the same with the report's alpha = 0.1 1/s, beta = 0.2 s).

    Attributes
    ----------
    table : ipywidgets.HTML
        Table 2 for the current alpha, beta; a mode with |zeta - 1| < :data:`NEAR_CRITICAL`
        (but not exactly 1) is marked "(near critical)".
    curve, oscillating, not_oscillating, line, reference : Line2D
        The artists updated in place.
    initial_shapes : ndarray, shape (n, n)
        Column j: the static deflection under a force on mass j+1, scaled to 1 m at that mass.
    modal : ModalAnalysis
        Of the last valid alpha, beta.
    """

    def __init__(self, system, alpha=_REPORT_ALPHA, beta=_REPORT_BETA, mass=1, x0=0.01, t=None):
        self.system = _system(system)
        n = self.system.n
        base = modal_analysis(System(self.system.M, self.system.K))
        self.omega = base.omega_n
        if self.omega[0] <= 0:
            raise ValueError("system must be supported (no rigid-body mode, every omega_n > 0): "
                             "alpha M would give a zero-frequency mode infinite zeta")
        self.t = np.linspace(0.0, 20.0, 401) if t is None else checks.time_vector(t)
        if self.t.size > 5000:
            raise ValueError(f"t must hold at most 5000 times so that a slider move stays "
                             f"quick, got {self.t.size}")
        alpha = checks.real_number("alpha", alpha, minimum=0.0)
        beta = checks.real_number("beta", beta, minimum=0.0)
        x0 = checks.real_number("x0", x0)
        mass = _mass_number(mass, n)
        if alpha > 4.0 or beta > 2.0 or abs(x0) > 0.02:
            raise ValueError("alpha must be in [0, 4] 1/s, beta in [0, 2] s and x0 in "
                             "[-0.02, 0.02] m (the slider ranges)")
        self.table = widgets.HTML(value="")
        self.modal = None
        # Initial shapes: the static deflection under a force on mass j, scaled to x_j(0) = 1 m
        # (column j of K^-1 over its diagonal entry), as in the notebook's section 6.
        flex = np.linalg.solve(self.system.K, np.eye(n))
        self.initial_shapes = flex / np.diag(flex)[None, :]
        # The report's damping, one free vibration per mass for x0 = 1 m (scaled on each move).
        ref = rayleigh(self.system, _REPORT_ALPHA, _REPORT_BETA)
        self._reference = np.stack([response(ref, t=self.t, x0=self.initial_shapes[:, j]).x[j]
                                    for j in range(n)])
        # alpha in steps of 0.001 1/s: fine enough to bring mode 1 within 2e-4 of zeta = 1.
        sliders = {"alpha": slider("alpha", alpha, 0.0, 4.0, 0.001, unit="1/s",
                                   readout_format=".3f"),
                   "beta": slider("beta", beta, 0.0, 2.0, 0.01, unit="s"),
                   "mass": int_slider("mass", mass, 1, n),
                   "x0": slider("x0", x0, -0.02, 0.02, 0.001, unit="m")}
        super().__init__(sliders, nrows=1, ncols=2, figsize=(11, 4.2))

    def setup(self):
        ax_z, ax_x = self.axes
        w = self.omega
        self.omega_grid = np.linspace(0.25 * w[0], 1.15 * w[-1], 300)
        s0 = style(0)
        ax_z.axhspan(1.0, 1e6, color=COLORS[1], alpha=0.08, linewidth=0)
        ax_z.axhline(1.0, color=_GREY, linestyle="--", linewidth=1.2,
                     label=r"$\zeta = 1$: critical damping")
        self.curve, = ax_z.plot(self.omega_grid, np.zeros_like(self.omega_grid),
                                color=s0["color"], linestyle="-", gid="zeta_curve",
                                label=r"$\zeta(\omega) = \alpha/(2\omega) + \beta\omega/2$")
        self.oscillating, = ax_z.plot([], [], linestyle="none", marker="o", markersize=8,
                                      color=COLORS[2], gid="oscillating",
                                      label=r"mode with $\zeta < 1$ (oscillates)")
        self.not_oscillating, = ax_z.plot([], [], linestyle="none", marker="X", markersize=10,
                                          color=COLORS[1], gid="not_oscillating",
                                          label=r"mode with $\zeta \geq 1$ (does not)")
        # clipped to the frame: the labels move with alpha and beta, and a move then
        # redraws only this frame (vibelib.widgets.blit)
        self.labels = [ax_z.annotate(f"{i + 1}", (wi, 0.0), textcoords="offset points",
                                     xytext=(5, 5), fontsize=9, clip_on=True)
                       for i, wi in enumerate(w)]
        ax_z.set_xlim(0.0, self.omega_grid[-1])
        ax_z.set_xlabel(r"natural frequency $\omega$ (rad/s)")
        ax_z.set_ylabel(_ZETA_LABEL)
        # Outside the axes: inside, it would hide modes (mode 1 at alpha = 4 1/s, beta = 0).
        for text in legend_outside(ax_z).get_texts():
            text.set_fontsize(8.5)
        s1 = style(6)
        self.reference, = ax_x.plot(self.t, np.zeros_like(self.t), color=_GREY,
                                    linestyle=s1["linestyle"], linewidth=1.6, gid="reference",
                                    label=r"report: $\alpha$ = 0.1 1/s, $\beta$ = 0.2 s")
        self.line, = ax_x.plot(self.t, np.zeros_like(self.t), color=s0["color"],
                               linestyle="-", gid="free_vibration",
                               label=r"current $\alpha$, $\beta$")
        ax_x.axhline(0.0, color=_GREY, linewidth=0.8)
        ax_x.set_xlim(self.t[0], self.t[-1])
        ax_x.set_xlabel(TIME_LABEL)
        ax_x.set_ylabel(DISPLACEMENT_LABEL)
        ax_x.legend(loc="upper right", fontsize=8.5)
        self.title = ax_x.set_title("", fontsize=10)

    def redraw(self, alpha, beta, mass, x0):
        n = self.system.n
        d = rayleigh(self.system, alpha, beta)
        m = modal_analysis(d)
        self.modal = m
        table = modal_table(m, title=f"Table 2 for alpha = {alpha:.4g} 1/s, "
                                     f"beta = {beta:.3g} s")
        table.columns["motion"] = [_near_critical(kind, z) for kind, z in
                                   zip(table.columns["motion"], m.zeta)]
        self.table.value = table._repr_html_()

        # zeta(omega): finite on the grid (omega > 0); the modes as markers on it.
        w = self.omega
        self.curve.set_ydata(alpha / (2 * self.omega_grid) + beta * self.omega_grid / 2)
        zeta = alpha / (2 * w) + beta * w / 2
        osc = _oscillates(zeta)
        self.oscillating.set_data(w[osc], zeta[osc])
        self.not_oscillating.set_data(w[~osc], zeta[~osc])
        for label, wi, zi in zip(self.labels, w, zeta):
            label.xy = (wi, zi)
        follow_limits(self.axes[0], 0.0, max(1.25, float(zeta.max())), margin=0.1,
                      from_zero=True)

        # Free vibration of the chosen mass, released from the static shape of a force on it.
        j = int(mass) - 1
        self.title.set_text(f"force on mass {mass} removed at t = 0; x{mass}(0) = {x0:.3g} m")
        ref = x0 * self._reference[j]
        self.reference.set_ydata(ref)
        if x0 == 0:
            self.line.set_ydata(np.zeros_like(self.t))
            set_limits(self.axes[1], y=(-0.011, 0.011))
            raise ValueError("x0 = 0 m: the chain starts at rest in equilibrium and stays "
                             "there; move x0 away from 0 to see a free vibration")
        x = response(d, t=self.t, x0=x0 * self.initial_shapes[:, j]).x[j]
        self.line.set_ydata(x)
        top = max(np.abs(x).max(), np.abs(ref).max())
        follow_limits(self.axes[1], -top, top, margin=0.05)

    def update(self):
        ok = super().update()
        if ok and self.sliders["alpha"].value == 0 and self.sliders["beta"].value == 0:
            show_message(self.message, "alpha = beta = 0: no damping (every zeta = 0), so the "
                                       "free vibration never dies out")
        return ok

    @property
    def widget(self):
        if self._widget is None:
            panel_box = super().widget
            controls, *rest = panel_box.children
            panel_box.children = (controls, *rest[:-1], self.table, rest[-1])
        return self._widget


def rayleigh_explorer(system=None, alpha=_REPORT_ALPHA, beta=_REPORT_BETA, mass=1, x0=0.01,
                      t=None):
    """Explore Rayleigh damping ``C = alpha M + beta K`` (report, section 4) with sliders.

    Every mode gets ``2 zeta_i omega_i = alpha + beta omega_i^2`` (Lambda_C = alpha I +
    beta Lambda_K), i.e. ``zeta(omega) = alpha / (2 omega) + beta omega / 2``: the alpha term
    damps the slow modes, the beta term the fast ones, and for beta > 0 zeta grows without bound,
    so fast enough modes are over-damped (they creep back without oscillating).

    Parameters
    ----------
    system : System, optional
        The undamped chain (its C is replaced); default the report's six masses.
    alpha : float
        Initial alpha (1/s), in [0, 4].
    beta : float
        Initial beta (s), in [0, 2].
    mass : int
        The mass (1-based) that a steady force holds at x0 until t = 0, and that is watched.
        The chain starts from that force's static deflection, at rest.
    x0 : float
        Its initial displacement (m), in [-0.02, 0.02]; 0 gives a message (nothing moves).
    t : array_like, optional
        Times (s) of the free vibration; default 0..20 s, 401 points.

    Returns
    -------
    RayleighExplorer
        Displays as the panel in a notebook; ``.sliders``, ``.message``, ``.table``, ``.fig``.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> w = rayleigh_explorer()
    >>> w.sliders["beta"].value = 2.0          # every mode now has zeta > 1
    >>> w.table.value.count("over-damped")
    6
    >>> w.close()
    """
    from ..core.systems import report_system
    return RayleighExplorer(report_system() if system is None else system, alpha=alpha,
                            beta=beta, mass=mass, x0=x0, t=t)
