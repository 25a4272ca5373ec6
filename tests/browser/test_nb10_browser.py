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
    path = notebook_dir / NOTEBOOK
    if not path.exists():
        pytest.skip(f"{NOTEBOOK} is not in {notebook_dir}")
    page = bk.new_page(browser)
    page.vl_skip = bk.raises_exception_cells(path)
    page.vl_panels = len(bk.widget_cells(path))
    try:
        page.goto(voila_server.url(f"/voila/render/{NOTEBOOK}"), wait_until="commit")
        bk.wait_voila_ready(page, page.vl_panels, page.vl_skip)
        yield page
    finally:
        bk.close_page(page, unload=True)


def _clean(page, when):
    problems = bk.page_problems(page, page.vl_skip) + bk.widget_console_errors(page)
    assert not problems, f"{when}: " + "; ".join(problems)


def _sliders(page):
    found = {s.label.split("\n")[0].strip(): s for s in bk.live_sliders(page)}
    missing = [label for label in LABELS if label not in found]
    assert not missing, f"sliders {missing} not found; the page has {sorted(found)}"
    return found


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
