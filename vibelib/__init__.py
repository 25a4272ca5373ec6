"""vibelib: the numerics, plots and widgets of the vibrations teaching suite.

The package is in four layers, each importing only from the layers below it:

``vibelib.core``
    numpy and scipy only: systems, modal analysis, damping, forces, responses, frequency
    response, input checks and exact kernels.
``vibelib.topics``
    one module per subject, numbers only (sympy for :mod:`~vibelib.topics.lagrange`): Holzer's
    method, shock spectra, friction, supports, the report's own values, and the later subjects.
``vibelib.presentation``
    matplotlib: the style, the chain drawing, the figures of each subject, and tables.
``vibelib.widgets`` and ``vibelib.exercises``
    ipywidgets with ipympl live figures, and the exercise checks.

The public names of DESIGN.md are here at the top: ``chain``, ``System``, ``rayleigh``,
``fit_rayleigh``, ``modal_analysis``, the forces, ``response``. Subject modules load on first use
under their short names (``vibelib.lagrange``, ``vibelib.frequency``, ``vibelib.plotting`` ...),
listed in :data:`MODULES`, so that ``import vibelib`` stays quick and free of sympy, matplotlib
and ipywidgets.
"""

import importlib

from .core.damping import fit_rayleigh, is_proportional, rayleigh, rayleigh_zeta
from .core.excitation import (Force, decaying_sine, half_sine_pulse, harmonic, impulse,
                              rectangular_pulse, report_force_1, report_force_2,
                              report_force_2_continuous, report_time, sampled, step)
from .core.modal import ModalAnalysis, modal_analysis
from .core.response import METHODS, Response, response
from .core.systems import Chain, System, chain, report_one_mode_system, report_system

__all__ = ["Chain", "System", "chain", "report_system", "report_one_mode_system",
           "ModalAnalysis", "modal_analysis", "rayleigh", "fit_rayleigh", "rayleigh_zeta",
           "is_proportional", "Force", "rectangular_pulse", "half_sine_pulse", "step", "impulse",
           "decaying_sine", "harmonic", "sampled", "report_time", "report_force_1",
           "report_force_2", "report_force_2_continuous", "METHODS", "Response", "response",
           "attach_absorber"]

__version__ = "0.1.0"

#: The short names of the subject modules (``vl.frequency``, ``from vibelib import lagrange``)
#: and where each lives. A new subject adds its line here.
MODULES = {
    # core numerics
    "systems": "core.systems", "modal": "core.modal", "damping": "core.damping",
    "excitation": "core.excitation", "response": "core.response",
    "frequency": "core.frequency", "checks": "core.checks", "kernels": "core.kernels",
    # topics
    "lagrange": "topics.lagrange", "holzer": "topics.holzer", "shock": "topics.shock",
    "friction": "topics.friction", "supports": "topics.supports", "report": "topics.report",
    "waves": "topics.waves", "absorbers": "topics.absorbers",
    "random_vibration": "topics.random_vibration", "measurement": "topics.measurement",
    # presentation
    "plotting": "presentation.plotting", "tables": "presentation.tables",
    # widgets and exercises
    "widgets": "widgets", "exercises": "exercises", "units": "exercises.units",
    # the layers themselves
    "core": "core", "topics": "topics", "presentation": "presentation",
}

#: Functions of subject modules offered at the top level too, as DESIGN.md names them.
_FUNCTIONS = {"attach_absorber": "absorbers"}


def __getattr__(name):
    # Subject modules import on first use, keeping `import vibelib` quick.
    if name in MODULES:
        module = importlib.import_module(f".{MODULES[name]}", __name__)
        globals()[name] = module
        return module
    if name in _FUNCTIONS:
        return getattr(__getattr__(_FUNCTIONS[name]), name)
    raise AttributeError(f"module 'vibelib' has no attribute {name!r}")


def __dir__():
    return sorted(set(globals()) | set(MODULES) | set(_FUNCTIONS))
