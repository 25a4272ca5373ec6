"""The feedback object every exercise check returns."""

import html
import numbers

import numpy as np


#: Longest piece of a student's text quoted back in a message (characters).
QUOTE_LIMIT = 40
#: Longest reason a Feedback shows (characters).
MAX_REASON = 600


def quote(text, limit=QUOTE_LIMIT):
    """A student's text quoted for a message, cut short so a huge answer is never echoed whole.

    Parameters
    ----------
    text : str or object
        The answer (anything else is quoted by its ``repr``).
    limit : int
        Most characters of the text shown.

    Returns
    -------
    str
        ``'k1 +'`` in quotes, or the first ``limit`` characters, an ellipsis and the length.

    Examples
    --------
    >>> quote("k1 +")
    "'k1 +'"
    >>> quote("k" * 1_000_000)
    "'kkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkk...' (1000000 characters)"
    """
    if not isinstance(text, str):
        text = repr(text) if not isinstance(text, (list, tuple, dict, set)) \
            else f"a {type(text).__name__}"
        return text if len(text) <= limit else text[:limit] + "..."
    if len(text) <= limit:
        return repr(text)
    return repr(text[:limit] + "...") + f" ({len(text)} characters)"


class Feedback:
    """Right or wrong, with a reason that never gives the answer away.

    Parameters
    ----------
    ok : bool
        Whether the answer is right.
    reason : str
        Why, in words for the student (never the expected value).

    >>> right("the units match")
    Right: the units match
    >>> bool(wrong("check the sign"))
    False
    """

    def __init__(self, ok, reason):
        self.ok = bool(ok)
        reason = str(reason)
        # A last guard: no check may echo a huge answer whole into the notebook.
        if len(reason) > MAX_REASON:
            reason = reason[:MAX_REASON] + "..."
        self.reason = reason

    def __bool__(self):
        return self.ok

    def __repr__(self):
        return f"{'Right' if self.ok else 'Not yet'}: {self.reason}"

    def _repr_html_(self):
        color, mark = ("#009E73", "&#10004;") if self.ok else ("#D55E00", "&#10008;")
        word = "Right" if self.ok else "Not yet"
        return (f"<div style='color:{color};font-weight:bold'>{mark} {word}: "
                f"<span style='font-weight:normal'>{html.escape(self.reason)}</span></div>")


def as_number(answer):
    """A student's answer as one finite float, or None when it is not one.

    Accepts ints, floats, numpy scalars and numeric strings ("6", " 2.5e-3 "); not booleans.
    :func:`read_number` gives the message that goes with a None.

    Parameters
    ----------
    answer : object
        The answer.

    Returns
    -------
    float or None

    >>> as_number("6"), as_number(6.0), as_number(True), as_number("six")
    (6.0, 6.0, None, None)
    """
    return read_number(answer, "the answer")[0]          # one reading of a number


def read_number(answer, what, unit=""):
    """A numeric answer as a float, or the Feedback that says why it is not one.

    The one reading of a number for every check: ints, floats, numpy scalars and numeric
    strings (``"6"``, ``" 2.5e-3 "``) are numbers; None (the placeholder), True/False, other
    text, lists and NaN or inf each get their own message, and a long text is not echoed whole.

    Parameters
    ----------
    answer : object
        What the student put in place of None.
    what : str
        How the quantity is named ("the frequency").
    unit : str
        Its unit, for the message ("rad/s"); "" for none.

    Returns
    -------
    (float, None) or (None, Feedback)

    Examples
    --------
    >>> read_number(" 6.5 ", "the frequency", "rad/s")
    (6.5, None)
    >>> read_number(None, "the frequency", "rad/s")[1]
    Not yet: no answer yet: put your value of the frequency (a number in rad/s) in place of None
    >>> read_number("1e999", "the frequency", "rad/s")[1]
    Not yet: the frequency must be a finite number, got '1e999'
    >>> read_number("six", "the frequency")[1]
    Not yet: the frequency should be a number, got the text 'six'
    """
    in_unit = f" in {unit}" if unit else ""
    if answer is None:
        return None, wrong(f"no answer yet: put your value of {what} (a number{in_unit}) in "
                           "place of None")
    if isinstance(answer, (bool, np.bool_)):
        return None, wrong(f"{what} should be a number{in_unit}, not {bool(answer)!r}")
    if isinstance(answer, str):
        try:
            x = float(answer.strip())
        except ValueError:
            return None, wrong(f"{what} should be a number{in_unit}, got the text "
                               f"{quote(answer)}")
        if not np.isfinite(x):
            return None, wrong(f"{what} must be a finite number, got {quote(answer)}")
        return x, None
    if not isinstance(answer, (numbers.Real, np.floating, np.integer)):
        return None, wrong(f"{what} should be one number{in_unit}, got {quote(answer)}")
    x = float(answer)
    if not np.isfinite(x):
        return None, wrong(f"{what} must be a finite number, got {x}")
    return x, None


def right(reason):
    """A Feedback that says Right.

    Parameters
    ----------
    reason : str
        Why it is right (what the answer shows).

    Returns
    -------
    Feedback
    """
    return Feedback(True, reason)


def wrong(reason):
    """A Feedback that says Not yet.

    Parameters
    ----------
    reason : str
        What to look at, never the expected value.

    Returns
    -------
    Feedback
    """
    return Feedback(False, reason)


def close_to(answer, expected, rtol=1e-3, what="your answer", hint_low=None, hint_high=None,
             unit=""):
    """Compare a numeric answer with the expected value without revealing it.

    Returns Feedback saying whether it is within ``rtol``, and if not whether it is too low or
    too high (and by roughly what factor, when that points at a common slip: a factor 2, 2 pi,
    or the square).

    Parameters
    ----------
    answer : float or array_like
        The student's value(s).
    expected : float or array_like
        The value(s) computed by the check (never shown).
    rtol : float
        Relative tolerance.
    what : str
        How the quantity is named in the message.
    hint_low, hint_high : str, optional
        Messages for an answer below or above the expected value.
    unit : str
        The unit, for the message.

    Returns
    -------
    Feedback
    """
    try:
        a = np.asarray(answer, dtype=float)
    except (TypeError, ValueError):
        return wrong(f"{what} should be a number{' in ' + unit if unit else ''}, "
                     f"got {quote(answer)}")
    e = np.asarray(expected, dtype=float)
    if a.shape != e.shape:
        return wrong(f"{what} should have shape {e.shape} (got {a.shape})")
    if not np.all(np.isfinite(a)):
        return wrong(f"{what} must be finite")
    if np.allclose(a, e, rtol=rtol, atol=1e-12 * max(np.abs(e).max(), 1.0)):
        return right(f"{what} is correct to within {rtol:.0e} relative")
    if a.ndim == 0 and e != 0 and a != 0:
        ratio = float(a / e)
        for factor, name in ((2.0, "a factor of 2"), (2 * np.pi, "a factor of 2 pi"),
                             (np.pi, "a factor of pi")):
            if np.isclose(ratio, factor, rtol=rtol) or np.isclose(ratio, 1 / factor, rtol=rtol):
                return wrong(f"{what} is off by {name}: check the formula's constants")
        if np.isclose(ratio, float(e), rtol=rtol) or np.isclose(a, np.sqrt(abs(e)), rtol=rtol) \
                and abs(e) > 1:
            return wrong(f"{what} looks squared or square-rooted once too often")
        if a < e:
            return wrong(hint_low or f"{what} is too small")
        return wrong(hint_high or f"{what} is too large")
    bad = int(np.sum(~np.isclose(a, e, rtol=rtol)))
    return wrong(f"{bad} of the {e.size} values of {what} are not right yet")
