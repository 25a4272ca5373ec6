"""Checks for the exercises of notebook 01 (Lagrange's equations, report section 2).

Exercise 1: the entry in row 3, column 3 of the stiffness matrix K of the report's six-mass
chain, in symbols (a sympy expression or a string such as ``"k1 - m2"``).

Exercise 2: the numeric K (N/m) of a chain of three masses fixed to a wall at the left and free
at the right, with k1 = 300 N/m (wall to mass 1), k2 = 200 N/m and k3 = 100 N/m.

Exercise 3: the symbolic damping matrix C of a chain of three masses free at the left and fixed
at the right, in c1, c2, c3 (c1 joins masses 1 and 2, c3 joins mass 3 to the wall).

Answers are compared with :func:`sympy.simplify` of the difference (exercise 2: numerically), and
a wrong matrix is told which entries are wrong, by position, never what they should be. A string
answer is read with :func:`sympy.parse_expr`; symbol names ``k3`` and ``k_3`` are the same.

>>> check_1(None)
Not yet: no answer yet: replace None by your expression, e.g. as a string
>>> check_2([[0, 0, 0], [0, 0, 0], [0, 0, 0]])
Not yet: K of a chain tied to a wall is not all zeros: the springs store energy when the masses move
"""

import re

import numpy as np
import sympy as sp

from ._feedback import right, wrong

__all__ = ["check_1", "check_2", "check_3", "parse_expression", "EXERCISE_2_SPRINGS"]

#: Exercise 2: k1 (wall to mass 1), k2, k3 in N/m; fixed at the left, free at the right.
EXERCISE_2_SPRINGS = (300.0, 200.0, 100.0)

_WORDS = ("one", "two", "three", "four", "five", "six", "seven", "eight", "nine")


def _symbol(name):
    return sp.Symbol(name, positive=True)


def _normalise(expr):
    """Every symbol as the positive symbol of the same name, underscores dropped (k_3 -> k3)."""
    return expr.xreplace({s: _symbol(s.name.replace("_", "")) for s in expr.free_symbols})


def parse_expression(answer, what="the answer"):
    """An answer (sympy expression, number or string) as a sympy expression in positive symbols.

    Parameters
    ----------
    answer : str, number or sympy.Expr
    what : str
        How to name the answer in the error message.

    Returns
    -------
    sympy.Expr

    Raises
    ------
    ValueError
        If the answer cannot be read.

    Examples
    --------
    >>> parse_expression("k_1 + 2*k2")
    k1 + 2*k2
    >>> parse_expression("k1 +")
    Traceback (most recent call last):
    ...
    ValueError: could not read the answer 'k1 +' as an expression; write it like 'k1 - 2*m2'
    """
    if isinstance(answer, bool) or answer is None:
        raise ValueError(f"{what} is missing: give an expression such as 'k1 - 2*m2'")
    if isinstance(answer, str):
        text = answer.strip()
        names = set(re.findall(r"[A-Za-z_]\w*", text))
        local = {name: _symbol(name.replace("_", "")) for name in names}
        try:
            expr = sp.parse_expr(text, local_dict=local)
        except Exception:          # SyntaxError, TokenError, TypeError...: all mean unreadable
            raise ValueError(f"could not read {what} {answer!r} as an expression; write it "
                             "like 'k1 - 2*m2'") from None
    else:
        try:
            expr = sp.sympify(answer, strict=True)
        except (sp.SympifyError, TypeError):
            raise ValueError(f"{what} must be a sympy expression, a number or a string, "
                             f"got {answer!r}") from None
    if not isinstance(expr, sp.Expr):
        raise ValueError(f"{what} must be one expression, got {expr!r}")
    return _normalise(expr)


def _position(i, j):
    return f"(row {_WORDS[i]}, column {_WORDS[j]})"


def _listing(cells):
    names = [_position(i, j) for i, j in cells]
    return names[0] if len(names) == 1 else ", ".join(names[:-1]) + " and " + names[-1]


def _letters(expr):
    return {re.sub(r"\d+$", "", s.name) for s in expr.free_symbols}


# --- exercise 1 ---------------------------------------------------------------------------

def _expected_1():
    return _symbol("k3") + _symbol("k4")


def check_1(answer):
    """Exercise 1: K in row 3, column 3 of the report's chain (mass 3's own stiffness).

    Parameters
    ----------
    answer : sympy.Expr or str

    Returns
    -------
    Feedback

    Examples
    --------
    >>> bool(check_1("k3"))
    False
    """
    if answer is None:
        return wrong("no answer yet: replace None by your expression, e.g. as a string")
    try:
        a = parse_expression(answer)
    except ValueError as error:
        return wrong(str(error))
    e = _expected_1()
    if sp.simplify(a - e) == 0:
        return right("a diagonal entry of K adds up every spring attached to that mass")
    letters = _letters(a)
    if letters - {"k"}:
        return wrong("K holds stiffnesses only: no masses, dampers or other symbols, just "
                     "spring symbols k followed by their number")
    poly = sp.Poly(a, *sorted(a.free_symbols, key=lambda s: s.name)) if a.free_symbols else None
    if poly is None:
        return wrong("an entry of the symbolic K is written in the spring symbols, not as a "
                     "number")
    if poly.total_degree() != 1 or a.as_coeff_Add()[0] != 0:
        return wrong("an entry of K is a plain sum of stiffnesses: no products, powers or "
                     "constants")
    coeffs = {s: a.coeff(s) for s in a.free_symbols}
    if any(c < 0 for c in coeffs.values()):
        return wrong("a diagonal entry of K is positive: it is the force on a mass per unit of "
                     "its own displacement, every spring it touches pulling it back")
    want = set(e.free_symbols)
    have = set(coeffs)
    if have - want:
        return wrong("a spring in your answer is not attached to that mass")
    if want - have:
        return wrong("a spring attached to that mass is missing: it has a neighbour on each side")
    return wrong("each spring attached to the mass counts once, with coefficient one")


# --- exercise 2 ---------------------------------------------------------------------------

def _expected_2():
    k1, k2, k3 = EXERCISE_2_SPRINGS
    return np.array([[k1 + k2, -k2, 0.0],
                     [-k2, k2 + k3, -k3],
                     [0.0, -k3, k3]])


def check_2(answer):
    """Exercise 2: the numeric K (N/m) of the fixed-free three-mass chain.

    Parameters
    ----------
    answer : 3 x 3 array_like of numbers

    Returns
    -------
    Feedback

    Examples
    --------
    >>> bool(check_2(np.eye(3)))
    False
    """
    if answer is None:
        return wrong("no answer yet: replace None by a three-by-three list of numbers")
    try:
        a = np.array(answer, dtype=float)
    except (TypeError, ValueError):
        return wrong("K should be a three-by-three list of numbers (N/m), like "
                     "[[a, b, c], [d, e, f], [g, h, i]]")
    if a.shape != (3, 3):
        return wrong("K of a chain of three masses is a three-by-three matrix, one row and "
                     "one column per mass")
    if not np.all(np.isfinite(a)):
        return wrong("every entry of K must be a finite number")
    e = _expected_2()
    if np.allclose(a, e, rtol=1e-9, atol=1e-9):
        return right("each diagonal entry adds the springs on that mass, each neighbour pair "
                     "shares minus their spring")
    if not np.any(a):
        return wrong("K of a chain tied to a wall is not all zeros: the springs store energy "
                     "when the masses move")
    if not np.allclose(a, a.T):
        return wrong("K must be symmetric: the force on mass i per unit displacement of mass j "
                     "equals the force on j per unit displacement of i")
    off = a[~np.eye(3, dtype=bool)]
    if np.any(off > 0):
        return wrong("off-diagonal entries of a chain's K are negative or zero: pushing one "
                     "mass pulls its neighbour along")
    bad = [(i, j) for i in range(3) for j in range(3) if not np.isclose(a[i, j], e[i, j])]
    hint = ""
    if not np.isclose(a[2].sum(), 0.0):
        hint = "; the last mass is free on its right, so its row sums to zero"
    return wrong(f"{'this entry is' if len(bad) == 1 else 'these entries are'} not right yet: "
                 f"{_listing(bad)}{hint}")


# --- exercise 3 ---------------------------------------------------------------------------

def _expected_3():
    c1, c2, c3 = (_symbol(f"c{i}") for i in (1, 2, 3))
    return sp.Matrix([[c1, -c1, 0], [-c1, c1 + c2, -c2], [0, -c2, c2 + c3]])


def check_3(answer):
    """Exercise 3: the symbolic C of the free-fixed three-mass chain (dampers c1, c2, c3).

    Parameters
    ----------
    answer : sympy.Matrix or 3 x 3 nested list of expressions or strings

    Returns
    -------
    Feedback

    Examples
    --------
    >>> bool(check_3([["c1", "0", "0"], ["0", "c2", "0"], ["0", "0", "c3"]]))
    False
    """
    if answer is None:
        return wrong("no answer yet: replace None by a three-by-three list of expressions")
    try:
        rows = [list(r) for r in (answer.tolist() if hasattr(answer, "tolist") else answer)]
    except TypeError:
        return wrong("C should be a three-by-three list of expressions, like "
                     "[['a', 'b', 'c'], ['d', 'e', 'f'], ['g', 'h', 'i']]")
    if len(rows) != 3 or any(len(r) != 3 for r in rows):
        return wrong("C of a chain of three masses is a three-by-three matrix, one row and "
                     "one column per mass")
    try:
        a = sp.Matrix([[parse_expression(x, "an entry") for x in r] for r in rows])
    except ValueError as error:
        return wrong(str(error))
    e = _expected_3()
    diff = (a - e).applyfunc(sp.simplify)
    if diff.is_zero_matrix:
        return right("C has the pattern of K, with each damper where its spring is")
    letters = set().union(*(_letters(x) for x in a))
    if letters - {"c"}:
        return wrong("C holds damper coefficients only: use c followed by the damper's number")
    if (a - a.T).applyfunc(sp.simplify) != sp.zeros(3, 3):
        return wrong("C must be symmetric, like K: it comes from the quadratic form D")
    bad = [(i, j) for i in range(3) for j in range(3) if diff[i, j] != 0]
    hint = ""
    if sp.simplify(sum(a[0, :])) != 0:
        hint = "; the first mass has no wall on its left, so its row sums to zero"
    return wrong(f"{'this entry is' if len(bad) == 1 else 'these entries are'} not right yet: "
                 f"{_listing(bad)}{hint}")
