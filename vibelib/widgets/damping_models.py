"""Widgets of notebook 06 (damping models, report section 7).

:func:`rayleigh_targets`
    Choose the damping ratio of two modes; alpha and beta follow (:func:`vibelib.fit_rayleigh`),
    and the curve ``zeta(omega) = alpha / (2 omega) + beta omega / 2`` shows what every other mode
    gets (section 7.1). Targets that need a negative alpha or beta show why they cannot be met.
:func:`coulomb_decay`
    One mass on a spring with dry friction: kinetic and static friction coefficients and the
    release point. The curve is the exact piecewise solution
    (:func:`vibelib.friction.coulomb_oscillator`, microseconds per move), not a new ODE solution:
    the tests check that solution against :func:`vibelib.friction.friction_response`.

Both are :class:`~vibelib.widgets.base.LiveFigure` objects: the figure is made once and each
slider move only updates the lines' data.
"""

import numpy as np

from ..topics import friction
from ..core.damping import fit_rayleigh, rayleigh_zeta
from ..core.modal import modal_analysis
from ..presentation.plotting import legend_outside, style
from ..core.systems import System, report_system
from .base import LiveFigure, int_slider, slider

__all__ = ["RayleighTargets", "rayleigh_targets", "CoulombDecay", "coulomb_decay"]


class RayleighTargets(LiveFigure):
    """zeta(omega) of the Rayleigh damping that meets two target damping ratios.

    Attributes
    ----------
    alpha, beta : float
        After each valid move: the fitted coefficients (1/s and s).
    mode_zeta : ndarray
        The damping ratio every mode of the system gets (dimensionless).
    """

    def __init__(self, system, sliders, reference=(0.1, 0.2)):
        self.omega = modal_analysis(System(system.M, system.K)).omega_n
        if np.any(self.omega <= 0):
            raise ValueError("system must have no rigid-body mode (omega = 0 cannot be damped "
                             "by a finite alpha)")
        self.reference = reference
        self.alpha = self.beta = None
        self.mode_zeta = None
        super().__init__(sliders, figsize=(8, 4.2))

    def setup(self):
        ax = self.ax
        w_max = 1.15 * self.omega.max()
        self.grid = np.linspace(0.02 * w_max, w_max, 400)
        st0, st1, st2 = style(0), style(1), style(2)
        self.curve, = ax.plot([], [], color=st0["color"], linestyle=st0["linestyle"],
                              label="zeta(omega) of the fit")
        self.modes, = ax.plot([], [], linestyle="none", marker=st0["marker"], ms=7,
                              color=st0["color"], label="the modes' zeta")
        self.targets, = ax.plot([], [], linestyle="none", marker=st1["marker"], ms=12,
                                mfc="none", mew=2, color=st1["color"], label="targets")
        a, b = self.reference
        ax.plot(self.grid, rayleigh_zeta(self.grid, a, b), color=st2["color"],
                linestyle=st2["linestyle"], lw=1.4,
                label=f"report: alpha = {a:g} 1/s, beta = {b:g} s")
        ax.set_xlim(0, w_max)
        ax.set_ylim(0, 1.0)
        ax.set_xlabel("natural frequency $\\omega$ (rad/s)")
        ax.set_ylabel("damping ratio $\\zeta$ (-)")
        self.title = ax.set_title(" ")
        legend_outside(ax)

    def redraw(self, mode_a, zeta_a, mode_b, zeta_b):
        if mode_a == mode_b:
            raise ValueError("choose two different modes: one mode cannot fix both alpha and "
                             "beta")
        w = self.omega[[mode_a - 1, mode_b - 1]]
        alpha, beta = fit_rayleigh(w, [zeta_a, zeta_b])
        self.alpha, self.beta = alpha, beta
        self.mode_zeta = rayleigh_zeta(self.omega, alpha, beta)
        self.curve.set_data(self.grid, rayleigh_zeta(self.grid, alpha, beta))
        self.modes.set_data(self.omega, self.mode_zeta)
        self.targets.set_data(w, [zeta_a, zeta_b])
        self.title.set_text(f"alpha = {alpha:.4g} 1/s, beta = {beta:.4g} s")


def rayleigh_targets(system=None, mode_a=1, zeta_a=0.05, mode_b=None, zeta_b=0.05):
    """Sliders for two target damping ratios; alpha, beta and zeta(omega) follow (section 7.1).

    Parameters
    ----------
    system : System, optional
        Default: the report's chain. Its undamped frequencies are used.
    mode_a, mode_b : int
        Initial modes (1-based); mode_b defaults to the highest.
    zeta_a, zeta_b : float
        Initial target damping ratios (dimensionless, 0 to 1).

    Returns
    -------
    RayleighTargets
        Sliders ``mode_a``, ``zeta_a``, ``mode_b``, ``zeta_b``.
    """
    system = report_system() if system is None else system
    if not isinstance(system, System):
        raise ValueError("system must be a vibelib System")
    n = system.n
    if n < 2:
        raise ValueError("system must have at least two modes to fit alpha and beta")
    mode_b = n if mode_b is None else mode_b
    sliders = {"mode_a": int_slider("mode a", mode_a, 1, n),
               "zeta_a": slider("zeta at mode a", zeta_a, 0.0, 1.0, 0.005),
               "mode_b": int_slider("mode b", mode_b, 1, n),
               "zeta_b": slider("zeta at mode b", zeta_b, 0.0, 1.0, 0.005)}
    return RayleighTargets(system, sliders)


class CoulombDecay(LiveFigure):
    """One mass on a spring with Coulomb friction against equivalent viscous damping.

    Attributes
    ----------
    t_rest : float
        After each valid move: when the mass stops for good (s): 0 if it never moves, inf if not within the plot.
    x_rest : float
        Where it is at the end of the plot (m).
    """

    def __init__(self, sliders, m, k, t_end, g):
        self.m, self.k, self.g = float(m), float(k), float(g)
        self.t = np.linspace(0.0, float(t_end), 1201)
        self.t_rest = self.x_rest = None
        super().__init__(sliders, figsize=(9, 4.2))

    def setup(self):
        ax = self.ax
        self.lines = friction._decay_artists(ax)
        x_max = self.sliders["x0"].max
        ax.set_xlim(self.t[0], self.t[-1])
        ax.set_ylim(-1.1 * x_max, 1.1 * x_max)
        ax.set_xlabel("time t (s)")
        ax.set_ylabel("displacement x (m)")
        self.title = ax.set_title(" ", fontsize="medium")
        legend_outside(ax)

    def redraw(self, mu, mu_s, x0):
        if mu_s < mu:
            raise ValueError("mu_s must be at least mu: static friction cannot be weaker than "
                             "kinetic friction")
        t_rest, x_rest = friction._decay_update(self.lines, self.m, self.k, mu, x0, self.t,
                                                mu_s, self.g)
        self.t_rest, self.x_rest = t_rest, x_rest
        if t_rest == 0:
            text = "static friction holds the mass (k x0 <= mu_s m g): it never moves"
        elif np.isinf(t_rest):
            text = "still moving at the end of the plot"
        else:
            text = f"at rest from t = {t_rest:.3f} s at x = {x_rest:.4f} m"
        loss = friction.decay_per_cycle(self.m, self.k, mu, self.g)
        self.title.set_text(f"{text}\namplitude lost per cycle 4 mu m g / k = {loss:.4f} m")


def coulomb_decay(m=10.0, k=400.0, mu=0.05, mu_s=0.05, x0=0.2, t_end=6.0, g=friction.G):
    """Sliders for a mass on a spring with dry friction (section 7.2).

    Parameters
    ----------
    m, k : float
        Mass (kg) and stiffness (N/m); the default is mass 1 of the report held by k1 + k2.
    mu, mu_s, x0 : float
        Initial kinetic and static coefficients (dimensionless) and release point (m).
    t_end : float
        Length of the plot (s).
    g : float
        Gravity (m/s^2).

    Returns
    -------
    CoulombDecay
        Sliders ``mu``, ``mu_s``, ``x0``.
    """
    friction._sdof_params(m, k, mu, g)
    sliders = {"mu": slider("mu (kinetic)", mu, 0.0, 0.2, 0.005),
               "mu_s": slider("mu_s (static)", mu_s, 0.0, 0.3, 0.005),
               "x0": slider("x0", x0, 0.02, 0.3, 0.01, unit="m")}
    return CoulombDecay(sliders, m, k, t_end, g)
