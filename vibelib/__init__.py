"""vibelib: the numerics, plots and widgets of the vibrations teaching suite.

The public names are those of DESIGN.md: ``chain``, ``System``, ``rayleigh``, ``fit_rayleigh``,
``modal_analysis``, the forces of :mod:`vibelib.excitation`, and ``response``. Further modules
(``lagrange``, ``plotting``, ``widgets``, ``frequency``, ...) load on first use as
``vibelib.<module>``.
"""

import importlib

from .damping import fit_rayleigh, is_proportional, rayleigh, rayleigh_zeta
from .excitation import (Force, decaying_sine, half_sine_pulse, harmonic, impulse,
                         rectangular_pulse, report_force_1, report_force_2,
                         report_force_2_continuous, report_time, sampled, step)
from .modal import ModalAnalysis, modal_analysis
from .response import METHODS, Response, response
from .systems import Chain, System, chain, report_one_mode_system, report_system

__all__ = ["Chain", "System", "chain", "report_system", "report_one_mode_system",
           "ModalAnalysis", "modal_analysis", "rayleigh", "fit_rayleigh", "rayleigh_zeta",
           "is_proportional", "Force", "rectangular_pulse", "half_sine_pulse", "step", "impulse",
           "decaying_sine", "harmonic", "sampled", "report_time", "report_force_1",
           "report_force_2", "report_force_2_continuous", "METHODS", "Response", "response"]

__version__ = "0.1.0"


def __getattr__(name):
    # Submodules (lagrange, plotting, widgets, ...) import on first use, keeping
    # `import vibelib` quick and free of sympy/matplotlib/ipywidgets.
    if not name.startswith("_"):
        try:
            return importlib.import_module(f".{name}", __name__)
        except ModuleNotFoundError as e:
            if e.name != f"{__name__}.{name}":
                raise
    raise AttributeError(f"module 'vibelib' has no attribute {name!r}")
