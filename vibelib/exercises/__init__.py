"""Checks for the exercises at the end of each notebook: one module per notebook.

A check says right or wrong and why, without printing the answer. Each returns a
:class:`Feedback`, which shows as one line in a notebook and is truthy when right.

Reading answers: :func:`read_number` for a number (with the message for None, text, NaN...),
:mod:`vibelib.exercises.units` for a unit typed as text and :mod:`vibelib.exercises.answers`
for a symbolic expression typed as text (read by a small grammar, never by ``eval``).
"""

from ._feedback import Feedback, as_number, close_to, quote, read_number, right, wrong

__all__ = ["Feedback", "right", "wrong", "close_to", "as_number", "read_number", "quote"]
