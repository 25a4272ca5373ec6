"""Figures of Coulomb friction (report, section 7.2): what :mod:`vibelib.topics.friction` computes.

:func:`plot_friction_decay`
    One mass on a spring: friction's straight decay against the exponential one of the viscous
    damping that loses the same energy in the first cycle.
:func:`plot_chain_response`
    Every mass of a chain on a floor, with where each stops for good.
:func:`decay_artists`, :func:`update_decay`
    The lines of the decay figure, made once and refilled: the static figure and the live one
    of :func:`vibelib.widgets.damping_models.coulomb_decay` share them.
"""

import numpy as np

from ..topics import friction
from . import plotting

__all__ = ["plot_friction_decay", "plot_chain_response", "decay_artists", "update_decay"]


def decay_artists(ax):
    """Create the (empty) lines of the friction-decay figure on ``ax``.

    Parameters
    ----------
    ax : Axes

    Returns
    -------
    dict
        Lines by name: ``friction``, ``friction_env``, ``viscous``, ``viscous_env``, ``band``;
        fill them with :func:`update_decay`.
    """
    def line(i, label, lw=2.0):
        st = plotting.style(i)
        return ax.plot([], [], color=st["color"], linestyle=st["linestyle"], lw=lw,
                       label=label)[0]
    return dict(
        friction=line(0, "Coulomb friction"),
        friction_env=line(2, "linear envelope", lw=1.3),
        viscous=line(1, "equivalent viscous"),
        viscous_env=line(3, "exponential envelope", lw=1.3),
        band=line(6, "stick band |x| <= mu_s m g / k", lw=1.0),
    )


def update_decay(artists, comparison):
    """Fill the lines of :func:`decay_artists` with a :class:`~vibelib.friction.DecayComparison`.

    Parameters
    ----------
    artists : dict
        From :func:`decay_artists`.
    comparison : DecayComparison
        From :func:`vibelib.friction.decay_comparison`.

    Returns
    -------
    list of Line2D
        The lines changed (all of them).
    """
    if not isinstance(comparison, friction.DecayComparison):
        raise TypeError("comparison must be a DecayComparison (from friction.decay_comparison), "
                        f"got {type(comparison).__name__}")
    d = comparison
    gap = [np.nan]                              # one line draws both halves of an envelope
    artists["friction"].set_data(d.t, d.x)
    artists["friction_env"].set_data(np.concatenate([d.t_envelope, gap, d.t_envelope]),
                                     np.concatenate([d.envelope, gap, -d.envelope]))
    artists["viscous"].set_data(d.t, d.x_viscous)
    artists["viscous_env"].set_data(np.concatenate([d.t, gap, d.t]),
                                    np.concatenate([d.viscous_envelope, gap,
                                                    -d.viscous_envelope]))
    t0, t1 = d.t[0], d.t[-1]
    artists["band"].set_data([t0, t1, np.nan, t0, t1], [d.band, d.band, np.nan, -d.band, -d.band])
    return list(artists.values())


def plot_friction_decay(m, k, mu, x0, t, mu_static=None, g=friction.G, ax=None):
    """Friction's linear decay against viscous damping's exponential one, for one mass.

    Draws x(t) with friction (exact, :func:`vibelib.friction.coulomb_oscillator`), its straight
    envelope ``+-(x0 - 4 mu m g / k * t / T)``, the response with the equivalent viscous
    damping ``zeta_eq = 2 mu m g / (pi k x0)`` and its envelope ``+-x0 exp(-zeta_eq omega t)``,
    and the band ``|x| <= mu_s m g / k`` where the mass can stop (section 7.2).

    Parameters
    ----------
    m, k : float
        Mass (kg) and stiffness (N/m), positive.
    mu : float
        Kinetic friction coefficient (dimensionless, >= 0).
    x0 : float
        Release position (m), from rest.
    t : array_like
        Times (s), strictly increasing; the release is at ``t[0]``.
    mu_static : float, optional
        Static friction coefficient, >= mu (default mu).
    g : float
        Gravity (m/s^2).
    ax : Axes, optional
        Where to draw; default a new figure (show it with :func:`vibelib.plotting.show`).

    Returns
    -------
    Axes
    """
    d = friction.decay_comparison(m, k, mu, x0, t, mu_static, g)
    if ax is None:
        _, ax = plotting.new_figure(figsize=(8, 4))
    update_decay(decay_artists(ax), d)
    ax.set_xlim(d.t[0], d.t[-1])
    if d.x[0] != 0:
        ax.set_ylim(-1.1 * abs(d.x[0]), 1.1 * abs(d.x[0]))
    ax.set_xlabel(plotting.TIME_LABEL)
    ax.set_ylabel(plotting.DISPLACEMENT_LABEL)
    plotting.legend_outside(ax)
    return ax


def plot_chain_response(r, ax=None, figsize=(9, 4)):
    """Displacements of all masses of a friction response, with where each stops for good.

    One line per mass (the suite's styles), and a star at each mass's rest time and position
    (:meth:`vibelib.friction.FrictionResponse.rest_time`). Section 7.2.

    Parameters
    ----------
    r : FrictionResponse
        From :func:`vibelib.friction.friction_response`.
    ax : Axes, optional
        Where to draw; default a new figure (show it with :func:`vibelib.plotting.show`).
    figsize : (float, float)
        Size of the new figure (inches).

    Returns
    -------
    Axes
    """
    if not isinstance(r, friction.FrictionResponse):
        raise TypeError("r must be a FrictionResponse (from friction_response), got "
                        f"{type(r).__name__}")
    if ax is None:
        _, ax = plotting.new_figure(figsize=figsize)
    plotting.plot_time_response(r.t, r.x, ax=ax)
    label = "stops for good"
    for i in range(r.x.shape[0]):
        t_rest = r.rest_time(i + 1)
        if t_rest is not None:
            # in the colour plot_time_response gives mass i + 1
            ax.plot([t_rest], [r.x[i, -1]], linestyle="none", marker="*",
                    ms=13, color=plotting.style(i)["color"], mec="black", mew=0.8, label=label,
                    gid=f"rest{i + 1}")
            label = None
    ax.set_xlim(r.t[0], r.t[-1])
    plotting.legend_outside(ax)
    return ax
