"""Exercise checks of notebook 06 (damping models, report section 7).

Each check returns a :class:`~vibelib.exercises.Feedback` (right or wrong, and why) without
showing the expected answer.

1. :func:`check_1`: alpha and beta that give modes 2 and 4 of the report's chain the same
   damping ratio zeta = 0.04.
2. :func:`check_2`: where a 10 kg mass on a 400 N/m spring, with mu = mu_s = 0.1, released from
   rest at x0 = 0.35 m, comes to rest (m).

The data are chosen so that the widgets of notebook 06 do not show the answers (the Coulomb
widget's release point stops at 0.3 m; its default Rayleigh targets are 0.05).
3. :func:`check_3`: seven dampers c1..c7 for the report's chain (Figure 1) that make its damping
   proportional.
"""

import numpy as np

from ..topics import friction
from ..core.modal import is_proportional, modal_analysis
from ..core.systems import chain, report_system
from ._feedback import as_number, close_to, right, wrong

__all__ = ["check_1", "check_2", "check_3", "EX1_ZETA", "EX1_MODES", "EX2"]

#: Exercise 1: the target damping ratio and the two modes (1-based).
EX1_ZETA = 0.04
EX1_MODES = (2, 4)
#: Exercise 2: mass (kg), stiffness (N/m), mu = mu_s, release point (m), g (m/s^2).
EX2 = dict(m=10.0, k=400.0, mu=0.1, x0=0.35, g=9.81)


def check_1(answer):
    """Exercise 1: ``answer = (alpha, beta)`` in 1/s and s.

    The two modes must satisfy ``alpha / (2 omega_i) + beta omega_i / 2 = zeta`` (section 7.1).
    """
    if answer is None or isinstance(answer, str) or np.ndim(answer) != 1 or len(answer) != 2:
        return wrong("give your answer as a pair (alpha, beta): alpha in 1/s, beta in s")
    alpha, beta = as_number(answer[0]), as_number(answer[1])
    if alpha is None or beta is None:
        return wrong("alpha and beta must both be finite numbers")
    omega_all = modal_analysis(report_system()).omega_n
    omega = omega_all[[i - 1 for i in EX1_MODES]]
    w1, w2 = omega
    # Equal zeta at two modes: alpha = 2 zeta w1 w2 / (w1 + w2), beta = 2 zeta / (w1 + w2).
    a_ok = 2 * EX1_ZETA * w1 * w2 / (w1 + w2)
    b_ok = 2 * EX1_ZETA / (w1 + w2)
    fa = close_to(alpha, a_ok, rtol=5e-3, what="alpha")
    fb = close_to(beta, b_ok, rtol=5e-3, what="beta")
    if fa and fb:
        return right(f"both modes get zeta = {EX1_ZETA:g}; the mode between them gets less, "
                     "the modes outside more")
    if close_to(alpha, b_ok, rtol=5e-3) and close_to(beta, a_ok, rtol=5e-3):
        return wrong("the two numbers are swapped: the answer is (alpha, beta), alpha being "
                     "the coefficient of M")
    # Equal damping ratios at another pair of modes: the fit for the wrong modes (for example
    # the notebook's own fit for modes 1 and 6).
    zeta_all = alpha / (2 * omega_all) + beta * omega_all / 2
    n = omega_all.size
    for i in range(n):
        for j in range(i + 1, n):
            if (i + 1, j + 1) != tuple(EX1_MODES) and zeta_all[i] > 0 and \
                    np.isclose(zeta_all[i], zeta_all[j], rtol=5e-3):
                return wrong(f"that is the fit for modes {i + 1} and {j + 1} (they get equal "
                             f"damping ratios); the exercise asks for modes {EX1_MODES[0]} and "
                             f"{EX1_MODES[1]}")
    zeta = alpha / (2 * omega) + beta * omega / 2
    if zeta[0] > 0 and np.isclose(zeta[0], zeta[1], rtol=5e-3):
        return wrong(f"modes {EX1_MODES[0]} and {EX1_MODES[1]} get equal damping ratios, but "
                     f"not the one asked for: check the target zeta")
    hit = np.isclose(zeta, EX1_ZETA, rtol=5e-3)
    if hit.any() and not hit.all():
        k = EX1_MODES[int(np.flatnonzero(hit)[0])]
        return wrong(f"mode {k} gets the right zeta but the other mode does not: solve the two "
                     "equations together")
    return wrong(f"{fa.reason if not fa else 'alpha is right'}; "
                 f"{fb.reason if not fb else 'beta is right'}. Use the modes' omega_n in rad/s")


def check_2(answer):
    """Exercise 2: the rest position of the mass (m), with its sign (section 7.2)."""
    x = as_number(answer)
    if x is None:
        return wrong("give the rest position as one number in metres (with its sign)")
    p = EX2
    pts = friction.turning_points(p["m"], p["k"], p["mu"], p["x0"], g=p["g"])
    x_rest = pts[-1]
    d2 = 2 * p["mu"] * p["m"] * p["g"] / p["k"]
    tol = 1e-4                                   # 0.1 mm
    if abs(x - x_rest) <= tol:
        return right(f"it stops after {pts.size - 1} half cycles, inside the band where the "
                     "spring force is below static friction")
    if abs(x + x_rest) <= tol:
        return wrong("right distance from the centre, wrong side: count the half cycles, each "
                     "one ends on the other side")
    if abs(abs(x) - (abs(x_rest) + d2)) <= tol:
        return wrong("that is a turning point, but there the spring force still beats static "
                     "friction: the mass moves on for another half cycle")
    if abs(x) > p["mu"] * p["m"] * p["g"] / p["k"] + tol:
        return wrong("static friction cannot hold the mass there: the spring force k|x| is "
                     "larger than mu m g")
    return wrong("inside the band, but not where this mass stops: each half cycle takes "
                 "2 mu m g / k off the distance from the centre")


def check_3(dampers):
    """Exercise 3: dampers c1..c7 (N s/m) that make the report's chain proportionally damped."""
    try:
        c = np.asarray(dampers, dtype=float)
    except (TypeError, ValueError):
        return wrong("give seven damper values c1..c7 in N s/m")
    if c.shape != (7,):
        return wrong("give seven damper values c1..c7 in N s/m, one per spring of Figure 1")
    if not np.all(np.isfinite(c)) or np.any(c < 0):
        return wrong("damper values must be finite and non-negative (N s/m)")
    if not np.any(c > 0):
        return wrong("with every damper zero there is no damping at all: make them positive")
    s = report_system()
    if is_proportional(chain(s.masses, s.springs, dampers=c)):
        return right("C M^-1 K = K M^-1 C: the undamped modes diagonalise C, the modes stay "
                     "real and the modal equations decouple")
    return wrong("C M^-1 K differs from K M^-1 C, so these dampers couple the modes. Which "
                 "matrices may C be built from (section 7.1), and which of them can dampers "
                 "placed beside the springs make?")
