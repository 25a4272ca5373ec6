"""What every widget notebook shares: sliders, a message line, a live figure, a panel.

The pattern (DESIGN.md, "Live figures"): the figure is created **once** under ``plt.ioff()``;
slider callbacks update its artists in place (``set_data``, ``set_ydata``...), and the figure is
then redrawn by a :class:`~vibelib.widgets.blit.Blitter`: only the artists that moved when it
can, one panel when only that panel's axes changed, else in full (with ipympl, when the page asks
for it: ``fig.canvas.draw_idle()``). A builder helps it by changing axis limits only when needed
(:mod:`vibelib.widgets.limits`). Bad input never shows a traceback: the callback's exception
becomes a short message under the sliders, cleared by the next valid move.

A widget builder (one module per notebook in this package) subclasses :class:`LiveFigure`::

    class ModeShapes(LiveFigure):
        def setup(self):                       # called once: create the artists
            self.line, = self.ax.plot([], [])
        def redraw(self, alpha, beta):         # called on every move, with the slider values
            if alpha == beta == 0:
                raise ValueError("alpha and beta cannot both be 0")
            self.line.set_data(...)

    def mode_shapes():
        return ModeShapes({"alpha": slider("alpha", 0.1, 0, 1, 0.01, unit="1/s"),
                           "beta": slider("beta", 0.2, 0, 1, 0.01, unit="s")})

Testing from pytest (with the Agg backend): ipywidgets runs ``observe`` callbacks synchronously,
so after ``w.sliders["alpha"].value = 0.3`` the artists have already been updated and
``w.message.value`` holds the message (or ``""``); ``w.update()`` redraws with the current values
and returns True when they were valid.
"""

import asyncio
import html

import ipywidgets as widgets
import matplotlib.pyplot as plt

from ..presentation.plotting import COLORS, new_figure
from . import frames
from .blit import Blitter

__all__ = ["slider", "int_slider", "message_widget", "show_message", "clear_message",
           "safe_update", "panel", "LiveFigure"]

_MESSAGE_COLOR = COLORS[1]          # vermillion: visible, and not confused with a curve colour
_MAX_MESSAGE = 240                  # characters
_PANEL_GAP = 0.12                   # inches added between the panels of a live figure
_AFTER_FRAME_S = 0.05               # after a frame is sent, time for the page to draw it
_AFTER_FRAME_LATEST_S = 0.5         # what waits for a frame runs by then in any case


def _width_em(text):
    """A description width (CSS em) that fits ``text`` on one line."""
    return f"{max(6.0, 0.55 * len(text) + 1.0):.1f}em"


def slider(description, value, min, max, step, unit=None, readout_format=".3g"):
    """A FloatSlider with ``continuous_update=True`` and the unit in its description.

    Parameters
    ----------
    description : str
        The quantity, e.g. ``"alpha"`` or ``"m1"``.
    value, min, max, step : float
        Initial value and range, in ``unit``.
    unit : str, optional
        Shown as ``"alpha (1/s)"``; omit for dimensionless quantities (zeta).
    readout_format : str
        Python format of the number beside the slider.
    """
    lo, hi, step, value = float(min), float(max), float(step), float(value)
    if not lo < hi:
        raise ValueError(f"slider {description!r}: min must be less than max, got {lo}, {hi}")
    if not step > 0:
        raise ValueError(f"slider {description!r}: step must be positive, got {step}")
    if not lo <= value <= hi:
        raise ValueError(f"slider {description!r}: value {value} is outside [{lo}, {hi}]")
    text = f"{description} ({unit})" if unit else str(description)
    return widgets.FloatSlider(
        value=value, min=lo, max=hi, step=step, description=text,
        continuous_update=True, readout_format=readout_format,
        style={"description_width": _width_em(text)},
        layout=widgets.Layout(width="auto", min_width="22em", max_width="36em"))


def int_slider(description, value, min, max, step=1, unit=None):
    """An IntSlider in the same style (mode number, number of masses...)."""
    lo, hi, value = int(min), int(max), int(value)
    if not lo < hi:
        raise ValueError(f"slider {description!r}: min must be less than max, got {lo}, {hi}")
    if not lo <= value <= hi:
        raise ValueError(f"slider {description!r}: value {value} is outside [{lo}, {hi}]")
    text = f"{description} ({unit})" if unit else str(description)
    return widgets.IntSlider(
        value=value, min=lo, max=hi, step=int(step), description=text,
        continuous_update=True, style={"description_width": _width_em(text)},
        layout=widgets.Layout(width="auto", min_width="22em", max_width="36em"))


def message_widget():
    """An empty HTML line for messages about the slider values."""
    w = widgets.HTML(value="", layout=widgets.Layout(min_height="1.6em"))
    w.add_class("vibelib-message")   # how browser tests (and CSS) find it
    return w


def show_message(message_widget, text):
    """Show ``text`` (escaped, one short line) in an HTML or Label widget."""
    text = " ".join(str(text).split())
    if len(text) > _MAX_MESSAGE:
        text = text[:_MAX_MESSAGE - 3] + "..."
    if isinstance(message_widget, widgets.HTML):
        message_widget.value = (f'<span style="color:{_MESSAGE_COLOR}; font-weight:bold">'
                                f"{html.escape(text)}</span>")
    else:
        message_widget.value = text


def clear_message(message_widget):
    message_widget.value = ""


def _describe(error):
    """The short text shown for an exception: the message of a ValueError, else its kind too."""
    text = str(error).strip().splitlines()[0] if str(error).strip() else ""
    if isinstance(error, ValueError):
        return text or "these values are not allowed"
    return f"{type(error).__name__}: {text}" if text else type(error).__name__


def safe_update(callback, message_widget):
    """Wrap a slider callback: an exception becomes a message, never a traceback.

    The wrapper calls ``callback(*args, **kwargs)``. On success it clears the message and returns
    True; on any exception it shows the exception's message (for a ValueError, just its text, e.g.
    "alpha and beta cannot both be 0") and returns False. The last exception is kept in
    ``wrapper.last_error`` (None after a success) for tests.
    """
    def wrapper(*args, **kwargs):
        try:
            callback(*args, **kwargs)
        except Exception as error:      # a widget must never show a traceback
            wrapper.last_error = error
            show_message(message_widget, _describe(error))
            return False
        wrapper.last_error = None
        clear_message(message_widget)
        return True

    wrapper.last_error = None
    wrapper.__wrapped__ = callback
    wrapper.__doc__ = getattr(callback, "__doc__", None)
    return wrapper


def _figure_view(figure_canvas):
    """The widget that shows a figure: the ipympl canvas itself, else an Output holding it."""
    canvas = getattr(figure_canvas, "canvas", figure_canvas)
    if isinstance(canvas, widgets.DOMWidget):
        return canvas, None
    if isinstance(figure_canvas, widgets.Widget):
        return figure_canvas, None
    out = widgets.Output()
    return out, getattr(canvas, "figure", None)


def panel(controls, figure_canvas, message=None):
    """Lay out sliders, a message line and a figure (JupyterLab and Voila).

    Parameters
    ----------
    controls : sequence of widgets (or a dict of them)
        Sliders and other controls; they wrap onto several columns when there are many.
    figure_canvas : Figure, ipympl canvas or widget
        Under ``%matplotlib widget`` the figure's canvas is a widget and is placed as it is;
        with another backend the figure is shown (as a still image) inside an Output widget.
    message : widget, optional
        The message line, shown between the controls and the figure.

    Returns
    -------
    ipywidgets.VBox
    """
    if isinstance(controls, dict):
        controls = list(controls.values())
    controls = list(controls)
    view, fig = _figure_view(figure_canvas)
    if fig is not None:
        _show_in(view, fig)
    box = widgets.Box(controls, layout=widgets.Layout(display="flex", flex_flow="row wrap",
                                                      align_items="center",
                                                      grid_gap="0.2em 1.5em"))
    children = [box] + ([message] if message is not None else []) + [view]
    return widgets.VBox(children, layout=widgets.Layout(width="100%"))


def _show_in(output, fig):
    """Re-render ``fig`` into an Output widget (the fallback when the canvas is not a widget)."""
    try:
        from IPython import get_ipython
        from IPython.display import display
    except ImportError:          # pragma: no cover
        return
    if get_ipython() is None:    # plain Python / pytest: nothing to display into
        return
    output.clear_output(wait=True)
    with output:
        display(fig)


class LiveFigure:
    """A figure updated in place by sliders: the base of every widget builder.

    Parameters
    ----------
    sliders : dict name -> widget
        Their values are passed to :meth:`redraw` as keyword arguments of the same names.
    setup : callable(live), optional
        Creates the artists once (instead of overriding :meth:`setup`).
    redraw : callable(live, **values), optional
        Updates the artists (instead of overriding :meth:`redraw`); raise ValueError for values
        that are not allowed, with a short message naming them.
    nrows, ncols, figsize, **figure_kw
        Passed to :func:`vibelib.plotting.new_figure`.

    Attributes
    ----------
    sliders : dict
    fig : Figure
    axes : Axes or array of Axes; ``ax`` is the first Axes
    message : ipywidgets.HTML
        Empty, or the message about the current values.
    widget : ipywidgets.VBox
        The panel (built on first use); a LiveFigure displays as this panel in a notebook.
    """

    def __init__(self, sliders, setup=None, redraw=None, *, nrows=1, ncols=1, figsize=(7, 4),
                 **figure_kw):
        self.sliders = dict(sliders)
        self._setup_fn, self._redraw_fn = setup, redraw
        self.message = message_widget()
        with plt.ioff():                 # displayed once, by the panel, never by pyplot
            self.fig, self.axes = new_figure(nrows, ncols, figsize=figsize, **figure_kw)
        self.ax = self.axes if not hasattr(self.axes, "flat") else self.axes.flat[0]
        self._widget = None
        self._output = None
        self._safe_redraw = safe_update(self._redraw_values, self.message)
        self._layout_frozen = False
        self._page_draws = False
        self._after = []                     # what waits for the next frame (after_frame)
        self.blitter = self._make_blitter()
        self.setup()
        for s in self.sliders.values():
            s.observe(self._on_change, names="value")
        self.update()

    # -- to override ------------------------------------------------------------------------
    def setup(self):
        """Create the artists (once). Override, or pass ``setup=``."""
        if self._setup_fn is not None:
            self._setup_fn(self)

    def redraw(self, **values):
        """Update the artists for the slider ``values``. Override, or pass ``redraw=``."""
        if self._redraw_fn is not None:
            self._redraw_fn(self, **values)

    # -- machinery ---------------------------------------------------------------------------
    @property
    def values(self):
        """The current slider values, as a dict name -> value."""
        return {name: s.value for name, s in self.sliders.items()}

    @property
    def last_error(self):
        """The exception of the last update, or None when it was valid."""
        return self._safe_redraw.last_error

    def _redraw_values(self):
        self.redraw(**self.values)

    def _on_change(self, change):
        self.update()

    def update(self):
        """Redraw for the current slider values; True when they were valid."""
        ok = self._safe_redraw()
        if not self._layout_frozen:
            self._freeze_layout()
        if self._output is not None:         # a still image (no ipympl): shown afresh
            _show_in(self._output, self.fig)
        elif self.blitter is None or self._page_draws:
            self.fig.canvas.draw_idle()      # ipympl: the page asks back, _page_draw blits
        else:                                # Agg (tests, benchmarks): draw now
            self.blitter.draw()
        return ok

    def _make_blitter(self):
        """A :class:`~vibelib.widgets.blit.Blitter` for Agg-based canvases (ipympl, Agg).

        ipympl's canvas draws when the page asks (``handle_draw``, one image in flight at a
        time); that request now goes to the blitter, so a slider move costs a few ms of
        rendering instead of a full figure (50-80 ms here).
        """
        canvas = self.fig.canvas
        try:
            blitter = Blitter(self.fig)
        except ValueError:                   # another canvas (pdf, svg...): full draws
            return None
        self._page_draws = hasattr(canvas, "handle_draw") and hasattr(canvas, "send_event")
        if self._page_draws:
            canvas.handle_draw = self._page_draw
            frames.install(canvas)           # and its frames are encoded 3x faster
        return blitter

    def _page_draw(self, *_event):
        """The page asks for the figure (ipympl's ``handle_draw``): draw it, then what waited."""
        self.blitter.draw()
        if self._after:
            self._run_soon(_AFTER_FRAME_S)

    def after_frame(self, fn):
        """Run ``fn()`` once the next image of the figure is on its way to the page.

        For updates the page is slow to show (typeset LaTeX: 60-100 ms of MathJax) that
        would otherwise hold back the figure. Without a page (tests, Agg) ``fn`` runs now; with
        one it runs shortly after the next frame is sent, and at the latest after
        0.5 s (a figure that is never asked for).
        """
        if not self._page_draws or self._loop() is None:
            fn()
            return
        self._after.append(fn)
        self._run_soon(_AFTER_FRAME_LATEST_S)

    @staticmethod
    def _loop():
        try:
            return asyncio.get_running_loop()
        except RuntimeError:                 # no event loop (plain Python): nothing can wait
            return None

    def _run_soon(self, delay):
        loop = self._loop()
        if loop is None:
            self._run_after()
        else:
            loop.call_later(delay, self._run_after)

    def _run_after(self):
        waiting, self._after = self._after, []
        for fn in waiting:
            try:
                fn()
            except Exception as error:      # shown like any other bad update, never raised
                show_message(self.message, _describe(error))

    def _freeze_layout(self):
        """Lay the figure out once, then keep that layout for every slider move.

        Constrained layout doubles the cost of each redraw (measured: 160 ms to 310 ms for a
        two-panel figure); the artists move, the axes do not, so once is enough.
        """
        self._layout_frozen = True
        engine = self.fig.get_layout_engine()
        if engine is None or type(engine).__name__ == "PlaceHolderLayoutEngine":
            return
        if hasattr(engine, "get") and "h_pad" in engine.get():
            # A little more room between panels (0.12 in, 12 px on screen): then a panel whose
            # axis limits change can be redrawn alone, its region meeting no other panel
            # (vibelib.widgets.blit), instead of the whole figure.
            pads = engine.get()
            engine.set(h_pad=pads["h_pad"] + _PANEL_GAP, w_pad=pads["w_pad"] + _PANEL_GAP)
        # Layout without rendering: a real canvas.draw() here, before the page has connected,
        # leaves ipympl a data URL the browser cannot load (a blank figure for good).
        self.fig.draw_without_rendering()
        self.fig.set_layout_engine("none")
        if self.blitter is not None:
            self.blitter.invalidate()        # whatever that pass left in the buffer is not it

    @property
    def widget(self):
        if self._widget is None:
            view, fig = _figure_view(self.fig)
            if fig is not None:
                self._output = view
                _show_in(view, fig)
            self._widget = panel(list(self.sliders.values()), view, self.message)
        return self._widget

    def _ipython_display_(self):
        from IPython.display import display
        display(self.widget)

    def close(self):
        """Close the figure and the widgets (tests call this)."""
        if self.blitter is not None:
            self.blitter.close()
        plt.close(self.fig)
        for s in self.sliders.values():
            s.unobserve(self._on_change, names="value")
        if self._widget is not None:
            self._widget.close()
