"""Linear mass-spring-damper systems ``M x'' + C x' + K x = f`` (report, section 2).

Two constructors: :func:`chain` builds the report's Figure 1 for any number of masses, and
:class:`System` takes any symmetric matrices. A chain keeps its tridiagonal structure, so that the
modal analysis of a long chain needs no dense O(N^3) work.
"""

import numpy as np

from . import checks

__all__ = ["System", "Chain", "chain", "report_system", "report_one_mode_system"]

#: The report's Figure 1: masses (kg) and springs (N/m), numbered from the left.
REPORT_MASSES = (10.0, 20.0, 30.0, 20.0, 40.0, 60.0)
REPORT_SPRINGS = (200.0, 200.0, 300.0, 300.0, 300.0, 400.0, 400.0)


class System:
    """A linear system ``M x'' + C x' + K x = f(t)`` with ``n`` degrees of freedom.

    Parameters
    ----------
    M : (n, n) array_like
        Mass matrix (kg), symmetric positive definite. It need not be diagonal.
    K : (n, n) array_like
        Stiffness matrix (N/m), symmetric positive semidefinite (a zero eigenvalue is a
        rigid-body mode).
    C : (n, n) array_like, optional
        Viscous damping matrix (N s/m), symmetric positive semidefinite. Zeros if omitted.

    Examples
    --------
    A single-degree-of-freedom oscillator, 2 kg on 50 N/m:

    >>> s = System([[2.0]], [[50.0]])
    >>> s.n, float(s.C[0, 0])
    (1, 0.0)
    """

    def __init__(self, M, K, C=None):
        M = checks.square_matrix("M", M)
        n = M.shape[0]
        if n == 0:
            raise ValueError("M must have at least one degree of freedom")
        K = checks.square_matrix("K", K, n)
        C = np.zeros((n, n)) if C is None else checks.square_matrix("C", C, n)
        self._set(M, K, C)
        if self._banded is None:
            try:
                np.linalg.cholesky(M)
            except np.linalg.LinAlgError:
                raise ValueError("M must be positive definite (every mass positive)") from None
        elif np.any(self._banded[0] <= 0):
            raise ValueError("M must be positive definite: every diagonal mass must be > 0")

    def _set(self, M, K, C):
        # Read-only, so that cached modal analyses can never go stale.
        for A in (M, K, C):
            A.setflags(write=False)
        self.M, self.K, self.C = M, K, C
        self._modal = None
        self._modes = None
        self.n = M.shape[0]
        self._banded = _bands(M, K, C)

    @property
    def damped(self):
        """True when C is not all zeros."""
        return bool(np.any(self.C != 0))

    def with_damping(self, C):
        """A copy of this system with damping matrix ``C`` (N s/m)."""
        return System(self.M, self.K, C)

    def __repr__(self):
        return f"<System n={self.n} damped={self.damped}>"


def _bands(M, K, C):
    """(m, k_diag, k_off, c_diag, c_off) when M is diagonal and K, C tridiagonal, else None."""
    n = M.shape[0]
    if n < 3:
        return None
    tri = np.abs(np.subtract.outer(np.arange(n), np.arange(n))) > 1
    if np.any(M[~np.eye(n, dtype=bool)] != 0) or np.any(K[tri] != 0) or np.any(C[tri] != 0):
        return None
    return (np.diag(M).copy(), np.diag(K).copy(), np.diag(K, 1).copy(),
            np.diag(C).copy(), np.diag(C, 1).copy())


class Chain(System):
    """A chain of masses joined by springs and dampers (the report's Figure 1).

    Built by :func:`chain`; besides ``M``, ``K``, ``C`` it keeps the element values, so that
    drawings and derivations can name ``m1``, ``k1``, ``c1`` as the report does.

    Attributes
    ----------
    masses, springs : ndarray
        Masses (kg) and spring stiffnesses (N/m), numbered from the left.
    dampers : ndarray or None
        Damper coefficients (N s/m), one per spring, or None.
    left, right : {"fixed", "free"}
        End conditions.
    """

    def __init__(self, masses, springs, dampers=None, left="fixed", right="fixed"):
        checks.choice("left", left, ("fixed", "free"))
        checks.choice("right", right, ("fixed", "free"))
        masses = checks.finite_array("masses", masses, ndim=1)
        n = masses.size
        if n == 0:
            raise ValueError("masses must hold at least one mass")
        if np.any(masses <= 0):
            raise ValueError("masses must all be positive (kg)")
        n_springs = n - 1 + (left == "fixed") + (right == "fixed")
        springs = checks.finite_array("springs", springs, ndim=1)
        if springs.size != n_springs:
            raise ValueError(
                f"springs must hold {n_springs} values for {n} masses with left={left!r}, "
                f"right={right!r} (n-1 inner springs plus one per fixed end); got {springs.size}")
        if np.any(springs < 0):
            raise ValueError("springs must all be non-negative (N/m)")
        if dampers is not None:
            dampers = checks.finite_array("dampers", dampers, ndim=1)
            if dampers.size != n_springs:
                raise ValueError(f"dampers must hold {n_springs} values (one per spring), "
                                 f"got {dampers.size}")
            if np.any(dampers < 0):
                raise ValueError("dampers must all be non-negative (N s/m)")
        self.masses, self.springs, self.dampers = masses, springs, dampers
        self.left, self.right = left, right
        K = _chain_matrix(springs, n, left, right)
        C = np.zeros((n, n)) if dampers is None else _chain_matrix(dampers, n, left, right)
        self._set(np.diag(masses), K, C)

    def __repr__(self):
        return (f"<Chain n={self.n} left={self.left!r} right={self.right!r} "
                f"damped={self.damped}>")


def _chain_matrix(values, n, left, right):
    """Assemble the tridiagonal matrix of springs (or dampers) numbered from the left (2.7)."""
    # Pad with zero-stiffness "springs" at free ends so element i always joins masses i-1 and i.
    k = np.concatenate([values[:1] if left == "fixed" else [0.0],
                        values[(left == "fixed"):len(values) - (right == "fixed")],
                        values[-1:] if right == "fixed" else [0.0]])
    A = np.diag(k[:-1] + k[1:])
    off = -k[1:-1]
    A[np.arange(n - 1), np.arange(1, n)] = off
    A[np.arange(1, n), np.arange(n - 1)] = off
    return A


def chain(masses, springs, dampers=None, left="fixed", right="fixed"):
    """Build a chain of masses between walls (report, Figure 1 and equation 2.7).

    Parameters
    ----------
    masses : sequence of float
        The n masses m1..mn (kg), all positive.
    springs : sequence of float
        Stiffnesses k1.. (N/m) numbered from the left: n-1 springs between masses plus one for
        each fixed end (so n+1 for the report's fixed-fixed chain).
    dampers : sequence of float, optional
        Damper coefficients c1.. (N s/m), one per spring, or None for no dampers.
    left, right : {"fixed", "free"}
        "fixed": the end mass is tied to a rigid wall by the first (last) spring.

    Returns
    -------
    Chain

    Examples
    --------
    The report's system (2.8):

    >>> s = chain([10, 20, 30, 20, 40, 60], [200, 200, 300, 300, 300, 400, 400])
    >>> s.K[0, :2], s.K[5, 4:]
    (array([ 400., -200.]), array([-400.,  800.]))
    """
    return Chain(masses, springs, dampers, left, right)


def report_system(dampers=None):
    """The report's six-mass chain of Figure 1 (masses in kg, springs in N/m)."""
    return chain(REPORT_MASSES, REPORT_SPRINGS, dampers=dampers)


def report_one_mode_system():
    """The single-degree-of-freedom system behind the report's ``tf(0.1, [1 10.2295 50.6474])``.

    Section 5 models mass 1 of the six-mass chain by one mode: 1/m = 0.1 (m1 = 10 kg) with mode
    6's ``2 zeta omega_n = 10.2295`` 1/s and ``omega_n^2 = 50.6474`` 1/s^2, i.e.
    m = 10 kg, c = 102.295 N s/m, k = 506.474 N/m. It is not the six-mass system: mode 6 is
    mass-normalised, so its modal force is ``S[0, 5] F``, not ``F / m1``, and the other five
    modes are missing.

    >>> s = report_one_mode_system()
    >>> float(s.M[0, 0]), float(s.C[0, 0]), float(s.K[0, 0])
    (10.0, 102.295, 506.474)
    """
    return System([[10.0]], [[506.474]], [[102.295]])
