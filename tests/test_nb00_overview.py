"""Notebook 00 (overview): the drawings it shows, its road map and its exercise checks.

References are typed in from the report's Figure 1 and counted by hand, never taken from vibelib.
"""

import json
import pathlib
import re

import matplotlib

matplotlib.use("Agg", force=True)

import numpy as np  # noqa: E402
import pytest  # noqa: E402

import vibelib as vl  # noqa: E402
from vibelib.exercises import ex00_overview as ex  # noqa: E402

NOTEBOOK = pathlib.Path(__file__).resolve().parents[1] / "notebooks" / "00_overview.ipynb"

# The report's Figure 1, typed in.
FIGURE_1_MASSES = {1: 10, 2: 20, 3: 30, 4: 20, 5: 40, 6: 60}                  # kg
FIGURE_1_SPRINGS = {1: 200, 2: 200, 3: 300, 4: 300, 5: 300, 6: 400, 7: 400}    # N/m
# c_j = beta k_j with beta = 0.2 s, by hand: 0.2 * 200 = 40 and so on (N s/m).
DRAWN_DAMPERS = {1: 40, 2: 40, 3: 60, 4: 60, 5: 60, 6: 80, 7: 80}

ROAD_MAP = ["00_overview", "01_lagrange_equations", "02_natural_frequencies_and_modes",
            "03_modal_analysis", "04_pulse_responses", "05_other_excitation",
            "06_damping_models", "07_checking_the_report"]


@pytest.fixture(scope="module")
def notebook():
    return json.loads(NOTEBOOK.read_text(encoding="utf-8"))


def _texts(ax):
    return [t.get_text() for t in ax.texts]


def _gids(artists, pattern):
    rx = re.compile(pattern)
    return sorted(a.get_gid() for a in artists if a.get_gid() and rx.fullmatch(a.get_gid()))


def _stream(nb, startswith):
    """The printed text of the code cell whose source starts with ``startswith``."""
    for cell in nb["cells"]:
        if cell["cell_type"] == "code" and "".join(cell["source"]).startswith(startswith):
            return "".join("".join(o.get("text", "")) for o in cell["outputs"]
                           if o["output_type"] == "stream")
    raise AssertionError(f"no code cell starting with {startswith!r}")


def _markdown(nb):
    return "\n".join("".join(c["source"]) for c in nb["cells"] if c["cell_type"] == "markdown")


# --- the drawings -------------------------------------------------------------------------

def report_drawing():
    # The notebook's call: dampers c_j = beta k_j with beta = 0.2 s.
    report = vl.report_system(dampers=0.2 * vl.report_system().springs)
    return report, vl.plotting.draw_system(report)


def test_report_drawing_has_the_labels_of_figure_1():
    _, ax = report_drawing()
    labels = _texts(ax)
    for i, m in FIGURE_1_MASSES.items():
        assert f"m{i} = {m} kg" in labels
    for j, k in FIGURE_1_SPRINGS.items():
        assert f"k{j} = {k} N/m" in labels
    for j, c in DRAWN_DAMPERS.items():
        assert f"c{j} = {c} N s/m" in labels
    assert [t for t in labels if re.fullmatch(r"x\d", t)] == [f"x{i}" for i in range(1, 7)]
    assert _gids(ax.patches, r"mass\d") == [f"mass{i}" for i in range(1, 7)]
    assert len(_gids(ax.lines, r"spring\d")) == 7
    assert len(_gids(ax.lines, r"damper\d")) == 7           # the dampers are shown
    assert _gids(ax.patches, r"wall-(left|right)") == ["wall-left", "wall-right"]


def test_report_numbers_the_notebook_prints(notebook):
    report, _ = report_drawing()
    np.testing.assert_allclose(report.dampers, [DRAWN_DAMPERS[j] for j in range(1, 8)])
    out = _stream(notebook, "print(f\"{report.n} masses")
    # 6 masses, 6 - 1 inner springs + 2 wall springs = 7, one damper per spring.
    assert out.splitlines()[0] == "6 masses, 7 springs, 7 dampers"
    assert out.splitlines()[1] == "c (N s/m): [40. 40. 60. 60. 60. 80. 80.]"


def test_second_chain_free_fixed(notebook):
    small = vl.chain(masses=[1, 2, 3], springs=[100, 200, 300], left="free", right="fixed")
    ax = vl.plotting.draw_system(small)
    labels = _texts(ax)
    for want in ["m1 = 1 kg", "m2 = 2 kg", "m3 = 3 kg", "k1 = 100 N/m", "k2 = 200 N/m",
                 "k3 = 300 N/m"]:
        assert want in labels
    assert _gids(ax.patches, r"wall-(left|right)") == ["wall-right"]
    assert len(_gids(ax.lines, r"spring\d")) == 3            # 3 - 1 inner + 1 wall spring
    assert _gids(ax.lines, r"damper\d") == []
    assert _stream(notebook, "print(f\"{small.n}").strip() == \
        "3 masses, 3 springs, ends: free-fixed"


# --- the text -----------------------------------------------------------------------------

def test_road_map_lists_the_eight_notebooks_in_order(notebook):
    text = _markdown(notebook)
    table = [ln for ln in text.splitlines() if ln.startswith("| [")]
    names = [re.match(r"\| \[(\w+)\]", ln).group(1) for ln in table]
    assert names == ROAD_MAP
    for ln in table:
        assert re.search(r"§\d|all", ln.split("|")[3]), ln        # mapped to report sections


def test_notebook_says_how_to_run_it(notebook):
    text = _markdown(notebook)
    for command in ("./suite lab", "./suite test", "./suite voila notebooks/", "./suite bench"):
        assert command in text
    assert ".venv/bin/voila" not in text          # ./suite voila does the set-up too
    for words in ("arrow keys", "message"):
        assert words in text
    suite = (NOTEBOOK.parents[1] / "suite").read_text()
    for command in ("lab", "test", "voila", "bench"):
        assert re.search(rf"^{command}\)", suite, re.M), command


def test_static_figures_are_shown_as_images(notebook):
    sources = ["".join(c["source"]) for c in notebook["cells"] if c["cell_type"] == "code"]
    text = "\n".join(sources)
    assert text.count("vl.plotting.show(vl.plotting.draw_system(") == 2
    assert "plt.ioff" not in text and ".canvas" not in text
    for cell in notebook["cells"]:
        if "vl.plotting.show(" in "".join(cell["source"]):
            kinds = [set(o.get("data", {})) for o in cell["outputs"]]
            assert kinds == [{"image/png", "text/plain"}]          # a PNG, no live canvas
            assert "nbval-ignore-output" not in cell["metadata"].get("tags", [])


def test_drawing_labels_are_explained_in_the_text(notebook):
    text = _markdown(notebook)
    # the drawing's plain-text labels and the symbols of the text, tied together
    assert "`m1 = 10 kg` is $m_1 = 10$ kg" in text and "`x1` is $x_1$" in text


def test_exercise_2_does_not_point_at_the_answer_before_the_check(notebook):
    cells = notebook["cells"]
    i = next(k for k, c in enumerate(cells) if "".join(c["source"]).startswith("**Exercise 2.**"))
    question = "".join(cells[i]["source"])
    assert "Table 2" not in question and "N s/m" not in question
    assert "".join(cells[i + 1]["source"]) == "ex.check_2(None)"
    after = "".join(cells[i + 2]["source"])
    assert "Table 2" in after and "07_checking_the_report" in after


def test_exercise_cells_call_the_checks_with_placeholders(notebook):
    sources = ["".join(c["source"]) for c in notebook["cells"] if c["cell_type"] == "code"]
    assert "ex.check_1(None)" in sources and "ex.check_2(None)" in sources


# --- exercise 1: springs of a 10-mass fixed-fixed chain (9 inner + 2 walls = 11) -----------

def test_check_1_right():
    assert ex.check_1(11)
    assert ex.check_1(11.0)
    assert ex.check_1(np.int64(11))


@pytest.mark.parametrize("answer", [None, 9, 10, 12, 3, 0, -11, 10.5, "x", True, float("nan")])
def test_check_1_wrong_without_the_answer(answer):
    fb = ex.check_1(answer)
    assert not fb
    assert "11" not in fb.reason and "eleven" not in fb.reason.lower()
    assert fb.reason


def test_check_1_reasons_point_at_the_slip():
    assert "walls" in ex.check_1(9).reason
    assert "wall" in ex.check_1(10).reason
    assert "too many" in ex.check_1(12).reason


# --- exercise 2: unit of a damper coefficient (N s/m = kg/s) --------------------------------

@pytest.mark.parametrize("answer", ["N s/m", "Ns/m", "N*s/m", "N·s/m", "kg/s", "kg s^-1",
                                    "kg*s**-1", "N s m⁻¹", " kg / s ",
                                    # parentheses are honoured: a force per velocity
                                    "N/(m/s)", "N/(m s^-1)", "(N s)/m", "(kg/s)", "kg^2/(kg s)",
                                    "N/(m/s)^1"])
def test_check_2_right(answer):
    assert ex.check_2(answer)


@pytest.mark.parametrize("answer, hint", [
    ("N/m", "stiffness"), ("1/s", "rate"), ("", "could not read"), ("N", "force"),
    ("Nm/s", "power"), ("kg", "powers"), ("m/s", "velocity"), ("abc", "could not read"),
    (None, "no answer"), (3, "could not read"), ("-", "could not read"),
    # N/(m s) = kg s^-3 and N/m/s = (N/m)/s: honoured as written, not a force per velocity
    ("N/(m s)", "powers"), ("N/m/s", "powers"), ("kg/(s m s)", "powers"), ("kg/(s m^0 s)", "stiffness"),
    # more than one factor after '/' without parentheses: refused, not guessed
    ("N/m s", "ambiguous"), ("N/m*s", "ambiguous"), ("kg m/s m", "ambiguous"),
    ("(kg m", "not closed"), ("kg m)/s", "no matching"), ("kg/()", "holds no unit"),
    ("kg m/", "at the end")])
def test_check_2_wrong_with_reason(answer, hint):
    fb = ex.check_2(answer)
    assert not fb
    assert hint in fb.reason
    for form in ("N s/m", "Ns/m", "kg/s", "kg s^-1"):
        assert form not in fb.reason


def test_parse_unit_dimensions_by_hand():
    # (kg, m, s): N = kg m s^-2, J = N m, W = J/s, Pa = N/m^2.
    assert ex.parse_unit("N") == (1, 1, -2)
    assert ex.parse_unit("J") == (1, 2, -2)
    assert ex.parse_unit("W") == (1, 2, -3)
    assert ex.parse_unit("Pa") == (1, -1, -2)
    assert ex.parse_unit("N/m") == (1, 0, -2)
    assert ex.parse_unit("m/s^2") == (0, 1, -2)
    assert ex.parse_unit("kg m^2") == (1, 2, 0)
    assert ex.parse_unit("rad/s") == (0, 0, -1)
    with pytest.raises(ValueError, match="text must be a string"):
        ex.parse_unit(5)
    with pytest.raises(ValueError, match="cannot read"):
        ex.parse_unit("furlong")
    with pytest.raises(ValueError, match="empty"):
        ex.parse_unit("  ")


def test_parse_unit_honours_parentheses_and_powers_of_groups():
    # By hand: N = kg m s^-2, so N/(m/s) = kg m s^-2 m^-1 s = kg s^-1, and so on.
    assert ex.parse_unit("N/(m/s)") == (1, 0, -1)
    assert ex.parse_unit("N/(m s)") == (1, 0, -3)
    assert ex.parse_unit("(N s)/m") == (1, 0, -1)
    assert ex.parse_unit("N/m/s") == (1, 0, -3)            # (N/m)/s, left to right
    assert ex.parse_unit("kg/(m s^2)") == (1, -1, -2)      # a pascal
    assert ex.parse_unit("(m/s)^2") == (0, 2, -2)
    assert ex.parse_unit("kg (m/s)^2") == (1, 2, -2)       # a joule
    assert ex.parse_unit("1/(s^2)") == (0, 0, -2)
    assert ex.parse_unit("((kg))") == (1, 0, 0)
    assert ex.parse_unit("N/(kg (m/s^2))") == (0, 0, 0)


@pytest.mark.parametrize("text, words", [
    ("N/m s", "ambiguous"), ("kg/m*s", "ambiguous"), ("N/ms", "ambiguous"),
    ("(N", "not closed"), ("N)", "no matching"), ("()", "holds no unit"),
    ("/s", "each side"), ("N//m", "each side"), ("N/", "at the end")])
def test_parse_unit_refuses_what_it_cannot_read_unambiguously(text, words):
    with pytest.raises(ValueError, match="text") as info:
        ex.parse_unit(text)
    assert words in str(info.value) and words in info.value.reason
