"""Tests of vibelib.widgets.base: sliders, messages instead of tracebacks, in-place updates."""

import matplotlib

matplotlib.use("Agg", force=True)

import ipywidgets as widgets  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

from vibelib import widgets as vw  # noqa: E402
from vibelib.widgets import base  # noqa: E402


def test_init_exports_only_base_names():
    assert set(vw.__all__) == set(base.__all__)
    for name in vw.__all__:
        assert getattr(vw, name) is getattr(base, name)


def test_slider_has_unit_continuous_update_and_range():
    s = vw.slider("alpha", 0.1, 0.0, 2.0, 0.01, unit="1/s")
    assert isinstance(s, widgets.FloatSlider)
    assert s.description == "alpha (1/s)"
    assert s.continuous_update is True
    assert (s.value, s.min, s.max, s.step) == (0.1, 0.0, 2.0, 0.01)
    assert float(s.style.description_width.rstrip("em")) >= 0.55 * len("alpha (1/s)")
    assert vw.slider("zeta", 0.05, 0, 1, 0.01).description == "zeta"
    assert vw.slider("c", 1, 0, 10, 0.5, readout_format=".1f").readout_format == ".1f"
    with pytest.raises(ValueError, match="min must be less than max"):
        vw.slider("alpha", 0.1, 1.0, 0.0, 0.01)
    with pytest.raises(ValueError, match="outside"):
        vw.slider("alpha", 5.0, 0.0, 1.0, 0.01)
    with pytest.raises(ValueError, match="step must be positive"):
        vw.slider("alpha", 0.5, 0.0, 1.0, 0.0)
    n = vw.int_slider("mode", 2, 1, 6)
    assert isinstance(n, widgets.IntSlider) and n.continuous_update and n.value == 2


def test_safe_update_shows_message_then_clears_it():
    msg = vw.message_widget()
    calls = []

    def callback(alpha, beta):
        if alpha == 0 and beta == 0:
            raise ValueError("alpha and beta cannot both be 0 for Rayleigh damping")
        calls.append((alpha, beta))

    update = vw.safe_update(callback, msg)
    assert update(0.1, 0.2) is True and msg.value == "" and calls == [(0.1, 0.2)]
    assert update(0, 0) is False                       # no exception escapes
    assert "alpha and beta cannot both be 0 for Rayleigh damping" in msg.value
    assert "Traceback" not in msg.value and "ValueError" not in msg.value
    assert isinstance(update.last_error, ValueError)
    assert update(0.3, 0) is True
    assert msg.value == "" and update.last_error is None and calls[-1] == (0.3, 0)


def test_safe_update_other_errors_escaped_and_short_label():
    label = widgets.Label()
    update = vw.safe_update(lambda: 1 / 0, label)
    assert update() is False
    assert label.value == "ZeroDivisionError: division by zero"
    msg = vw.message_widget()

    def bad():
        raise ValueError("k1 must be < 5 <script>\n  second line of detail " + "x" * 500)

    vw.safe_update(bad, msg)()
    assert "&lt;script&gt;" in msg.value and "<script>" not in msg.value
    assert len(msg.value) < 400


class Parabola(vw.LiveFigure):
    """y = a x^2 on a fixed grid; a < 0 is refused with a message."""

    def setup(self):
        self.x = np.linspace(-1, 1, 21)
        self.line, = self.ax.plot(self.x, 0 * self.x)
        self.redraws = 0

    def redraw(self, a, shift):
        if a < 0:
            raise ValueError("a must be >= 0 (m^-1)")
        self.redraws += 1
        self.line.set_ydata(a * self.x ** 2 + shift)


def make_parabola():
    return Parabola({"a": vw.slider("a", 1.0, -1.0, 3.0, 0.1, unit="1/m"),
                     "shift": vw.slider("shift", 0.0, -1.0, 1.0, 0.1, unit="m")},
                    figsize=(5, 3))


def test_live_figure_updates_in_place_synchronously():
    w = make_parabola()
    fig, line = w.fig, w.line
    np.testing.assert_allclose(line.get_ydata(), w.x ** 2)      # first render
    w.sliders["a"].value = 2.0                                  # runs the callback now
    np.testing.assert_allclose(line.get_ydata(), 2 * w.x ** 2)
    w.sliders["shift"].value = 0.5
    np.testing.assert_allclose(line.get_ydata(), 2 * w.x ** 2 + 0.5)
    assert w.message.value == ""
    # bad value: a message, the artists keep the last valid state
    w.sliders["a"].value = -0.5
    assert "a must be &gt;= 0" in w.message.value
    np.testing.assert_allclose(line.get_ydata(), 2 * w.x ** 2 + 0.5)
    assert isinstance(w.last_error, ValueError)
    # the next valid move clears it
    w.sliders["a"].value = 0.3
    assert w.message.value == "" and w.last_error is None
    np.testing.assert_allclose(line.get_ydata(), 0.3 * w.x ** 2 + 0.5)
    # never rebuilt: same figure, same single line
    assert w.fig is fig and w.ax.lines[0] is line and len(w.ax.lines) == 1
    assert plt.get_fignums() == [fig.number]
    assert w.update() is True and w.redraws == 5
    assert tuple(fig.get_size_inches()) == (5.0, 3.0)
    w.close()
    assert plt.get_fignums() == []


def test_live_figure_with_callables_and_panel():
    def setup(live):
        live.artists = {"dot": live.ax.plot([0], [0], "o")[0]}

    def redraw(live, x):
        live.artists["dot"].set_data([x], [x ** 2])

    s = vw.slider("x", 0.5, 0, 1, 0.1, unit="m")
    w = vw.LiveFigure({"x": s}, setup=setup, redraw=redraw)
    assert list(w.artists["dot"].get_xdata()) == [0.5]
    s.value = 0.8
    assert list(w.artists["dot"].get_ydata()) == pytest.approx([0.64])
    box = w.widget
    assert isinstance(box, widgets.VBox)
    controls, message, view = box.children
    assert list(controls.children) == [s] and message is w.message
    # with Agg (no ipympl) the figure goes into an Output widget
    assert isinstance(view, widgets.Output)
    assert w.widget is box                                      # built once
    w.close()


def test_panel_accepts_dict_and_widget_canvas():
    s = vw.slider("m1", 10, 1, 50, 1, unit="kg")
    msg = vw.message_widget()
    canvas = widgets.HTML("stand-in for an ipympl canvas")
    box = vw.panel({"m1": s}, canvas, msg)
    assert box.children[1] is msg and box.children[2] is canvas
    assert box.children[0].layout.flex_flow == "row wrap"
    assert len(vw.panel([s], canvas).children) == 2
