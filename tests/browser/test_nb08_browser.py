"""Notebook 08 in Voila, driven in chromium: both live panels render and their sliders work.

The general Voila tests (test_voila.py) cover notebook 08 with every other widget notebook; this
module checks what is particular to it: the dispersion cursor and the pulse explorer's sliders
are there by name; dragging the cursor redraws the dispersion figure; moving the pulse's time
and its number of masses (which runs a new simulation) redraws the pulse figure, with no message.
"""

import pytest

import browserkit as bk

pytestmark = pytest.mark.browser

NOTEBOOK = "08_waves_and_the_continuum.ipynb"
LABELS = ("kappa a (rad)", "masses N", "pulse width (masses)", "time t (s)")


@pytest.fixture(scope="module")
def page08(browser, voila_server, notebook_dir):
    with bk.voila_page(browser, voila_server, notebook_dir / NOTEBOOK) as page:
        yield page


def _clean(page, when):
    bk.assert_clean(page, when)


def _sliders(page):
    return bk.sliders_by_label(page, LABELS)


def test_nb08_panels_render(page08):
    _clean(page08, "after loading")
    assert page08.vl_panels == 2
    state = bk.panels_state(page08)
    assert state["panels"] >= 2 and state["drawn"] == state["figures"], state


@pytest.mark.parametrize("label", ["kappa a (rad)", "time t (s)", "masses N"])
def test_nb08_slider_redraws_its_figure(page08, label):
    s = _sliders(page08)[label]
    move = s.valid_move("drag")
    (r0, r1), (h0, h1) = move["readout"], move["figure"]
    assert r1 != r0, f"{label}: the readout did not change"
    assert h1 != h0, f"{label}: readout {r0} -> {r1} but the figure did not change"
    assert move["message"] == "", f"{label}: {move['message']!r}"
    _clean(page08, f"after dragging {label}")


def test_nb08_cursor_steps_with_the_arrow_keys(page08):
    s = _sliders(page08)["kappa a (rad)"]
    seen = {s.figure_hash()}
    for key in ("ArrowRight", "ArrowRight", "ArrowRight"):
        readout = s.readout()
        t = s.press(key)
        s.wait_readout(readout)
        seen.add(s.settle(t))
        assert s.message() == ""
    assert len(seen) >= 3, seen
    _clean(page08, "after the arrow keys")
