"""Rayleigh damping and the proportionality test, against hand solutions."""

import numpy as np
import pytest

import vibelib as vl


def test_rayleigh_matrix_is_alpha_m_plus_beta_k():
    s = vl.report_system()
    d = vl.rayleigh(s, 0.1, 0.2)
    expected = np.array([[81, -40, 0, 0, 0, 0], [-40, 102, -60, 0, 0, 0],
                         [0, -60, 123, -60, 0, 0], [0, 0, -60, 122, -60, 0],
                         [0, 0, 0, -60, 144, -80], [0, 0, 0, 0, -80, 166]], float)
    np.testing.assert_array_equal(d.C, expected)   # the report's (4.1) has 126 at [4,4]
    assert isinstance(d, vl.Chain) and d.masses.tolist() == [10, 20, 30, 20, 40, 60]


def test_fit_rayleigh_two_modes_exact_by_hand():
    # alpha/(2 w) + beta w/2 = zeta at w = 2 and 10: solve the 2x2 system by Cramer's rule.
    w1, w2, z1, z2 = 2.0, 10.0, 0.05, 0.08
    a11, a12, a21, a22 = 1 / (2 * w1), w1 / 2, 1 / (2 * w2), w2 / 2
    det = a11 * a22 - a12 * a21
    alpha = (z1 * a22 - a12 * z2) / det
    beta = (a11 * z2 - a21 * z1) / det
    a, b = vl.fit_rayleigh([w1, w2], [z1, z2])
    assert a == pytest.approx(alpha, rel=1e-12) and b == pytest.approx(beta, rel=1e-12)
    np.testing.assert_allclose(vl.rayleigh_zeta(np.array([w1, w2]), a, b), [z1, z2], rtol=1e-12)


def test_fit_rayleigh_recovers_the_reports_constants_from_all_six_modes():
    m = vl.modal_analysis(vl.rayleigh(vl.report_system(), 0.1, 0.2))
    a, b = vl.fit_rayleigh(m.omega_n, m.zeta)
    assert a == pytest.approx(0.1, rel=1e-10) and b == pytest.approx(0.2, rel=1e-10)


def test_fit_rayleigh_least_squares_matches_normal_equations():
    w = np.array([1.0, 2.0, 4.0, 8.0])
    z = np.array([0.05, 0.04, 0.05, 0.09])
    A = np.column_stack([1 / (2 * w), w / 2]) / z[:, None]
    expected = np.linalg.solve(A.T @ A, A.T @ np.ones(4))
    np.testing.assert_allclose(vl.fit_rayleigh(w, z), expected, rtol=1e-10)


def test_fit_rayleigh_refuses_negative_coefficients():
    with pytest.raises(ValueError, match="alpha = .* and beta"):
        vl.fit_rayleigh([1.0, 10.0], [0.5, 0.01])   # zeta falling faster than 1/omega
    with pytest.raises(ValueError, match="omega must hold at least two"):
        vl.fit_rayleigh([1.0], [0.1])
    with pytest.raises(ValueError, match="zeta must have one value per frequency"):
        vl.fit_rayleigh([1.0, 2.0], [0.1])
    with pytest.raises(ValueError, match="omega must be positive"):
        vl.fit_rayleigh([0.0, 2.0], [0.1, 0.1])


def test_commutation_test_by_hand():
    s = vl.report_system()
    assert vl.is_proportional(vl.rayleigh(s, 0.3, 0.01))
    assert vl.is_proportional(s)                      # undamped counts as proportional
    one = vl.chain(s.masses, s.springs, dampers=[1, 0, 0, 0, 0, 0, 0])
    C, K, Minv = one.C, one.K, np.linalg.inv(one.M)
    assert not np.allclose(C @ Minv @ K, K @ Minv @ C)
    assert not vl.is_proportional(one)
    # Dampers in the same ratio as the springs (c_i = beta k_i) are proportional.
    assert vl.is_proportional(vl.chain(s.masses, s.springs, dampers=0.05 * s.springs))
    big = vl.chain(np.full(3000, 2.0), np.full(3001, 100.0), dampers=np.full(3001, 0.3))
    assert vl.is_proportional(big)


def test_rayleigh_zeta_formula():
    assert vl.rayleigh_zeta(2.0, 0.4, 0.1) == pytest.approx(0.4 / 4 + 0.1)
    assert np.isinf(vl.rayleigh_zeta(0.0, 0.1, 0.2))
    with pytest.raises(ValueError, match="omega must be non-negative"):
        vl.rayleigh_zeta(-1.0, 0.1, 0.2)


@pytest.mark.parametrize("seed", range(6))
def test_banded_commutation_test_agrees_with_dense_products(seed):
    rng = np.random.default_rng(seed)
    n = 3 + seed
    masses, springs = rng.uniform(1, 5, n), rng.uniform(50, 300, n + 1)
    for dampers in (0.03 * springs, rng.uniform(0, 3, n + 1)):
        s = vl.chain(masses, springs, dampers=dampers)
        Minv = np.diag(1 / masses)
        dense = np.abs(s.C @ Minv @ s.K - s.K @ Minv @ s.C).max() <= 1e-9 * \
            np.abs(s.K).max() * np.abs(s.C).max() / masses.min()
        assert vl.is_proportional(s) == dense
        assert vl.modal_analysis(s).proportional == dense
