"""Widgets of notebook 04_pulse_responses: a pulse on the chain, and the shock spectrum.

:func:`pulse_explorer`
    A rectangular or half-sine pulse (amplitude, start, duration) on any mass of the report's
    chain with Rayleigh damping ``C = alpha M + beta K``; the force and the displacement of the
    watched mass are redrawn in place by the exact modal solution.
:func:`shock_spectrum_explorer`
    The shock response spectrum of a single-degree-of-freedom oscillator (rectangular and
    half-sine pulses) against ``t_d / T_n``, redrawn for the damping ratio on the slider, over
    the undamped spectra.

Both follow :class:`vibelib.widgets.base.LiveFigure`: the figure is made once, sliders update
its artists, and a combination that is not allowed shows a one-line message instead of a
traceback.
"""

import ipywidgets as widgets
import numpy as np

from ..topics import shock
from ..core.damping import rayleigh
from ..core.excitation import half_sine_pulse, rectangular_pulse
from ..presentation.plotting import COLORS, TIME_LABEL, legend_outside, style
from ..core.response import response
from ..core.systems import System, report_system
from .base import LiveFigure, int_slider, slider
from .limits import follow_limits

__all__ = ["PulseExplorer", "pulse_explorer", "ShockSpectrumExplorer",
           "shock_spectrum_explorer"]


def _line(i, **kw):
    st = style(i)
    return dict(color=st["color"], linestyle=st["linestyle"], **kw)


class PulseExplorer(LiveFigure):
    """A pulse on one mass of a chain, the response of another (see :func:`pulse_explorer`).

    Attributes
    ----------
    t : ndarray
        The time grid (s).
    force_line, response_line, static_line, peak_marker : Line2D
        The force (N), the watched mass's displacement (mm), its static deflection under the
        pulse amplitude (mm), and the largest ``|x|`` (mm).
    peak : float
        The largest ``|x|`` of the watched mass (m) for the values drawn last.
    """

    def __init__(self, sliders, base_system, t_end, dt, **kw):
        self.base = base_system
        self.t_end = float(t_end)
        self.t = np.arange(int(round(t_end / dt)) + 1) * dt
        self._K_inv = np.linalg.inv(base_system.K)
        self.peak = np.nan
        super().__init__(sliders, **kw)

    def setup(self):
        ax_f, ax_x = self.axes
        t = self.t
        self.force_line, = ax_f.plot(t, 0 * t, label="force f(t)", **_line(0))
        ax_f.set_ylabel("f on mass 1 (N)")
        self.static_line, = ax_x.plot(t[[0, -1]], [0, 0], linewidth=1.2,
                                      label="static deflection F0 (K$^{-1}$)$_{wp}$", **_line(2))
        self.response_line, = ax_x.plot(t, 0 * t, label="displacement of the mass watched",
                                        **_line(1))
        self.peak_marker, = ax_x.plot([], [], linestyle="none", marker="o", markersize=7,
                                      markerfacecolor="none", markeredgewidth=2,
                                      color=COLORS[6], label="largest |x|")
        ax_x.set_xlabel(TIME_LABEL)
        ax_x.set_ylabel("x1 (mm)")
        # The layout is fixed at the first draw (LiveFigure), but the tick labels change width
        # with the data: the y labels sit at a fixed place with room for "-0.025".
        for ax in (ax_f, ax_x):
            ax.yaxis.set_label_coords(-0.12, 0.5)
        ax_x.set_xlim(t[0], t[-1])
        legend_outside(ax_x)
        legend_outside(ax_f)

    def redraw(self, amplitude, start, duration, shape, pushed, watched, alpha, beta):
        if start + duration > self.t_end + 1e-9:
            raise ValueError(f"The pulse must end inside the {self.t_end:g} s window: "
                             f"start + duration = {start + duration:.3g} s. Shorten it or "
                             "start it earlier.")
        if shape == "rectangular":
            force = rectangular_pulse(amplitude, start, start + duration)
        elif shape == "half-sine":
            force = half_sine_pulse(amplitude, start, duration)
        else:
            raise ValueError(f"shape must be 'rectangular' or 'half-sine', got {shape!r}")
        system = rayleigh(self.base, alpha, beta)
        x = response(system, force, self.t, mass=int(pushed), method="modal").x[int(watched) - 1]
        mm = 1e3 * x
        k = int(np.argmax(np.abs(mm)))
        self.peak = abs(float(x[k]))
        static = 1e3 * amplitude * self._K_inv[int(watched) - 1, int(pushed) - 1]
        self.force_line.set_ydata(force(self.t))
        self.response_line.set_ydata(mm)
        self.static_line.set_ydata([static, static])
        self.peak_marker.set_data([self.t[k]], [mm[k]])
        ax_f, ax_x = self.axes
        for ax, label in ((ax_f, f"f on mass {int(pushed)} (N)"), (ax_x, f"x{int(watched)} (mm)")):
            if ax.get_ylabel() != label:          # an unchanged label keeps the figure blitting
                ax.set_ylabel(label)
        ax_x.set_title(f"largest |x{int(watched)}| = {1e3 * self.peak:.3g} mm at "
                       f"t = {self.t[k]:.3g} s", fontsize="medium")
        for ax, lo, hi in ((ax_f, min(0.0, amplitude), max(0.0, amplitude)),
                           (ax_x, min(mm.min(), static, 0.0), max(mm.max(), static, 0.0))):
            # The response is linear in F0: keep the scale until the curve fills less than a
            # quarter of it, so that doubling F0 is seen as a curve twice as tall.
            follow_limits(ax, lo, hi, margin=0.08, fill=0.25)


def pulse_explorer(system=None, t_end=50.0, dt=0.05):
    """A pulse on one mass of the report's chain and the response of any mass (section 5).

    Sliders: amplitude F0 (N), start and duration (s), shape (rectangular or half-sine), the
    mass pushed, the mass watched, and Rayleigh's alpha (1/s) and beta (s); the response is the
    exact modal solution (:func:`vibelib.response`, method "modal"). The dash-dotted line is the
    static deflection ``F0 (K^-1)_(watched, pushed)`` the response settles on under a long
    rectangular pulse. A pulse that does not end inside the time window shows a message.

    Parameters
    ----------
    system : Chain, optional
        Masses and springs (its damping is replaced by ``alpha M + beta K``); default the
        report's six-mass chain.
    t_end, dt : float
        Time window 0..t_end and its step (s).

    Returns
    -------
    PulseExplorer
    """
    base = report_system() if system is None else system
    if not isinstance(base, System):
        raise ValueError("system must be a vibelib System (vl.chain(...), vl.report_system())")
    if np.linalg.matrix_rank(base.K) < base.n:
        raise ValueError("system must be held by at least one wall (K invertible): the static "
                         "deflection F0 K^-1 is drawn")
    t_end = float(t_end)
    dt = float(dt)
    if not (np.isfinite(t_end) and t_end > 0):
        raise ValueError(f"t_end must be a positive time (s), got {t_end}")
    if not (np.isfinite(dt) and 0 < dt <= t_end / 10):
        raise ValueError(f"dt must be positive and at most t_end/10 (s), got {dt}")
    n = base.n
    sliders = {
        "amplitude": slider("amplitude F0", 1.0, -5.0, 5.0, 0.1, unit="N"),
        "start": slider("start", 5.0, 0.0, 0.9 * t_end, 0.1, unit="s"),
        "duration": slider("duration", 10.0, 0.1, 0.6 * t_end, 0.1, unit="s"),
        "shape": widgets.ToggleButtons(options=["rectangular", "half-sine"],
                                       value="rectangular", description="shape"),
        "pushed": int_slider("mass pushed", 1, 1, n),
        "watched": int_slider("mass watched", 1, 1, n),
        "alpha": slider("alpha", 0.1, 0.0, 1.0, 0.01, unit="1/s"),
        "beta": slider("beta", 0.2, 0.0, 0.5, 0.01, unit="s"),
    }
    return PulseExplorer(sliders, base, t_end, dt, nrows=2, ncols=1, figsize=(9, 5.5),
                         sharex=True, gridspec_kw={"height_ratios": [1, 2]})


class ShockSpectrumExplorer(LiveFigure):
    """The shock spectra of :func:`vibelib.shock.shock_spectrum` for the zeta on the slider.

    Attributes
    ----------
    ratios : ndarray
        ``t_d / T_n`` of the curves (dimensionless).
    lines : dict
        shape -> Line2D of the damped spectrum (updated); ``reference`` holds the undamped ones.
    """

    def __init__(self, sliders, ratios, **kw):
        self.ratios = ratios
        super().__init__(sliders, **kw)

    def setup(self):
        ax = self.ax
        # The undamped spectra never change: drawn once, thin, as the reference.
        undamped = {f"{shape}, undamped": shock.shock_spectrum(self.ratios, 0.0, shape)
                    for shape in shock.SHAPES}
        ref_styles = [dict(color=style(k)["color"], linestyle=(0, (1, 2)), linewidth=1.3)
                      for k in range(2)]
        self.reference = dict(zip(shock.SHAPES, shock.plot_shock_spectrum(
            ax, self.ratios, undamped, styles=ref_styles)))
        damped = {f"{shape}, zeta on the slider": np.zeros_like(self.ratios)
                  for shape in shock.SHAPES}
        self.lines = dict(zip(shock.SHAPES, shock.plot_shock_spectrum(ax, self.ratios, damped)))
        ax.set_ylim(0, 2.1)
        legend_outside(ax)

    def redraw(self, zeta):
        if not 0 <= zeta < 1:
            raise ValueError(f"zeta must be in [0, 1), got {zeta:g}")
        for shape, line in self.lines.items():
            line.set_ydata(shock.shock_spectrum(self.ratios, zeta, shape))
        self.ax.set_title(f"damping ratio zeta = {zeta:.2f}", fontsize="medium")


def shock_spectrum_explorer(zeta=0.05, max_ratio=4.0, points=400):
    """Shock spectra (peak |x| / (F0/k) against t_d / T_n) with a damping-ratio slider.

    Parameters
    ----------
    zeta : float
        Initial damping ratio, in [0, 0.95].
    max_ratio : float
        Largest ``t_d / T_n`` shown.
    points : int
        Points per curve.

    Returns
    -------
    ShockSpectrumExplorer
    """
    zeta = float(zeta)
    if not 0 <= zeta <= 0.95:
        raise ValueError(f"zeta must be in [0, 0.95], got {zeta}")
    max_ratio = float(max_ratio)
    if not (np.isfinite(max_ratio) and max_ratio > 0):
        raise ValueError(f"max_ratio must be positive, got {max_ratio}")
    if isinstance(points, bool) or not isinstance(points, (int, np.integer)) or points < 10:
        raise ValueError(f"points must be a whole number >= 10, got {points!r}")
    ratios = np.linspace(max_ratio / points, max_ratio, int(points))
    sliders = {"zeta": slider("zeta", zeta, 0.0, 0.95, 0.01, readout_format=".2f")}
    return ShockSpectrumExplorer(sliders, ratios, figsize=(8.5, 4))
