"""Figures of walls that give (report, section 7.3): what :mod:`vibelib.topics.supports` computes.

:func:`plot_wall_frequencies`
    Natural frequencies against wall stiffness, from free ends to rigid walls.
:func:`plot_wall_energy`
    Energy left in a chain with wall dashpots, and the power each dashpot takes.
:func:`plot_decay_times`
    Energy decay time against an end dashpot, the matched value ``sqrt(k m)`` marked.
:func:`plot_proportional_comparison`
    A response with discrete dampers against its proportional approximation.
"""

import numpy as np

from ..core import checks
from ..core.modal import modal_analysis
from ..core.systems import System
from ..topics import supports
from . import plotting

__all__ = ["plot_wall_frequencies", "plot_wall_energy", "plot_decay_times",
           "plot_proportional_comparison"]


def plot_wall_frequencies(chain, k_walls, ax=None):
    """Natural frequencies against wall stiffness (log axis), with both limits marked.

    Massless, undamped walls (springs in series with the end springs, section 7.3). Fixed-wall
    frequencies (``k_wall -> inf``, the report's Table 2) are marked at the right edge, free-end
    ones (``k_wall = 0``, with the rigid-body mode at 0 rad/s) at the left edge, where they are
    drawn although the axis there is at the smallest ``k_walls``.

    Parameters
    ----------
    chain : Chain
        A chain with at least one fixed end (:func:`vibelib.chain`).
    k_walls : array_like
        Wall stiffnesses (N/m), positive (a log axis).
    ax : Axes, optional
        Where to draw; default a new figure (show it with :func:`vibelib.plotting.show`).

    Returns
    -------
    Axes
    """
    k_walls = checks.finite_array("k_walls", k_walls, ndim=1)
    if k_walls.size < 2 or np.any(k_walls <= 0):
        raise ValueError("k_walls must be two or more positive stiffnesses (N/m) on the log "
                         "axis; k_wall = 0 is marked at the left edge")
    k_walls = np.sort(k_walls)
    W = supports.wall_frequencies(chain, k_walls)
    w_free = supports.wall_frequencies(chain, [0.0])[0]
    w_fixed = modal_analysis(System(chain.M, chain.K)).omega_n
    if ax is None:
        _, ax = plotting.new_figure(figsize=(8, 4.5))
    for i in range(W.shape[1]):
        st = plotting.style(i)
        ax.semilogx(k_walls, W[:, i], color=st["color"], linestyle=st["linestyle"],
                    label=f"mode {i + 1}")
    ax.plot(np.full(w_free.size, k_walls[0]), w_free, linestyle="none", marker="o",
            color="black", mfc="white", ms=7, label="k_w = 0, free ends\n(drawn at the left edge)",
            clip_on=False)
    ax.plot(np.full(w_fixed.size, k_walls[-1]), w_fixed, linestyle="none", marker="s",
            color="black", ms=6, label="k_w = inf, rigid walls\n(drawn at the right edge)",
            clip_on=False)
    ax.set_xlim(k_walls[0], k_walls[-1])
    ax.set_xlabel("wall stiffness k_w (N/m)")
    ax.set_ylabel("natural frequency $\\omega_n$ (rad/s)")
    plotting.legend_outside(ax)
    return ax


def plot_wall_energy(system, r, axes=None):
    """Energy in the system (mJ) and power into each wall dashpot (mW) against time.

    The energy axis starts at 0 J, so that the share lost is seen at its true size (a few per
    cent of the energy look like a few per cent of the axis); the start value is marked.
    Section 7.3.

    Parameters
    ----------
    system : Chain or CompliantSystem
        From :func:`vibelib.supports.compliant_walls` or :func:`~vibelib.supports.end_dashpot`.
    r : Response
        A response of ``system`` (:func:`vibelib.response`).
    axes : pair of Axes, optional
        Where to draw (energy, power); default a new two-panel figure.

    Returns
    -------
    Figure
    """
    E = supports.mechanical_energy(system, r)
    P = supports.wall_power(system, r)
    if axes is None:
        fig, axes = plotting.new_figure(nrows=2, ncols=1, figsize=(8, 5.5), sharex=True)
    else:
        fig = axes[0].figure
    st = plotting.style(0)
    axes[0].plot(r.t, 1e3 * E, color=st["color"], linestyle=st["linestyle"],
                 label="energy E(t)")
    axes[0].axhline(1e3 * E[0], color="0.6", lw=0.8, linestyle=":",
                    label=f"E(0) = {1e3 * E[0]:.3g} mJ")
    axes[0].set_ylim(0.0, 1.1e3 * max(E.max(), 1e-300))
    axes[0].set_ylabel("energy (mJ)")
    for i, (side, p) in enumerate(P.items()):
        st = plotting.style(i + 1)
        axes[1].plot(r.t, 1e3 * p, color=st["color"], linestyle=st["linestyle"],
                     label=f"{side} wall dashpot")
    axes[1].set_ylim(bottom=0.0)
    axes[1].set_ylabel("power dissipated (mW)")
    axes[1].set_xlabel(plotting.TIME_LABEL)
    axes[1].set_xlim(r.t[0], r.t[-1])
    for ax in axes:
        plotting.legend_outside(ax)
    return fig


def plot_decay_times(c_values, times, matched=None, ax=None):
    """Energy decay time against end dashpot (log axis), the matched value marked.

    Section 7.3; the times come from :func:`vibelib.supports.dashpot_decay_times`.

    Parameters
    ----------
    c_values : array_like
        End dashpots (N s/m), positive.
    times : array_like
        Decay times (s), one per dashpot (``inf`` where the energy did not fall far enough).
    matched : float, optional
        The matched dashpot ``sqrt(k m)`` (N s/m), marked by a vertical line.
    ax : Axes, optional
        Where to draw; default a new figure (show it with :func:`vibelib.plotting.show`).

    Returns
    -------
    Axes
    """
    c_values = checks.finite_array("c_values", c_values, ndim=1)
    if np.any(c_values <= 0):
        raise ValueError("c_values must be positive (N s/m) on the log axis")
    try:
        times = np.asarray(times, dtype=float)     # inf: still above 1 % at t_max
    except (TypeError, ValueError):
        raise TypeError("times must be decay times (s), numbers") from None
    if np.any(np.isnan(times)) or np.any(times < 0):
        raise ValueError("times must be decay times (s), >= 0 (inf where not reached)")
    if times.shape != c_values.shape:
        raise ValueError(f"times must have one value per dashpot ({c_values.size}), got "
                         f"{times.size}")
    if matched is not None:
        matched = checks.real_number("matched", matched, minimum=0.0, strict=True)
    if ax is None:
        _, ax = plotting.new_figure(figsize=(8, 4))
    st = plotting.style(0)
    ax.semilogx(c_values, times, color=st["color"], linestyle=st["linestyle"],
                marker=st["marker"], ms=4, label="time to lose 99 % of the energy")
    if matched is not None:
        st = plotting.style(1)
        ax.axvline(matched, color=st["color"], linestyle=st["linestyle"],
                   label=f"matched c = sqrt(k m) = {matched:g} N s/m")
    ax.set_xlabel("end dashpot c_w (N s/m)")
    ax.set_ylabel("decay time (s)")
    plotting.legend_outside(ax)
    return ax


def plot_proportional_comparison(exact, approx, show=1):
    """Mass ``show`` with the full damping and its proportional approximation, and the difference.

    The top panel draws both displacements (mm), the bottom one their difference (mm) on its
    own scale, so that the coupling the approximation drops can be seen (section 7.3).

    Parameters
    ----------
    exact, approx : Response
        The two responses of :func:`vibelib.supports.proportional_responses`.
    show : int
        The mass to plot, numbered from 1.

    Returns
    -------
    Figure
    """
    for name, r in (("exact", exact), ("approx", approx)):
        if not hasattr(r, "x") or not hasattr(r, "t") or np.ndim(r.x) != 2:
            raise TypeError(f"{name} must be a response (from proportional_responses), got "
                            f"{type(r).__name__}")
    if np.shape(exact.x) != np.shape(approx.x):
        raise ValueError("exact and approx must be responses of the same system on the same t")
    i = checks.index("show", show, np.shape(exact.x)[0])
    fig, axes = plotting.new_figure(nrows=2, ncols=1, figsize=(8, 5.5), sharex=True,
                                    height_ratios=[2, 1])
    xe, xa = exact.x[i], approx.x[i]
    for j, (x, label) in enumerate(((xe, f"x{i + 1}, discrete dampers (complex modes)"),
                                    (xa, f"x{i + 1}, diagonal of S^T C S only"))):
        st = plotting.style(j)
        axes[0].plot(exact.t, 1e3 * x, color=st["color"], linestyle=st["linestyle"],
                     label=label)
    axes[0].set_ylabel("displacement (mm)")
    st = plotting.style(2)
    axes[1].plot(exact.t, 1e3 * (xe - xa), color=st["color"], linestyle="-", lw=1.5,
                 label="difference\n(exact - approximation)")
    axes[1].axhline(0.0, color="0.6", lw=0.8)
    axes[1].set_ylabel("difference (mm)")
    axes[1].set_xlabel(plotting.TIME_LABEL)
    axes[1].set_xlim(exact.t[0], exact.t[-1])
    for ax in axes:
        plotting.legend_outside(ax)
    return fig
