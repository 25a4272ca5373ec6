"""Notebook 10 in Voila, driven in chromium: the FRF explorer renders and its sliders work.

The general Voila tests (test_voila.py) cover notebook 10 with every other widget notebook; this
module checks what is particular to its live panel: the noise and averages sliders are there by
name, dragging each redraws the figure with no message, and the arrow keys step the number of
hits both ways with the figure changing each time.
"""

import pytest

import browserkit as bk

pytestmark = pytest.mark.browser

NOTEBOOK = "10_measured_vibration.ipynb"
LABELS = ("noise", "averages")


@pytest.fixture(scope="module")
def page10(browser, voila_server, notebook_dir):
    with bk.voila_page(browser, voila_server, notebook_dir / NOTEBOOK) as page:
        yield page


def _clean(page, when):
    bk.assert_clean(page, when)


def _sliders(page):
    return bk.sliders_by_label(page, LABELS)


def test_nb10_panel_renders(page10):
    _clean(page10, "after loading")
    assert page10.vl_panels == 1
    state = bk.panels_state(page10)
    assert state["panels"] >= 1 and state["drawn"] == state["figures"], state


def test_nb10_each_slider_redraws_the_figure(page10):
    for label, s in _sliders(page10).items():
        move = s.valid_move("drag")
        (r0, r1), (h0, h1) = move["readout"], move["figure"]
        assert r1 != r0, f"{label}: the readout did not change"
        assert h1 != h0, f"{label}: readout {r0} -> {r1} but the figure did not change"
        assert move["message"] == "", f"{label}: {move['message']!r}"
    _clean(page10, "after dragging")


def test_nb10_averages_step_both_ways(page10):
    s = _sliders(page10)["averages"]
    seen = {s.figure_hash()}
    for key in ("ArrowLeft", "ArrowLeft", "ArrowRight", "ArrowRight", "ArrowRight"):
        readout = s.readout()
        t = s.press(key)
        s.wait_readout(readout)
        seen.add(s.settle(t))
        assert s.message() == ""
    assert len(seen) >= 4, seen
    _clean(page10, "after the arrow keys")
