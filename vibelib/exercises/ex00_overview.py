"""Checks for the exercises of notebook 00 (overview: the chain of the report's Figure 1).

Exercise 1: how many springs has a chain of 10 masses fixed to walls at both ends?
Exercise 2: the SI unit of a damper coefficient c (the report leaves c1..c7 without values).

Each check returns a :class:`~vibelib.exercises.Feedback`: right, or wrong with a reason that
does not give the answer away.

>>> check_1(None)
Not yet: no answer yet: replace None by a whole number
>>> check_2("N/m")
Not yet: N/m is the unit of a spring stiffness (force per displacement); a damper's force is proportional to the velocity instead
"""

import numpy as np

from .units import UnitError, parse_unit
from ._feedback import right, wrong

__all__ = ["check_1", "check_2", "parse_unit", "UnitError", "EXERCISE_1_MASSES"]

#: The chain of exercise 1: this many masses, fixed at both ends.
EXERCISE_1_MASSES = 10


def _springs(n, left="fixed", right="fixed"):
    # n - 1 springs join neighbours; each fixed end adds one to the wall (report, Figure 1).
    return n - 1 + (left == "fixed") + (right == "fixed")


def check_1(answer):
    """Exercise 1: the number of springs of a 10-mass chain with both ends fixed.

    Parameters
    ----------
    answer : int
        Your count.

    Returns
    -------
    Feedback

    Examples
    --------
    >>> bool(check_1(EXERCISE_1_MASSES - 1))
    False
    """
    if answer is None:
        return wrong("no answer yet: replace None by a whole number")
    if isinstance(answer, bool):
        return wrong("the answer is a number of springs, a whole number, not True or False")
    try:
        value = float(answer)
    except (TypeError, ValueError):
        return wrong(f"the answer should be a whole number of springs, got {answer!r}")
    if not np.isfinite(value) or value != int(value):
        return wrong("a number of springs is a whole number")
    count = int(value)
    n = EXERCISE_1_MASSES
    expected = _springs(n)
    if count == expected:
        return right("n - 1 springs join neighbouring masses and each wall adds one")
    if count == n - 1:
        return wrong("you counted the springs between neighbouring masses; the walls are "
                     "tied on by springs too")
    if count == n:
        return wrong("one wall spring is missing: both ends are fixed")
    if count < n - 1:
        return wrong("too few: every pair of neighbouring masses is joined by a spring")
    return wrong("too many: count one spring per gap, the gaps to the walls included")


# --- units --------------------------------------------------------------------------------
# The one unit parser of the suite (vibelib.units), re-exported: powers of (kg, m, s).


_STIFFNESS = (1, 0, -2)
_DAMPER = (1, 0, -1)


def check_2(answer):
    """Exercise 2: the SI unit of a viscous damper coefficient c (force = c times velocity).

    Any equivalent form is accepted (base units or derived ones).

    Parameters
    ----------
    answer : str
        The unit, e.g. typed as ``"kg m^2"`` (that one is not it).

    Returns
    -------
    Feedback

    Examples
    --------
    >>> bool(check_2("kg m^2"))
    False
    """
    if answer is None:
        return wrong("no answer yet: replace None by the unit, as a string")
    if not isinstance(answer, str):
        return wrong(f"could not read {answer!r} as a unit: type it as a string of N, kg, m "
                     "and s with spaces, /, ^ and parentheses (for example 'kg m^2')")
    try:
        dims = parse_unit(answer)
    except UnitError as error:
        return wrong(f"could not read {answer.strip()!r} as a unit: {error.reason}")
    if dims == _DAMPER:
        return right("c is a force per unit velocity")
    if dims == _STIFFNESS:
        return wrong(f"{answer.strip()} is the unit of a spring stiffness (force per "
                     "displacement); a damper's force is proportional to the velocity instead")
    if dims == (0, 0, 0):
        return wrong("that has no unit, like the damping ratio zeta; but c times a velocity "
                     "must give a force")
    if dims == (0, 0, -1):
        return wrong("that is the unit of a rate such as the damping factor 2 zeta omega_n; c "
                     "also carries a mass")
    if dims == (1, 1, -2):
        return wrong("that is the unit of a force; c is a force divided by a velocity")
    if dims == (0, 1, -1):
        return wrong("that is the unit of a velocity; c is the force per unit of velocity")
    if dims == (1, 2, -3):
        return wrong("that is the unit of a power (a force times a velocity); c is a force "
                     "divided by a velocity")
    return wrong("not a force per velocity: check the powers of kg, m and s")
