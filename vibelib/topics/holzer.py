"""Holzer's method: natural frequencies of a chain by marching along it (report, section 3).

The report chose the matrix method "over the Holzer method because it is more appropriate for
computational analysis". Holzer's method is the other classical route, and a useful check. Guess
a frequency omega, give mass 1 the amplitude ``x_1 = 1`` m, and march from the left wall to the
right, using only the equation of motion of one mass at a time:

.. math::

    T_1 = k_1 x_1 \\ (\\text{or } 0 \\text{ at a free left end}), \\qquad
    T_{i+1} = T_i - \\omega^2 m_i x_i, \\qquad
    x_{i+1} = x_i + T_{i+1} / k_{i+1},

where ``T_i`` is the tension of spring ``k_i`` (the spring on the left of mass i) and
``omega^2 m_i x_i`` is the inertia force of mass i. At the far end the boundary condition is met
only at a natural frequency. The *residual* is the harmonic force that would have to act on the
last mass to keep the motion going:

.. math::

    R(\\omega) = T_{n+1} + k_{n+1} x_n \\quad (\\text{fixed right end}), \\qquad
    R(\\omega) = T_{n+1} \\quad (\\text{free right end}).

``R`` is a polynomial of degree n in omega^2 with
``R(omega) = det(K - omega^2 M) / (k_2 k_3 ... k_n)`` (the product of the springs between
masses), so its zeros are exactly the natural frequencies of the matrix method (3.1).

Functions
---------
holzer_march(system, omega)        displacements and spring forces of the march
holzer_residual(system, omega)     R(omega), vectorised over omega
holzer_frequencies(system, ...)    the zeros of R: sign changes bracketed, refined by brentq
holzer_table(system, omega)        the classical Holzer table, as a vibelib Table
plot_residual(system, ...)         R against omega with its zeros marked
"""

import numpy as np
import scipy.optimize

from ..core import checks

__all__ = ["holzer_march", "holzer_residual", "holzer_frequencies", "holzer_table",
           "plot_residual"]


def _chain_parts(system):
    """masses, wall springs (left, right; 0 at a free end) and inner springs of a chain."""
    if not all(hasattr(system, a) for a in ("masses", "springs", "left", "right")):
        raise ValueError("system must be a chain built by vl.chain(...): Holzer's method marches "
                         f"from mass to mass along the springs; got {system!r}")
    m = np.asarray(system.masses, dtype=float)
    k = np.asarray(system.springs, dtype=float)
    lo = 1 if system.left == "fixed" else 0
    k_left = k[0] if system.left == "fixed" else 0.0
    k_right = k[-1] if system.right == "fixed" else 0.0
    inner = k[lo:lo + m.size - 1]
    if np.any(inner <= 0):
        j = int(np.flatnonzero(inner <= 0)[0]) + lo + 1
        raise ValueError(f"springs: Holzer's march needs every spring between two masses to be "
                         f"positive; k{j} = {float(inner[j - lo - 1]):g} N/m cuts the chain in two")
    return m, k_left, k_right, inner


def _omega_array(omega):
    w = checks.finite_array("omega", omega)
    if np.any(w < 0):
        raise ValueError("omega must be non-negative (rad/s)")
    return w


def holzer_march(system, omega):
    """March along a chain at trial frequency ``omega`` with ``x_1 = 1`` m.

    Parameters
    ----------
    system : Chain
        Built by :func:`vibelib.chain`; every spring between two masses must be positive.
    omega : float or array_like
        Trial frequency (rad/s), non-negative.

    Returns
    -------
    x : ndarray, shape (n,) + shape(omega)
        Displacement amplitude of masses 1..n (m, for ``x_1 = 1`` m).
    T : ndarray, shape (n + 1,) + shape(omega)
        ``T[i]`` is the tension of the spring on the left of mass i+1 (N); ``T[n]`` is the force
        the march carries past the last mass, ``T_{n+1} = T_n - omega^2 m_n x_n``.

    Examples
    --------
    One mass between two walls (m = 2 kg, k1 = k2 = 50 N/m) at omega = 3 rad/s:

    >>> import vibelib as vl
    >>> x, T = holzer_march(vl.chain([2.0], [50.0, 50.0]), 3.0)
    >>> x.tolist(), T.tolist()
    ([1.0], [50.0, 32.0])
    """
    m, k_left, _, inner = _chain_parts(system)
    w2 = _omega_array(omega) ** 2
    n = m.size
    x = np.empty((n,) + w2.shape)
    T = np.empty((n + 1,) + w2.shape)
    x[0] = 1.0
    T[0] = k_left * x[0]
    for i in range(n):
        T[i + 1] = T[i] - w2 * m[i] * x[i]
        if i < n - 1:
            x[i + 1] = x[i] + T[i + 1] / inner[i]
    return x, T


def holzer_residual(system, omega):
    """The force left over at the far end of Holzer's march (report, section 3).

    .. math::

        R(\\omega) = T_{n+1} + k_{n+1} x_n \\ (\\text{fixed right end}), \\qquad
        R(\\omega) = T_{n+1} \\ (\\text{free right end}),

    the harmonic force amplitude (N, for ``x_1 = 1`` m) that must act on the last mass to keep
    the motion going at frequency ``omega``. It is zero exactly at the natural frequencies:
    ``R(omega) = det(K - omega^2 M) / (k_2 ... k_n)``, the characteristic polynomial of (3.1)
    divided by the product of the springs between masses.

    Parameters
    ----------
    system : Chain
    omega : float or array_like
        Trial frequency (rad/s), non-negative.

    Returns
    -------
    float or ndarray
        Same shape as ``omega`` (N per m of ``x_1``).

    Examples
    --------
    One mass: ``R = k1 + k2 - omega^2 m``, zero at ``omega = sqrt(100 / 2)``:

    >>> import vibelib as vl
    >>> s = vl.chain([2.0], [50.0, 50.0])
    >>> float(holzer_residual(s, 3.0)), float(holzer_residual(s, np.sqrt(50.0)))
    (82.0, 0.0)
    """
    x, T = holzer_march(system, omega)
    k_right = _chain_parts(system)[2]
    R = T[-1] + k_right * x[-1]
    return float(R) if R.ndim == 0 else R


def _sturm_count(system, omega):
    """How many natural frequencies lie below each ``omega`` (Sylvester's law of inertia).

    The number of negative pivots of the LDL^T factorisation of the tridiagonal K - omega^2 M.
    It does not use the march, so it checks the bracketing independently.
    """
    K = system.K
    m = np.asarray(system.masses, dtype=float)
    w2 = np.asarray(omega, dtype=float) ** 2
    a = np.diag(K)[:, None] - m[:, None] * w2[None, :]
    b2 = np.diag(K, 1) ** 2
    tiny = np.finfo(float).eps * max(np.abs(K).max(), 1.0)
    count = np.zeros(w2.shape, dtype=int)
    d = a[0].copy()
    for i in range(m.size):
        if i > 0:
            d = a[i] - b2[i - 1] / d
        d = np.where(d == 0.0, -tiny, d)
        count += d < 0
    return count


def holzer_frequencies(system, omega_max=None, n_grid=None, xtol=1e-14):
    """Natural frequencies from Holzer's method: the zeros of :func:`holzer_residual`.

    The residual is sampled on a grid from 0 to ``omega_max``; each grid interval where it
    changes sign brackets a natural frequency, which :func:`scipy.optimize.brentq` refines. A
    Sturm count (the number of negative pivots of ``K - omega^2 M``) says how many frequencies
    each interval holds, so that two close frequencies in one interval (no sign change) are not
    missed: such an interval is halved until each part holds at most one.

    Parameters
    ----------
    system : Chain
        With at least one fixed end on a positive spring (a free-free chain has a rigid-body
        mode at 0 rad/s, where the march gives no sign change).
    omega_max : float, optional
        Search up to this frequency (rad/s). Default: a Gershgorin bound on the highest natural
        frequency, ``max_i sqrt(sum_j |K_ij| / m_i)``, so that all n are found.
    n_grid : int, optional
        Grid points (default ``20 n + 1``).
    xtol : float
        Absolute tolerance of brentq (rad/s); the relative tolerance is 4 machine epsilons.

    Returns
    -------
    ndarray
        The natural frequencies up to ``omega_max`` (rad/s), ascending.

    Examples
    --------
    The report's chain (the matrix method gives the same to 1e-12):

    >>> import vibelib as vl
    >>> holzer_frequencies(vl.report_system()).round(4)
    array([1.4514, 2.6591, 4.2858, 5.0976, 6.4541, 7.1167])
    """
    m, k_left, k_right, _ = _chain_parts(system)
    if k_left <= 0 and k_right <= 0:
        raise ValueError("system must be held by a wall: holzer_frequencies needs a fixed end "
                         "with a positive spring (a free chain moves as a rigid body at 0 rad/s)")
    n = m.size
    if omega_max is None:
        omega_max = float(np.sqrt(np.max(np.abs(system.K).sum(axis=1) / m))) * (1 + 1e-9)
    omega_max = checks.real_number("omega_max", omega_max, minimum=0.0, strict=True)
    if n_grid is None:
        n_grid = 20 * n + 1
    if isinstance(n_grid, bool) or int(n_grid) != n_grid or int(n_grid) < 2:
        raise ValueError(f"n_grid must be an integer of at least 2, got {n_grid!r}")
    xtol = checks.real_number("xtol", xtol, minimum=0.0, strict=True)

    grid = np.linspace(0.0, omega_max, int(n_grid))
    counts = _sturm_count(system, grid)
    f = lambda w: holzer_residual(system, w)  # noqa: E731
    roots = []
    stack = [(grid[i], grid[i + 1], counts[i + 1] - counts[i])
             for i in range(grid.size - 1) if counts[i + 1] > counts[i]]
    stack.reverse()
    while stack:
        a, b, c = stack.pop()
        if c == 1:
            roots.append(scipy.optimize.brentq(f, a, b, xtol=xtol,
                                               rtol=4 * np.finfo(float).eps))
            continue
        mid = 0.5 * (a + b)
        if not a < mid < b:          # cannot split further: frequencies equal to rounding
            roots.extend([mid] * c)
            continue
        n_left = int(np.diff(_sturm_count(system, [a, mid]))[0])
        if c - n_left > 0:
            stack.append((mid, b, c - n_left))
        if n_left > 0:
            stack.append((a, mid, n_left))
    return np.sort(np.array(roots, dtype=float))


def holzer_table(system, omega, digits=4):
    """The classical Holzer table of one trial frequency, as a :class:`vibelib.tables.Table`.

    One row per mass: its mass ``m_i`` (kg), displacement ``x_i`` (m, for ``x_1 = 1`` m),
    inertia force ``omega^2 m_i x_i`` (N) and the tension ``T_{i+1}`` of the spring on its right
    (N), as in the march of :func:`holzer_march`. The title gives the residual
    :func:`holzer_residual`.

    >>> import vibelib as vl
    >>> print(holzer_table(vl.chain([2.0], [50.0, 50.0]), 3.0, digits=1))
    Holzer table at omega = 3.0 rad/s: residual R = 82.0 N
    mass  m (kg)  x (m)  omega^2 m x (N)  T right (N)
       1       2    1.0             18.0         32.0
    """
    from ..presentation.tables import Table
    w = checks.real_number("omega", omega, minimum=0.0)
    if isinstance(digits, bool) or not isinstance(digits, (int, np.integer)) or digits < 0:
        raise ValueError(f"digits must be a non-negative integer, got {digits!r}")
    x, T = holzer_march(system, w)
    m = np.asarray(system.masses, dtype=float)
    R = holzer_residual(system, w)
    if abs(R) < 0.5 * 10.0 ** -digits:
        R = 0.0                      # print 0.0000, never -0.0000
    return Table({"mass": list(range(1, m.size + 1)),
                  "m (kg)": [f"{v:g}" for v in m],
                  "x (m)": x,
                  "omega^2 m x (N)": w * w * m * x,
                  "T right (N)": T[1:]}, digits=digits,
                 title=f"Holzer table at omega = {w:.{digits}f} rad/s: "
                       f"residual R = {R:.{digits}f} N")


def plot_residual(system, omega_max=None, ax=None, n_points=801, frequencies=None):
    """Plot Holzer's residual R(omega) with its zeros, the natural frequencies, marked.

    Parameters
    ----------
    system : Chain
    omega_max : float, optional
        Right end of the frequency axis (rad/s); default 1.05 times the highest natural
        frequency.
    ax : Axes, optional
        A new figure if omitted.
    n_points : int
        Points of the curve.
    frequencies : array_like, optional
        The zeros to mark (rad/s); default :func:`holzer_frequencies`.

    Returns
    -------
    Axes
        The curve has gid ``"residual"``, the zeros ``"zeros"``. The y-limits hold the curve up
        to the highest zero; beyond it the residual grows like ``omega^(2n)`` and leaves the axes.
    """
    from ..presentation.plotting import new_figure, style
    if frequencies is None:
        frequencies = holzer_frequencies(system)
    frequencies = checks.finite_array("frequencies", frequencies, ndim=1)
    if omega_max is None:
        omega_max = 1.05 * float(frequencies.max()) if frequencies.size else 1.0
    omega_max = checks.real_number("omega_max", omega_max, minimum=0.0, strict=True)
    if isinstance(n_points, bool) or int(n_points) != n_points or int(n_points) < 2:
        raise ValueError(f"n_points must be an integer of at least 2, got {n_points!r}")
    w = np.linspace(0.0, omega_max, int(n_points))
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
    ax.set_ylabel("end force R (N per m of $x_1$)")
    ax.legend(loc="upper left")
    return ax
