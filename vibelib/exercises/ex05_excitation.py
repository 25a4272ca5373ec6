"""Exercise checks of notebook 05 (other excitation, report section 6).

Each check takes the student's answer and returns :class:`~vibelib.exercises.Feedback`: right or
wrong and why, never the answer itself.

``check_1(omega)``
    the forcing frequency of ``e^{-t} sin(omega t)`` on mass 1 that gives mass 1 its largest
    peak displacement (the report's damping);
``check_2(unit)``
    the unit of the receptance;
``check_3(amplitude)``
    the steady-state amplitude of mass 1 under ``1 N sin(3 t)`` on mass 1 (the report's damping).
"""

import numpy as np

from ..core import frequency as fr
from . import units
from ..core.damping import rayleigh
from ..core.systems import report_system
from .units import UnitError
from ._feedback import as_number, close_to, right, wrong

__all__ = ["check_1", "check_2", "check_3", "parse_unit", "UnitError", "EXERCISE_1_T_MAX", "EXERCISE_3_OMEGA"]

EXERCISE_1_T_MAX = 20.0        # s: the peak is taken over the first 20 s, as in the explorer
EXERCISE_1_RTOL = 0.01         # an omega whose peak is within 1 % of the largest is accepted
EXERCISE_3_OMEGA = 3.0         # rad/s


def _report():
    return rayleigh(report_system(), 0.1, 0.2)


def _peak(omega):
    return fr.peak_displacement(_report(), omega, mass=1, of=1, t_max=EXERCISE_1_T_MAX)


def check_1(omega):
    """Exercise 1: the omega (rad/s) of ``e^{-t} sin(omega t)`` on mass 1 giving the largest peak.

    The report's chain and damping (alpha = 0.1 1/s, beta = 0.2 s), force on mass 1 only
    (B = e_1), peak of |x_1| over the first 20 s, omega between 0.5 and 50 rad/s: the explorer's
    starting settings. Any omega whose peak is within 1 % of the largest peak is accepted (the
    maximum is broad).

    >>> check_1(None)
    Not yet: omega should be a number in rad/s: put your answer in place of None
    >>> bool(check_1(50.0))
    False
    """
    x = as_number(omega)
    if x is None:
        return wrong("omega should be a number in rad/s: put your answer in place of None"
                     if omega is None else
                     f"omega should be a number in rad/s, not a {type(omega).__name__}")
    if not 0.5 <= x <= 50.0:
        return wrong("the question asks about forcing frequencies from half a rad/s to fifty "
                     "rad/s, the range of the explorer's omega slider")
    grid = np.geomspace(0.5, 50.0, 801)
    peaks = _peak(grid)
    best = grid[np.argmax(peaks)]
    mine = _peak(x)
    if mine >= (1 - EXERCISE_1_RTOL) * peaks.max():
        return right("at this omega the force pumps the most energy into the modes that move "
                     "mass one, before it dies away; the top of the curve is broad, not at a "
                     "natural frequency, because the damping is heavy and the force lasts "
                     "only about a second")
    side = "higher" if best > x else "lower"
    return wrong(f"the peak of mass one is larger at a {side} omega: follow the peak curve "
                 f"of the explorer, at its starting settings, to its top")


def parse_unit(text):
    """The exponents of metre, kilogram and second, in that order, of a unit written as text.

    Read by the suite's one unit parser, :func:`vibelib.units.parse_unit` (see its rules:
    words such as "metres per newton", symbols written together such as ``Ns``, powers by
    ``^``, superscripts or digits, a ``/`` dividing by the one factor after it); only the
    order of the exponents, (m, kg, s), is this module's own. Raises :class:`UnitError`
    (a ``ValueError``) for text it cannot read.

    >>> parse_unit("m/N"), parse_unit("kg^-1 s^2"), parse_unit("1/(N/m)"), parse_unit("s²/kg")
    ((0, -1, 2), (0, -1, 2), (0, -1, 2), (0, -1, 2))
    >>> parse_unit("metres per newton"), parse_unit("m/(N s^2)"), parse_unit("m/s/N")
    ((0, -1, 2), (0, -1, 0), (0, -1, 1))
    """
    d = units.parse_unit(text)
    return (d.m, d.kg, d.s)


_RECEPTANCE = (0, -1, 2)                          # m/N = kg^-1 s^2
_OTHER_UNITS = {
    (0, 1, -2): "that is the unit of stiffness, force per displacement: the receptance is the "
                "other way round, the displacement each newton of force produces",
    (1, 0, 0): "that is a displacement; the receptance is a displacement per unit of force",
    (1, 1, -2): "that is a force; the receptance is a displacement per unit of force",
    (0, -1, 1): "that is the unit of mobility (velocity per force); the receptance relates the "
                "displacement to the force",
    (0, -1, 0): "that is the unit of accelerance (acceleration per force); the receptance "
                "relates the displacement to the force",
    (0, 0, 0): "that has no unit at all; the receptance turns a force into a displacement",
}


def check_2(unit):
    """Exercise 2: the unit of the receptance ``H = (K - omega^2 M + i omega C)^-1``.

    Give it as a string (``"..."``). Every equivalent SI form is accepted: the answer is read
    by :func:`parse_unit` into powers of m, kg and s (N = kg m s^-2) and those are compared.

    >>> check_2(None)
    Not yet: give the unit as a string, e.g. "kg" (in quotes): put it in place of None
    >>> bool(check_2("N/m"))
    False
    """
    if not isinstance(unit, str):
        return wrong('give the unit as a string, e.g. "kg" (in quotes): put it in place of None'
                     if unit is None else
                     'give the unit as a string in quotes, e.g. "kg"')
    try:
        u = parse_unit(unit)
    except UnitError as err:
        return wrong(f"I could not read that unit ({err.reason}): write it with m, kg, s and N, "
                     f"using spaces or * to multiply, / to divide and ^ for powers")
    if u == _RECEPTANCE:
        return right("H multiplies a force in newtons and gives a displacement in metres; the "
                     "matrix it inverts, K - omega^2 M + i omega C, is a dynamic stiffness in "
                     "N/m")
    if u in _OTHER_UNITS:
        return wrong(_OTHER_UNITS[u])
    return wrong("look at x = H F: which unit turns newtons into metres?")


def check_3(amplitude):
    """Exercise 3: the steady-state amplitude |X_1| (m) under ``1 N sin(3 t)`` on mass 1.

    The report's chain and damping (alpha = 0.1 1/s, beta = 0.2 s). Accepted to within 0.5 %.

    >>> check_3(None)
    Not yet: the amplitude should be a number in metres: put your answer in place of None
    """
    x = as_number(amplitude)
    if x is None:
        return wrong("the amplitude should be a number in metres: put your answer in place of "
                     "None" if amplitude is None else
                     f"the amplitude should be a number in metres, not a "
                     f"{type(amplitude).__name__}")
    s = _report()
    H = fr.receptance(s, EXERCISE_3_OMEGA, mass=1)[0, 0]
    expected = abs(H)
    rtol = 5e-3
    if np.isclose(x, expected, rtol=rtol):
        return right("the amplitude is |H_11| times the force amplitude; its phase, "
                     "angle(H_11), says how far mass one lags behind the force")
    if x < 0:
        return wrong("an amplitude |X| is a magnitude: it is positive")
    if np.isclose(x, 1e3 * expected, rtol=rtol):
        return wrong("that looks like millimetres: give the amplitude in metres")
    if np.isclose(x, np.linalg.inv(s.K)[0, 0], rtol=rtol):
        return wrong("that is the static deflection (omega = 0); at this frequency inertia "
                     "and damping change it: use K - omega^2 M + i omega C")
    undamped = fr.receptance(report_system(), EXERCISE_3_OMEGA, mass=1)[0, 0]
    if np.isclose(x, abs(undamped), rtol=rtol):
        return wrong("that is the undamped amplitude: include the report's damping "
                     "C = alpha M + beta K")
    if np.isclose(x, abs(H.real), rtol=rtol) or np.isclose(x, abs(H.imag), rtol=rtol):
        return wrong("that is only the real or the imaginary part of H_11: the amplitude is "
                     "its modulus")
    return close_to(x, expected, rtol=rtol, what="the amplitude", unit="m")
