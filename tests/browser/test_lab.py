"""The widget notebooks in JupyterLab, driven in chromium.

For each notebook with live widget cells: open it in JupyterLab (running on a temporary copy of
``notebooks/``, autosave off, nothing saved), clear the stored outputs, run all cells, and check
that every live panel renders (no "Error displaying widget", no "model not found", no traceback
outside cells tagged ``raises-exception``) and that one slider drag redraws its figure.
"""

import hashlib

import pytest

import browserkit as bk

pytestmark = pytest.mark.browser

_RUN_DONE_JS = r"""
() => {
  const cells = Array.from(
      document.querySelectorAll('.jp-NotebookPanel .jp-Notebook .jp-CodeCell'));
  if (!cells.length) return false;
  const prompt = (c) => (c.querySelector('.jp-InputPrompt') || {}).innerText || '';
  if (cells.some(c => prompt(c).includes('*'))) return false;
  const code = cells.filter(c => ((c.querySelector('.cm-content') || {}).innerText || '').trim());
  const last = code[code.length - 1];
  if (last && /\[\d+\]/.test(prompt(last))) return true;
  // Run all stops at an unexpected error: done too (the test then reports the traceback).
  const stderr = '.jp-OutputArea-output[data-mime-type="application/vnd.jupyter.stderr"]';
  return !!document.querySelector(stderr);
}
"""


def _menu(page, menu, item):
    page.locator(".lm-MenuBar-itemLabel", has_text=menu).first.click()
    page.locator(".lm-Menu-itemLabel", has_text=item).first.click()


def _digest(path):
    return hashlib.sha256(path.read_bytes()).hexdigest()


def _open(server, notebook):
    """Open ``notebook`` in JupyterLab, clear its stored outputs and start running all cells."""
    def opener(page):
        stem = notebook.removesuffix(".ipynb")
        # A workspace of its own, so that no other test's notebooks are restored with it.
        page.goto(server.url(f"/lab/workspaces/vl-{stem}/tree/{notebook}"))
        page.wait_for_selector(".jp-NotebookPanel .jp-Notebook .jp-Cell", timeout=90_000)
        page.wait_for_function(
            "() => { const k = document.querySelector('.jp-NotebookPanel .jp-Toolbar-kernelName');"
            " return k && !/No Kernel|Connecting|Starting/.test(k.innerText); }",
            timeout=90_000)
        _menu(page, "Edit", "Clear Outputs of All Cells")
        _menu(page, "Run", "Run All Cells")
    return opener


@pytest.fixture(scope="module")
def lab(request, browser, lab_server, lab_root, lab_digests, prefetch, notebook):
    """JupyterLab with ``notebook`` open and all its cells run (once per notebook; the next
    notebook is opened and run meanwhile)."""
    path = lab_root / notebook
    page = prefetch.take(("lab", notebook))
    if page is None:
        page = bk.new_page(browser)
        _open(lab_server, notebook)(page)
    following = bk.next_notebook(request, notebook)
    try:
        page.wait_for_function(_RUN_DONE_JS, timeout=180_000, polling=250)
        if following:
            prefetch.start(("lab", following), _open(lab_server, following))
        page.vl_skip = bk.raises_exception_cells(path)
        page.vl_panels = len(bk.widget_cells(path))
        page.vl_path, page.vl_digest = path, lab_digests[notebook]
        page.vl_state = bk.wait_panels_drawn(page, page.vl_panels, page.vl_skip)
        yield page
    finally:
        bk.close_page(page)


def test_run_all_renders_widgets(lab):
    state = lab.vl_state
    problems = bk.page_problems(lab, lab.vl_skip) + bk.widget_console_errors(lab)
    assert not problems, "; ".join(problems)
    assert not state["broken"], state
    assert state["panels"] >= lab.vl_panels, state


def test_slider_drag_redraws(lab):
    sliders = bk.live_sliders(lab)
    assert sliders, "no slider with a figure after running all cells"
    s = sliders[0]
    move = s.valid_move("drag")
    (r0, r1), (h0, h1) = move["readout"], move["figure"]
    assert r1 != r0, f"{s}: the drag did not change the readout ({r0})"
    assert h1 != h0, f"{s}: the drag changed the readout {r0} -> {r1} but not the figure"
    problems = bk.page_problems(lab, lab.vl_skip) + bk.widget_console_errors(lab)
    assert not problems, "; ".join(problems)


def test_notebook_file_not_written(lab):
    """Running all cells left the working copy as it was (autosave is off, nothing saved)."""
    assert _digest(lab.vl_path) == lab.vl_digest, f"JupyterLab wrote {lab.vl_path}"
