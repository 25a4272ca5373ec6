"""Exercise checks of notebook 03 (modal analysis with proportional damping, report section 4).

Each check takes the student's answer and returns :class:`~vibelib.exercises.Feedback`: right or
wrong and why, never the answer itself.

``check_1(zeta_3)``
    the damping ratio of mode 3 from the diagonals of Lambda_C and Lambda_K;
``check_2(modes)``
    which modes of the report's chain are over-damped for alpha = 0.1 1/s, beta = 0.4 s;
``check_3(alpha)``
    the alpha (1/s) that makes mode 1 critically damped when beta = 0.2 s.
"""

import numbers

import numpy as np

from ..core.damping import rayleigh
from ..core.modal import modal_analysis
from ..core.systems import report_system
from ._feedback import as_number, close_to, right, wrong

__all__ = ["check_1", "check_2", "check_3", "EXERCISE_2_ALPHA", "EXERCISE_2_BETA",
           "EXERCISE_3_BETA"]

EXERCISE_2_ALPHA, EXERCISE_2_BETA = 0.1, 0.4     # 1/s, s
EXERCISE_3_BETA = 0.2                            # s


def _modes(alpha, beta):
    return modal_analysis(rayleigh(report_system(), alpha, beta))


def check_1(zeta_3):
    """Exercise 1: zeta_3, the damping ratio of mode 3 (dimensionless), from Lambda_C.

    The report's chain with alpha = 0.1 1/s, beta = 0.2 s: ``Lambda_C[i, i] = 2 zeta_i omega_i``
    and ``Lambda_K[i, i] = omega_i^2``, so ``zeta_i = Lambda_C[i, i] / (2 sqrt(Lambda_K[i, i]))``
    (report, section 4). Accepted to within 0.1 %.

    >>> check_1(None)
    Not yet: zeta_3 should be a number (a damping ratio has no unit):
    put your answer in place of None
    >>> bool(check_1(3.7735 / 2))
    False
    """
    x = as_number(zeta_3)
    if x is None:
        return wrong("zeta_3 should be a number (a damping ratio has no unit): put your answer "
                     "in place of None" if zeta_3 is None else
                     f"zeta_3 should be a number (a damping ratio has no unit), not a "
                     f"{type(zeta_3).__name__}")
    m = _modes(0.1, 0.2)
    expected = m.Lambda_C[2, 2] / (2 * np.sqrt(m.Lambda_K[2, 2]))
    if np.isclose(x, expected, rtol=1e-3):
        return right("zeta_3 = Lambda_C[2, 2] / (2 omega_3), with omega_3 = sqrt(Lambda_K[2, 2]) "
                     "and Python counting modes from zero")
    # Common slips, recognised without saying the value.
    zetas = m.zeta
    if np.any(np.isclose(x, np.delete(zetas, 2), rtol=1e-3)):
        return wrong("that is the damping ratio of another mode: arrays count from zero, so "
                     "the third mode is the third entry of the diagonal")
    c, w2 = m.Lambda_C[2, 2], m.Lambda_K[2, 2]
    if np.isclose(x, c / (2 * w2), rtol=1e-3) or np.isclose(x, c / w2, rtol=1e-3):
        return wrong("Lambda_K holds omega squared: take its square root before dividing")
    if x < 0:
        return wrong("a damping ratio of a damped mode is positive")
    return close_to(x, expected, rtol=1e-3, what="zeta_3")


def check_2(modes):
    """Exercise 2: which modes are over-damped (zeta >= 1) for alpha = 0.1 1/s, beta = 0.4 s?

    ``zeta_i = alpha / (2 omega_i) + beta omega_i / 2`` with the report's natural frequencies.
    Give the mode numbers (1 = lowest frequency) as a list, e.g. ``[1, 2]``; an empty list if
    none is.

    >>> check_2(None)
    Not yet: give a list of mode numbers (mode one has the lowest frequency);
    put it in place of None
    >>> check_2([])
    Not yet: you listed no mode, but at least one mode has a damping ratio of one or more:
    compute zeta of every mode from its natural frequency
    """
    if modes is None:
        return wrong("give a list of mode numbers (mode one has the lowest frequency); put it "
                     "in place of None")
    if isinstance(modes, (str, bytes)) or not hasattr(modes, "__iter__"):
        return wrong("give the over-damped modes as a list of mode numbers, even if there is "
                     "only one")
    chosen = set()
    for k in modes:
        if isinstance(k, bool) or not isinstance(k, (numbers.Integral, np.integer)):
            return wrong("mode numbers are whole numbers (mode one has the lowest frequency)")
        if not 1 <= int(k) <= 6:
            return wrong("the chain has six modes, numbered from one (lowest frequency) to six")
        chosen.add(int(k))
    m = _modes(EXERCISE_2_ALPHA, EXERCISE_2_BETA)
    expected = {i + 1 for i, z in enumerate(m.zeta) if z >= 1.0}
    if not chosen and expected:
        return wrong("you listed no mode, but at least one mode has a damping ratio of one or "
                     "more: compute zeta of every mode from its natural frequency")
    if chosen == expected:
        return right("exactly those modes have zeta >= 1: they creep back without oscillating "
                     "(omega_d = 0)")
    if chosen - expected:
        return wrong("at least one mode in your list has zeta below one: it still oscillates. "
                     "Compute zeta of every mode from its natural frequency (the formula "
                     "for zeta(omega) is in the text above)")
    return wrong("the modes you listed are over-damped, but you missed at least one more: "
                 "zeta grows with omega once the beta term dominates")


def check_3(alpha):
    """Exercise 3: the alpha (1/s) that makes mode 1 critically damped when beta = 0.2 s.

    Critical damping means ``zeta_1 = alpha / (2 omega_1) + beta omega_1 / 2 = 1``, so
    ``alpha = 2 omega_1 (1 - beta omega_1 / 2)`` with the report's omega_1. Accepted to within
    0.2 %.

    >>> check_3(None)
    Not yet: alpha should be a number in 1/s: put your answer in place of None
    """
    x = as_number(alpha)
    if x is None:
        return wrong("alpha should be a number in 1/s: put your answer in place of None"
                     if alpha is None else
                     f"alpha should be a number in 1/s, not a {type(alpha).__name__}")
    w1 = _modes(0.0, 0.0).omega_n[0]
    beta = EXERCISE_3_BETA
    expected = 2 * w1 * (1 - beta * w1 / 2)
    if np.isclose(x, expected, rtol=2e-3):
        return right("with this alpha, zeta_1 = alpha/(2 omega_1) + beta omega_1/2 = 1: "
                     "try it with the sliders")
    if np.isclose(x, 2 * w1, rtol=2e-3):
        return wrong("that alone would give zeta_1 = 1 without the beta term; beta = 0.2 s "
                     "already supplies part of the damping")
    if np.isclose(x, 2 * w1 * (1 + beta * w1 / 2), rtol=2e-3):
        return wrong("check the sign: the beta term helps, so alpha must supply less than "
                     "alpha = 2 omega_1 alone would")
    if x < 0:
        return wrong("alpha must be positive: beta = 0.2 s alone leaves mode 1 under-damped")
    return close_to(x, expected, rtol=2e-3, what="alpha", unit="1/s")
