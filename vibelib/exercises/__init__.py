"""Checks for the exercises at the end of each notebook: one module per notebook.

A check says right or wrong and why, without printing the answer. Each returns a
:class:`Feedback`, which shows as one line in a notebook and is truthy when right.
"""

from ._feedback import Feedback, as_number, close_to, right, wrong

__all__ = ["Feedback", "right", "wrong", "close_to", "as_number"]
