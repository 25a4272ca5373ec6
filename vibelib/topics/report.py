"""The report's printed numbers and formulas, exactly as printed, and what it really computed.

Notebook 07 (``07_checking_the_report``) audits the source report line by line. This module holds
its side of every comparison:

* the values the report prints, typed in from its text with the equation, figure or table they
  come from (upper-case names, read-only arrays; matrix indices here are 0-based, the report's
  are 1-based);
* the report's formulas and MATLAB lines as written (``eq_5_7``, ``figure_11a_y``, ``eq_5_9``,
  ``figure_12a_y``);
* functions that reproduce what the report must really have computed where its numbers are
  wrong (``K_tilde_as_computed``, ``C_tilde_as_computed``, ``p_differences``,
  ``reorder_as_report``);
* the correct closed forms, written from the textbook formulas and independent of
  :func:`vibelib.response` (``step_response``, ``rectangular_pulse_response``,
  ``x1_rectangular_pulse``, ``sdof_response_exp_poly``, ``x1_force_2``) and the report's
  convolution, redone (``convolution_like_matlab``);
* the notebook's two figures and its summary table.

Examples
--------
The report's printed mass-normalised stiffness is not symmetric, so it cannot be
``M^-1/2 K M^-1/2``:

>>> import numpy as np
>>> from vibelib import report
>>> bool(np.allclose(report.K_TILDE, report.K_TILDE.T))
False
>>> bool(np.allclose(K_tilde_as_computed().round(4), report.K_TILDE))
True
"""

import numpy as np

from ..core import checks
from ..core.damping import rayleigh
from ..core.modal import kinetic_energy_fractions, modal_analysis
from ..core.systems import REPORT_MASSES, System, report_system

__all__ = [
    "ALPHA", "BETA", "K", "C", "K_TILDE", "C_TILDE", "P", "P_ORDER", "OMEGA_N_UNSORTED",
    "TABLE_1_OMEGA", "TABLE_1_MASS", "LAMBDA_K", "LAMBDA_C", "OMEGA_N_FROM_LAMBDA_K",
    "TABLE_2", "TABLE_2_UNITS", "GRAPH_1_X_UNIT", "TF_FORCE_1", "TF_FORCE_2", "QUOTES",
    "EQ_5_7", "EQ_5_9", "FIGURE_11A_CODE", "FIGURE_12A_CODE",
    "damped_system", "mass_pattern_matrix", "K_tilde_as_computed", "C_used_for_C_tilde",
    "C_tilde_as_computed", "p_differences", "reorder_as_report", "table_1_shares",
    "one_mode_system_force_2", "eq_5_7", "figure_11a_y", "eq_5_9", "figure_12a_y",
    "step_response", "rectangular_pulse_response", "x1_rectangular_pulse",
    "sdof_response_exp_poly", "x1_force_2", "peak_x1_force_2", "convolution_like_matlab",
    "convolution_error", "critical_damping_frequencies", "table_1_table",
    "plot_one_mode_comparison", "plot_validations", "summary_table",
]


def _frozen(a):
    a = np.array(a, dtype=float)
    a.setflags(write=False)
    return a


#: Proportional damping coefficients of section 4: alpha (1/s), beta (s).
ALPHA, BETA = 0.1, 0.2

# --- Section 2 -----------------------------------------------------------------------------
#: Stiffness matrix (2.8), N/m. Correct.
K = _frozen([[400, -200, 0, 0, 0, 0],
             [-200, 500, -300, 0, 0, 0],
             [0, -300, 600, -300, 0, 0],
             [0, 0, -300, 600, -300, 0],
             [0, 0, 0, -300, 700, -400],
             [0, 0, 0, 0, -400, 800]])

# --- Section 3 -----------------------------------------------------------------------------
#: The diagonal of ``nat_freq = sqrt(d)`` after ``[v,d] = eig(A)`` (section 3), rad/s, in the
#: order MATLAB returned it: not ascending.
OMEGA_N_UNSORTED = _frozen([7.1167, 6.4541, 5.0976, 4.2858, 1.4514, 2.6591])

#: Table 1: each natural frequency (rad/s, ascending) "allocated" to one mass (1-based).
TABLE_1_OMEGA = _frozen([1.4514, 2.6591, 4.2858, 5.0976, 6.4541, 7.1167])
TABLE_1_MASS = (5, 6, 4, 3, 2, 1)

# --- Section 4 -----------------------------------------------------------------------------
#: Damping matrix C = 0.1 M + 0.2 K as printed in (4.1), N s/m: C[3, 3] (1-based [4,4]) is
#: printed 126; 0.1*20 + 0.2*600 = 122.
C = _frozen([[81, -40, 0, 0, 0, 0],
             [-40, 102, -60, 0, 0, 0],
             [0, -60, 123, -60, 0, 0],
             [0, 0, -60, 126, -60, 0],
             [0, 0, 0, -60, 144, -80],
             [0, 0, 0, 0, -80, 166]])

#: "Mass-normalised stiffness" as printed after (4.1) and in (4.2): not symmetric.
K_TILDE = _frozen([[400, -141.4214, 0, 0, 0, 0],
                   [-282.8427, 500, -244.9490, 0, 0, 0],
                   [0, -367.4235, 600, -367.4235, 0, 0],
                   [0, 0, -244.9490, 600, -212.1320, 0],
                   [0, 0, 0, -424.2641, 700, -326.5986],
                   [0, 0, 0, 0, -489.8979, 800]])

#: "Mass-normalised damping" as printed after (4.1) and in (4.2): not symmetric.
C_TILDE = _frozen([[83, -29.6985, 0, 0, 0, 0],
                   [-59.3970, 105, -51.4393, 0, 0, 0],
                   [0, -77.1589, 125, -75.9342, 0, 0],
                   [0, 0, -50.6228, 126, -45.2548, 0],
                   [0, 0, 0, -90.5097, 150, -70.2187],
                   [0, 0, 0, 0, -105.3281, 166]])

#: The eigenvector matrix P as printed before (4.3) ("in ascending order of natural frequency").
P = _frozen([[0.1436, -0.1880, 0.2826, 0.4092, -0.3943, -0.7357],
             [0.3848, -0.4379, 0.4323, 0.4055, 0.0461, 0.5539],
             [0.5534, -0.4238, -0.0922, -0.5051, 0.3925, -0.3104],
             [0.4238, -0.0096, -0.4446, -0.1587, -0.7402, 0.2228],
             [0.4738, 0.4687, -0.3811, 0.5232, 0.3601, -0.0754],
             [0.3457, 0.6111, 0.6180, -0.3377, -0.1038, 0.0165]])

#: Figure 10: ``P = [v1(:,5),v1(:,6),v1(:,4),v1(:,3),v1(:,2),v1(:,1)]`` (1-based columns).
P_ORDER = (5, 6, 4, 3, 2, 1)

#: Diagonal of Lambda_K = P' K_tilde P (4.3), 1/s^2 (= omega_n^2).
LAMBDA_K = _frozen([2.1067, 7.0710, 18.3677, 25.9854, 41.6552, 50.6474])
#: Diagonal of Lambda_C = P' C_tilde P (4.3), 1/s (= 2 zeta omega_n).
LAMBDA_C = _frozen([0.5213, 1.5142, 3.7735, 5.2971, 8.4310, 10.2295])
#: omega_n = sqrt(Lambda_K) as printed after (4.4), rad/s.
OMEGA_N_FROM_LAMBDA_K = _frozen([1.4514, 2.6591, 4.2858, 5.0976, 6.4541, 7.1167])

#: Table 2, column by column (the units the report gives are in TABLE_2_UNITS).
TABLE_2 = {"omega_n": _frozen([1.4514, 2.6591, 4.2858, 5.0976, 6.4541, 7.1167]),
           "zeta": _frozen([0.1796, 0.2847, 0.4402, 0.5196, 0.6532, 0.7187]),
           "damping_factor": _frozen([0.5213, 1.5142, 3.7735, 5.2971, 8.4310, 10.2295]),
           "omega_d": _frozen([1.4279, 2.5491, 3.8481, 4.3555, 4.8872, 4.9484])}
#: The units Table 2 (and the zeta lines before it) print. zeta has none; 2 zeta omega_n is 1/s.
TABLE_2_UNITS = {"omega_n": "rad/s", "zeta": "Ns/m", "damping_factor": "Ns/m",
                 "omega_d": "rad/s"}
#: Graph 1's x-axis unit for the damping ratio.
GRAPH_1_X_UNIT = "Nm/s"

# --- Section 5 -----------------------------------------------------------------------------
#: Figure 11A: ``sys=tf(0.1,[1 10.2295 50.6474])``, numerator and denominator (mode 6).
TF_FORCE_1 = (0.1, (1.0, 10.2295, 50.6474))
#: Figure 12A: ``sys=tf(0.1,[1 0.5213 2.1067])`` (mode 1).
TF_FORCE_2 = (0.1, (1.0, 0.5213, 2.1067))

#: (5.7) as printed: ``x(t) = 1/200 [-cos(7.1167 t) + cos(7.1167 (t - t1))]``.
EQ_5_7 = {"amplitude": 1 / 200, "omega": 7.1167}
#: (5.9) as printed: ``x(t) = 1/200 [1 - e^{-5.1148 t}/sqrt(1-0.7187^2)] sin(4.9484 t - 0.802)``.
EQ_5_9 = {"amplitude": 1 / 200, "decay": 5.1148, "zeta": 0.7187, "omega_d": 4.9484,
          "phase": 0.802}

#: The two "analytical validation" lines of MATLAB, as printed (Figures 11A and 12A).
FIGURE_11A_CODE = "y=0.005.*((-cos(7.1167*t))+(cos(7.1167.*(t-(t-0.1)))))"
FIGURE_12A_CODE = ("y = 0.2.*(1-(exp(-5.1148*t)/sqrt(1-0.7187^2).*(sin(4.9484*t-"
                   "(atan(0.7187/sqrt(1-0.7187^2)))))))")

#: Sentences of the report that the notebook corrects, verbatim.
QUOTES = {
    "limit": "damping factor increases to a limit of",
    "half_sine": "In this case a half-sine pulse was applied to m1",
    "flaw": "This is due to an unknown flaw in the",
}


# --------------------------------------------------------------------------------------------
# What the report computed
# --------------------------------------------------------------------------------------------

def damped_system():
    """The report's chain with its proportional damping C = 0.1 M + 0.2 K (section 4)."""
    return rayleigh(report_system(), ALPHA, BETA)


def _m_half():
    m = np.asarray(REPORT_MASSES)
    return np.diag(np.sqrt(m)), np.diag(1 / np.sqrt(m))


def mass_pattern_matrix():
    """The matrix Y that explains the printed C_tilde: K's pattern with the *masses* as springs.

    ``Y`` is the stiffness matrix of a chain fixed on the left and free on the right whose
    "springs" are the values 10, 20, 30, 20, 40, 60 of the masses (kg). Nothing in the report
    defines it; it is what the printed C_tilde's numbers imply (see :func:`C_used_for_C_tilde`).

    >>> mass_pattern_matrix()[:2, :3]
    array([[ 30., -20.,   0.],
           [-20.,  50., -30.]])
    """
    m = np.asarray(REPORT_MASSES)
    Y = np.diag(m + np.append(m[1:], 0.0))
    i = np.arange(m.size - 1)
    Y[i, i + 1] = Y[i + 1, i] = -m[1:]
    return Y


def K_tilde_as_computed():
    """The product that reproduces the report's printed K_tilde: ``M^1/2 K M^-1/2``.

    The report writes ``K_tilde = M^-1/2 K M^-1/2`` (section 4, Figure 10), which is symmetric
    with diagonal ``k_ii / m_i`` (1/s^2). Its printed matrix keeps K's diagonal (400, 500, ...)
    and has ``K[i, j] sqrt(m_i / m_j)`` off the diagonal: that is ``M^1/2 K M^-1/2`` (the
    other candidate, ``M^-1/2 K M^1/2``, is its transpose). It is not symmetric, which defeats
    the purpose the report gives for it ("in order to form a symmetric eigenvalue problem"),
    and it is similar to K itself: its eigenvalues are K's (N/m), not omega_n^2, so it cannot
    be the matrix whose eigenvalues the report lists in Lambda_K.

    >>> K_tilde_as_computed()[:2, :2].round(4)
    array([[ 400.    , -141.4214],
           [-282.8427,  500.    ]])
    """
    Mh, Mih = _m_half()
    return Mh @ K @ Mih


def C_used_for_C_tilde():
    """The damping matrix the printed C_tilde corresponds to: ``0.1 Y + 0.2 K`` (N s/m).

    ``M^1/2 X M^-1/2`` keeps the diagonal of X, so the printed C_tilde's diagonal
    (83, 105, 125, 126, 150, 166) is the diagonal of the X it was made from. That is neither the
    printed C (4.1), diagonal (81, 102, 123, 126, 144, 166), nor the correct C. Entry for entry,
    to 4 decimals, the printed C_tilde is ``M^1/2 (0.1 Y + 0.2 K) M^-1/2`` with Y from
    :func:`mass_pattern_matrix`: as if a matrix of mass values in the pattern of K had stood in
    for M in ``C = 0.1*M + 0.2*K``. Its [4,4] (1-based) entry is 0.1*60 + 0.2*600 = 126, the
    value printed in C (4.1) too.

    >>> C_used_for_C_tilde().diagonal()
    array([ 83., 105., 125., 126., 150., 166.])
    """
    return ALPHA * mass_pattern_matrix() + BETA * K


def C_tilde_as_computed():
    """``M^1/2 (0.1 Y + 0.2 K) M^-1/2``: reproduces the printed C_tilde to 4 decimals.

    >>> import numpy as np
    >>> bool(np.array_equal(C_tilde_as_computed().round(4), C_TILDE))
    True
    """
    Mh, Mih = _m_half()
    return Mh @ C_used_for_C_tilde() @ Mih


def p_differences(P_true, printed=None, decimals=4):
    """Entries of the printed P that differ from the true P after rounding, up to column signs.

    An eigenvector's sign is arbitrary, so each printed column is first given the sign that
    matches the true column best; then every entry is compared at ``decimals`` decimals.

    Parameters
    ----------
    P_true : (6, 6) array_like
        The correct orthonormal eigenvectors of ``M^-1/2 K M^-1/2``, ascending frequency.
    printed : (6, 6) array_like, optional
        Defaults to the report's :data:`P`.
    decimals : int
        Rounding of the comparison (the report prints 4).

    Returns
    -------
    list of (row, column, printed value, true value)
        Row and column 1-based, as in the report; the true value with the printed column's sign.

    Examples
    --------
    >>> import vibelib as vl
    >>> p_differences(vl.modal_analysis(vl.report_system()).P)
    [(5, 1, 0.4738, 0.4754)]
    """
    printed = P if printed is None else printed
    P_true = checks.finite_array("P_true", P_true, ndim=2)
    printed = checks.finite_array("printed", printed, ndim=2)
    if P_true.shape != printed.shape or P_true.shape[0] != P_true.shape[1]:
        raise ValueError(f"P_true must be square and shaped like printed {printed.shape}, "
                         f"got {P_true.shape}")
    if isinstance(decimals, bool) or not isinstance(decimals, (int, np.integer)) \
            or not 0 <= decimals <= 15:
        raise ValueError(f"decimals must be a whole number from 0 to 15, got {decimals!r}")
    signs = np.sign(np.sum(printed * P_true, axis=0))
    signs[signs == 0] = 1.0
    ref = np.round(P_true * signs, decimals)
    rows, cols = np.nonzero(np.round(printed, decimals) != ref)
    return [(int(i) + 1, int(j) + 1, float(printed[i, j]), float(ref[i, j]))
            for i, j in zip(rows, cols)]


def reorder_as_report(values, order=P_ORDER):
    """Apply Figure 10's hard-coded reordering ``[v(:,5), v(:,6), v(:,4), ...]``.

    The permutation was read off one run of ``eig(A)`` (section 3). It is right only if
    ``eig(K_tilda)`` returns its eigenvalues in that same order; a symmetric solver returns them
    ascending, and then the same permutation scrambles the modes. Sort instead
    (``np.argsort``), or use ``eigh``.

    Parameters
    ----------
    values : array_like
        Eigenvalues (1-D, length 6) or eigenvectors as columns (6 x 6).
    order : sequence of int
        1-based column numbers.

    Examples
    --------
    >>> reorder_as_report(OMEGA_N_UNSORTED)
    array([1.4514, 2.6591, 4.2858, 5.0976, 6.4541, 7.1167])
    >>> reorder_as_report(TABLE_1_OMEGA)       # an already ascending list is scrambled
    array([6.4541, 7.1167, 5.0976, 4.2858, 2.6591, 1.4514])
    """
    values = checks.finite_array("values", values)
    n = values.shape[-1]
    if values.ndim not in (1, 2):
        raise ValueError(f"values must be 1-D (eigenvalues) or 2-D (eigenvectors as columns), "
                         f"got {values.ndim} dimensions")
    idx = [int(k) - 1 for k in order]
    if sorted(idx) != list(range(n)):
        raise ValueError(f"order must be a permutation of 1..{n}, got {tuple(order)}")
    return values[..., idx]


def table_1_shares():
    """For each row of Table 1: the share of the mode's kinetic energy in the mass it names.

    Returns
    -------
    dict of lists (one entry per mode, ascending frequency)
        ``omega_n`` (rad/s), ``table_mass`` (Table 1's mass, 1-based), ``table_share``
        (that mass's share, dimensionless), ``largest_mass`` and ``largest_share``, and
        ``masses_over_10pct`` (how many masses hold more than 10 % of the mode's energy).

    >>> table_1_shares()["largest_mass"][0]      # mode 1 moves mass 3 most, not mass 5
    3
    """
    m = modal_analysis(report_system())
    E = kinetic_energy_fractions(m)
    out = {"omega_n": list(m.omega_n), "table_mass": list(TABLE_1_MASS), "table_share": [],
           "largest_mass": [], "largest_share": [], "masses_over_10pct": []}
    for j, mass in enumerate(TABLE_1_MASS):
        col = E[:, j]
        out["table_share"].append(float(col[mass - 1]))
        out["largest_mass"].append(int(np.argmax(col)) + 1)
        out["largest_share"].append(float(col.max()))
        out["masses_over_10pct"].append(int(np.sum(col > 0.1)))
    return out


def table_1_table(digits=3):
    """Table 1 against the kinetic-energy shares, mode by mode, as a :class:`~vibelib.tables.Table`.

    The columns of :func:`vibelib.widgets.modes.table1_comparison` (mode, omega_n in rad/s,
    Table 1's mass and its share, the mass with the largest share and that share, all shares
    dimensionless) and one more: how many masses hold more than 10 % of the mode's kinetic
    energy (:func:`table_1_shares`).

    Parameters
    ----------
    digits : int
        Decimals of the shares.

    >>> print(table_1_table().columns["masses > 10 %"])
    [5, 4, 4, 5, 4, 2]
    """
    from ..widgets.modes import table1_comparison
    tab = table1_comparison(modal_analysis(report_system()), TABLE_1_MASS, digits=digits)
    tab.columns["masses > 10 %"] = table_1_shares()["masses_over_10pct"]
    tab.title = "Table 1 against the kinetic-energy shares"
    return tab


def one_mode_system_force_2():
    """The SDOF system behind Figure 12A's ``tf(0.1, [1 0.5213 2.1067])`` (mode 1's values).

    1/m = 0.1 with mode 1's 2 zeta omega_n = 0.5213 1/s and omega_n^2 = 2.1067 1/s^2:
    m = 10 kg, c = 5.213 N s/m, k = 21.067 N/m. (Figure 11A's is
    :func:`vibelib.report_one_mode_system`.)

    >>> s = one_mode_system_force_2()
    >>> float(s.C[0, 0]), float(s.K[0, 0])
    (5.213, 21.067)
    """
    num, (a0, a1, a2) = TF_FORCE_2
    m = 1 / num
    return System([[m]], [[a2 * m]], [[a1 * m]])


# --------------------------------------------------------------------------------------------
# The report's formulas as written
# --------------------------------------------------------------------------------------------

def _t(t):
    return checks.finite_array("t", t)


def eq_5_7(t, t1):
    """(5.7) as printed: ``x = 1/200 [-cos(7.1167 t) + cos(7.1167 (t - t1))]`` (m).

    This is (5.6), the response of an *undamped* SDOF oscillator (k = 200 N/m) to a pulse of
    height 1 N from 0 to t1, valid only for t > t1, evaluated with mode 6's undamped frequency.
    """
    t = _t(t)
    t1 = checks.real_number("t1", t1)
    a, w = EQ_5_7["amplitude"], EQ_5_7["omega"]
    return a * (-np.cos(w * t) + np.cos(w * (t - t1)))


def figure_11a_y(t):
    """Figure 11A's "analytical validation" exactly as coded (m).

    ``y=0.005.*((-cos(7.1167*t))+(cos(7.1167.*(t-(t-0.1)))))``: the second cosine's argument
    ``7.1167 (t - (t - 0.1))`` is the constant 0.71167, so y is a cosine about a constant offset
    that never decays.

    >>> import numpy as np
    >>> y = figure_11a_y(np.array([0.0, 50.0]))
    >>> y.round(5)
    array([-0.00121,  0.00714])
    """
    t = _t(t)
    return 0.005 * ((-np.cos(7.1167 * t)) + (np.cos(7.1167 * (t - (t - 0.1)))))


def eq_5_9(t):
    """(5.9) as printed, with the bracket where the report puts it (m).

    ``x = 1/200 [1 - e^{-5.1148 t} / sqrt(1 - 0.7187^2)] sin(4.9484 t - 0.802)``.
    """
    t = _t(t)
    p = EQ_5_9
    return p["amplitude"] * (1 - np.exp(-p["decay"] * t) / np.sqrt(1 - p["zeta"] ** 2)) \
        * np.sin(p["omega_d"] * t - p["phase"])


def figure_12a_y(t):
    """Figure 12A's "analytical validation" exactly as coded (m).

    ``y = 0.2.*(1-(exp(-5.1148*t)/sqrt(1-0.7187^2).*(sin(4.9484*t-(atan(0.7187/sqrt(1-0.7187^2)))))))``:
    a step response with amplitude 0.2 (not F0/k = 1/200), mode 6's decay and damped frequency
    (while the transfer function above it uses mode 1), and the phase of the wrong sign, so
    that it does not start from rest.

    >>> float(figure_12a_y(0.0).round(4))        # a response from rest must start at 0
    0.4067
    """
    t = _t(t)
    return 0.2 * (1 - (np.exp(-5.1148 * t) / np.sqrt(1 - 0.7187 ** 2)
                       * (np.sin(4.9484 * t - (np.arctan(0.7187 / np.sqrt(1 - 0.7187 ** 2)))))))


# --------------------------------------------------------------------------------------------
# Correct closed forms (textbook formulas; independent of vibelib.response)
# --------------------------------------------------------------------------------------------

def _sdof_params(omega_n, zeta):
    omega_n = checks.real_number("omega_n", omega_n, minimum=0.0, strict=True)
    zeta = checks.real_number("zeta", zeta, minimum=0.0)
    if zeta >= 1:
        raise ValueError(f"zeta must be below 1 (an under-damped mode) for this closed form, "
                         f"got {zeta}")
    return omega_n, zeta, omega_n * np.sqrt(1 - zeta ** 2)


def step_response(t, omega_n, zeta, k=1.0, F0=1.0, start=0.0):
    """Response of a damped SDOF oscillator to a step ``F0`` applied at ``start`` (m).

    The textbook formula (what (5.8) should read), for ``tau = t - start >= 0``:

    .. math::

        x = \\frac{F_0}{k}\\left[1 - e^{-\\zeta\\omega_n\\tau}\\left(\\cos\\omega_d\\tau
            + \\frac{\\zeta}{\\sqrt{1-\\zeta^2}}\\sin\\omega_d\\tau\\right)\\right]
          = \\frac{F_0}{k}\\left[1 - \\frac{e^{-\\zeta\\omega_n\\tau}}{\\sqrt{1-\\zeta^2}}
            \\sin(\\omega_d\\tau + \\arccos\\zeta)\\right]

    and 0 before ``start``. x and dx/dt are 0 at tau = 0, and x tends to F0/k.

    Parameters
    ----------
    t : array_like
        Times (s).
    omega_n : float
        Natural frequency (rad/s), > 0.
    zeta : float
        Damping ratio (dimensionless), 0 <= zeta < 1.
    k : float
        Stiffness (N/m), > 0; 1 for a mass-normalised mode (then k = omega_n^2 is *not* implied:
        pass ``k=omega_n**2``).
    F0 : float
        Step height (N).
    start : float
        Time the step is applied (s).

    Examples
    --------
    An undamped oscillator overshoots to twice the static deflection at half a period:

    >>> float(step_response(np.pi / 10, omega_n=10.0, zeta=0.0, k=100.0).round(12))
    0.02
    """
    t = _t(t)
    omega_n, zeta, wd = _sdof_params(omega_n, zeta)
    k = checks.real_number("k", k, minimum=0.0, strict=True)
    F0 = checks.real_number("F0", F0)
    start = checks.real_number("start", start)
    tau = np.maximum(t - start, 0.0)
    x = F0 / k * (1 - np.exp(-zeta * omega_n * tau)
                  * (np.cos(wd * tau) + zeta / np.sqrt(1 - zeta ** 2) * np.sin(wd * tau)))
    return np.where(t >= start, x, 0.0)


def rectangular_pulse_response(t, omega_n, zeta, k=1.0, F0=1.0, start=0.0, stop=1.0):
    """Damped SDOF response to ``F0`` on ``start <= t < stop``: two steps (5.4-5.6, corrected).

    ``x(t) = g(t - start) - g(t - stop)`` with g the :func:`step_response`. With zeta = 0 and
    start = 0 this is the report's (5.6) for t > t1 = stop.

    >>> x = rectangular_pulse_response([20.0], 2.0, 0.0, k=4.0, stop=np.pi)   # a full period
    >>> float(x[0].round(12))
    0.0
    """
    start = checks.real_number("start", start)
    stop = checks.real_number("stop", stop)
    if not stop > start:
        raise ValueError(f"stop must be after start (got start={start}, stop={stop})")
    return (step_response(t, omega_n, zeta, k, F0, start)
            - step_response(t, omega_n, zeta, k, F0, stop))


def _modes():
    m = modal_analysis(damped_system())
    return m.omega_n, m.zeta, m.S


def x1_rectangular_pulse(t, F0=1.0, start=5.0, stop=15.0, mass=1):
    """Displacement of mass 1 of the report's damped chain under a pulse on ``mass`` (m).

    Modal superposition written out (4.4): with mass-normalised shapes S, mode i obeys
    ``r_i'' + 2 zeta_i omega_i r_i' + omega_i^2 r_i = S[mass, i] F(t)``, a unit-mass SDOF
    oscillator with k = omega_i^2, so

    .. math::

        x_1(t) = \\sum_i S_{1i} S_{mi}\\, x_\\text{pulse}(t; \\omega_i, \\zeta_i, k=\\omega_i^2)

    with :func:`rectangular_pulse_response` for each mode. For a force on mass 1 the weights are
    ``S_1i^2`` (kg^-1), not the report's 1/m1 = 0.1 on a single mode.
    """
    t = _t(t)
    if isinstance(mass, bool) or not isinstance(mass, (int, np.integer)) or not 1 <= mass <= 6:
        raise ValueError(f"mass must be a whole number from 1 to 6, got {mass!r}")
    w, z, S = _modes()
    x = np.zeros(t.shape)
    for i in range(w.size):
        x = x + S[0, i] * S[mass - 1, i] * rectangular_pulse_response(
            t, w[i], z[i], k=w[i] ** 2, F0=F0, start=start, stop=stop)
    return x


def sdof_response_exp_poly(t, omega_n, zeta, terms, stop=np.inf):
    """Unit-mass SDOF response, from rest at t = 0, to ``Re sum (a + b t) e^{lam t}`` on [0, stop).

    Solves ``r'' + 2 zeta omega_n r' + omega_n^2 r = f(t)`` by undetermined coefficients: with
    ``p(s) = s^2 + 2 zeta omega_n s + omega_n^2``, the particular solution of ``(a + b t) e^{lam t}``
    is ``(A + B t) e^{lam t}`` with ``B = b / p(lam)`` and ``A = (a - B p'(lam)) / p(lam)``.
    Adding ``e^{-zeta omega_n t}(C1 cos omega_d t + C2 sin omega_d t)`` meets r(0) = r'(0) = 0.
    After ``stop`` the force is 0 and the motion is free vibration from the state at ``stop``:

    .. math::

        r = e^{-\\zeta\\omega_n\\tau}\\left[r_0\\cos\\omega_d\\tau
            + \\frac{v_0 + \\zeta\\omega_n r_0}{\\omega_d}\\sin\\omega_d\\tau\\right],
        \\quad \\tau = t - t_\\text{stop}

    Parameters
    ----------
    t : array_like
        Times (s).
    omega_n, zeta : float
        Natural frequency (rad/s) and damping ratio (0 <= zeta < 1).
    terms : sequence of (a, b, lam)
        Complex coefficients; ``lam`` must not be a root of p (no resonance with the mode's own
        decaying oscillation).
    stop : float
        Time the force ends (s), > 0.

    Returns
    -------
    r, v : ndarray
        Displacement (m per unit modal force) and velocity.

    Examples
    --------
    A constant force 1 on r'' + r = f: r = 1 - cos t.

    >>> r, v = sdof_response_exp_poly(np.array([np.pi]), 1.0, 0.0, [(1, 0, 0)])
    >>> float(r[0].round(12))
    2.0
    """
    t = _t(t)
    omega_n, zeta, wd = _sdof_params(omega_n, zeta)
    stop = checks.real_number("stop", stop, minimum=0.0, strict=True) if np.isfinite(stop) \
        else np.inf
    sig = zeta * omega_n

    def p(s):
        return s * s + 2 * sig * s + omega_n ** 2

    parts = []
    for term in terms:
        try:
            a, b, lam = (complex(v) for v in term)
        except (TypeError, ValueError):
            raise ValueError(f"terms must be (a, b, lam) triples of numbers, got {term!r}") \
                from None
        if abs(p(lam)) < 1e-12 * max(omega_n ** 2, abs(lam) ** 2, 1.0):
            raise ValueError(f"terms: lam = {lam} is a root of the mode's characteristic "
                             "polynomial (resonant forcing); this closed form does not apply")
        B = b / p(lam)
        A = (a - B * (2 * lam + 2 * sig)) / p(lam)
        parts.append((A, B, lam))

    def forced(tt):
        rp = sum((A + B * tt) * np.exp(lam * tt) for A, B, lam in parts)
        vp = sum((B + lam * (A + B * tt)) * np.exp(lam * tt) for A, B, lam in parts)
        r0 = sum(A for A, B, lam in parts)
        v0 = sum(B + lam * A for A, B, lam in parts)
        C1 = -r0
        C2 = (-v0 + sig * C1) / wd
        e = np.exp(-sig * tt)
        rh = e * (C1 * np.cos(wd * tt) + C2 * np.sin(wd * tt))
        vh = e * ((-sig * C1 + wd * C2) * np.cos(wd * tt) + (-sig * C2 - wd * C1) * np.sin(wd * tt))
        return np.real(rp + rh), np.real(vp + vh)

    r, v = forced(np.clip(t, 0.0, stop if np.isfinite(stop) else None))
    if np.isfinite(stop):
        rs, vs = forced(np.array([stop]))
        tau = np.maximum(t - stop, 0.0)
        e = np.exp(-sig * tau)
        rf = e * (rs[0] * np.cos(wd * tau) + (vs[0] + sig * rs[0]) / wd * np.sin(wd * tau))
        vf = e * (vs[0] * np.cos(wd * tau)
                  - (omega_n ** 2 * rs[0] + sig * vs[0]) / wd * np.sin(wd * tau))
        after = t >= stop
        r, v = np.where(after, rf, r), np.where(after, vf, v)
    before = t < 0
    return np.where(before, 0.0, r), np.where(before, 0.0, v)


#: Force_2 (Appendix 2): ``t sin t + 0.1`` = Re[0.1 + (-i t) e^{i t}] for t < 8.1 s.
_FORCE_2_TERMS = ((0.1, 0.0, 0.0), (0.0, -1j, 1j))
_FORCE_2_STOP = 8.1


def x1_force_2(t):
    """Displacement of mass 1 (m) of the report's chain under Force_2 on mass 1, closed form.

    Force_2 is ``t sin t + 0.1`` N for 0 <= t < 8.1 s (not a half-sine pulse). Each mode is
    :func:`sdof_response_exp_poly` with that force, weighted by ``S_1i^2``.
    """
    t = _t(t)
    w, z, S = _modes()
    x = np.zeros(t.shape)
    for i in range(w.size):
        r, _ = sdof_response_exp_poly(t, w[i], z[i], _FORCE_2_TERMS, stop=_FORCE_2_STOP)
        x = x + S[0, i] ** 2 * r
    return x


def peak_x1_force_2(force="sampled"):
    """Largest |x1| (m) of the report's damped chain under Force_2 on mass 1, for one input.

    Force_2 reaches the chain in two forms that differ at its end, and so do their peaks:

    ``"sampled"``
        Appendix 2's samples on ``t = 0:0.1:50`` held linearly between them, as MATLAB's
        ``lsim`` does (:func:`vibelib.report_force_2`): the last nonzero sample is at 8.0 s
        (8.01 N), so the 8 N drop is a ramp from 8.0 s to 8.1 s. Exact modal response
        (``vl.response(method="modal")``) on that grid; the peak is at t = 8.0 s.
    ``"continuous"``
        ``t sin t + 0.1`` N up to 8.1 s, dropping to 0 at once
        (:func:`vibelib.report_force_2_continuous`): the closed form :func:`x1_force_2` on a
        1 ms grid over 0-30 s, refined to 1 us around the largest value; the peak is just after
        8.1 s.

    The ramp leaves out about 0.4 N s of impulse at the moment x1 peaks, so the sampled peak
    is about 3 % lower.

    Parameters
    ----------
    force : {"sampled", "continuous"}

    Returns
    -------
    float
        Peak displacement (m).

    >>> round(peak_x1_force_2("sampled"), 5), round(peak_x1_force_2("continuous"), 5)
    (0.03477, 0.03593)
    """
    if force == "sampled":
        from ..core.excitation import report_force_2, report_time
        from ..core.response import response
        return float(np.abs(response(damped_system(), report_force_2(), report_time(),
                                     method="modal").x[0]).max())
    if force == "continuous":
        t = np.linspace(0.0, 30.0, 30001)
        i = int(np.argmax(np.abs(x1_force_2(t))))
        near = np.linspace(t[max(i - 1, 0)], t[min(i + 1, t.size - 1)], 2001)   # 1 us steps
        return float(np.abs(x1_force_2(near)).max())
    raise ValueError(f"force must be 'sampled' or 'continuous', got {force!r}")


def _tf_params(tf):
    """(k, omega_n, zeta) of ``tf(num, [a0 a1 a2])`` = 1 / (m s^2 + c s + k), m = a0 / num."""
    num, (a0, a1, a2) = tf
    wn = np.sqrt(a2 / a0)
    return a2 / num, wn, a1 / a0 / (2 * wn)


def convolution_like_matlab(dt=0.1, tf=TF_FORCE_1):
    """Figure 11A's ``sol_2 = conv(f, h)*dt`` redone, with the exact answer beside it.

    ``t = 0:dt:50``; f is 1 N on 5 <= t < 15 s (Force_1 for dt = 0.1); h is the exact impulse
    response of ``tf(num, [1 a1 a2])`` sampled on t (what MATLAB's ``impulse`` returns),
    ``h = num e^{-zeta omega t} sin(omega_d t) / omega_d``. The convolution sum is a rectangle
    rule for (5.3), so its error falls like dt (first order).

    Parameters
    ----------
    dt : float
        Time step (s); 5 s and 15 s must be whole multiples of it (0.1, 0.05, ...).
    tf : (num, (1, a1, a2))
        The transfer function; the default is Figure 11A's.

    Returns
    -------
    t, conv, exact : ndarray
        Times (s), ``conv(f, h)*dt`` cut to ``len(t)`` (m) and the exact pulse response (m).
    """
    dt = checks.real_number("dt", dt, minimum=0.0, strict=True)
    for edge in (5.0, 15.0):
        if abs(edge / dt - round(edge / dt)) > 1e-9 * edge / dt or dt > 5.0:
            raise ValueError(f"dt must divide 5 s and 15 s exactly (e.g. 0.1 or 0.05 s), got {dt}")
    k_tf, wn, zeta = _tf_params(tf)
    n = int(round(50.0 / dt)) + 1
    k = np.arange(n)
    t = k * dt
    f = ((k >= round(5.0 / dt)) & (k < round(15.0 / dt))).astype(float)
    _, _, wd = _sdof_params(wn, zeta)
    h = tf[0] / tf[1][0] * np.exp(-zeta * wn * t) * np.sin(wd * t) / wd
    conv = np.convolve(f, h)[:n] * dt
    exact = rectangular_pulse_response(t, wn, zeta, k=k_tf, F0=1.0, start=5.0, stop=15.0)
    return t, conv, exact


def convolution_error(dt=0.1, tf=TF_FORCE_1):
    """Largest ``|conv(f, h)*dt - exact|`` over 0..50 s (m); see :func:`convolution_like_matlab`.

    >>> ratio = convolution_error(0.1) / convolution_error(0.05)
    >>> bool(1.8 < ratio < 2.2)          # halving dt halves the error: first order
    True
    """
    _, conv, exact = convolution_like_matlab(dt, tf)
    return float(np.abs(conv - exact).max())


def critical_damping_frequencies(alpha=ALPHA, beta=BETA):
    """The frequencies (rad/s) between which Rayleigh damping leaves a mode under-damped.

    ``zeta(omega) = alpha/(2 omega) + beta omega/2`` (from 7.1) has no upper limit: it grows
    without bound at both ends. ``zeta = 1`` where ``beta omega^2 - 2 omega + alpha = 0``:

    .. math::  \\omega = \\frac{1 \\mp \\sqrt{1 - \\alpha\\beta}}{\\beta}

    Modes outside this interval are over-damped (they do not oscillate; omega_d = 0).

    Parameters
    ----------
    alpha : float
        (1/s), >= 0.
    beta : float
        (s), > 0.

    Returns
    -------
    (low, high) : tuple of float
        rad/s. If alpha*beta >= 1 no mode is under-damped and ValueError is raised.

    >>> lo, hi = critical_damping_frequencies(0.1, 0.2)
    >>> round(lo, 4), round(hi, 4)
    (0.0503, 9.9497)
    """
    alpha = checks.real_number("alpha", alpha, minimum=0.0)
    beta = checks.real_number("beta", beta, minimum=0.0, strict=True)
    disc = 1 - alpha * beta
    if disc <= 0:
        raise ValueError(f"alpha*beta must be below 1 for any mode to be under-damped, got "
                         f"{alpha * beta:g}")
    root = np.sqrt(disc)
    # The small root written without cancellation: alpha / (1 + sqrt(1 - alpha beta)).
    return float(alpha / (1 + root)), float((1 + root) / beta)


# --------------------------------------------------------------------------------------------
# The notebook's figures and summary
# --------------------------------------------------------------------------------------------

def _new_figure(figsize, **kw):
    from ..presentation import plotting
    return plotting, *plotting.new_figure(1, 2, figsize=figsize, **kw)


def plot_one_mode_comparison(figsize=(11, 5)):
    """Section 5's one-mode transfer functions against the six-mass system (x1 in m).

    Left: Force_1 (1 N, 5-15 s) through ``tf(0.1, [1 10.2295 50.6474])`` and the chain.
    Right: Force_2 through ``tf(0.1, [1 0.5213 2.1067])`` and the chain. Both forces are the
    sampled ones of Appendix 2 (every 0.1 s), held linearly between samples as MATLAB's ``lsim``
    does, and the same for both curves of a panel; the titles say so.

    Returns
    -------
    matplotlib.figure.Figure
    """
    from ..core.excitation import report_force_1, report_force_2, report_time
    from ..core.response import response
    from ..core.systems import report_one_mode_system
    plotting, fig, axes = _new_figure(figsize)
    t = report_time()
    d = damped_system()
    panels = ((report_force_1(), report_one_mode_system(),
               "tf(0.1, [1 10.2295 50.6474]) (mode 6)",
               "Force_1 sampled every 0.1 s: rectangular pulse"),
              (report_force_2(), one_mode_system_force_2(),
               "tf(0.1, [1 0.5213 2.1067]) (mode 1)",
               "Force_2 sampled every 0.1 s: t sin t + 0.1, t < 8.1 s"))
    for ax, (f, one, label, title) in zip(axes, panels):
        x_one = response(one, f, t, method="lsim").x[0]
        x_true = response(d, f, t, method="modal").x[0]
        ax.plot(t, x_one, label="report: " + label, **_line(plotting, 1))
        ax.plot(t, x_true, label="six-mass chain, mass 1", **_line(plotting, 0))
        ax.set_xlabel(plotting.TIME_LABEL)
        ax.set_ylabel("displacement of mass 1, $x_1$ (m)")
        ax.set_title(title)
        ax.set_xlim(0, 35)
        _legend_below(ax)
    return fig


def _legend_below(ax):
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.2), ncols=1, fontsize="small")


def _line(plotting, i, marker=False):
    st = plotting.style(i)
    if not marker:
        st.pop("marker")
    return st


def plot_validations(figsize=(11, 5.5)):
    """The report's "analytical validations" against the correct closed forms (m).

    Left (5.4-5.7, Figure 11A): the coded y (a thin, light dotted line: it oscillates
    undamped all the time), the damped SDOF pulse response of the one-mode model, and the
    chain's x1 as a sum of six modal closed forms, with ``vibelib.response(method="modal")`` as
    markers. Right (5.8-5.9, Figure 12A): the coded y and the chain's x1 under the continuous
    Force_2 in closed form, with the modal response as markers. Both panels show 0-30 s.

    Returns
    -------
    matplotlib.figure.Figure
    """
    from ..core.excitation import rectangular_pulse, report_force_2_continuous
    from ..core.response import response
    plotting, fig, (a1, a2) = _new_figure(figsize, sharex=True)
    d = damped_system()
    t = np.linspace(0.0, 30.0, 1201)
    k_tf, wn, zeta = _tf_params(TF_FORCE_1)
    every = slice(0, None, 40)
    thin = dict(_line(plotting, 1), linestyle=":", linewidth=1.3)
    faint = dict(thin, linewidth=0.8, alpha=0.5, zorder=1)
    a1.plot(t, figure_11a_y(t), label="report, Figure 11A code (undamped, never decays)",
            **faint)
    a1.plot(t, rectangular_pulse_response(t, wn, zeta, k=k_tf, start=5.0, stop=15.0),
            label="one-mode model, damped closed form", **_line(plotting, 2))
    a1.plot(t, x1_rectangular_pulse(t), label="chain $x_1$, closed form", **_line(plotting, 0))
    r = response(d, rectangular_pulse(1.0, 5.0, 15.0), t[every], method="modal")
    a1.plot(t[every], r.x[0], linestyle="none", marker=plotting.style(3)["marker"],
            color=plotting.style(3)["color"], label="chain $x_1$, vl.response (modal)")
    a1.set_title("Force_1, continuous (1 N, 5-15 s)")
    a2.plot(t, figure_12a_y(t), label="report, Figure 12A code", **thin)
    a2.plot(t, x1_force_2(t), label="chain $x_1$, closed form", **_line(plotting, 0))
    r2 = response(d, report_force_2_continuous(), t[every], method="modal")
    a2.plot(t[every], r2.x[0], linestyle="none", marker=plotting.style(3)["marker"],
            color=plotting.style(3)["color"], label="chain $x_1$, vl.response (modal)")
    a2.set_title("Force_2, continuous (t sin t + 0.1, t < 8.1 s)")
    for ax in (a1, a2):
        ax.set_xlim(0, 30)
        ax.set_xlabel(plotting.TIME_LABEL)
        ax.set_ylabel("displacement of mass 1, $x_1$ (m)")
        _legend_below(ax)
    return fig


def summary_table():
    """One row per mistake: where, what, the report's value and the correct one (with units).

    Every "correct" entry is computed here, so the table cannot drift from the numbers. The
    third column holds what the report printed or coded; the two peak displacements, which the
    report never printed, are marked "its model:" (its one-mode transfer functions, simulated
    here under the same sampled force as the chain). Each peak row names its input.
    """
    from ..core.excitation import report_force_1, report_force_2, report_time
    from ..core.response import response
    from ..core.systems import report_one_mode_system
    from ..presentation.tables import Table
    d = damped_system()
    m = modal_analysis(d)
    t = report_time()
    x_true_1 = response(d, report_force_1(), t).x[0]
    x_one_1 = response(report_one_mode_system(), report_force_1(), t, method="lsim").x[0]
    x_one_2 = response(one_mode_system_force_2(), report_force_2(), t, method="lsim").x[0]
    sh = table_1_shares()
    (row, col, p_printed, p_true), = p_differences(m.P)
    lo, hi = critical_damping_frequencies()
    rows = [
        ("(2.3)", "V misses the wall spring k7", "6 terms", "+ k7 x6^2/2"),
        ("(2.5)", "damping terms use x, not x'", "(c1+c2) x1", "(c1+c2) x1'"),
        ("Table 1", "one mass per frequency", "1.4514 rad/s: m5",
         f"m5 holds {sh['table_share'][0]:.0%}; {sh['masses_over_10pct'][0]} masses >10%"),
        ("(4.1)", "C[4,4]", f"{C[3, 3]:.0f} N s/m", f"{d.C[3, 3]:.0f} N s/m"),
        ("K_tilde", "printed M^1/2 K M^-1/2", f"[2,1] = {K_TILDE[1, 0]:.4f}",
         f"[2,1] = {m.K_tilde[1, 0]:.4f} 1/s^2"),
        ("C_tilde", "from 0.1 Y + 0.2 K", f"[4,4] = {C_TILDE[3, 3]:.0f}",
         f"[4,4] = {m.C_tilde[3, 3]:.4f} 1/s"),
        ("P", f"entry [{row},{col}]", f"{p_printed:.4f}", f"{p_true:.4f}"),
        ("Fig. 10", "hard-coded mode order", "P_ORDER 5,6,4,3,2,1", "sort by omega"),
        ("Table 2", "units of zeta", "Ns/m", "dimensionless"),
        ("Table 2", "units of 2 zeta omega_n", "Ns/m", "1/s"),
        ("Table 2", "omega_d1", f"{TABLE_2['omega_d'][0]:.4f} rad/s",
         f"{m.omega_d[0]:.4f} rad/s"),
        ("sect. 4", "zeta 'limit of 1'", "bounded by 1",
         f"unbounded; zeta > 1 above {hi:.2f} rad/s"),
        ("5.1", "peak x1, Force_1 sampled", f"its model: {x_one_1.max():.5f} m",
         f"{x_true_1.max():.5f} m"),
        ("5.1", "conv(f,h)*dt error", "'accurate'",
         f"{convolution_error(0.1):.1e} m at dt=0.1 s"),
        ("(5.7)", "undamped, k = k1 alone, t1", "constant cos arg", "damped 2-step form"),
        ("5.2", "Force_2 called half-sine", "half-sine", "t sin t + 0.1, t<8.1 s"),
        ("5.2", "peak |x1|, Force_2 sampled", f"its model: {np.abs(x_one_2).max():.5f} m",
         f"{peak_x1_force_2('sampled'):.5f} m; continuous f: "
         f"{peak_x1_force_2('continuous'):.5f} m"),
        ("12A", "dt used, only DT defined", "conv(f,h)*dt", "conv(f,h)*DT"),
        ("(5.9)", "static level F0/k", "0.2 m (code)",
         f"{np.linalg.solve(d.K, np.eye(6)[0])[0]:.4f} m (chain x1)"),
        ("(5.8)", "phase of the step response", "sin(wd t - asin zeta)", "sin(wd t + acos zeta)"),
        ("(5.9)", "y(0) (from rest: 0)", f"{float(figure_12a_y(0.0)):.4f} m", "0 m"),
    ]
    return Table({"where": [r[0] for r in rows], "mistake": [r[1] for r in rows],
                  "report (or its model)": [r[2] for r in rows],
                  "correct": [r[3] for r in rows]},
                 title="The report's mistakes (details above)")
