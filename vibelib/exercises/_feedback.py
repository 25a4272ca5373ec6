"""The feedback object every exercise check returns."""

import html
import numbers

import numpy as np


class Feedback:
    """Right or wrong, with a reason that never gives the answer away.

    >>> right("the units match")
    Right: the units match
    >>> bool(wrong("check the sign"))
    False
    """

    def __init__(self, ok, reason):
        self.ok = bool(ok)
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

    >>> as_number("6"), as_number(6.0), as_number(True), as_number("six")
    (6.0, 6.0, None, None)
    """
    if isinstance(answer, str):
        try:
            answer = float(answer.strip())
        except ValueError:
            return None
    if isinstance(answer, bool) or not isinstance(answer, (numbers.Real, np.floating,
                                                            np.integer)):
        return None
    x = float(answer)
    return x if np.isfinite(x) else None


def right(reason):
    return Feedback(True, reason)


def wrong(reason):
    return Feedback(False, reason)


def close_to(answer, expected, rtol=1e-3, what="your answer", hint_low=None, hint_high=None,
             unit=""):
    """Compare a numeric answer with the expected value without revealing it.

    Returns Feedback saying whether it is within ``rtol``, and if not whether it is too low or
    too high (and by roughly what factor, when that points at a common slip: a factor 2, 2 pi,
    or the square).
    """
    try:
        a = np.asarray(answer, dtype=float)
    except (TypeError, ValueError):
        return wrong(f"{what} should be a number{' in ' + unit if unit else ''}, "
                     f"got {answer!r}")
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
