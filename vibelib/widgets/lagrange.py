"""The widget of notebook 01: choose a chain, watch Lagrange's equations give its M, C and K.

:func:`lagrange_explorer` shows three controls (the number of masses and the two end conditions),
the chain drawn with symbolic labels ``m1``, ``k1``, ``c1``, ``x1`` as in the report's Figure 1,
and the matrices M, C, K that :func:`vibelib.lagrange.derive` finds from T, V and D (report,
section 2, equations 2.2-2.7). Every change re-derives them with sympy (results are cached, so a
combination seen before comes back at once) and redraws the chain on the same figure.

A chain free at both ends is allowed: it is drawn and derived, and a note (the neutral
``.info`` line, not the ``.message`` line kept for errors) says that its K is singular (a
rigid-body mode at 0 rad/s).

>>> import matplotlib; matplotlib.use("Agg")
>>> w = lagrange_explorer(n=2, left="fixed", right="free")
>>> print(w.derivation.K)
Matrix([[k1 + k2, -k2], [-k2, k2]])
>>> w.sliders["right"].value = "fixed"
>>> w.derivation.K[1, 1]
k2 + k3
>>> w.close()
"""

import functools
import html

import ipywidgets as widgets
import numpy as np
import sympy as sp

from ..topics import lagrange as _lagrange
from ..presentation.plotting import draw_system
from ..core.systems import chain
from .base import LiveFigure, int_slider

__all__ = ["MAX_MASSES", "ENDS", "LagrangeExplorer", "lagrange_explorer", "matrices_latex",
           "rigid_body_note"]

#: Largest number of masses offered by the slider (the report's chain has six).
MAX_MASSES = 8
#: End conditions, as in :func:`vibelib.chain`.
ENDS = ("fixed", "free")

_LABEL_SIZE = 9.5            # points, every label of every chain
_NOTE_COLOR = "#444444"          # dark grey: information, unlike the vermillion of an error
#: Room (drawing units) kept right of the last mass's coordinate label "x_n" at a free end.
_LABEL_ROOM = 0.9


@functools.lru_cache(maxsize=64)
def matrices_latex(n, left="fixed", right="fixed"):
    r"""LaTeX of the symbolic M, C and K of an ``n``-mass chain (report, 2.7), one per line.

    Parameters
    ----------
    n : int
        Number of masses, 1 to :data:`MAX_MASSES`.
    left, right : {"fixed", "free"}

    Returns
    -------
    str
        Three display equations ``$$\mathbf{M} = ...$$`` for an ``ipywidgets.HTMLMath``.

    Examples
    --------
    >>> print(matrices_latex(1, "fixed", "free"))
    $$\mathbf{M} = \left[\begin{matrix}m_{1}\end{matrix}\right]$$
    $$\mathbf{C} = \left[\begin{matrix}c_{1}\end{matrix}\right]$$
    $$\mathbf{K} = \left[\begin{matrix}k_{1}\end{matrix}\right]$$
    """
    n, left, right = _check(n, left, right)
    d = _lagrange.derive(n, left, right)
    return "\n".join(rf"$$\mathbf{{{name}}} = {sp.latex(A)}$$"
                     for name, A in (("M", d.M), ("C", d.C), ("K", d.K)))


def rigid_body_note(n, left, right):
    """The message shown for a chain with no wall: K is singular, a rigid-body mode exists.

    Returns ``""`` when at least one end is fixed (K is then positive definite).

    >>> rigid_body_note(3, "fixed", "free")
    ''
    >>> rigid_body_note(3, "free", "free").startswith("Free at both ends")
    True
    """
    n, left, right = _check(n, left, right)
    if left == "fixed" or right == "fixed":
        return ""
    if n == 1:
        return ("Free at both ends: one mass with no spring has K = 0, so it moves as a rigid "
                "body (natural frequency 0 rad/s).")
    return ("Free at both ends: K is singular (every row sums to zero), so the chain has a "
            "rigid-body mode at 0 rad/s, all masses moving together with no spring stretched.")


def _note_html(note):
    """The note as a neutral (grey, not bold) line of HTML; "" for no note."""
    if not note:
        return ""
    return f'<span style="color:{_NOTE_COLOR}">&#9432; {html.escape(note)}</span>'


def _check(n, left, right):
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or not 1 <= n <= MAX_MASSES:
        raise ValueError(f"n (the number of masses) must be a whole number from 1 to "
                         f"{MAX_MASSES}, got {n!r}")
    for name, value in (("left", left), ("right", right)):
        if value not in ENDS:
            raise ValueError(f"{name} must be 'fixed' or 'free', got {value!r}")
    return int(n), left, right


def _symbol_label(letter, i):
    return rf"${letter}_{{{i}}}$"


class LagrangeExplorer(LiveFigure):
    """The chain drawing, its controls and its derived matrices (see :func:`lagrange_explorer`).

    Attributes
    ----------
    sliders : dict
        ``"n"`` (IntSlider), ``"left"`` and ``"right"`` (ToggleButtons "fixed"/"free").
    derivation : vibelib.lagrange.Derivation
        The derivation of the chain now shown (T, V, D, q, eom, M, C, K).
    matrices_view : ipywidgets.HTMLMath
        The LaTeX of M, C and K.
    message : ipywidgets.HTML
        Empty, or what is wrong with the values (never a traceback).
    info : ipywidgets.HTML
        A neutral note about the chain shown: the rigid-body note for a free-free chain, else
        empty.
    """

    def __init__(self, n=6, left="fixed", right="fixed", figsize=(9.0, 1.9)):
        n, left, right = _check(n, left, right)
        self.matrices_view = widgets.HTMLMath(value="", layout=widgets.Layout(width="100%"))
        self.derivation = None
        self.note = ""
        self.info = widgets.HTML(value="", layout=widgets.Layout(min_height="1.6em"))
        self._outer = None
        self._drawings = {}          # (n, left, right) -> the Axes holding that chain's drawing
        n_slider = int_slider("number of masses n", n, 1, MAX_MASSES)
        # Each new n is a new sympy derivation: derive once on release, not at every tick.
        n_slider.continuous_update = False
        controls = {
            "n": n_slider,
            "left": widgets.ToggleButtons(options=list(ENDS), value=left,
                                          description="left end",
                                          style={"button_width": "5em"}),
            "right": widgets.ToggleButtons(options=list(ENDS), value=right,
                                           description="right end",
                                           style={"button_width": "5em"}),
        }
        # No layout engine: the drawing fills the figure, and constrained layout would cost
        # more than the drawing itself on every move.
        super().__init__(controls, figsize=figsize, layout=None)

    def setup(self):
        self.ax.set_position([0.01, 0.02, 0.98, 0.96])
        self.ax.set_axis_off()

    @property
    def drawing_ax(self):
        """The Axes that shows the chain now (one per chain seen, the others hidden)."""
        return self._drawings.get(self._key)

    def redraw(self, n, left, right):
        self.info.value = ""             # a refused move leaves only its error message
        n, left, right = _check(n, left, right)
        d = _lagrange.derive(n, left, right)
        latex = matrices_latex(n, left, right)
        # MathJax takes 60-100 ms to typeset them: let the chain's drawing reach the page first
        self.after_frame(lambda: setattr(self.matrices_view, "value", latex))
        self.derivation = d
        self._key = (n, left, right)
        # Each chain is drawn once, on its own Axes of this one figure; a move shows it and
        # hides the others, so a chain seen before costs no drawing at all.
        if self._key not in self._drawings:
            ax = self.ax if not self._drawings else self.fig.add_axes(self.ax.get_position())
            self._draw_chain(ax, n, left, right)
            self._drawings[self._key] = ax
        for key, ax in self._drawings.items():
            ax.set_visible(key == self._key)
        self.note = rigid_body_note(n, left, right)
        self.info.value = _note_html(self.note)

    @staticmethod
    def _draw_chain(ax, n, left, right):
        ne = n - 1 + (left == "fixed") + (right == "fixed")
        # Unit values: only the layout is used, the labels are the symbols of the derivation.
        s = chain(np.ones(n), np.ones(ne), dampers=np.ones(ne) if ne else None,
                  left=left, right=right)
        draw_system(s, ax=ax, show_labels=False)
        boxes = {p.get_gid(): p for p in ax.patches if p.get_gid()}
        lines = {ln.get_gid(): ln for ln in ax.lines if ln.get_gid()}
        # One font size for every chain: matplotlib keeps the last 50 parsed math labels, and
        # the 34 labels of all chains ($m_{1}$ .. $c_{9}$) at one size stay in it, so showing a
        # chain again costs only the rendering (several sizes would parse them again each time).
        kw = dict(fontsize=_LABEL_SIZE)
        for i in range(1, n + 1):
            b = boxes[f"mass{i}"]
            ax.text(b.get_x() + b.get_width() / 2, b.get_y() + b.get_height() / 2,
                    _symbol_label("m", i), ha="center", va="center", zorder=4,
                    gid=f"mass{i}-label", **kw)
            datum = lines[f"datum{i}"]
            xc, y = datum.get_xdata()[0], np.mean(datum.get_ydata())
            ax.text(xc + 0.6 * b.get_width(), y, _symbol_label("x", i), ha="left",
                    va="center", gid=f"arrow{i}-label", **kw)
        # At a free right end nothing lies beyond the last mass, and its label "x_n" would
        # stick out of the drawing: keep room for it.
        lo, hi = ax.get_xlim()
        ax.set_xlim(lo, max(hi, xc + 0.6 * b.get_width() + _LABEL_ROOM))
        top = max(boxes[f"mass{i}"].get_y() + boxes[f"mass{i}"].get_height()
                  for i in range(1, n + 1))
        for j in range(1, ne + 1):
            x = lines[f"spring{j}"].get_xdata()
            ax.text(0.5 * (x[0] + x[-1]), top + 0.08, _symbol_label("k", j), ha="center",
                    va="bottom", gid=f"spring{j}-label", **kw)
            xd = lines[f"damper{j}"].get_xdata()
            ax.text(0.5 * (np.nanmin(xd) + np.nanmax(xd)), -0.1, _symbol_label("c", j),
                    ha="center", va="top", gid=f"damper{j}-label", **kw)
        lo, hi = ax.get_ylim()
        ax.set_ylim(min(lo, -0.7), hi)

    @property
    def widget(self):
        """Controls, message, figure, the note and the matrices below them."""
        if self._outer is None:
            self._outer = widgets.VBox([LiveFigure.widget.fget(self), self.info,
                                        self.matrices_view],
                                       layout=widgets.Layout(width="100%"))
        return self._outer

    def close(self):
        super().close()
        if self._outer is not None:
            self._outer.close()
        self.matrices_view.close()
        self.info.close()


def lagrange_explorer(n=6, left="fixed", right="fixed", figsize=(9.0, 1.9)):
    """Build the Lagrange explorer of notebook 01 (report, section 2).

    Parameters
    ----------
    n : int
        Number of masses to start with, 1 to :data:`MAX_MASSES` (the report: 6).
    left, right : {"fixed", "free"}
        End conditions to start with (the report: both fixed).
    figsize : (float, float)
        Size of the drawing in inches.

    Returns
    -------
    LagrangeExplorer
        Displays as its panel in a notebook; ``.sliders``, ``.derivation``, ``.matrices_view``
        and ``.message`` are there for tests.

    Raises
    ------
    ValueError
        If ``n`` is not a whole number from 1 to 8 or an end is not "fixed" or "free".
    """
    return LagrangeExplorer(n, left, right, figsize=figsize)
