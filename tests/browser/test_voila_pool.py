"""Lecture mode from a warm kernel pool (issue 15): ``./suite voila NOTEBOOK --pool=1``.

The pool's kernel has run the notebook before the page is opened; the page takes it (Voila's
log says "Using pre-heated kernel") and shows live sliders with every figure drawn, without
running the notebook again. The time from navigation to live sliders is printed; it is asserted
only loosely (CI machines are noisy): ``./suite bench page_open`` measures it properly.
"""

import pathlib
import sys

import pytest

import browserkit as bk

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "benchmarks"))
import bench_page_open as bpo  # noqa: E402

pytestmark = pytest.mark.browser

NOTEBOOK = "04_pulse_responses.ipynb"


@pytest.fixture(scope="module")
def warm_voila(browser_available, notebook_dir):
    path = notebook_dir / NOTEBOOK
    if not path.exists():
        pytest.skip(f"{NOTEBOOK} is not in {notebook_dir}")
    server = bpo.SuiteVoila(path, pool=1)
    yield server
    server.stop()


def test_page_opens_from_the_warm_pool(browser, warm_voila, notebook_dir):
    n_panels = len(bk.widget_cells(notebook_dir / NOTEBOOK))
    times = bpo.open_once(browser, warm_voila, n_panels)
    print(f"\n{NOTEBOOK} from the warm pool: " +
          ", ".join(f"{k} {v:.2f} s" for k, v in times.items()))
    assert "Using pre-heated kernel" in warm_voila.log_path.read_text(errors="replace")
    # The notebook ran before the page was opened: the whole page arrives at once.
    assert times["html"] < 5.0, times
    assert times["live"] < 30.0, times
