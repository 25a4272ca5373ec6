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

import re

import numpy as np

from ._feedback import right, wrong

__all__ = ["check_1", "check_2", "parse_unit", "EXERCISE_1_MASSES"]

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

# SI base dimensions (kg, m, s) of the symbols a student may type.
_UNITS = {"kg": (1, 0, 0), "N": (1, 1, -2), "J": (1, 2, -2), "W": (1, 2, -3),
          "Pa": (1, -1, -2), "m": (0, 1, 0), "s": (0, 0, 1), "rad": (0, 0, 0),
          "1": (0, 0, 0)}
_SUPERSCRIPTS = str.maketrans("⁻¹²³⁴", "-1234")
_TOKEN = re.compile(r"(kg|Pa|rad|N|J|W|m|s|1)(?:\^|\*\*)?(-?\d+)?")


def parse_unit(text):
    """The SI base dimensions (kg, m, s) of a unit typed as text, e.g. ``"N s/m"``.

    Symbols N, J, W, Pa, kg, m, s and rad, separated by spaces, ``*``, ``.`` or ``·``; powers as
    ``^2``, ``**2``, ``2``, ``^-1`` or superscripts; everything after a ``/`` divides.
    Parentheses are ignored.

    Parameters
    ----------
    text : str

    Returns
    -------
    tuple of int
        Powers of (kg, m, s).

    Raises
    ------
    ValueError
        If ``text`` is not a string or holds a symbol other than those above.

    Examples
    --------
    >>> parse_unit("N/m")
    (1, 0, -2)
    >>> parse_unit("kg m s^-2") == parse_unit("N")
    True
    >>> parse_unit("1/s")
    (0, 0, -1)
    """
    if not isinstance(text, str):
        raise ValueError(f"text must be a string such as 'kg m^2', got {text!r}")
    s = text.translate(_SUPERSCRIPTS).replace("**", "^")
    for sep in "·⋅*()":
        s = s.replace(sep, " ")
    if not s.strip():
        raise ValueError("text is empty: type a unit such as 'kg m^2'")
    dims = np.zeros(3, dtype=int)
    sign = 1
    for part in re.split(r"(/)", s):
        if part == "/":
            sign = -1
            continue
        for word in part.replace(".", " ").split():
            pos = 0
            while pos < len(word):
                mt = _TOKEN.match(word, pos)
                if not mt or mt.end() == pos:
                    raise ValueError(f"text: cannot read {word[pos:]!r}; use N, J, W, Pa, kg, "
                                     "m, s with spaces, / and ^")
                symbol, power = mt.group(1), int(mt.group(2) or 1)
                if symbol == "1" and mt.group(2) is None:
                    pass                      # '1/s': the 1 has no dimension
                else:
                    dims += sign * power * np.array(_UNITS[symbol])
                pos = mt.end()
    return tuple(int(d) for d in dims)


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
    try:
        dims = parse_unit(answer)
    except ValueError:
        return wrong(f"could not read {answer!r} as a unit: type a string of N, kg, m and s "
                     "with spaces, / and ^ (for example 'kg m^2')")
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
    if dims == (1, 2, -3):
        return wrong("that is the unit of a power (a force times a velocity); c is a force "
                     "divided by a velocity")
    return wrong("not a force per velocity: check the powers of kg, m and s")
