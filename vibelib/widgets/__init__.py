"""Interactive widgets of the notebooks (ipywidgets + ipympl).

:mod:`vibelib.widgets.base` holds what every widget shares; each widget notebook has its own
module here (imported by name, e.g. ``from vibelib.widgets import damping``), so that this
package imports only the base names below.
"""

from .base import (LiveFigure, clear_message, describe_error, int_slider, message_widget, panel,
                   safe_update, show_message, show_note, slider)

__all__ = ["LiveFigure", "clear_message", "describe_error", "int_slider", "message_widget",
           "panel", "safe_update", "show_message", "show_note", "slider"]
