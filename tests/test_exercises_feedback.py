"""vibelib.exercises._feedback: one reading of a number, short quotes, bounded messages (issue 10)."""

import numpy as np
import pytest

from vibelib.exercises import Feedback, as_number, quote, read_number


@pytest.mark.parametrize("answer, value", [(6, 6.0), (6.5, 6.5), ("6", 6.0), (" 2.5e-3 ", 2.5e-3),
                                           (np.float32(0.5), 0.5), (np.int64(3), 3.0)])
def test_numbers_and_numeric_strings_are_read(answer, value):
    assert read_number(answer, "x") == (value, None)
    assert as_number(answer) == value


@pytest.mark.parametrize("answer, words", [
    (None, "in place of None"), (True, "not True"), (np.bool_(False), "not False"),
    ("six", "the text 'six'"), ("", "the text"), ("1e999", "finite"), ("nan", "finite"),
    (float("inf"), "finite"), ([1.0], "one number"), ({"a": 1}, "one number"),
    (1 + 2j, "one number")])
def test_each_non_number_gets_its_own_message(answer, words):
    x, fb = read_number(answer, "the frequency", "rad/s")
    assert x is None and not fb
    assert words in fb.reason, fb.reason
    assert as_number(answer) is None


def test_only_none_is_told_to_replace_none():
    # issue 10: "put your number in place of None" was said to answers that were not None
    for answer in ("1e999", "six", "", [1], True, float("nan")):
        assert "None" not in read_number(answer, "x")[1].reason


def test_a_huge_answer_is_never_echoed_whole():
    text = "9" * 1_000_000 + "x"
    fb = read_number(text, "the frequency", "rad/s")[1]
    assert len(fb.reason) < 200 and "1000001 characters" in fb.reason
    assert quote("abc") == "'abc'" and len(quote("a" * 10**6)) < 80
    assert len(Feedback(False, "x" * 10**6).reason) <= 610           # the last guard
