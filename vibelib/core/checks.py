"""Input checks shared by the modules: each raises ``ValueError`` naming the parameter."""

import numbers

import numpy as np


def finite_array(name, value, ndim=None, dtype=float):
    """Return ``value`` as a float array, or raise ValueError naming ``name``."""
    try:
        arr = np.asarray(value, dtype=dtype)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be numeric, got {value!r}") from None
    if ndim is not None and arr.ndim != ndim:
        shape = {0: "a number", 1: "a 1-D sequence", 2: "a 2-D matrix"}[ndim]
        raise ValueError(f"{name} must be {shape}, got an array of shape {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite (no NaN or inf)")
    return arr


def real_number(name, value, minimum=None, strict=False, allow_none=False):
    """Return ``value`` as a float, checking it is finite and (optionally) bounded below."""
    if value is None and allow_none:
        return None
    if isinstance(value, bool) or not isinstance(value, (numbers.Real, np.floating, np.integer)):
        raise ValueError(f"{name} must be a real number, got {value!r}")
    x = float(value)
    if not np.isfinite(x):
        raise ValueError(f"{name} must be finite, got {x}")
    if minimum is not None:
        if strict and not x > minimum:
            raise ValueError(f"{name} must be greater than {minimum}, got {x}")
        if not strict and not x >= minimum:
            raise ValueError(f"{name} must be at least {minimum}, got {x}")
    return x


def square_matrix(name, value, n=None):
    arr = finite_array(name, value, ndim=2)
    if arr.shape[0] != arr.shape[1]:
        raise ValueError(f"{name} must be square, got shape {arr.shape}")
    if n is not None and arr.shape[0] != n:
        raise ValueError(f"{name} must be {n}x{n} to match M, got shape {arr.shape}")
    scale = max(np.abs(arr).max(), 1.0) if arr.size else 1.0
    if not np.allclose(arr, arr.T, rtol=0, atol=1e-10 * scale):
        raise ValueError(f"{name} must be symmetric; {name} - {name}.T has largest entry "
                         f"{np.abs(arr - arr.T).max():.3g}")
    return 0.5 * (arr + arr.T)


def time_vector(t, name="t"):
    t = finite_array(name, t, ndim=1)
    if t.size < 2:
        raise ValueError(f"{name} must hold at least two times")
    if np.any(np.diff(t) <= 0):
        raise ValueError(f"{name} must be strictly increasing")
    return t


def choice(name, value, allowed):
    if value not in allowed:
        raise ValueError(f"{name} must be one of {', '.join(map(repr, allowed))}; got {value!r}")
    return value
