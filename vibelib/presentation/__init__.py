"""Presentation (matplotlib): the style, the chain drawing, figures per subject, and tables.

:mod:`.plotting` holds the style and the figures shared by several subjects; a subject's own
figures live in the module of the subject's name (``presentation.shock`` draws what
``topics.shock`` computes); :mod:`.tables` renders tables; :mod:`.compat` is the one place that
touches matplotlib's and ipympl's internals.
"""
