"""Shared by every test (tests/ and the notebooks): the Agg backend, no figure left open."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import pytest  # noqa: E402


@pytest.fixture(autouse=True)
def _close_figures():
    # Widget builders and plot helpers open figures; close them so hundreds of tests do not
    # pile up open figures (and matplotlib's too-many-figures warning).
    yield
    plt.close("all")
