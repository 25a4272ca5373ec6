"""Pulse responses of the chain and the shock response spectrum (report, section 5).

Section 5 of the report drives mass 1 of the six-mass chain with two sampled inputs (Force_1.m,
a rectangular pulse it calls an "impulse force", and Force_2.m, ``t sin t + 0.1`` for
``t < 8.1`` s, which it calls a half-sine pulse) and computes the response of *one* mode with
MATLAB's ``impulse``, ``lsim`` and ``conv(f, h)*dt``. This module holds what notebook
04_pulse_responses needs to do that properly for the whole system:

* :func:`compare_methods` -- responses by several methods of :func:`vibelib.response` and their
  largest differences from the exact modal solution, per mass (:class:`MethodComparison`);
* :func:`compare_one_mode` -- the report's one-mode transfer function against the full system,
  with the peaks found on a fine grid (the modal solution is exact at any time);
* :func:`convolution_errors` and :func:`observed_order` -- how the error of ``conv(f, h)*dt``
  falls with the time step;
* :func:`shock_spectrum` -- the peak response of a single-degree-of-freedom oscillator to a
  rectangular or half-sine pulse against pulse duration / natural period (the shock response
  spectrum), in closed form;
* ``plot_*`` -- the notebook's figures (matplotlib is imported only when one is drawn).

The shock spectrum
------------------
An oscillator ``m x'' + c x' + k x = F0 p(t)`` (natural period ``T_n = 2 pi / omega_n``, damping
ratio ``zeta``) starts at rest; the pulse shape is ``p = 1`` (rectangular) or
``p = sin(pi t / t_d)`` (half-sine) for ``0 <= t < t_d``, and 0 after. Measured in units of the
static deflection ``x_st = F0 / k``, the largest ``|x(t)|`` over the pulse *and* after it depends
only on ``t_d / T_n`` and ``zeta``: that function is the shock response spectrum (its values are
also called peak factors or dynamic load factors). Undamped, the classical results are

* rectangular pulse: ``2 sin(pi t_d / T_n)`` for ``t_d / T_n < 1/2`` (the peak comes after the
  pulse) and 2 for ``t_d / T_n >= 1/2`` (the step response's first overshoot, during it);
* half-sine pulse, with ``r = T_n / (2 t_d)``: after the pulse the oscillator swings with
  amplitude ``|2 r cos(pi / (2 r)) / (r^2 - 1)|`` (``pi/2`` at ``r = 1``), the peak for
  ``t_d / T_n <= 1/2``; for longer pulses the peak comes during the pulse, at the velocity zeros
  ``omega_n t = 2 pi l / (1 + r)``: ``max_l sin(2 pi l r / (1 + r)) / (1 - r)`` over the
  ``l = 1, 2, ...`` with ``t <= t_d``.
"""

import dataclasses

import numpy as np

from ..core import checks
from ..core.excitation import Force, impulse
from ..core.response import Response, response
from ..core.systems import System
from ..presentation.tables import Table

__all__ = ["SHAPES", "MethodComparison", "compare_methods", "OneModeComparison",
           "compare_one_mode", "convolution_errors", "observed_order", "shock_spectrum",
           "sdof_pulse_response", "impulse_response", "plot_inputs", "plot_impulse_responses",
           "plot_method_comparison", "plot_one_mode_comparison", "plot_convolution_errors",
           "plot_shock_spectrum", "METHOD_LABELS", "IMPULSE_LABEL"]

#: Pulse shapes of the shock spectrum.
SHAPES = ("rectangular", "half-sine")

#: How the notebook names the methods of :func:`vibelib.response`.
METHOD_LABELS = {"modal": "modal (exact)", "lsim": "linear simulation (lsim)",
                 "convolution": "convolution conv(f, h) dt", "ode": "ODE solver (solve_ivp)"}

IMPULSE_LABEL = "impulse response h (m/(N s))"


# --------------------------------------------------------------------------------------------
# Four methods on one system
# --------------------------------------------------------------------------------------------

def _check_system(system):
    if not isinstance(system, System):
        raise ValueError("system must be a vibelib System (vl.chain, vl.System, vl.rayleigh)")
    return system


def _inputs(inputs):
    """{label: (Force, hold)} from {label: Force or (Force, hold)}.

    A sampled force carries its own hold; "lsim" and "convolution" must use the same one, so it
    is the default, and asking for the other is an error.
    """
    if not isinstance(inputs, dict) or not inputs:
        raise ValueError("inputs must be a non-empty dict: label -> Force or (Force, hold)")
    out = {}
    for label, value in inputs.items():
        if isinstance(value, Force):
            force, hold = value, None
        elif isinstance(value, tuple) and len(value) == 2 and isinstance(value[0], Force):
            force, hold = value
            checks.choice(f"hold of inputs[{label!r}]", hold, ("linear", "zero"))
        else:
            raise ValueError(f"inputs[{label!r}] must be a Force or a (Force, hold) pair, "
                             f"got {value!r}")
        own = {smp.hold for smp in force.samples}
        if len(own) > 1:
            raise ValueError(f"inputs[{label!r}] mixes sampled forces with different holds")
        if own:
            (own,) = own
            if hold is not None and hold != own:
                raise ValueError(
                    f"hold of inputs[{label!r}] is {hold!r}, but its samples are held {own!r}; "
                    f"build the force with hold={hold!r} (e.g. vl.report_force_1(hold={hold!r}))")
            hold = own
        out[str(label)] = (force, hold or "linear")
    return out


@dataclasses.dataclass
class MethodComparison:
    """Responses of one system to several inputs by several methods (build with
    :func:`compare_methods`).

    Attributes
    ----------
    t : ndarray
        Output times (s).
    mass : int
        The mass pushed (1-based).
    responses : dict
        ``responses[label][method]`` is a :class:`~vibelib.Response`; ``"modal"`` is always
        there and is the reference.
    errors : dict
        ``errors[label][method]`` is ``max_t |x_i - x_i^modal|`` for every mass i (m), shape (n,).
    """
    t: np.ndarray
    mass: int
    responses: dict
    errors: dict

    @property
    def labels(self):
        return list(self.responses)

    @property
    def methods(self):
        """The methods compared with the modal solution (for at least one input), in order."""
        out = []
        for per in self.errors.values():
            out += [m for m in per if m not in out]
        return out

    def table(self, digits=3, floor=1e-12):
        """Largest difference from the exact modal solution, per input, method and mass (m).

        Parameters
        ----------
        digits : int
            Significant digits shown.
        floor : float
            Differences below this (m) are rounding noise and are shown as ``< floor``.

        Returns
        -------
        vibelib.tables.Table
            One row per (input, method); one column per mass, in metres, in scientific
            notation.
        """
        rows = [(label, method, err) for label, per in self.errors.items()
                for method, err in per.items()]
        n = rows[0][2].size
        cols = {"input": [r[0] for r in rows], "method": [r[1] for r in rows]}
        for i in range(n):
            cols[f"x{i + 1} (m)"] = [f"< {floor:.0e}" if r[2][i] < floor
                                     else f"{r[2][i]:.{digits - 1}e}" for r in rows]
        return Table(cols, title="max |x - x_modal| over 0 <= t <= "
                                 f"{self.t[-1]:g} s, force on mass {self.mass}")


def compare_methods(system, inputs, t, mass=1, methods=("lsim", "convolution"), extra=None):
    """Solve ``M x'' + C x' + K x = b f(t)`` by several methods and compare them (section 5).

    The report computes its responses with MATLAB's ``lsim`` and with ``conv(f, h)*dt`` (5.3);
    here both, and any other method of :func:`vibelib.response`, are compared with the exact modal
    solution for every mass.

    Parameters
    ----------
    system : System
    inputs : dict
        label -> Force, or label -> (Force, hold) with hold "linear" or "zero": how "lsim" and
        "convolution" hold an analytic force between the times ``t``. A sampled force
        (:func:`vibelib.sampled`) is always held as it was built.
    t : array_like
        Output times (s), equally spaced (the convolution needs a fixed dt).
    mass : int
        The mass pushed (1-based).
    methods : sequence of str
        Methods compared with ``"modal"`` for every input: "lsim", "convolution", "ode".
    extra : dict, optional
        label -> sequence of further methods for that input only (e.g. ``{"half-sine":
        ["ode"]}``: ``solve_ivp`` takes about a second per input, so it may be run on one).

    Returns
    -------
    MethodComparison

    Examples
    --------
    Force_1 held with zero order is exactly a 1 N pulse on [5, 15) s, which lsim integrates
    exactly; the convolution's rectangle rule is off by O(dt):

    >>> import vibelib as vl
    >>> s = vl.rayleigh(vl.report_system(), 0.1, 0.2)
    >>> c = compare_methods(s, {"Force_1": vl.report_force_1(hold="zero")}, vl.report_time())
    >>> bool(c.errors["Force_1"]["lsim"].max() < 1e-12)
    True
    >>> float(c.errors["Force_1"]["convolution"][0].round(6))    # m, mass 1
    0.000401
    """
    _check_system(system)
    inputs = _inputs(inputs)
    t = checks.time_vector(t)
    checks.index("mass", mass, system.n)
    if isinstance(methods, str):
        raise ValueError(f"methods must be a sequence of method names, got the string "
                         f"{methods!r}; write ({methods!r},)")
    methods = list(methods)
    for m in methods:
        checks.choice("methods", m, ("lsim", "convolution", "ode"))
    extra = {} if extra is None else extra
    if not isinstance(extra, dict):
        raise ValueError("extra must be a dict: input label -> sequence of further methods")
    for label, more in extra.items():
        if label not in inputs:
            raise ValueError(f"extra names the input {label!r}, which is not in inputs "
                             f"({', '.join(map(repr, inputs))})")
        if isinstance(more, str):
            raise ValueError(f"extra[{label!r}] must be a sequence of method names, "
                             f"e.g. [{more!r}]")
        for m in more:
            checks.choice(f"extra[{label!r}]", m, ("lsim", "convolution", "ode"))
    responses, errors = {}, {}
    for label, (force, hold) in inputs.items():
        ref = response(system, force, t, mass=mass, method="modal", hold=hold)
        responses[label] = {"modal": ref}
        errors[label] = {}
        for m in methods + [m for m in extra.get(label, ()) if m not in methods]:
            r = response(system, force, t, mass=mass, method=m, hold=hold)
            responses[label][m] = r
            errors[label][m] = np.abs(r.x - ref.x).max(axis=1)
    return MethodComparison(t, int(mass), responses, errors)


def impulse_response(system, t, mass=1):
    """The exact response of every mass to a unit impulse (1 N s) on ``mass`` at ``t[0]``.

    ``x(t) = h(t)``: the impulse response of (5.3), ``h_ij(t) = sum_k S_ik S_jk
    e^(-zeta_k omega_k t) sin(omega_dk t) / omega_dk`` for an under-damped system (m/(N s)).
    """
    _check_system(system)
    t = checks.time_vector(t)
    return response(system, impulse(1.0, time=float(t[0])), t, mass=mass, method="modal")


@dataclasses.dataclass
class OneModeComparison:
    """The report's one-mode model against the full system (build with
    :func:`compare_one_mode`).

    Attributes
    ----------
    full, one_mode : Response
        Responses of the full system and of the one-mode system, on the times asked for.
    mass : int
        The mass watched (and pushed) in the full system.
    peak_full, peak_one_mode : float
        Largest ``|x|`` of that mass (m) over the whole time window, found on a grid of step
        ``peak_dt`` and refined by a parabola through the three grid points around the largest
        one (so not limited to the coarse times of ``full.t``).
    peak_dt : float
        Step of the grid the peaks were searched on (s).
    ratio : float
        ``peak_full / peak_one_mode`` (dimensionless).
    """
    full: Response
    one_mode: Response
    mass: int
    peak_full: float
    peak_one_mode: float
    peak_dt: float = np.nan

    @property
    def ratio(self):
        return self.peak_full / self.peak_one_mode


def _peak(system, force, t0, t1, mass, hold, dt):
    """max |x_mass| over [t0, t1] (m): exact modal solution on a grid of step <= dt, refined."""
    steps = max(2, int(np.ceil((t1 - t0) / dt - 1e-9)))
    tf = np.linspace(t0, t1, steps + 1)
    a = np.abs(response(system, force, tf, mass=mass, method="modal", hold=hold).x[mass - 1])
    k = int(np.argmax(a))
    best = float(a[k])
    if 0 < k < steps:
        y0, y1, y2 = a[k - 1], a[k], a[k + 1]
        curv = y0 - 2 * y1 + y2
        if curv < 0:                       # a parabola through the three points: its vertex
            best = max(best, float(y1 - (y2 - y0) ** 2 / (8 * curv)))
    return best


def compare_one_mode(system, one_mode, force, t, mass=1, hold=None, peak_dt=1e-3):
    """The peak of ``mass`` in ``system`` against a single-degree-of-freedom model of it.

    Section 5.1 models mass 1 by ``tf(0.1, [1 10.2295 50.6474])``
    (:func:`vibelib.report_one_mode_system`): mode 6's modal damping and stiffness with
    ``1/m1`` as the input gain. The mode is mass-normalised, so its force is
    ``S[0, 5] F``, not ``F / m1``, and modes 1-5 are left out.

    The responses are returned on ``t``; the peaks are searched on a finer grid (step
    ``peak_dt``) over ``t[0] .. t[-1]``, since the modal solution is exact at any time: on the
    report's 0.1 s grid the one-mode peak would be 0.13 % low.

    Parameters
    ----------
    system : System
        The full system.
    one_mode : System
        A one-degree-of-freedom system.
    force : Force
    t : array_like
        Times (s).
    mass : int
        The mass pushed and watched in ``system`` (1-based).
    hold : {"linear", "zero"}
    peak_dt : float
        Largest step (s) of the grid on which the peaks are searched.

    Returns
    -------
    OneModeComparison

    Examples
    --------
    The one-mode model (zeta = 0.7187) overshoots its static deflection 0.1/50.6474 m once,
    by ``exp(-zeta pi / sqrt(1 - zeta^2))``, long before Force_1 ends:

    >>> import vibelib as vl
    >>> s = vl.rayleigh(vl.report_system(), 0.1, 0.2)
    >>> c = compare_one_mode(s, vl.report_one_mode_system(), vl.report_force_1(hold="zero"),
    ...                      vl.report_time())
    >>> round(1e3 * c.peak_one_mode, 4), round(1e3 * c.peak_full, 4)     # mm
    (2.0512, 4.5116)
    """
    _check_system(system)
    _check_system(one_mode)
    if one_mode.n != 1:
        raise ValueError(f"one_mode must have one degree of freedom, got {one_mode.n}")
    if not isinstance(force, Force):
        raise ValueError("force must be a vibelib Force")
    t = checks.time_vector(t)
    checks.index("mass", mass, system.n)
    peak_dt = checks.real_number("peak_dt", peak_dt, minimum=0.0, strict=True)
    full = response(system, force, t, mass=mass, method="modal", hold=hold)
    one = response(one_mode, force, t, mass=1, method="modal", hold=hold)
    dt = min(peak_dt, float(np.min(np.diff(t))))
    return OneModeComparison(full, one, int(mass),
                             _peak(system, force, t[0], t[-1], int(mass), hold, dt),
                             _peak(one_mode, force, t[0], t[-1], 1, hold, dt), dt)


def convolution_errors(system, force, dts, t_end=50.0, mass=1):
    """Largest error of the convolution ``conv(f, h)*dt`` (report, 5.3) for each time step.

    The report evaluates ``x(t) = int_0^t f(xi) h(t - xi) d xi`` as ``conv(f, h)*dt``:
    ``x_k = dt sum_j f_j h_(k-j)``, a rectangle rule. It is the trapezoidal rule plus
    ``dt/2 (f_0 h_k + f_k h_0)``; ``h_0 = 0`` for displacements, so for a force that is continuous
    and starts from zero the error falls like ``dt^2``, and every jump of the force (a rectangular
    pulse has two) adds an error ``~ dt |jump| |h|/2``: first order.

    Parameters
    ----------
    system : System
    force : Force
        An analytic force (a sampled one has its own fixed time step).
    dts : sequence of float
        Time steps (s), each dividing ``t_end`` into a whole number of steps.
    t_end : float
        Length of the time window (s), from 0.
    mass : int
        The mass pushed (1-based).

    Returns
    -------
    ndarray
        ``max |x_conv - x_modal|`` over every mass and every time of the grid (m), per dt.
    """
    _check_system(system)
    if not isinstance(force, Force):
        raise ValueError("force must be a vibelib Force")
    if force.samples:
        raise ValueError("force must be analytic (vl.rectangular_pulse, vl.half_sine_pulse, "
                         "...): a sampled force fixes its own time step")
    t_end = checks.real_number("t_end", t_end, minimum=0.0, strict=True)
    dts = checks.finite_array("dts", dts, ndim=1)
    if dts.size == 0 or np.any(dts <= 0):
        raise ValueError("dts must be a non-empty sequence of positive time steps (s)")
    out = []
    for dt in dts:
        steps = t_end / dt
        if abs(steps - round(steps)) > 1e-9 * steps:
            raise ValueError(f"dts must divide t_end = {t_end:g} s into whole steps; "
                             f"{dt:g} s does not")
        t = np.arange(int(round(steps)) + 1) * dt
        a = response(system, force, t, mass=mass, method="convolution").x
        b = response(system, force, t, mass=mass, method="modal").x
        out.append(np.abs(a - b).max())
    return np.array(out)


def observed_order(dts, errors):
    """Observed order of accuracy, ``log(e_i / e_(i+1)) / log(dt_i / dt_(i+1))``, step to step.

    >>> observed_order([0.2, 0.1, 0.05], [4e-3, 2e-3, 1e-3]).tolist()
    [1.0, 1.0]
    """
    dts = checks.finite_array("dts", dts, ndim=1)
    errors = checks.finite_array("errors", errors, ndim=1)
    if dts.size != errors.size or dts.size < 2:
        raise ValueError("dts and errors must have the same length, at least 2")
    if np.any(dts <= 0) or np.any(errors <= 0):
        raise ValueError("dts and errors must be positive")
    return np.log(errors[:-1] / errors[1:]) / np.log(dts[:-1] / dts[1:])


# --------------------------------------------------------------------------------------------
# The shock response spectrum (closed form)
# --------------------------------------------------------------------------------------------

def _check_ratios(ratios):
    r = checks.finite_array("ratios", ratios)
    if r.ndim > 1:
        raise ValueError(f"ratios must be a number or a 1-D sequence, got shape {r.shape}")
    if np.any(r <= 0):
        raise ValueError("ratios (pulse duration / natural period t_d/T_n) must all be > 0")
    return r


def _check_zeta(zeta):
    z = checks.real_number("zeta", zeta, minimum=0.0)
    if not z < 1.0:
        raise ValueError(f"zeta must be in [0, 1) (an under-damped oscillator), got {z:g}")
    return z


class _Oscillator:
    """``x'' + 2 s x' + w^2 x = w^2 p(tau)`` with ``T_n = 1`` (so ``w = 2 pi``), x in ``x_st``."""

    def __init__(self, zeta):
        self.w = 2 * np.pi
        self.s = zeta * self.w
        self.wd = self.w * np.sqrt(1 - zeta * zeta)

    def forced(self, shape, rho, tau):
        """x and v during the pulse (from rest), rho = t_d/T_n broadcast against tau."""
        w, s, wd = self.w, self.s, self.wd
        e = np.exp(-s * tau)
        c, sn = np.cos(wd * tau), np.sin(wd * tau)
        if shape == "rectangular":
            # Step response: x = 1 - e^(-s tau) (cos wd tau + s/wd sin wd tau).
            return 1 - e * (c + (s / wd) * sn), (w * w / wd) * e * sn
        W = np.pi / rho                                   # the half sine's angular frequency
        # Undamped resonance (t_d = T_n / 2) has its own form; elsewhere
        # x = Im(H e^(i W tau)) + free vibration cancelling x(0) and v(0).
        res = (s == 0) & (np.abs(W - w) <= 1e-8 * w)
        den = w * w - W * W + 2j * s * W
        H = w * w / np.where(res, 1.0, den)
        E = H * np.exp(1j * W * tau)
        A = -H.imag
        B = (s * A - W * H.real) / wd
        x = E.imag + e * (A * c + B * sn)
        v = W * E.real + e * ((wd * B - s * A) * c - (wd * A + s * B) * sn)
        if np.any(res):
            # x = (sin w tau - w tau cos w tau) / 2,  v = w^2 tau sin(w tau) / 2.
            x = np.where(res, 0.5 * (np.sin(w * tau) - w * tau * np.cos(w * tau)), x)
            v = np.where(res, 0.5 * w * w * tau * np.sin(w * tau), v)
        return x, v

    def force(self, shape, rho, tau):
        return np.ones_like(tau) if shape == "rectangular" else np.sin(np.pi * tau / rho)

    def free(self, x0, v0, tau):
        """x after the pulse, tau measured from its end."""
        s, wd = self.s, self.wd
        return np.exp(-s * tau) * (x0 * np.cos(wd * tau) + (v0 + s * x0) / wd * np.sin(wd * tau))

    def residual_peak(self, x0, v0):
        """max |x| for tau >= 0 of free vibration from (x0, v0): at tau = 0 or the first v = 0."""
        s, w, wd = self.s, self.w, self.wd
        # v = e^(-s tau) (P cos theta - Q sin theta), theta = wd tau; later extrema are smaller
        # by e^(-s pi / wd) each, so the first velocity zero after the pulse is the one that counts.
        P, Q = v0, (s * v0 + w * w * x0) / wd
        theta = np.mod(np.pi / 2 - np.arctan2(Q, P), np.pi)
        return np.maximum(np.abs(x0), np.abs(self.free(x0, v0, theta / wd)))


def _forced_peak(osc, shape, rho, per_period):
    """max |x| over 0 <= tau <= rho, and x, v at the end of the pulse (tau = rho)."""
    R = rho[:, None]
    x0, v0 = (a[:, 0] for a in osc.forced(shape, R, R))
    if shape == "rectangular":
        # The step response rises to its first (largest) peak 1 + e^(-s pi/wd) at tau = pi/wd.
        first = np.pi / osc.wd
        top = 1 + np.exp(-osc.s * first)
        return np.where(rho >= first, top, np.abs(x0)), x0, v0
    # Half sine: a grid over the pulse, then Newton steps on v = 0 from each local maximum of
    # |x| on it (the grid resolves every oscillation, so each true maximum is bracketed).
    samples = max(33, int(np.ceil(per_period * max(rho.max(), 1.0))) + 1)
    u = np.linspace(0.0, 1.0, samples)
    tau = R * u[None, :]
    x, _ = osc.forced(shape, R, tau)
    ax = np.abs(x)
    best = ax.max(axis=1)
    peak = np.zeros(ax.shape, dtype=bool)
    peak[:, 1:-1] = (ax[:, 1:-1] >= ax[:, :-2]) & (ax[:, 1:-1] >= ax[:, 2:])
    peak[:, 0] = ax[:, 0] >= ax[:, 1]
    peak[:, -1] = ax[:, -1] >= ax[:, -2]          # a maximum just before the pulse ends
    rows, cols = np.nonzero(peak)
    if rows.size:
        Rr = rho[rows]
        tr = tau[rows, cols]
        for _ in range(4):
            xr, vr = osc.forced(shape, Rr, tr)
            a = osc.w ** 2 * (osc.force(shape, Rr, tr) - xr) - 2 * osc.s * vr
            ok = np.abs(a) > 1e-300
            tr = np.clip(tr - np.where(ok, vr / np.where(ok, a, 1.0), 0.0), 0.0, Rr)
        xr, _ = osc.forced(shape, Rr, tr)
        np.maximum.at(best, rows, np.abs(xr))
    return best, x0, v0


def shock_spectrum(ratios, zeta=0.0, shape="rectangular", per_period=17):
    """Peak response of an oscillator to a pulse, in static deflections (the shock spectrum).

    For ``m x'' + c x' + k x = F0 p(t)`` starting at rest, with the pulse ``p`` of duration
    ``t_d`` (see the module notes), returns

        R(t_d / T_n, zeta) = max_(t >= 0) |x(t)| / (F0 / k),

    the largest displacement during the pulse or after it. The response is in closed form in
    both phases: during the pulse (the step response, or the half sine's steady-state part plus the
    free vibration that starts it from rest) its maxima are found by Newton's method on
    ``x' = 0`` from a fine grid; after the pulse the free vibration's largest excursion is at
    the end of the pulse or at its first velocity zero (later ones decay). Report section 5
    (pulses of Force_1.m and of a true half sine).

    Parameters
    ----------
    ratios : float or 1-D array_like
        Pulse duration over natural period, ``t_d / T_n`` (dimensionless), all > 0.
    zeta : float
        Damping ratio, ``0 <= zeta < 1``.
    shape : {"rectangular", "half-sine"}
    per_period : int
        Grid points per natural period over a half-sine pulse, where the Newton search starts
        (at least 33 in all); 17 resolve every oscillation of the response.

    Returns
    -------
    ndarray or float
        ``R`` (dimensionless), the shape of ``ratios``.

    Examples
    --------
    A short rectangular pulse (``t_d = T_n / 6``) gives ``2 sin(pi/6) = 1``; a long one
    overshoots to twice the static deflection; an undamped half sine of ``t_d = T_n / 2``
    gives ``pi / 2``:

    >>> shock_spectrum([1 / 6, 2.0]).round(12).tolist()
    [1.0, 2.0]
    >>> round(float(shock_spectrum(0.5, shape="half-sine")), 10)
    1.5707963268
    """
    r = _check_ratios(ratios)
    z = _check_zeta(zeta)
    checks.choice("shape", shape, SHAPES)
    rho = np.atleast_1d(r).astype(float)
    if (isinstance(per_period, bool) or not isinstance(per_period, (int, np.integer))
            or per_period < 8):
        raise ValueError(f"per_period must be a whole number >= 8, got {per_period!r}")
    osc = _Oscillator(z)
    forced, x0, v0 = _forced_peak(osc, shape, rho, int(per_period))
    peak = np.maximum(forced, osc.residual_peak(x0, v0))
    return float(peak[0]) if r.ndim == 0 else peak


def sdof_pulse_response(t, duration, period, zeta=0.0, shape="rectangular"):
    """Displacement of an oscillator under a unit pulse from t = 0, in static deflections.

    ``x(t) / (F0 / k)`` for the oscillator and pulse of :func:`shock_spectrum` (natural period
    ``period``, pulse length ``duration``), in closed form.

    >>> import numpy as np
    >>> sdof_pulse_response([0.5, 1.0], duration=2.0, period=1.0).round(12).tolist()
    [2.0, 0.0]
    """
    t = checks.finite_array("t", t)
    duration = checks.real_number("duration", duration, minimum=0.0, strict=True)
    period = checks.real_number("period", period, minimum=0.0, strict=True)
    z = _check_zeta(zeta)
    checks.choice("shape", shape, SHAPES)
    if np.any(t < 0):
        raise ValueError("t must be >= 0 (s): the pulse starts at t = 0")
    osc = _Oscillator(z)
    rho = duration / period
    tau = t / period
    during = tau < rho
    xf, _ = osc.forced(shape, np.asarray(rho), np.where(during, tau, 0.0))
    x0, v0 = osc.forced(shape, np.asarray(rho), np.asarray(rho))
    xa = osc.free(x0, v0, np.where(during, 0.0, tau - rho))
    return np.where(during, xf, xa)


# --------------------------------------------------------------------------------------------
# Figures of notebook 04
# --------------------------------------------------------------------------------------------

def _line_style(i, n_points):
    from ..presentation.plotting import style
    st = style(i)
    step = max(1, n_points // 12)
    return dict(color=st["color"], linestyle=st["linestyle"], marker=st["marker"],
                markevery=((i * step) // 4 % step, step), markersize=5)


def _figure(nrows=1, ncols=1, figsize=(8, 4), **kw):
    import matplotlib.pyplot as plt

    from ..presentation.plotting import new_figure
    with plt.ioff():                  # shown once, by the notebook, as a still image
        return new_figure(nrows, ncols, figsize=figsize, **kw)


def plot_inputs(t, inputs, figsize=(8, 3.2)):
    """The forces of ``inputs`` (label -> Force or (Force, hold)) against time (N).

    A sampled force is drawn as it is held ("zero": steps; "linear": straight segments).
    """
    from ..presentation.plotting import TIME_LABEL, legend_outside
    inputs = _inputs(inputs)
    t = checks.time_vector(t)
    fig, ax = _figure(figsize=figsize)
    fine = np.linspace(t[0], t[-1], 20 * (t.size - 1) + 1)
    for i, (label, (force, _)) in enumerate(inputs.items()):
        ax.plot(fine, force(fine), label=label, **_line_style(i, fine.size))
    ax.set_xlabel(TIME_LABEL)
    ax.set_ylabel("force f(t) on mass 1 (N)")
    ax.set_xlim(t[0], t[-1])
    legend_outside(ax)
    return fig


def plot_impulse_responses(h, figsize=(8, 3.5)):
    """Every mass's impulse response ``h`` (a Response from :func:`impulse_response`)."""
    from ..presentation.plotting import plot_time_response
    if not isinstance(h, Response):
        raise ValueError("h must be a Response, from impulse_response(system, t)")
    fig, ax = _figure(figsize=figsize)
    plot_time_response(ax, h.t, h.x, ylabel=IMPULSE_LABEL)
    ax.set_title("unit impulse (1 N s) on mass 1 at t = 0")
    return fig


def plot_method_comparison(comparison, mass=1, figsize=(8, 7)):
    """``x_mass`` by every method, one panel per input of a :class:`MethodComparison`.

    Each method has the same colour and line style in every panel; the legend (beside the
    first panel) names the inputs a method was run on when it was not run on all of them.
    """
    from ..presentation.plotting import TIME_LABEL, legend_outside
    if not isinstance(comparison, MethodComparison):
        raise ValueError("comparison must come from compare_methods")
    labels = comparison.labels
    fig, axes = _figure(len(labels), 1, figsize=figsize, sharex=True, squeeze=False)
    order = ["modal"] + comparison.methods      # one style per method, the same in every panel
    handles = {}
    for ax, label in zip(axes[:, 0], labels):
        res = comparison.responses[label]
        i = checks.index("mass", mass, res["modal"].system.n)
        for k, method in enumerate(order):
            if method not in res:
                continue
            r = res[method]
            line, = ax.plot(r.t, 1e3 * r.x[i], label=METHOD_LABELS[method],
                            **_line_style(k, r.t.size))
            handles.setdefault(method, line)
        ax.set_ylabel(f"x{mass} (mm)")
        ax.set_title(label, fontsize="medium")
    axes[-1, 0].set_xlabel(TIME_LABEL)
    axes[-1, 0].set_xlim(comparison.t[0], comparison.t[-1])

    def legend_label(method):            # a method run on some inputs only says which
        where = [lb for lb in labels if method in comparison.responses[lb]]
        only = "" if len(where) == len(labels) else f" ({', '.join(where)} only)"
        return METHOD_LABELS[method] + only

    legend_outside(axes[0, 0], [handles[m] for m in order], [legend_label(m) for m in order])
    return fig


def plot_one_mode_comparison(comparison, figsize=(8, 3.5)):
    """The full system's ``x`` against the one-mode model (a :class:`OneModeComparison`)."""
    from ..presentation.plotting import TIME_LABEL
    if not isinstance(comparison, OneModeComparison):
        raise ValueError("comparison must come from compare_one_mode")
    fig, ax = _figure(figsize=figsize)
    i = comparison.mass - 1
    for k, (r, row, label) in enumerate(
            ((comparison.full, i, f"full system, x{comparison.mass}"),
             (comparison.one_mode, 0, "the report's one-mode model"))):
        ax.plot(r.t, 1e3 * r.x[row], label=label, **_line_style(k, r.t.size))
    ax.set_xlabel(TIME_LABEL)
    ax.set_ylabel(f"x{comparison.mass} (mm)")
    ax.set_xlim(comparison.full.t[0], comparison.full.t[-1])
    ax.legend(loc="upper right")
    return fig


def plot_convolution_errors(dts, errors, figsize=(7, 4)):
    """Log-log plot of the convolution's error against dt, with slope-1 and slope-2 guides.

    Parameters
    ----------
    dts : sequence of float
        Time steps (s).
    errors : dict
        label -> errors (m), one per dt (from :func:`convolution_errors`). The guides start
        from the first and the last series' error at the largest dt.
    """
    dts = checks.finite_array("dts", dts, ndim=1)
    if not isinstance(errors, dict) or not errors:
        raise ValueError("errors must be a dict: label -> one error per dt")
    fig, ax = _figure(figsize=figsize)
    series = []
    for k, (label, e) in enumerate(errors.items()):
        e = checks.finite_array(f"errors[{label!r}]", e, ndim=1)
        if e.size != dts.size:
            raise ValueError(f"errors[{label!r}] must hold one value per dt ({dts.size})")
        ax.loglog(dts, e, label=label, **dict(_line_style(k, dts.size), markevery=1))
        series.append(e)
    ends = np.array([dts.max(), dts.min()])
    for order, e, dash in ((1, series[0], (0, (4, 3))), (2, series[-1], (0, (1, 2)))):
        start = e[np.argmax(dts)] * 0.5
        ax.loglog(ends, start * (ends / ends[0]) ** order, color="#555555", linestyle=dash,
                  linewidth=1.3, label=f"slope {order}: error ~ dt^{order}")
    from matplotlib.ticker import FixedLocator, NullFormatter, NullLocator
    ax.xaxis.set_major_locator(FixedLocator(np.sort(dts)))
    ax.xaxis.set_major_formatter(lambda x, pos: f"{x:g}")
    ax.xaxis.set_minor_locator(NullLocator())
    ax.xaxis.set_minor_formatter(NullFormatter())
    ax.set_xlabel("time step dt (s)")
    ax.set_ylabel("max |x_conv - x_modal| (m)")
    ax.legend(loc="lower right")
    return fig


def plot_shock_spectrum(ax, ratios, spectra, styles=None):
    """Draw shock spectra on ``ax``: ``spectra`` maps label -> peak factors at ``ratios``.

    Parameters
    ----------
    ax : Axes
    ratios : 1-D array
        ``t_d / T_n`` (dimensionless).
    spectra : dict
        label -> peak factors ``R`` (dimensionless), one per ratio.
    styles : sequence of dict, optional
        Line properties per curve (default :func:`vibelib.plotting.style`, without markers).

    Returns
    -------
    list of Line2D
        For widgets to update, in the order of ``spectra``.
    """
    from ..presentation.plotting import style
    ratios = _check_ratios(ratios)
    if ratios.ndim != 1:
        raise ValueError("ratios must be a 1-D sequence")
    if not isinstance(spectra, dict) or not spectra:
        raise ValueError("spectra must be a non-empty dict: label -> peak factors")
    for label, values in spectra.items():
        if np.shape(values) != ratios.shape:
            raise ValueError(f"spectra[{label!r}] must hold one value per ratio ({ratios.size})")
    if styles is not None and len(styles) != len(spectra):
        raise ValueError(f"styles must hold one dict per curve ({len(spectra)})")
    lines = []
    for k, (label, values) in enumerate(spectra.items()):
        st = style(k) if styles is None else styles[k]
        line, = ax.plot(ratios, values, label=label,
                        **{key: st[key] for key in st if key != "marker"})
        lines.append(line)
    ax.set_xlabel("pulse duration / natural period  t_d / T_n (-)")
    ax.set_ylabel("peak |x| / (F0/k) (-)")
    ax.set_xlim(0, float(np.max(ratios)))
    return lines
