"""Linear mass-spring-damper systems ``M x'' + C x' + K x = f`` (report, section 2).

Two constructors: :func:`chain` builds the report's Figure 1 for any number of masses, and
:class:`System` takes any symmetric matrices. A chain keeps its tridiagonal structure, so that the
modal analysis of a long chain needs no dense O(N^3) work.
"""

import collections

import numpy as np

from . import checks

__all__ = ["System", "Chain", "Bands", "chain", "state_space", "report_system", "report_one_mode_system",
           "REPORT_MASSES", "REPORT_SPRINGS", "REPORT_ALPHA", "REPORT_BETA"]

#: The report's Figure 1: masses (kg) and springs (N/m), numbered from the left.
REPORT_MASSES = (10.0, 20.0, 30.0, 20.0, 40.0, 60.0)
REPORT_SPRINGS = (200.0, 200.0, 300.0, 300.0, 300.0, 400.0, 400.0)
#: The report's proportional damping ``C = alpha M + beta K`` (section 4): alpha in 1/s, beta in s.
REPORT_ALPHA = 0.1
REPORT_BETA = 0.2

#: The bands of a system whose M is diagonal and K, C tridiagonal (a chain): the masses (kg),
#: K's diagonal and first off-diagonal (N/m), C's diagonal and first off-diagonal (N s/m).
Bands = collections.namedtuple("Bands", ["m", "k_diag", "k_off", "c_diag", "c_off"])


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

    Attributes
    ----------
    M, K, C : ndarray
        The matrices, read-only (so that analyses kept for a system never go stale).
    n : int
        Number of degrees of freedom.
    bands : Bands or None
        For diagonal M and tridiagonal K and C (three or more masses), their bands, which the
        O(n) chain algorithms use; None otherwise.
    alpha, beta : float or None
        The Rayleigh coefficients when the damping was built as ``alpha M + beta K`` by
        :func:`vibelib.rayleigh` (1/s and s), else None.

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
        if self.bands is None:
            try:
                np.linalg.cholesky(M)
            except np.linalg.LinAlgError:
                raise ValueError("M must be positive definite (every mass positive)") from None
        elif np.any(self.bands.m <= 0):
            raise ValueError("M must be positive definite: every diagonal mass must be > 0")

    def _set(self, M, K, C, alpha=None, beta=None):
        # Read-only, so that analyses kept for this system can never go stale.
        for A in (M, K, C):
            A.setflags(write=False)
        self.M, self.K, self.C = M, K, C
        self.n = M.shape[0]
        self.bands = _bands(M, K, C)
        self.alpha, self.beta = alpha, beta

    @property
    def damped(self):
        """True when C is not all zeros."""
        return bool(np.any(self.C != 0))

    def with_damping(self, C, alpha=None, beta=None):
        """A copy of this system with damping matrix ``C`` (N s/m).

        Parameters
        ----------
        C : (n, n) array_like
            The new damping matrix (N s/m), symmetric.
        alpha, beta : float, optional
            Record that ``C = alpha M + beta K`` (as :func:`vibelib.rayleigh` does).

        Returns
        -------
        System
        """
        out = System(self.M, self.K, C)
        out.alpha, out.beta = alpha, beta
        return out

    def __repr__(self):
        return f"<System n={self.n} damped={self.damped}>"


def _bands(M, K, C):
    """:class:`Bands` when M is diagonal and K, C tridiagonal, else None."""
    n = M.shape[0]
    if n < 3:
        return None
    tri = np.abs(np.subtract.outer(np.arange(n), np.arange(n))) > 1
    if np.any(M[~np.eye(n, dtype=bool)] != 0) or np.any(K[tri] != 0) or np.any(C[tri] != 0):
        return None
    return Bands(np.diag(M).copy(), np.diag(K).copy(), np.diag(K, 1).copy(),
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

    def with_damping(self, C, alpha=None, beta=None):
        """A copy of this chain with damping matrix ``C`` (N s/m); it stays a :class:`Chain`.

        Parameters
        ----------
        C : (n, n) array_like
            The new damping matrix (N s/m), symmetric. The copy's ``dampers`` are None: a
            general C (``alpha M`` among it) is not made of dampers between masses.
        alpha, beta : float, optional
            Record that ``C = alpha M + beta K`` (as :func:`vibelib.rayleigh` does).

        Returns
        -------
        Chain
        """
        C = checks.square_matrix("C", C, self.n)
        out = Chain(self.masses, self.springs, None, self.left, self.right)
        out._set(self.M, self.K, C, alpha, beta)
        return out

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
    """The report's six-mass chain of Figure 1 (masses in kg, springs in N/m).

    Parameters
    ----------
    dampers : sequence of 7 float, optional
        Damper coefficients c1..c7 (N s/m), or None for an undamped chain.

    Returns
    -------
    Chain
    """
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


def state_space(system):
    """The first-order form ``z' = A z + B f`` of ``M x'' + C x' + K x = f``, ``z = (x, x')``.

    Parameters
    ----------
    system : System
        The system.

    Returns
    -------
    A : ndarray, shape (2n, 2n)
        ``[[0, I], [-M^-1 K, -M^-1 C]]`` (1/s^2 and 1/s blocks).
    M_inv : ndarray, shape (n, n)
        ``M^-1`` (1/kg): ``B = [[0], [M^-1]]``.

    Examples
    --------
    >>> A, M_inv = state_space(System([[2.0]], [[50.0]], [[4.0]]))
    >>> A.tolist()
    [[0.0, 1.0], [-25.0, -2.0]]
    """
    checks.system("system", system)
    n = system.n
    M_inv = np.linalg.inv(system.M)
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-M_inv @ system.K, -M_inv @ system.C]])
    return A, M_inv
