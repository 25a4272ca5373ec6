"""Exercise checks of notebook 04_pulse_responses.

Each check takes the student's answer (a number) and returns a
:class:`~vibelib.exercises.Feedback` saying whether it is right and, if not, what to look at;
it never shows the expected value.

1. :func:`check_static_deflection`: the static deflection of mass 1 (m) under a steady 1 N on
   mass 1, the level the response to Force_1 settles on during the pulse.
2. :func:`check_short_pulse_peak`: the peak factor of an undamped oscillator under a rectangular
   pulse lasting a fifth of its natural period.
3. :func:`check_impulse`: the impulse (N s) that Force_1, which the report calls an "impulse
   force", delivers.
"""

import numpy as np

from ..core.modal import modal_analysis
from ..core.systems import report_system
from ._feedback import close_to, right, wrong

__all__ = ["check_static_deflection", "check_short_pulse_peak", "check_impulse"]


def _number(answer, what, unit):
    """None (not answered yet) or a non-number gives a Feedback; else the float."""
    if answer is None:
        return wrong(f"replace None by your value of {what}{' in ' + unit if unit else ''}")
    if isinstance(answer, bool):
        return wrong(f"{what} should be a number, not {answer!r}")
    try:
        value = float(answer)
    except (TypeError, ValueError):
        return wrong(f"{what} should be a number{' in ' + unit if unit else ''}, got {answer!r}")
    if not np.isfinite(value):
        return wrong(f"{what} must be finite")
    return value


def check_static_deflection(answer):
    """Static deflection of mass 1 (m) under 1 N applied steadily to mass 1.

    Solve ``K x = f`` with ``f = (1, 0, 0, 0, 0, 0)`` N: ``x1 = (K^-1)_11``. The report's (5.7)
    divides by ``k1`` alone, as if mass 1 were held by one spring; its one-mode model has static
    deflection ``0.1 / 50.6474`` m.
    """
    value = _number(answer, "the static deflection x1", "m")
    if not isinstance(value, float):
        return value
    if value == 0:
        return wrong("a steady force on a mass held only by springs moves it: x1 is not zero")
    if value < 0:
        return wrong("check the sign: a steady push on mass 1 moves it the way the force acts, "
                     "so x1 has the sign of the 1 N force (K^-1 has a positive diagonal)")
    chain = report_system()
    K = chain.K
    expected = np.linalg.solve(K, np.eye(K.shape[0])[:, 0])[0]
    if np.isclose(value, 1 / chain.springs[0], rtol=1e-3):
        return wrong("that is F/k1: mass 1 held by the first spring alone. The other springs "
                     "share the load: solve K x = f for the whole chain.")
    if np.isclose(value, 1 / K[0, 0], rtol=1e-3):
        return wrong("that is F/K11: it holds masses 2 to 6 still. Let them move: solve "
                     "K x = f for every displacement.")
    if np.isclose(value, 0.1 / 50.6474, rtol=1e-3):
        return wrong("that is the static deflection of the report's one-mode model, which "
                     "leaves out five of the six modes")
    if np.isclose(value, 1e3 * expected, rtol=1e-3):
        return wrong("the value looks right but in mm: give it in metres")
    return close_to(value, expected, rtol=1e-3, what="the static deflection x1", unit="m",
                    hint_low="too small: is every spring between mass 1 and the walls in K?",
                    hint_high="too large: check that both walls hold the chain")


def check_short_pulse_peak(answer):
    """Peak factor ``max |x| / (F0/k)`` of an undamped oscillator, rectangular pulse, t_d = T_n/5.

    The pulse ends before the first overshoot, so the peak comes after it: the free vibration
    from the state at ``t_d`` has amplitude ``2 sin(pi t_d / T_n)`` static deflections.
    """
    value = _number(answer, "the peak factor", "")
    if not isinstance(value, float):
        return value
    ratio = 0.2
    expected = 2 * np.sin(np.pi * ratio)
    rtol = 5e-3                          # three significant figures are enough
    if np.isclose(value, 2.0, rtol=1e-3):
        return wrong("that is the long-pulse value, reached only when the pulse lasts at least "
                     "half a natural period. This one ends sooner.")
    if np.isclose(value, 1 - np.cos(2 * np.pi * ratio), rtol=1e-3):
        return wrong("that is the displacement when the pulse ends; the mass is still moving "
                     "then, and swings further in the free vibration after the pulse")
    if np.isclose(value, 2 * np.sin(2 * np.pi * ratio), rtol=1e-3) or \
            np.isclose(value, 2 * np.sin(ratio), rtol=1e-3):
        return wrong("check the argument of the sine: it is pi t_d / T_n (radians)")
    if not np.isclose(value, expected, rtol=rtol) and np.isclose(value, expected, rtol=0.03):
        return wrong("close, but not within 0.5 %: give 3 decimals, and keep full precision "
                     "until the end (do not round the sine first)")
    return close_to(value, expected, rtol=rtol, what="the peak factor",
                    hint_low="too small: use the amplitude of the free vibration after the "
                             "pulse, sqrt(x^2 + (v/omega_n)^2) at its end",
                    hint_high="too large: a pulse this short cannot reach the step response's "
                              "overshoot")


def check_impulse(answer):
    """The impulse ``int f dt`` (N s) of Force_1: 1 N held from 5 s to 15 s."""
    value = _number(answer, "the impulse", "N s")
    if not isinstance(value, float):
        return value
    expected = 1.0 * (15.0 - 5.0)
    if np.isclose(value, 1.0, rtol=1e-6):
        return wrong("that is the force in N; the impulse is the force integrated over time "
                     "(N s)")
    if np.isclose(value, 100.0, rtol=1e-6):
        return wrong("that counts samples; multiply by the time step dt, not by 1")
    fb = close_to(value, expected, rtol=1e-3, what="the impulse", unit="N s",
                  hint_low="too small: integrate over the whole pulse, 5 s to 15 s",
                  hint_high="too large: the force is zero outside 5 s to 15 s")
    if not fb:
        return fb
    slowest = 2 * np.pi / modal_analysis(report_system()).omega_n[0]           # s
    return right(f"{fb.reason}. And it is not short: it lasts {15.0 - 5.0:g} s, about "
                 f"{(15.0 - 5.0) / slowest:.1f} times the slowest natural period "
                 f"({slowest:.2f} s), so the chain feels a rectangular pulse (it settles "
                 f"on the static deflection while the force is on), not an impulse")
