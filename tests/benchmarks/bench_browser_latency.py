"""Slider drag to changed figure, in the browser (issue: Lecture mode).

    .venv/bin/python tests/benchmarks/run.py browser_latency
    .venv/bin/python tests/benchmarks/bench_browser_latency.py [NOTEBOOK ...]   # some only

For each widget notebook (found as the browser tests find them) served by Voila, and for the
first slider of each live panel: 20 small drags with the mouse, alternating in direction (one
slider step, at least 4 px; when the first direction gives a value the widget refuses, the other
one is used). Each latency is measured in the page, on its own clock: from the mouse-up to the
first image drawn onto the panel's ipympl canvas whose pixels differ from the figure before the
drag. The kernel is let finish (idle, no draw for 150 ms) before the next drag, so drags do not
queue behind each other. Targets (issue): median <= 150 ms, 95th percentile <= 300 ms.

Environment: ``VIBELIB_CHROMIUM`` (default /usr/bin/chromium); ``VIBELIB_BROWSER_NOTEBOOKS``
(default notebooks/); ``VIBELIB_BENCH_DPR`` (device pixel ratio, default 1: 2 is a zoomed or
high-density screen, four times the pixels to render); ``VIBELIB_BENCH_DRAGS`` (default 20).
"""

import os
import pathlib
import sys

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "browser"))
import browserkit as bk  # noqa: E402

DRAGS = 20
MEDIAN_MS, P95_MS = 150.0, 300.0

#: Where the time goes, from the page's record of the kernel websocket: the new value sent
#: (first message after the mouse-down) -> ipympl's "draw" event from the kernel (the callback
#: ran and called draw_idle) -> the page's draw request -> the image (Agg render, PNG,
#: transfer) -> drawn onto the canvas (decode). Each phase in ms, or null when unknown.
_PHASES_JS = r"""
([n, since, old]) => {
  const c = Array.from(document.querySelectorAll('.jupyter-matplotlib-canvas-div canvas'))
      .filter(c => window.__vl.isFigure(c))[n];
  const drawn = window.__vl.draws.find(d => d.canvas === c && d.t > since && d.hash !== old);
  if (!drawn) return null;
  const k = window.__vl.kernel;
  const image = k.imageTimes.filter(t => t > since && t <= drawn.t).pop();
  const asked = k.drawAsked.filter(t => t > since && t <= image);
  const value = k.sent.find(t => t > since);
  if (image === undefined || !asked.length || value === undefined) return null;
  const request = k.sent.find(t => t >= asked[0] && t <= image);
  if (request === undefined) return null;
  return [asked[0] - value, request - asked[0], image - request, drawn.t - image];
}
"""

_LATENCY_JS = r"""
([n, since, old]) => {
  const c = Array.from(document.querySelectorAll('.jupyter-matplotlib-canvas-div canvas'))
      .filter(c => window.__vl.isFigure(c))[n];
  const ups = window.__vl.inputs.filter(e => e.type === 'mouseup' && e.t > since);
  if (!ups.length) return null;
  const up = ups[0].t;
  const changed = window.__vl.draws.find(d => d.canvas === c && d.t > since && d.hash !== old);
  return changed ? Math.max(0, changed.t - up) : null;
}
"""


def drag_latencies(page, slider, drags):
    """``drags`` latencies (ms) of mouse drags of ``slider``, alternating in direction, and
    for each its phases (callback, render and transfer, decode; ms) or None."""
    first = slider.valid_move("drag")
    if first["message"] not in ("", first["quiet"]):
        raise RuntimeError(f"{slider}: no direction gives a valid value")
    direction = -first["direction"]           # back where it started, then to and fro
    out, phases = [], []
    for _ in range(drags):
        before = slider.figure_hash()
        t = slider.drag(direction)
        page.wait_for_function(f"(a) => ({_LATENCY_JS})(a) !== null",
                               arg=[slider.figure, t, before], timeout=30_000, polling=20)
        out.append(page.evaluate(_LATENCY_JS, [slider.figure, t, before]))
        phases.append(page.evaluate(_PHASES_JS, [slider.figure, t, before]))
        slider.settle(t)
        direction = -direction
    return out, phases


def measure(names=None, drags=None, dpr=None):
    """{(notebook, figure index, slider label): (latencies, phases)} (see drag_latencies) for
    the widget notebooks."""
    from playwright.sync_api import sync_playwright

    drags = int(os.environ.get("VIBELIB_BENCH_DRAGS", DRAGS)) if drags is None else drags
    dpr = float(os.environ.get("VIBELIB_BENCH_DPR", 1)) if dpr is None else dpr
    root = bk.notebook_dir()
    names = names or bk.widget_notebooks(root)
    results = {}
    server = bk.Server("voila", root)
    try:
        with sync_playwright() as pw:
            browser = bk.launch_chromium(pw)
            try:
                for name in names:
                    page = bk.new_page(browser, device_scale_factor=dpr)
                    stem = name.removesuffix(".ipynb")
                    try:
                        page.goto(server.url(f"/voila/render/{name}"), wait_until="commit")
                        bk.wait_voila_ready(page, len(bk.widget_cells(root / name)),
                                            bk.raises_exception_cells(root / name))
                        page.evaluate("() => { window.__vl.record = true; }")
                        seen = set()
                        for s in bk.live_sliders(page):
                            if s.figure in seen:
                                continue
                            seen.add(s.figure)
                            results[(stem, s.figure, s.label)] = drag_latencies(page, s, drags)
                    except Exception as error:      # report it, measure the other notebooks
                        text = " ".join(str(error).split())[:160]
                        results[(stem, -1, f"not measured: {text}")] = ([], [])
                    finally:
                        bk.close_page(page, unload=True)
            finally:
                browser.close()
    finally:
        server.stop()
    return results


def summary(latencies):
    a = np.asarray(latencies, dtype=float)
    return float(np.median(a)), float(np.percentile(a, 95))


def run(names=None):
    problem = bk.browser_problem()
    if problem is not None:
        print(f"  browser latency not measured: {problem}", file=sys.stderr)
        return []
    rows = []
    for (nb, fig, label), (lat, phases) in measure(names).items():
        if not lat:
            rows.append((f"{nb} [{label}]", float("nan"), "ms", f"<= {MEDIAN_MS:g}", False))
            continue
        med, p95 = summary(lat)
        what = f"{nb} #{fig + 1} [{label}]"
        pad = " " * len(what)
        rows.append((f"{what} median", med, "ms", f"<= {MEDIAN_MS:g}", med <= MEDIAN_MS))
        rows.append((f"{pad} p95 of {len(lat)}", p95, "ms", f"<= {P95_MS:g}", p95 <= P95_MS))
        known = np.array([p for p in phases if p is not None], dtype=float)
        if len(known):
            kernel, page_, render, decode = np.median(known, axis=0)
            rows.append((f"{pad} = callback {kernel:.0f} + page {page_:.0f} + render "
                         f"{render:.0f} + decode {decode:.0f}", float(known.sum(1).mean()),
                         "ms", "(medians)", True))
    return rows


if __name__ == "__main__":
    chosen = [a if a.endswith(".ipynb") else a + ".ipynb" for a in sys.argv[1:]]
    missed = 0
    for name, value, unit, target, ok in run(chosen or None):
        missed += not ok
        print(f"  {name:58s} {value:10.4g} {unit:5s} target {target:10s} "
              f"{'ok' if ok else 'MISSED'}")
    sys.exit(1 if missed else 0)
