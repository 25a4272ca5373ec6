"""Figures and explorers of notebook 05, other excitation (report, section 6).

``forcing_figure(omegas)``
    the report's figures 13 and 14: ``F(t) = e^{-t} sin(omega t)`` at omega = 5 and 50 rad/s;
``response_figure(system, omega)``
    every mass's displacement under that force, on mass 1 and on every mass (the report's B),
    from the closed form, with ``solve_ivp`` samples on top as a check;
``bode_figure(systems)``
    magnitude and phase of a receptance, resonances and anti-resonances marked;
``peak_explorer()``
    an omega slider: the peak |x_j| against omega (natural frequencies marked) and the time
    history at the slider's omega;
``steady_state_explorer()``
    a forcing-frequency slider and a play button: the masses moving in their steady state
    ``x_j = |X_j| sin(omega t + phase_j)``, beside the receptance of every mass.

Every figure is made once. The static ones are made under ``plt.ioff()`` and returned: the
notebook shows each with ``vl.plotting.show(fig)``. The explorers update their artists in place.
"""

import ipywidgets as widgets
import matplotlib.pyplot as plt
import numpy as np

from ..core import checks
from ..core import frequency as fr
from ..core.damping import rayleigh
from ..core.excitation import decaying_sine
from ..core.modal import modal_analysis
from ..presentation.plotting import COLORS, TIME_LABEL, legend_outside, new_figure, style
from ..core.response import response
from ..core.systems import System, report_system
from .base import LiveFigure, int_slider, slider
from .limits import follow_limits

__all__ = ["REPORT_ALPHA", "REPORT_BETA", "LOADS", "report_damped_system", "forcing_figure",
           "response_figure", "bode_figure", "PeakExplorer", "peak_explorer",
           "SteadyStateExplorer", "steady_state_explorer"]

REPORT_ALPHA, REPORT_BETA = 0.1, 0.2        # 1/s and s: the report's Rayleigh damping (section 4)

#: The two input matrices of section 6: a force on mass 1 (B = e_1) or on every mass (B = I).
LOADS = {"mass 1 (B = e1)": 1, "every mass (B = I)": "all"}

FORCE_LABEL = "force F (N)"
MM_LABEL = "displacement x (mm)"
MM = 1e3                                    # mm per m: displacements are drawn in mm
OMEGA_LABEL = r"forcing frequency $\omega$ (rad/s)"
_GREY = "#777777"


RESPONSE_LABEL = r"amplitude per newton $|X_j|/F_0$ (m/N)"


def _receptance_title(mass):
    """What the bottom panel's curves are, for a force on one mass or the same on all."""
    if mass == "all":
        return r"$|X_j|/F_0 = |\sum_k H_{jk}|$"
    return rf"$|X_j|/F_0 = |H_{{j{mass}}}|$"


def _static_figure(nrows, ncols=1, figsize=(7, 4), **kw):
    """A new static figure, made under ``plt.ioff()`` so that no backend shows it by itself:
    the notebook shows it once, with ``vl.plotting.show(fig)``."""
    with plt.ioff():
        return new_figure(nrows, ncols, figsize=figsize, **kw)


def _system(system):
    if not isinstance(system, System):
        raise ValueError(f"system must be a vibelib System (vl.chain, vl.rayleigh or "
                         f"vl.System), got {type(system).__name__}")
    return system


def _load(load):
    if load in LOADS:
        return LOADS[load]
    if load in LOADS.values():
        return load
    raise ValueError(f"load must be one of {', '.join(map(repr, LOADS))}; got {load!r}")


def _load_name(mass):
    return "every mass" if mass == "all" else f"mass {mass}"


def report_damped_system(fraction=1.0):
    """The report's chain with Rayleigh damping ``fraction * (0.1 M + 0.2 K)`` (section 4).

    ``fraction = 1`` is the report's damping (zeta from 0.18 to 0.72); 0.05 is light damping
    (zeta below 0.04) with the same natural frequencies and mode shapes.

    >>> float(report_damped_system(0.5).C[0, 0])     # 0.5 (0.1 x 10 + 0.2 x 400) N s/m
    40.5
    """
    fraction = checks.real_number("fraction", fraction, minimum=0.0)
    return rayleigh(report_system(), REPORT_ALPHA * fraction, REPORT_BETA * fraction)


def _exponent(decay):
    """The exponent of e^{-a t} in LaTeX: "-t" for a = 1, "-0.5t" otherwise."""
    return "-t" if decay == 1 else f"-{decay:g}t"


def _pin_ylabels(axes, x=-0.1):
    """Fix the y labels' position: a live figure's layout is frozen after its first draw, and
    wider tick labels later must not push the label off the figure."""
    for ax in np.ravel(axes):
        ax.yaxis.set_label_coords(x, 0.5)


def _mark_frequencies(ax, omegas, label=r"natural frequencies $\omega_n$"):
    lines = []
    for k, w in enumerate(omegas):
        lines.append(ax.axvline(w, color=_GREY, linestyle=":", linewidth=1.2, zorder=1,
                                label=label if k == 0 else None, gid=f"omega_n{k + 1}"))
    return lines


# --------------------------------------------------------------------------------------------
# Static figures
# --------------------------------------------------------------------------------------------

def forcing_figure(omegas=(5.0, 50.0), decay=1.0, t_max=6.0, figsize=(8, 4.6)):
    """``F(t) = e^{-decay t} sin(omega t)`` for each omega, with its envelope (figures 13-14).

    Returns
    -------
    Figure
        One row per omega; the force lines have gid ``"force"``, the envelopes ``"envelope"``.
    """
    omegas = [checks.real_number("omegas", w, minimum=0.0, strict=True)
              for w in np.atleast_1d(omegas)]
    decay = checks.real_number("decay", decay, minimum=0.0)
    t_max = checks.real_number("t_max", t_max, minimum=0.0, strict=True)
    t = np.linspace(0.0, t_max, 3001)
    fig, axes = _static_figure(len(omegas), 1, figsize=figsize, sharex=True, squeeze=False)
    for k, (w, ax) in enumerate(zip(omegas, axes[:, 0])):
        f = decaying_sine(1.0, decay, w)(t)
        env = np.exp(-decay * t)
        e = _exponent(decay)
        ax.plot(t, f, color=COLORS[0], linestyle="-", gid="force",
                label=rf"$e^{{{e}}}\sin({w:g}t)$")
        ax.plot(t, env, color=_GREY, linestyle="--", linewidth=1.2, gid="envelope",
                label=rf"envelope $\pm e^{{{e}}}$")
        ax.plot(t, -env, color=_GREY, linestyle="--", linewidth=1.2, gid="envelope")
        ax.set_ylabel(FORCE_LABEL)
        ax.set_title(rf"$\omega$ = {w:g} rad/s", loc="left")
        ax.set_ylim(-1.1, 1.1)
        legend_outside(ax)
    axes[-1, 0].set_xlabel(TIME_LABEL)
    axes[-1, 0].set_xlim(0.0, t_max)
    return fig


def response_figure(system, omega=5.0, t_max=15.0, loads=(1, "all"), check_every=40,
                    figsize=(8.5, 6.0)):
    """Displacements under ``e^{-t} sin(omega t)``: closed form (lines), ODE check (markers).

    One row per load (default: on mass 1, then on every mass). Lines are
    :func:`vibelib.frequency.decaying_sine_response`; the markers on mass 1 are
    ``vl.response(method="ode")`` every ``check_every`` samples.

    Returns
    -------
    Figure
        Lines gid ``"x1"``.., markers ``"ode-x1"`` (displacements in mm).
    """
    system = _system(system)
    omega = checks.real_number("omega", omega, minimum=0.0)
    t = np.linspace(0.0, t_max, 1501)
    fig, axes = _static_figure(len(loads), 1, figsize=figsize, sharex=True, squeeze=False)
    for ax, load in zip(axes[:, 0], loads):
        x = fr.decaying_sine_response(system, omega, t, mass=load)
        for j in range(system.n):
            st = style(j)
            ax.plot(t, MM * x[j], color=st["color"], linestyle=st["linestyle"], gid=f"x{j + 1}",
                    label=f"x{j + 1}")
        ode = response(system, decaying_sine(1.0, 1.0, omega), t[::check_every], mass=load,
                       method="ode")
        ax.plot(ode.t, MM * ode.x[0], linestyle="none", marker="o", markersize=6,
                markerfacecolor="none", markeredgecolor="#000000", gid="ode-x1",
                label="x1, solve_ivp")
        ax.set_ylabel(MM_LABEL)
        ax.set_title(rf"force $e^{{-t}}\sin({omega:g}t)$ N on {_load_name(load)}", loc="left")
        legend_outside(ax)
    axes[-1, 0].set_xlabel(TIME_LABEL)
    axes[-1, 0].set_xlim(0.0, t_max)
    return fig


def bode_figure(systems, mass=1, of=1, omega=None, figsize=(9.5, 6.0)):
    """Bode plot of the receptance ``H_{of, mass}``: magnitude (log-log) and phase.

    Parameters
    ----------
    systems : dict label -> System
        One curve pair per system (e.g. the report's damping and a light one).
    mass, of : int
        Driven and measured mass (numbered from 1). For ``of == mass`` (driving point) the
        anti-resonances, natural frequencies of the system with that mass held, are marked.
    omega : array, optional
        Frequencies (rad/s); default 1000 per decade from 0.5 to 20 rad/s plus the natural and
        anti-resonance frequencies, so that sharp peaks and dips are drawn at full height.

    Returns
    -------
    Figure
        Magnitude lines gid ``"mag0"``.., phase ``"phase0"``.., natural-frequency lines
        ``"omega_n1"``.., anti-resonance markers ``"anti0"``...
    """
    if not isinstance(systems, dict) or not systems:
        raise ValueError("systems must be a dict {label: System} with at least one system")
    first = next(iter(systems.values()))
    _system(first)
    if omega is None:
        # 1000 per decade, plus the natural and anti-resonance frequencies themselves, so that
        # sharp peaks and dips are drawn at their true height.
        special = [modal_analysis(first).omega_n] + (
            [fr.antiresonances(s, mass) for s in systems.values()] if of == mass else [])
        omega = np.union1d(np.geomspace(0.5, 20.0, 1603), np.concatenate(special))
        omega = omega[(omega >= 0.5) & (omega <= 20.0)]
    else:
        omega = np.atleast_1d(fr._frequencies(omega))
    fig, (ax_m, ax_p) = _static_figure(2, 1, figsize=figsize, sharex=True)
    for k, (label, system) in enumerate(systems.items()):
        _system(system)
        mag, phase = fr.bode(system, omega, mass=mass, of=of)
        st = style(k)
        ax_m.loglog(omega, mag, color=st["color"], linestyle=st["linestyle"], gid=f"mag{k}",
                    label=label)
        ax_p.semilogx(omega, phase, color=st["color"], linestyle=st["linestyle"],
                      gid=f"phase{k}", label=label)
        if of == mass:
            wa = fr.antiresonances(system, mass)
            wa = wa[(wa >= omega[0]) & (wa <= omega[-1])]
            if wa.size:
                ma, _ = fr.bode(system, wa, mass=mass, of=of)
                ax_m.plot(wa, ma, linestyle="none", marker="v", markersize=8, color=st["color"],
                          markeredgecolor="#000000", gid=f"anti{k}",
                          label=f"anti-resonances, {label}")
    _mark_frequencies(ax_m, modal_analysis(first).omega_n)
    _mark_frequencies(ax_p, modal_analysis(first).omega_n, label=None)
    ax_m.set_ylabel(f"$|H_{{{of}{mass}}}|$ (m/N)")
    ax_p.set_ylabel(f"phase of $H_{{{of}{mass}}}$ (degrees)")
    ax_p.set_xlabel(OMEGA_LABEL)
    ax_p.set_xlim(omega[0], omega[-1])
    kind = "driving-point" if of == mass else "transfer"
    ax_m.set_title(f"{kind} receptance: force on mass {mass}, displacement of mass {of}",
                   loc="left")
    legend_outside(ax_m)
    legend_outside(ax_p)
    return fig


# --------------------------------------------------------------------------------------------
# Explorer 1: peak response to e^{-t} sin(omega t) against omega
# --------------------------------------------------------------------------------------------

class PeakExplorer(LiveFigure):
    """Peak |x_j| under ``e^{-t} sin(omega t)`` against omega, and the history at one omega.

    Build it with :func:`peak_explorer`. Sliders: ``omega`` (rad/s), ``of`` (the watched mass),
    ``load`` (mass 1 or every mass) and ``damping`` (fraction of the report's alpha, beta).
    The curve is recomputed when of, load, damping or decay change; moving omega only moves the
    marker and redraws the time history (its y axis follows its own data).

    The curve is drawn on ``omega_grid`` (60 points per decade) plus ``refine`` points between
    the neighbours of each of its local maxima, so that sharp, lightly damped peaks are drawn
    at their height, not cut off by the chord between two grid points.

    Artists (displacements in mm): ``curve`` (peak against omega), ``marker`` and ``vline``
    (the slider's omega), ``history`` (x_j(t)), ``band`` (two lines at +- the peak). After
    each move ``omegas`` and ``peaks`` (the curve's points, rad/s and m), ``x`` and ``peak``
    (m) hold the values drawn.
    """

    omega_grid = np.geomspace(0.5, 50.0, 121)       # rad/s, 60 per decade
    refine = 8                                       # extra points each side of a local maximum
    t = np.arange(2001) * 0.01                       # s: the first 20 s, every 10 ms

    def setup(self):
        ax_c, ax_t = self.axes
        self.curve, = ax_c.semilogx([], [], color=COLORS[0], linestyle="-", gid="curve",
                                    label=r"peak $|x_j|$ in the first 20 s")
        self.vline = ax_c.axvline(1.0, color=COLORS[1], linestyle="--", linewidth=1.2,
                                  gid="vline")
        self.marker, = ax_c.plot([], [], linestyle="none", marker="o", markersize=8,
                                 color=COLORS[1], gid="marker", label=r"slider's $\omega$")
        modes = modal_analysis(report_system())
        self.omega_n, self.shapes = modes.omega_n, modes.shapes
        _mark_frequencies(ax_c, self.omega_n)
        # a little beyond the slider's ends, so that its line stays visible there
        ax_c.set_xlim(self.omega_grid[0] / 1.1, self.omega_grid[-1] * 1.1)
        ax_c.set_xlabel(OMEGA_LABEL)
        ax_c.set_ylabel(r"peak $|x_j|$ (mm)")
        legend_outside(ax_c)
        self.history, = ax_t.plot(self.t, np.zeros_like(self.t), color=COLORS[0],
                                  linestyle="-", gid="history", label=r"$x_j(t)$")
        self.band = [ax_t.axhline(0.0, color=COLORS[1], linestyle=":", linewidth=1.2,
                                  gid="band", label=r"$\pm$ peak" if k == 0 else None)
                     for k in range(2)]
        ax_t.set_xlim(self.t[0], self.t[-1])
        ax_t.set_xlabel(TIME_LABEL)
        ax_t.set_ylabel(MM_LABEL)
        legend_outside(ax_t)
        _pin_ylabels(self.axes)
        self._key = None
        self.peaks = None

    def _modal(self, damping, decay, mass, of, omega):
        """x_of(t) under the decaying sine at each omega (m): the report's modes, scaled damping."""
        c = damping * (REPORT_ALPHA + REPORT_BETA * self.omega_n ** 2)    # 2 zeta omega_n, 1/s
        return fr.modal_decaying_sine_response(self.omega_n, c, self.shapes,
                                               fr.load_vector(6, mass), omega, self.t,
                                               decay=decay, of=of)[0]

    def redraw(self, omega, of, load, damping, decay=1.0):
        mass = _load(load)
        if not damping > 0:
            raise ValueError("With no damping the masses never stop vibrating, so the peak "
                             "depends on how long you watch: set the damping above 0.")
        if not 0 < omega <= 1e3:
            raise ValueError(f"omega must be between 0 and 1000 rad/s, got {omega}")
        ax_c, ax_t = self.axes
        if not decay >= 0:
            raise ValueError(f"decay must be at least 0 (1/s), got {decay}")
        key = (of, mass, damping, decay)
        if key != self._key:
            grid = self.omega_grid
            peaks = np.abs(self._modal(damping, decay, mass, of, grid)).max(axis=-1)    # m
            # Refine between the neighbours of every local maximum of the coarse curve.
            k = np.nonzero((peaks[1:-1] >= peaks[:-2]) & (peaks[1:-1] >= peaks[2:]))[0] + 1
            if k.size:
                f = np.linspace(0.0, 1.0, self.refine + 2)[1:-1]
                extra = np.concatenate([np.concatenate([grid[i - 1] + f * (grid[i] - grid[i - 1]),
                                                        grid[i] + f * (grid[i + 1] - grid[i])])
                                        for i in k])
                more = np.abs(self._modal(damping, decay, mass, of, extra)).max(axis=-1)
                order = np.argsort(np.concatenate([grid, extra]), kind="stable")
                grid = np.concatenate([grid, extra])[order]
                peaks = np.concatenate([peaks, more])[order]
            self.omegas, self.peaks = grid, peaks
            self.curve.set_data(grid, MM * peaks)
            follow_limits(ax_c, 0.0, MM * peaks.max(), margin=0.1, from_zero=True)
            self._key = key
        x = self._modal(damping, decay, mass, of, omega)
        peak = np.abs(x).max()
        follow_limits(ax_t, -MM * peak, MM * peak, margin=0.075)   # the history's own scale
        self.history.set_ydata(MM * x)
        for line, y in zip(self.band, (peak, -peak)):
            line.set_ydata([MM * y, MM * y])
        self.vline.set_xdata([omega, omega])
        self.marker.set_data([omega], [MM * peak])
        self.x, self.peak = x, peak          # m
        ax_c.set_title(f"force $e^{{{_exponent(decay)}}}\\sin(\\omega t)$ N on {_load_name(mass)}, "
                       f"watching mass {of}", loc="left")
        ax_t.set_title(rf"$\omega$ = {omega:.2f} rad/s: peak $|x_{{{of}}}|$ = "
                       f"{MM * peak:.3f} mm", loc="left")


def peak_explorer(omega=5.0, of=1, load="mass 1 (B = e1)", damping=1.0, decay=1.0):
    """The omega explorer of section 6: sliders omega (0.5-50 rad/s), of, load, damping, decay.

    ``damping`` multiplies the report's alpha = 0.1 1/s and beta = 0.2 s (1 = the report);
    ``decay`` is a in ``e^{-at} sin(omega t)`` (1/s; the report's 6.1 has a = 1). A slower decay
    lets the force pump energy in for longer, so resonances stand out.
    """
    sliders = {
        "omega": slider("omega", omega, 0.5, 50.0, 0.05, unit="rad/s", readout_format=".2f"),
        "of": int_slider("watched mass", of, 1, 6),
        "load": widgets.ToggleButtons(options=list(LOADS), value=load, description="force on",
                                      style={"button_width": "11em"}),
        "damping": slider("damping (x report)", damping, 0.0, 1.0, 0.05, readout_format=".2f"),
        "decay": slider("decay a", decay, 0.05, 2.0, 0.05, unit="1/s", readout_format=".2f"),
    }
    return PeakExplorer(sliders, nrows=2, figsize=(8.5, 6.2))


# --------------------------------------------------------------------------------------------
# Explorer 2: steady state under F0 sin(omega t)
# --------------------------------------------------------------------------------------------

class SteadyStateExplorer(LiveFigure):
    """The masses moving in their steady state under ``1 N sin(omega t)``, with the receptance.

    Build it with :func:`steady_state_explorer`. Sliders: ``omega`` (rad/s), ``damping``
    (fraction of the report's alpha, beta), ``load`` and ``frame`` (the time within one period,
    driven by the :attr:`play` button). Top: mass j at horizontal position j moves up and down
    by ``x_j(t) = |X_j| sin(omega t + phase_j)`` (longitudinal motion drawn sideways, as mode
    shapes are), between the grey bars ``+-|X_j|``. Bottom: the amplitude per newton of every
    mass against omega, ``|H_j1|`` for the force on mass 1 or ``|sum_k H_jk|`` for the same force
    on every mass, the slider's omega marked. The title says how play shows the motion: one
    period always takes :attr:`loop_seconds`, so it is slowed down or sped up (:meth:`playback`).

    Artists: ``masses`` (markers, mm), ``shape`` (the line through them), ``envelope`` (bars),
    ``driven`` (outline on the pushed masses), ``receptance_lines`` (one per mass, m/N),
    ``vline``. After each move ``X`` (complex amplitudes, m), ``x`` (m) and ``t`` (s) hold the
    values drawn, and ``speed`` the period over :attr:`loop_seconds` (above 1: sped up).
    """

    frames = 32                                      # frames per period of the forcing
    interval = 60                                    # ms per frame of the play button
    omega_grid = np.geomspace(0.27, 16.5, 400)       # rad/s, a little beyond the slider's ends

    def setup(self):
        ax_s, ax_h = self.axes
        n = 6
        self.n = n
        self.omega_n = modal_analysis(report_system()).omega_n
        j = np.arange(1, n + 1)
        self.envelope, = ax_s.plot([], [], color="#BBBBBB", linewidth=6, solid_capstyle="butt",
                                   gid="envelope", label=r"$\pm|X_j|$")
        self.shape, = ax_s.plot(j, np.zeros(n), color=COLORS[0], linestyle="--", linewidth=1.2,
                                gid="shape")
        self.masses, = ax_s.plot(j, np.zeros(n), linestyle="none", marker="s", markersize=14,
                                 color=COLORS[0], markeredgecolor="#000000", gid="masses",
                                 label=r"mass at $x_j(t)$")
        self.driven, = ax_s.plot([], [], linestyle="none", marker="s", markersize=14,
                                 markerfacecolor="none", markeredgecolor=COLORS[1],
                                 markeredgewidth=3, gid="driven", label="force acts here")
        ax_s.axhline(0.0, color=_GREY, linewidth=1.0)
        ax_s.set_xlim(0.4, n + 0.6)
        ax_s.set_xticks(j)
        ax_s.set_xlabel("mass")
        ax_s.set_ylabel(MM_LABEL)
        legend_outside(ax_s)
        self.receptance_lines = []
        for k in range(n):
            st = style(k)
            line, = ax_h.loglog(self.omega_grid, np.ones_like(self.omega_grid),
                                color=st["color"], linestyle=st["linestyle"], gid=f"H{k + 1}",
                                label=f"mass {k + 1}")
            self.receptance_lines.append(line)
        _mark_frequencies(ax_h, self.omega_n, label=r"$\omega_n$")
        self.vline = ax_h.axvline(1.0, color="#000000", linestyle="-", linewidth=1.0,
                                  gid="vline", label=r"slider's $\omega$")
        ax_h.set_xlim(self.omega_grid[0], self.omega_grid[-1])
        ax_h.set_xlabel(OMEGA_LABEL)
        ax_h.set_ylabel(RESPONSE_LABEL)
        legend_outside(ax_h, title=_receptance_title(1))
        _pin_ylabels(self.axes)
        self._key = None
        self._point = None

    def redraw(self, omega, damping, load, frame):
        mass = _load(load)
        if not damping >= 0:
            raise ValueError(f"damping must be at least 0, got {damping}")
        if damping == 0:
            near = np.abs(omega / self.omega_n - 1.0)
            k = int(np.argmin(near))
            if near[k] < 0.01:
                raise ValueError(
                    f"No damping and omega within 1% of a natural frequency "
                    f"({self.omega_n[k]:.4f} rad/s): the steady-state amplitude grows without "
                    f"bound. Move omega or add damping.")
        ax_s, ax_h = self.axes
        system = report_damped_system(damping)
        key = (damping, mass)
        if key != self._key:
            H = fr.receptance(system, self.omega_grid, mass=mass)
            for line, h in zip(self.receptance_lines, np.abs(H)):
                line.set_ydata(h)
            mags = np.abs(H)
            ax_h.set_ylim(max(mags.min(), mags.max() * 1e-6) / 2, mags.max() * 2)
            ax_h.get_legend().set_title(_receptance_title(mass))
            self._key = key
            self._point = None
        point = (omega, damping, mass)
        if point != self._point:
            self.X = fr.receptance(system, omega, mass=mass)[:, 0]     # m/N, F0 = 1 N
            amp = MM * np.abs(self.X).max()
            # Rescaled only when the motion outgrows the axis or shrinks below a quarter of it:
            # the growth towards a resonance is seen as growth, not hidden by a new scale.
            follow_limits(ax_s, -amp, amp, margin=0.1, fill=0.25)
            j = np.arange(1, self.n + 1)
            nan = np.full(self.n, np.nan)
            xs = np.column_stack([j, j, nan]).ravel()
            ys = MM * np.column_stack([-np.abs(self.X), np.abs(self.X), nan]).ravel()
            self.envelope.set_data(xs, ys)
            driven = j[fr.load_vector(self.n, mass) > 0]
            self.driven.set_xdata(driven)
            self.vline.set_xdata([omega, omega])
            self._point = point
        if not 0 <= frame < self.frames:
            raise ValueError(f"frame must be from 0 to {self.frames - 1}, got {frame}")
        period = 2 * np.pi / omega
        t = frame * period / self.frames
        x = (self.X * np.exp(1j * omega * t)).imag              # m
        self.masses.set_ydata(MM * x)
        self.shape.set_ydata(MM * x)
        self.driven.set_ydata(MM * x[fr.load_vector(self.n, mass) > 0])
        self.x, self.t = x, t
        self.speed = period / self.loop_seconds      # seconds of motion per second played
        ax_s.set_title(rf"1 N $\sin(\omega t)$ on {_load_name(mass)}, $\omega$ = {omega:.2f} "
                       f"rad/s: t = {t:.2f} s of the {period:.2f} s period "
                       f"({self.playback(omega)})", loc="left", fontsize="medium")

    @property
    def loop_seconds(self):
        """How long the play button takes for one period (s): frames x interval."""
        return self.frames * self.interval / 1000.0

    def playback(self, omega):
        """How play shows the motion: "play: slowed 3.4x", "play: sped up 1.6x" or "about real time".

        The period ``2 pi / omega`` is played in :attr:`loop_seconds` whatever omega is.
        """
        speed = 2 * np.pi / omega / self.loop_seconds
        if abs(np.log(speed)) < np.log(1.05):
            return "play: about real time"
        if speed > 1:
            return f"play: sped up {speed:.1f}x"
        return f"play: slowed {1 / speed:.1f}x"

    @property
    def widget(self):
        if self._widget is None:
            box = LiveFigure.widget.fget(self)
            controls = box.children[0]
            controls.children = (self.play,) + tuple(controls.children)
        return self._widget


def steady_state_explorer(omega=2.0, damping=0.05, load="mass 1 (B = e1)"):
    """The forcing-frequency explorer: sliders omega (0.3-15 rad/s), damping, load, time.

    The time slider is linked to a play button (``.play``, an ``ipywidgets.Play``) that loops
    through one period in 32 x 60 ms = 1.92 s, whatever omega is: the motion is slowed down
    for omega above 2 pi / 1.92 s = 3.27 rad/s and sped up below, and the title says by how much.
    """
    frames = SteadyStateExplorer.frames
    sliders = {
        "omega": slider("omega", omega, 0.3, 15.0, 0.01, unit="rad/s", readout_format=".2f"),
        "damping": slider("damping (x report)", damping, 0.0, 1.0, 0.01, readout_format=".2f"),
        "load": widgets.ToggleButtons(options=list(LOADS), value=load, description="force on",
                                      style={"button_width": "11em"}),
        "frame": int_slider("time step", 0, 0, frames - 1),
    }
    w = SteadyStateExplorer(sliders, nrows=2, figsize=(8.5, 6.6))
    w.play = widgets.Play(value=0, min=0, max=frames - 1, step=1,
                          interval=SteadyStateExplorer.interval, repeat=True,
                          description="play")
    w.link = widgets.jslink((w.play, "value"), (sliders["frame"], "value"))
    return w
