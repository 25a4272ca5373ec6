"""Topics: one module per subject, numbers only, built on :mod:`vibelib.core`.

A topic returns arrays, dataclasses and plain values; its figures live in the module of the same
name in :mod:`vibelib.presentation`, and its widgets in :mod:`vibelib.widgets`. No topic imports
matplotlib, ipywidgets, IPython or a higher layer (sympy is allowed: :mod:`.lagrange`).
"""
