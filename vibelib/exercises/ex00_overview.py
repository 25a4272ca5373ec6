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

# SI base dimensions (kg, m, s) of the symbols a student may type.
_UNITS = {"kg": (1, 0, 0), "N": (1, 1, -2), "J": (1, 2, -2), "W": (1, 2, -3),
          "Pa": (1, -1, -2), "m": (0, 1, 0), "s": (0, 0, 1), "rad": (0, 0, 0),
          "1": (0, 0, 0)}
_SUPERSCRIPTS = str.maketrans("⁻¹²³⁴", "-1234")
# One token: a unit symbol with an optional power, a parenthesis, an operator, or a space.
_LEXEME = re.compile(r"\s+|(?P<unit>kg|Pa|rad|N|J|W|m|s|1)(?:\^?(?P<power>-?\d+))?"
                     r"|(?P<op>[()/*])(?:(?<=\))\^?(?P<gpower>-?\d+))?")
_HOW = "use N, J, W, Pa, kg, m and s, with spaces, /, ^ and parentheses"


class UnitError(ValueError):
    """A unit that cannot be read; ``reason`` says why, in words fit for a student."""

    def __init__(self, text, reason):
        super().__init__(f"text {text!r}: {reason}")
        self.reason = reason


def _tokens(text, s):
    """[(kind, value, power)] with kind 'unit', '(', ')', '/' or '*'; ')' carries its power."""
    out, pos = [], 0
    while pos < len(s):
        mt = _LEXEME.match(s, pos)
        if not mt:
            raise UnitError(text, f"cannot read {s[pos:]!r}; {_HOW}")
        pos = mt.end()
        if mt.group("unit"):
            symbol, power = mt.group("unit"), mt.group("power")
            # '1/s': a bare 1 has no dimension; 'm2' and 'm^2' are powers.
            out.append(("unit", np.array(_UNITS[symbol]), int(power or 1)))
        elif mt.group("op"):
            out.append((mt.group("op"), None, int(mt.group("gpower") or 1)))
    return out


def _parse_group(text, toks, i, depth):
    """Parse ``factor (['*'] factor | '/' factor)*`` from toks[i]; return (dims, next index).

    A divisor is one factor: a unit with its power or a parenthesised group. Anything
    multiplied on after it ('N/m s', 'N/m*s') is refused as ambiguous.
    """
    dims = np.zeros(3, dtype=int)
    expect_factor, dividing, after_divisor = True, False, False
    empty = True
    while i < len(toks):
        kind, value, power = toks[i]
        if kind == ")":
            if depth == 0:
                raise UnitError(text, "a ')' has no matching '('")
            break
        if kind in "/*":
            if expect_factor:
                raise UnitError(text, f"a '{kind}' needs a unit on each side; {_HOW}")
            dividing = kind == "/"
            if kind == "*" and after_divisor:
                raise UnitError(text, "it is ambiguous: after a '/' put the whole divisor in "
                                      "parentheses, like 'kg/(m s^2)'")
            expect_factor = True
            i += 1
            continue
        # a factor: a unit, or a group in parentheses
        if after_divisor and not dividing:
            raise UnitError(text, "it is ambiguous: after a '/' put the whole divisor in "
                                  "parentheses, like 'kg/(m s^2)'")
        if kind == "unit":
            f, i = value * power, i + 1
        else:                                             # '('
            f, i = _parse_group(text, toks, i + 1, depth + 1)
            if i >= len(toks):
                raise UnitError(text, "a '(' is not closed by a ')'")
            f, i = f * toks[i][2], i + 1                  # the ')' and its power
        dims = dims - f if dividing else dims + f
        after_divisor, dividing, expect_factor, empty = dividing, False, False, False
    if empty:
        raise UnitError(text, "a pair of parentheses holds no unit")
    if expect_factor:
        raise UnitError(text, f"a '/' or '*' at the end needs a unit after it; {_HOW}")
    return dims, i


def parse_unit(text):
    """The SI base dimensions (kg, m, s) of a unit typed as text, e.g. ``"kg/(m s^2)"``.

    Symbols N, J, W, Pa, kg, m, s and rad (and 1, as in ``1/s``); a product is written with
    spaces, ``*``, ``.`` or ``·``; powers as ``^2``, ``**2``, ``2``, ``^-1`` or superscripts, on a
    symbol or on a group in parentheses. A ``/`` divides by the one factor that follows it: a
    symbol with its power or a group in parentheses, and ``a/b/c`` is ``a/(b c)``. Writing more
    factors after a ``/`` without parentheses (``"kg/m s"``) is ambiguous and refused.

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
        If ``text`` is not a string, holds a symbol other than those above, has unbalanced
        parentheses, or is ambiguous. Its ``reason`` attribute says why in plain words.

    Examples
    --------
    >>> parse_unit("N/m")
    (1, 0, -2)
    >>> parse_unit("kg m s^-2") == parse_unit("N")
    True
    >>> parse_unit("1/s")
    (0, 0, -1)

    Parentheses group, and a power applies to the whole group (a pressure, Pa):

    >>> parse_unit("kg/(m s^2)")
    (1, -1, -2)
    >>> parse_unit("N/(m/s)^2") == parse_unit("kg/m")
    True
    >>> parse_unit("kg/m s")
    Traceback (most recent call last):
    ...
    vibelib.exercises.ex00_overview.UnitError: text 'kg/m s': it is ambiguous: after a '/' put the whole divisor in parentheses, like 'kg/(m s^2)'
    """
    if not isinstance(text, str):
        raise ValueError(f"text must be a string such as 'kg m^2', got {text!r}")
    s = text.translate(_SUPERSCRIPTS).replace("**", "^")
    for sep in "·⋅.":
        s = s.replace(sep, "*")
    if not s.strip():
        raise UnitError(text, "it is empty: type a unit such as 'kg m^2'")
    dims, _ = _parse_group(text, _tokens(text, s), 0, 0)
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
