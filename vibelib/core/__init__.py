"""Core numerics (numpy and scipy only): systems, modal analysis, damping, forces, responses.

Nothing here imports matplotlib, ipywidgets, IPython, sympy or a module of a higher layer
(``topics``, ``presentation``, ``widgets``, ``exercises``); ``tests/test_layers.py`` checks it.
"""
