"""The table and the figure of Holzer's method (report, section 3): what
:mod:`vibelib.topics.holzer` computes, drawn.

Functions
---------
holzer_table(system, omega)        the classical Holzer table of one trial frequency
plot_residual(system, ...)         the residual R(omega) with its zeros marked
"""

import numpy as np

from ..core import checks
from ..topics.holzer import holzer_frequencies, holzer_march, holzer_residual
from .plotting import new_figure, style
from .tables import Table

__all__ = ["holzer_table", "plot_residual", "RESIDUAL_LABEL", "MAX_POINTS"]

#: The y-axis label of :func:`plot_residual`: the residual is a force per metre of ``x_1``.
RESIDUAL_LABEL = "residual R (N per m of $x_1$)"
#: The most points :func:`plot_residual` draws.
MAX_POINTS = 100_000


def holzer_table(system, omega, digits=4):
    """The classical Holzer table of one trial frequency, as a :class:`vibelib.tables.Table`.

    One row per mass: its mass ``m_i`` (kg), amplitude ratio ``x_i / x_1`` (dimensionless, the
    march starts from the trial amplitude ``x_1 = 1``), inertia force ``omega^2 m_i x_i`` and the
    tension ``T_{i+1}`` of the spring on its right, both per metre of ``x_1`` (N/m), as in the
    march of :func:`vibelib.holzer.holzer_march` (report, section 3). The title gives the
    residual :func:`vibelib.holzer.holzer_residual` (N/m), zero at a natural frequency.

    Parameters
    ----------
    system : Chain
        Built by :func:`vibelib.chain`; every spring between two masses must be positive.
    omega : float
        Trial frequency (rad/s), non-negative.
    digits : int
        Decimals printed, 0 to 15.

    Returns
    -------
    Table

    Examples
    --------
    >>> import vibelib as vl
    >>> print(holzer_table(vl.chain([2.0], [50.0, 50.0]), 3.0, digits=1))
    Holzer table at omega = 3.0 rad/s: residual R = 82.0 N/m (per metre of x1)
    mass  m (kg)  x / x1 (-)  omega^2 m x (N/m)  T right (N/m)
       1       2         1.0               18.0           32.0
    """
    w = checks.real_number("omega", omega, minimum=0.0)
    digits = checks.whole_number("digits", digits, minimum=0, maximum=15)
    x, T = holzer_march(system, w)
    m = np.asarray(system.masses, dtype=float)
    R = holzer_residual(system, w)
    if abs(R) < 0.5 * 10.0 ** -digits:
        R = 0.0                      # print 0.0000, never -0.0000
    return Table({"mass": list(range(1, m.size + 1)),
                  "m (kg)": [f"{v:g}" for v in m],
                  "x / x1 (-)": x,
                  "omega^2 m x (N/m)": w * w * m * x,
                  "T right (N/m)": T[1:]}, digits=digits,
                 title=f"Holzer table at omega = {w:.{digits}f} rad/s: "
                       f"residual R = {R:.{digits}f} N/m (per metre of x1)")


def plot_residual(system, omega_max=None, ax=None, n_points=801, frequencies=None):
    """Plot Holzer's residual R(omega) with its zeros, the natural frequencies, marked.

    ``R(omega) = det(K - omega^2 M) / (k_2 ... k_n)`` (N per metre of ``x_1``), zero exactly at
    the natural frequencies of (3.1) (report, section 3).

    Parameters
    ----------
    system : Chain
        Built by :func:`vibelib.chain`, held by at least one wall.
    omega_max : float, optional
        Right end of the frequency axis (rad/s); default 1.05 times the highest natural
        frequency.
    ax : Axes, optional
        A new figure if omitted.
    n_points : int
        Points of the curve, 2 to :data:`MAX_POINTS`.
    frequencies : array_like, optional
        The zeros to mark (rad/s); default :func:`vibelib.holzer.holzer_frequencies`.

    Returns
    -------
    Axes
        The curve has gid ``"residual"``, the zeros ``"zeros"``. The y-limits hold the curve up
        to the highest zero; beyond it the residual grows like ``omega^(2n)`` and leaves the axes.
    """
    n_points = checks.whole_number("n_points", n_points, minimum=2, maximum=MAX_POINTS)
    if frequencies is None:
        frequencies = holzer_frequencies(system)
    frequencies = checks.finite_array("frequencies", frequencies, ndim=1)
    if omega_max is None:
        omega_max = 1.05 * float(frequencies.max()) if frequencies.size else 1.0
    omega_max = checks.real_number("omega_max", omega_max, minimum=0.0, strict=True)
    w = np.linspace(0.0, omega_max, n_points)
    R = holzer_residual(system, w)
    if ax is None:
        _, ax = new_figure(figsize=(8, 3.8))
    st = style(0)
    ax.axhline(0.0, color="#777777", linewidth=1.0, zorder=1)
    ax.plot(w, R, color=st["color"], linestyle=st["linestyle"], gid="residual",
            label="residual R($\\omega$)")
    zs = style(1)
    shown = frequencies[frequencies <= omega_max]
    ax.plot(shown, np.zeros_like(shown), linestyle="none", marker=zs["marker"],
            markersize=8, markerfacecolor="none", markeredgecolor=zs["color"],
            markeredgewidth=2, gid="zeros", label="natural frequencies (zeros)")
    top = shown.max() if shown.size else omega_max
    inside = np.abs(R[w <= top])
    lim = 1.15 * float(inside.max()) if inside.size and inside.max() > 0 else 1.0
    ax.set_ylim(-lim, lim)
    ax.set_xlim(0.0, omega_max)
    ax.set_xlabel("trial frequency $\\omega$ (rad/s)")
    ax.set_ylabel(RESIDUAL_LABEL)
    ax.legend(loc="upper left")
    return ax
