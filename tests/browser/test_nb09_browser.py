"""Notebook 09 in Voila, driven in chromium: the absorber explorer renders and its sliders work.

The general Voila tests (test_voila.py) cover notebook 09 with every other widget notebook; this
module checks what is particular to its one live panel: the three sliders are there by name,
dragging each redraws the figure with no message, and the arrow keys step the tuning both ways
(past Den Hartog's value) with the figure changing each time.
"""

import pytest

import browserkit as bk

pytestmark = pytest.mark.browser

NOTEBOOK = "09_absorbers_and_wall_motion.ipynb"
LABELS = ("mass ratio mu", "tuning f", "absorber zeta")


@pytest.fixture(scope="module")
def page09(browser, voila_server, notebook_dir):
    with bk.voila_page(browser, voila_server, notebook_dir / NOTEBOOK) as page:
        yield page


def _clean(page, when):
    bk.assert_clean(page, when)


def _sliders(page):
    return bk.sliders_by_label(page, LABELS)


def test_nb09_panel_renders(page09):
    _clean(page09, "after loading")
    assert page09.vl_panels == 1
    state = bk.panels_state(page09)
    assert state["panels"] >= 1 and state["drawn"] == state["figures"], state


def test_nb09_each_slider_redraws_the_figure(page09):
    for label, s in _sliders(page09).items():
        move = s.valid_move("drag")
        (r0, r1), (h0, h1) = move["readout"], move["figure"]
        assert r1 != r0, f"{label}: the readout did not change"
        assert h1 != h0, f"{label}: readout {r0} -> {r1} but the figure did not change"
        assert move["message"] == "", f"{label}: {move['message']!r}"
    _clean(page09, "after dragging")


def test_nb09_tuning_steps_both_ways(page09):
    s = _sliders(page09)["tuning f"]
    seen = {s.figure_hash()}
    for key in ("ArrowLeft", "ArrowLeft", "ArrowRight", "ArrowRight", "ArrowRight"):
        readout = s.readout()
        t = s.press(key)
        s.wait_readout(readout)
        seen.add(s.settle(t))
        assert s.message() == ""
    # Five steps over four distinct values of f (two left, back, one right): four pictures.
    assert len(seen) >= 4, seen
    _clean(page09, "after the arrow keys")
