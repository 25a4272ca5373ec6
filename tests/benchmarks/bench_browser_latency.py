"""Slider drag to changed figure, in the browser (issue: Lecture mode).

    .venv/bin/python tests/benchmarks/run.py browser_latency
    .venv/bin/python tests/benchmarks/bench_browser_latency.py [NOTEBOOK ...]   # some only
    .venv/bin/python tests/benchmarks/bench_browser_latency.py --every --walk [NOTEBOOK ...]

For each widget notebook (found as the browser tests find them) served by Voila, and for the
first slider of each live panel: 20 small drags with the mouse, alternating in direction (one
slider step, at least 4 px; when the first direction gives a value the widget refuses, the other
one is used). ``--every`` measures every slider of each panel, and its dropdowns (20 changes to
the next option and back), not only the first slider. ``--walk`` drags in one direction until the
end of the range (then turns): every drag then asks for a value not asked before, so a widget
that caches its results is measured at its cost, not at its cache's (to and fro, all but the
first two drags find their value in the cache). Each latency is measured in the page, on its
own clock: from the mouse-up to the first image drawn onto the panel's ipympl canvas whose
pixels differ from the figure before the drag. The kernel is let finish (idle, no draw for 150 ms) before the next drag, so drags do not
queue behind each other. Targets (issue): median <= 150 ms, 95th percentile <= 300 ms.

Environment: ``VIBELIB_CHROMIUM`` (default /usr/bin/chromium); ``VIBELIB_BROWSER_NOTEBOOKS``
(default notebooks/); ``VIBELIB_BENCH_DPR`` (device pixel ratio, default 1: 2 is a zoomed or
high-density screen, four times the pixels to render); ``VIBELIB_BENCH_DRAGS`` (default 20);
``VIBELIB_BENCH_EVERY=1`` and ``VIBELIB_BENCH_WALK=1`` as ``--every`` and ``--walk``.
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


def _record(page, figure, t, before, js=_LATENCY_JS):
    """Wait for the changed figure after page time ``t``; (latency, phases)."""
    page.wait_for_function(f"(a) => ({js})(a) !== null",
                           arg=[figure, t, before], timeout=30_000, polling=20)
    return page.evaluate(js, [figure, t, before]), page.evaluate(_PHASES_JS, [figure, t, before])


def drag_latencies(page, slider, drags, walk=False):
    """``drags`` latencies (ms) of mouse drags of ``slider``, alternating in direction (with
    ``walk``: in one direction until the end of the range, then the other), and for each its
    phases (callback, render and transfer, decode; ms) or None."""
    first = slider.valid_move("drag")
    if first["message"] not in ("", first["quiet"]):
        raise RuntimeError(f"{slider}: no direction gives a valid value")
    direction = first["direction"] if walk else -first["direction"]
    out, phases = [], []
    for _ in range(drags):
        if walk:
            lo, hi, value = slider.bounds()
            step = slider.step()
            if (direction > 0 and value + step > hi + 1e-9) or \
                    (direction < 0 and value - step < lo - 1e-9):
                direction = -direction
        before = slider.figure_hash()
        t = slider.drag(direction)
        latency, phase = _record(page, slider.figure, t, before)
        out.append(latency)
        phases.append(phase)
        slider.settle(t)
        if not walk:
            direction = -direction
    return out, phases


#: The dropdowns of every live panel: (index among the page's dropdowns, figure, label).
_DROPDOWNS_JS = r"""
() => {
  const figures = Array.from(document.querySelectorAll('.jupyter-matplotlib-canvas-div canvas'))
      .filter(c => window.__vl.isFigure(c));
  const out = [];
  Array.from(document.querySelectorAll('.widget-dropdown')).forEach((d, index) => {
    const c = window.__vl.figureOf(d);
    if (!c || d.offsetParent === null) return;
    const label = d.querySelector('.widget-label');
    out.push({index, figure: figures.indexOf(c), label: label ? label.innerText.trim() : ''});
  });
  return out;
}
"""

#: From the page time ``since`` (just before the option was chosen) to the changed figure.
_CHANGE_JS = r"""
([n, since, old]) => {
  const c = Array.from(document.querySelectorAll('.jupyter-matplotlib-canvas-div canvas'))
      .filter(c => window.__vl.isFigure(c))[n];
  const changed = window.__vl.draws.find(d => d.canvas === c && d.t > since && d.hash !== old);
  return changed ? Math.max(0, changed.t - since) : null;
}
"""


def dropdown_latencies(page, info, changes):
    """``changes`` latencies (ms) of choosing another option of a panel's dropdown (the next
    option, then back: a dropdown has few values, so after the first two a cached widget
    answers from its cache), and their phases, as :func:`drag_latencies`."""
    select = page.locator(".widget-dropdown").nth(info["index"]).locator("select").first
    options = select.evaluate("s => Array.from(s.options).map(o => o.value)")
    start = select.evaluate("s => s.value")
    other = options[(options.index(start) + 1) % len(options)]
    helper = bk.Slider.__new__(bk.Slider)          # its figure_hash and settle only
    helper.page, helper.figure, helper.label = page, info["figure"], info["label"]
    out, phases = [], []
    for i in range(changes):
        before = helper.figure_hash()
        t = bk.now(page)
        select.select_option(other if i % 2 == 0 else start)
        latency, phase = _record(page, info["figure"], t, before, _CHANGE_JS)
        out.append(latency)
        phases.append(phase)
        helper.settle(t)
    return out, phases


def measure(names=None, drags=None, dpr=None, every=None, walk=None):
    """{(notebook, figure index, slider label): (latencies, phases)} (see drag_latencies) for
    the widget notebooks: the first slider of each panel, or with ``every`` each slider and
    dropdown; ``walk`` as in :func:`drag_latencies`."""
    from playwright.sync_api import sync_playwright

    drags = int(os.environ.get("VIBELIB_BENCH_DRAGS", DRAGS)) if drags is None else drags
    dpr = float(os.environ.get("VIBELIB_BENCH_DPR", 1)) if dpr is None else dpr
    every = os.environ.get("VIBELIB_BENCH_EVERY") == "1" if every is None else every
    walk = os.environ.get("VIBELIB_BENCH_WALK") == "1" if walk is None else walk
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
                            if s.figure in seen and not every:
                                continue
                            seen.add(s.figure)
                            results[(stem, s.figure, s.label)] = drag_latencies(
                                page, s, drags, walk)
                        if every:
                            for d in page.evaluate(_DROPDOWNS_JS):
                                results[(stem, d["figure"], d["label"] + " (dropdown)")] = \
                                    dropdown_latencies(page, d, drags)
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


def run(names=None, every=None, walk=None):
    problem = bk.browser_problem()
    if problem is not None:
        print(f"  browser latency not measured: {problem}", file=sys.stderr)
        return []
    rows = []
    for (nb, fig, label), (lat, phases) in measure(names, every=every, walk=walk).items():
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
    args = sys.argv[1:]
    flags = {a for a in args if a.startswith("--")}
    unknown = flags - {"--every", "--walk"}
    if unknown:
        sys.exit(f"unknown option(s) {sorted(unknown)}: --every, --walk")
    chosen = [a if a.endswith(".ipynb") else a + ".ipynb" for a in args if a not in flags]
    missed = 0
    for name, value, unit, target, ok in run(chosen or None, every="--every" in flags or None,
                                             walk="--walk" in flags or None):
        missed += not ok
        print(f"  {name:58s} {value:10.4g} {unit:5s} target {target:10s} "
              f"{'ok' if ok else 'MISSED'}")
    sys.exit(1 if missed else 0)
