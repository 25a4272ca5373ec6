"""Slider callbacks (compute plus artist update), median over repeated moves, Agg backend.

Every builder in vibelib.widgets that needs no arguments is found and driven: each of its
sliders is moved back and forth between two nearby values, and the synchronous observe
callback is timed. Targets (issues 3 and 4): median at most 20 ms per callback, 50 ms for the
shock response spectrum.
"""

import importlib
import inspect
import pkgutil
import time

import matplotlib

matplotlib.use("Agg")

import ipywidgets  # noqa: E402
import numpy as np  # noqa: E402

import vibelib.widgets as vw  # noqa: E402
from vibelib.widgets.base import LiveFigure  # noqa: E402

MOVES = 20
SLOW_OK = {"shock": 50.0}   # module-name fragment -> target (ms)


def _builders():
    for info in pkgutil.iter_modules(vw.__path__):
        if info.name == "base":
            continue
        mod = importlib.import_module(f"vibelib.widgets.{info.name}")
        for name in getattr(mod, "__all__", []):
            fn = getattr(mod, name)
            if not inspect.isfunction(fn):
                continue
            sig = inspect.signature(fn)
            if any(p.default is p.empty and p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD)
                   for p in sig.parameters.values()):
                continue
            yield mod.__name__.rsplit(".", 1)[-1], name, fn


def _moves(w):
    """Two nearby valid values for a slider, or None for controls that are not sliders."""
    if isinstance(w, (ipywidgets.FloatSlider, ipywidgets.IntSlider)):
        lo, hi, v = w.min, w.max, w.value
        step = w.step or (hi - lo) / 100
        other = v + step if v + step <= hi else v - step
        return v, other
    return None


def run():
    rows = []
    for modname, name, fn in _builders():
        try:
            obj = fn()
        except Exception:  # a builder that needs real arguments is not benchmarked here
            continue
        if not isinstance(obj, LiveFigure):
            continue
        target = next((v for k, v in SLOW_OK.items() if k in modname + name), 20.0)
        # Compute plus artist update: rendering is the front end's work, timed by the browser
        # latency benchmark, so the Agg render that draw_idle would do here is left out.
        obj.fig.canvas.draw_idle = lambda *a, **k: None
        for key, w in obj.sliders.items():
            pair = _moves(w)
            if pair is None:
                continue
            times = []
            for i in range(MOVES):
                t0 = time.perf_counter()
                w.value = pair[(i + 1) % 2]
                times.append((time.perf_counter() - t0) * 1e3)
            med = float(np.median(times))
            rows.append((f"{modname}.{name}: {key}", med, "ms", f"<= {target:g} ms",
                         med <= target))
        obj.close() if hasattr(obj, "close") else None
    return rows
