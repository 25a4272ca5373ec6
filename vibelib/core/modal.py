"""Natural frequencies, mode shapes and modal damping (report, sections 3 and 4).

The report forms ``A = M^-1 K`` and calls ``eig`` (3.2), which returns the frequencies unsorted;
then it mass-normalises, ``K_tilde = M^-1/2 K M^-1/2`` (section 4), whose eigenvectors ``P`` are
orthonormal. vibelib solves the symmetric problem throughout, so the frequencies come out
ascending and the shapes mass-normalised.
"""

import functools

import numpy as np
import scipy.linalg

from .systems import System, state_space

__all__ = ["ModalAnalysis", "modal_analysis", "is_proportional", "kinetic_energy_fractions"]

# Relative size of off-diagonal modal damping (or of the commutator C M^-1 K - K M^-1 C) below
# which damping counts as proportional; rounding in a 3000-mass chain stays far below it.
PROPORTIONAL_RTOL = 1e-9


def modal_analysis(system):
    """Modal analysis of a linear system (report, sections 3-4).

    Parameters
    ----------
    system : System
        Any system; damping may be proportional or not.

    Returns
    -------
    ModalAnalysis

    Examples
    --------
    The report's Table 2 (alpha = 0.1, beta = 0.2):

    >>> import vibelib as vl
    >>> m = vl.modal_analysis(vl.rayleigh(vl.report_system(), alpha=0.1, beta=0.2))
    >>> m.omega_n.round(4)
    array([1.4514, 2.6591, 4.2858, 5.0976, 6.4541, 7.1167])
    >>> m.zeta.round(4)
    array([0.1796, 0.2847, 0.4402, 0.5196, 0.6532, 0.7187])
    """
    if not isinstance(system, System):
        raise ValueError(f"system must be a vibelib System (from vl.chain or vl.System), "
                         f"got {type(system).__name__}")
    return ModalAnalysis(system)


def _shape_signs(S):
    """+-1 per column, making each column's largest-magnitude entry positive."""
    a = np.abs(S)
    # First index within rounding of the column maximum: stable when two entries tie (+-).
    idx = np.argmax(a >= a.max(axis=0) * (1 - 1e-9), axis=0)
    signs = np.sign(S[idx, np.arange(S.shape[1])])
    signs[signs == 0] = 1.0
    return signs


class ModalAnalysis:
    """The modes of a :class:`~vibelib.System`; build it with :func:`modal_analysis`.

    Attributes
    ----------
    omega_n : ndarray
        Natural frequencies (rad/s), ascending. With non-proportional damping these are the
        moduli ``|lambda|`` of the complex eigenvalues; ``omega_undamped`` always holds the
        undamped ones.
    zeta : ndarray
        Damping ratios (dimensionless; the report gives them in N s/m, wrongly). ``inf`` for a
        damped rigid-body mode.
    omega_d : ndarray
        Damped natural frequencies ``omega_n sqrt(1 - zeta^2)`` (rad/s, 4.5); 0 when zeta >= 1.
    damping_factor : ndarray
        ``2 zeta omega_n`` (1/s): the diagonal of the report's Lambda_C.
    shapes : ndarray
        Mass-normalised mode shapes as columns (``shapes.T @ M @ shapes = I``), each column's
        largest-magnitude entry positive. For non-proportional damping these are still the
        undamped (real) shapes; ``complex_shapes`` holds the damped ones.
    proportional : bool
        True when C is proportional (classical): ``C M^-1 K = K M^-1 C``.
    eigenvalues : ndarray
        Complex eigenvalues of the state-space form, one per mode, ``Im >= 0`` (for an over-damped
        mode, the slower real root).
    roots : tuple of two ndarray
        Both roots ``s1, s2`` of each mode's ``s^2 + 2 zeta omega_n s + omega_n^2 = 0`` (1/s):
        a conjugate pair for an under-damped mode, two real roots (slow first) otherwise.
    state_modes : tuple (eigenvalues, eigenvectors) or None
        For non-proportional damping, all 2n eigenvalues and eigenvectors of the state-space
        matrix ``[[0, I], [-M^-1 K, -M^-1 C]]``, as solved; None for proportional damping.
    """

    def __init__(self, system):
        self.system = system
        self.n = system.n
        band = system.bands
        if band is not None:
            m, kd, ko = band[0], band[1], band[2]
            r = 1.0 / np.sqrt(m)
            # K_tilde of a chain is tridiagonal: LAPACK's tridiagonal divide and conquer
            # (stevd) solves it without forming a dense matrix, measured 4x faster here than
            # the default MRRR (stemr).
            lam, V = scipy.linalg.eigh_tridiagonal(kd * r * r, ko * r[:-1] * r[1:],
                                                   lapack_driver="stevd")
            self._M_inv_half = None
            self._r = r
        else:
            w, U = np.linalg.eigh(system.M)
            self._M_inv_half = (U / np.sqrt(w)) @ U.T
            self._r = None
            lam, V = np.linalg.eigh(self._M_inv_half @ system.K @ self._M_inv_half)
        scale = max(abs(lam).max(), 1e-300)
        if lam[0] < -1e-9 * scale:
            raise ValueError("K must be positive semidefinite: M^-1 K has a negative eigenvalue "
                             f"({lam[0]:.4g})")
        # Rigid-body modes come out as rounding-level eigenvalues of either sign: make them 0.
        lam = np.where(lam < 1e-12 * scale, 0.0, lam)
        # Sign convention on the shapes S = M^-1/2 P; P (orthonormal) takes the same signs.
        S = self._mass_inv_half(V)
        signs = _shape_signs(S)
        S *= signs
        self.shapes = S
        # For a chain, P = M^1/2 S is formed on first use: a 3000-mass chain needs only S.
        self._P = None if self._r is not None else V * signs
        self.omega_undamped = np.sqrt(lam)
        self.state_modes = None
        self.Lambda_K_diag = lam
        self._modal_damping(system)

    # --- M^-1/2 and M^1/2 applied to columns, cheap for diagonal M ---------------------------
    def _mass_inv_half(self, X):
        return X * self._r[:, None] if self._r is not None else self._M_inv_half @ X

    def _modal_damping(self, system):
        S = self.shapes
        C = system.C
        if not system.damped:
            c = np.zeros(self.n)
            self.proportional = True
        elif system.bands is not None:
            cd, co = system.bands.c_diag, system.bands.c_off
            CS = cd[:, None] * S
            CS[:-1] += co[:, None] * S[1:]
            CS[1:] += co[:, None] * S[:-1]
            c = np.einsum("ij,ij->j", S, CS)
            self.proportional = _commutes_banded(system)
        else:
            LC = S.T @ C @ S
            c = np.diag(LC).copy()
            off = LC - np.diag(c)
            self.proportional = bool(np.abs(off).max() <= PROPORTIONAL_RTOL * max(np.abs(LC).max(), 1e-300))
        if self.proportional:
            self._set_from_roots(self.omega_undamped, c)
        else:
            self._complex_modes(system)

    def _set_from_roots(self, omega, c):
        """zeta, omega_d and the roots of s^2 + c s + omega^2 = 0, one mode per entry."""
        self.omega_n = omega
        self.damping_factor = c
        with np.errstate(divide="ignore", invalid="ignore"):
            zeta = np.where(omega > 0, c / (2 * omega), np.where(c > 0, np.inf, 0.0))
        self.zeta = zeta
        disc = c * c - 4 * omega * omega
        # Critical damping computed in floating point lands a rounding error either side of
        # disc = 0; call it critical (omega_d = 0, a double root), as it is.
        disc = np.where(np.abs(disc) <= 1e-12 * (c * c + 4 * omega * omega), 0.0, disc)
        under = disc < 0
        sq = np.sqrt(np.abs(disc))
        self.omega_d = np.where(under, sq / 2, 0.0)
        # Over-damped: slow root written without cancellation, -2 w^2 / (c + sqrt(c^2 - 4 w^2)).
        with np.errstate(divide="ignore", invalid="ignore"):
            slow = np.where(c + sq > 0, -2 * omega ** 2 / (c + sq), 0.0)
        s1 = np.where(under, -c / 2 + 0.5j * sq, slow)
        s2 = np.where(under, -c / 2 - 0.5j * sq, -(c + sq) / 2 + 0j)
        self.eigenvalues = s1.astype(complex)
        self.roots = (s1.astype(complex), s2.astype(complex))

    def _complex_modes(self, system):
        n = self.n
        A, _ = state_space(system)
        lam, X = np.linalg.eig(A)
        upper = lam.imag > 1e-12 * max(abs(lam).max(), 1.0)
        real = np.abs(lam.imag) <= 1e-12 * max(abs(lam).max(), 1.0)
        idx_c = np.flatnonzero(upper)
        idx_r = np.flatnonzero(real)
        idx_r = idx_r[np.argsort(lam[idx_r].real)[::-1]]
        om, c, ev, shapes = [], [], [], []
        for i in idx_c:
            om.append(abs(lam[i]))
            c.append(-2 * lam[i].real)
            ev.append(lam[i])
            shapes.append(X[:n, i])
        # Over-damped modes give two real roots each: pair neighbours (slow with the next).
        for a, b in zip(idx_r[0::2], idx_r[1::2]):
            la, lb = lam[a].real, lam[b].real
            om.append(np.sqrt(max(la * lb, 0.0)))
            c.append(-(la + lb))
            ev.append(complex(la))
            shapes.append(X[:n, a])
        order = np.argsort(om, kind="stable")
        om, c = np.array(om)[order], np.array(c)[order]
        self._set_from_roots(om, c)
        self.eigenvalues = np.array(ev, dtype=complex)[order]
        Z = np.array(shapes).T[:, order]
        # Scale each complex shape so its largest entry is real and positive.
        k = np.argmax(np.abs(Z), axis=0)
        self._complex_shapes = Z / (Z[k, np.arange(Z.shape[1])] / np.abs(Z[k, np.arange(Z.shape[1])]))
        self.state_modes = (lam, X)

    @property
    def complex_shapes(self):
        """Damped mode shapes (complex columns); the real shapes when damping is proportional."""
        if self.proportional:
            return self.shapes.astype(complex)
        return self._complex_shapes

    # --- the report's quantities (section 4), computed on first use ---------------------------
    @functools.cached_property
    def M_inv_half(self):
        """``M^-1/2`` (kg^-1/2), the symmetric inverse square root of M."""
        return np.diag(self._r) if self._r is not None else self._M_inv_half

    @functools.cached_property
    def K_tilde(self):
        """Mass-normalised stiffness ``M^-1/2 K M^-1/2`` (1/s^2); symmetric, unlike the report's."""
        Mi = self.M_inv_half
        return Mi @ self.system.K @ Mi

    @functools.cached_property
    def C_tilde(self):
        """Mass-normalised damping ``M^-1/2 C M^-1/2`` (1/s); symmetric."""
        Mi = self.M_inv_half
        return Mi @ self.system.C @ Mi

    @property
    def P(self):
        """Orthonormal eigenvectors of K_tilde as columns, ascending frequency (4.3)."""
        if self._P is None:
            self._P = self.shapes / self._r[:, None]
        return self._P

    @property
    def S(self):
        """``S = M^-1/2 P`` (4.4): modal to physical coordinates, ``x = S r``; equals shapes."""
        return self.shapes

    @functools.cached_property
    def Lambda_K(self):
        """``P.T K_tilde P = diag(omega_n^2)`` (1/s^2)."""
        return np.diag(self.Lambda_K_diag)

    @functools.cached_property
    def Lambda_C(self):
        """``P.T C_tilde P`` (1/s): ``diag(2 zeta omega_n)`` when damping is proportional."""
        return self.P.T @ self.C_tilde @ self.P

    def __repr__(self):
        return (f"<ModalAnalysis n={self.n} omega_n={np.array2string(self.omega_n, precision=4)} "
                f"proportional={self.proportional}>")


def _commutes_banded(system):
    """Caughey's test ``C M^-1 K = K M^-1 C`` on the bands of a chain, in O(n).

    The commutator is antisymmetric and pentadiagonal, so its two upper bands say it all.
    """
    m, k0, k1, c0, c1 = system.bands
    d = 1.0 / m
    band1 = (c0[:-1] * d[:-1] * k1 + c1 * d[1:] * k0[1:]
             - k0[:-1] * d[:-1] * c1 - k1 * d[1:] * c0[1:])
    band2 = c1[:-1] * d[1:-1] * k1[1:] - k1[:-1] * d[1:-1] * c1[1:]
    worst = max(np.abs(band1).max(initial=0.0), np.abs(band2).max(initial=0.0))
    ref = np.abs(k0).max() * np.abs(c0).max() * d.max()
    return bool(worst <= PROPORTIONAL_RTOL * max(ref, 1e-300))


def is_proportional(system):
    """Whether the damping of ``system`` is proportional (classical).

    Caughey's condition: ``C M^-1 K = K M^-1 C``. Then the undamped mode shapes also
    diagonalise C and the modal equations decouple (report, section 4).

    Examples
    --------
    >>> import vibelib as vl
    >>> s = vl.report_system()
    >>> is_proportional(vl.rayleigh(s, 0.1, 0.2))
    True
    >>> is_proportional(vl.chain(s.masses, s.springs, dampers=[1, 0, 0, 0, 0, 0, 0]))
    False
    """
    if not isinstance(system, System):
        raise ValueError("system must be a vibelib System")
    if system.bands is not None:
        return _commutes_banded(system) if system.damped else True
    M, K, C = system.M, system.K, system.C
    D = C @ np.linalg.solve(M, K) - K @ np.linalg.solve(M, C)
    ref = np.abs(C).max() * np.abs(K).max() / np.abs(np.linalg.eigvalsh(M)).min()
    return bool(np.abs(D).max() <= PROPORTIONAL_RTOL * max(ref, 1e-300))


def kinetic_energy_fractions(modal):
    """How each mass takes part in each mode: its share of the mode's kinetic energy.

    For diagonal M, mass i holds ``m_i phi_ij^2`` of mode j's kinetic energy
    ``sum_i m_i phi_ij^2 = 1`` (mass-normalised shapes). The report's Table 1 gives each
    frequency to a single mass; every mode in fact moves every mass, and this says how much.

    Returns
    -------
    ndarray, shape (n, n)
        Row i = mass i+1, column j = mode j+1; every column sums to 1 (dimensionless).

    Examples
    --------
    >>> import vibelib as vl
    >>> E = kinetic_energy_fractions(vl.modal_analysis(vl.report_system()))
    >>> E.sum(axis=0).round(12).tolist()
    [1.0, 1.0, 1.0, 1.0, 1.0, 1.0]
    """
    S = modal.shapes
    M = modal.system.M
    # For non-diagonal M the symmetric split phi_i (M phi)_i still sums to 1 per mode.
    return S * (M @ S)
