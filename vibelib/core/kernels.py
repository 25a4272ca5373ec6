"""Closed-form convolution integrals used by the exact modal response.

For a first-order mode ``y' = s y + g`` and a force piece ``g = (c0 + c1 tau) e^(lam tau)``,
every response needed is a combination of

    K_mj(s, lam, T) = int_0^T (T - tau)^m tau^j e^(s (T - tau)) e^(lam tau) d tau,  m, j in {0, 1},

which, with ``u = tau / T``, is ``T^(m+j+1)`` times ``int_0^1 (1-u)^m u^j e^(sT(1-u) + lam T u) du``.
Factoring out whichever of ``e^(sT)``, ``e^(lam T)`` is larger leaves an integral
``F_mj(z) = int_0^1 (1-u)^m u^j e^(z u) du`` with ``Re z <= 0``, evaluated by its power series
near 0 and in closed form elsewhere: nothing overflows and nothing cancels catastrophically,
for under-, critically and over-damped modes alike.
"""

import math

import numpy as np

__all__ = ["exprel", "F", "K", "impulse_pair"]

_SERIES_RADIUS = 2.0
_SERIES_TERMS = 32
_FACT = np.array([math.factorial(k) for k in range(_SERIES_TERMS)], dtype=float)


def _series_coeffs(m, j):
    k = np.arange(_SERIES_TERMS)
    p = j + k
    denom = (p + 1.0) if m == 0 else (p + 1.0) * (p + 2.0)
    return 1.0 / (_FACT * denom)


_COEFFS = {(m, j): _series_coeffs(m, j)[::-1] for m in (0, 1) for j in (0, 1)}


def exprel(z):
    """``(e^z - 1) / z``, 1 at z = 0, accurate to rounding for real or complex ``z``.

    ``int_0^1 e^(z u) du`` = ``F_00(z)``: the relative error of ``expm1(z) / z`` stays at
    rounding near 0 (numpy's complex ``expm1`` was checked against mpmath to 5e-16), where
    ``(exp(z) - 1) / z`` loses every digit. This is the one copy in vibelib (the frequency
    response uses it too).

    Parameters
    ----------
    z : complex or array_like
        Any shape.

    Returns
    -------
    ndarray of complex
        The shape of ``z``.

    Examples
    --------
    >>> complex(exprel(1e-20))
    (1+0j)
    >>> bool(np.isclose(exprel(1.0), np.e - 1, rtol=1e-15))
    True
    """
    z = np.asarray(z, dtype=complex)
    zero = z == 0
    zs = np.where(zero, 1.0, z)
    return np.where(zero, 1.0, np.expm1(zs) / zs)


def F(m, j, z):
    """``F_mj(z) = int_0^1 (1-u)^m u^j e^(z u) du`` for complex ``z`` with ``Re z <= 0``.

    Parameters
    ----------
    m, j : {0, 1}
        The powers of ``1 - u`` and ``u``.
    z : complex or array_like
        Any shape, ``Re z <= 0`` (larger values overflow sooner, but are not refused).

    Returns
    -------
    ndarray of complex
        The shape of ``z``: the power series for ``|z| < 2``, the closed form elsewhere.

    Examples
    --------
    >>> complex(F(1, 1, 0.0)).real        # int_0^1 (1-u) u du
    0.16666666666666666
    """
    if (m, j) == (0, 0):
        return exprel(z)
    z = np.asarray(z, dtype=complex)
    out = np.empty(z.shape, dtype=complex)
    small = np.abs(z) < _SERIES_RADIUS
    if small.any():
        zs = z[small]
        acc = np.zeros(zs.shape, dtype=complex)
        for c in _COEFFS[(m, j)]:  # Horner
            acc = acc * zs + c
        out[small] = acc
    big = ~small
    if big.any():
        zb = z[big]
        ez = np.exp(zb)
        if (m, j) == (0, 1):
            val = (ez * (zb - 1) + 1) / zb ** 2
        elif (m, j) == (1, 0):
            val = (ez - 1 - zb) / zb ** 2
        else:
            val = (ez * (zb - 2) + zb + 2) / zb ** 3
        out[big] = val
    return out


def K(m, j, s, lam, T):
    """``K_mj = int_0^T (T-tau)^m tau^j e^(s(T-tau)) e^(lam tau) d tau`` (broadcasting).

    Parameters
    ----------
    m, j : {0, 1}
        The powers of ``T - tau`` and ``tau``.
    s : complex or ndarray
        The mode's root (1/s), ``Re s <= 0``.
    lam : complex or ndarray
        The force piece's exponent (1/s), ``Re lam <= 0`` or the scalar 0.
    T : float or ndarray
        Elapsed times (s), >= 0.

    Returns
    -------
    ndarray of complex
        Broadcast shape of the inputs (s^(m+j+1)).

    Examples
    --------
    >>> complex(K(0, 0, 0j, 0, 2.0)).real      # int_0^2 d tau
    2.0
    """
    A = s * T
    if np.isscalar(lam) and lam == 0:
        # Polynomial force (constants, ramps): Re(sT) <= 0 already, no factoring needed.
        return T ** (m + j + 1) * F(j, m, A)
    B = lam * T
    first = A.real >= B.real
    z = np.where(first, B - A, A - B)
    pref = np.exp(np.where(first, A, B))
    if m == j:
        val = F(m, j, z)
    else:
        val = np.where(first, F(m, j, z), F(j, m, z))
    return T ** (m + j + 1) * pref * val


def impulse_pair(s1, s2, T):
    """``h(T) = (e^(s1 T) - e^(s2 T)) / (s1 - s2)`` and its derivative, stable as s1 -> s2.

    ``h = T e^(s1 T) F_00(-(s1 - s2) T)`` needs no division by ``s1 - s2``.

    Parameters
    ----------
    s1, s2 : complex or ndarray
        The roots (1/s), ``Re s1 >= Re s2``.
    T : float or ndarray
        Elapsed times (s), >= 0.

    Returns
    -------
    h, hd : ndarray of complex
        ``h`` (s) and ``dh/dT`` (dimensionless).

    Examples
    --------
    >>> h, hd = impulse_pair(-1.0 + 0j, -1.0 + 0j, 1.0)     # double root: h = T e^(-T)
    >>> bool(np.isclose(h.real, np.exp(-1.0))), bool(np.isclose(hd.real, 0.0))
    (True, True)
    """
    d = s1 - s2
    h = T * np.exp(s1 * T) * exprel(-d * T)
    hd = s1 * h + np.exp(s2 * T)
    return h, hd
