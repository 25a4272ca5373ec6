"""The static course site (issue 14) in chromium: built into a temporary folder, served from
127.0.0.1, every page opened with the network cut off.

For every page (index.html and one per notebook): no request leaves the site (each request is
recorded; any to another origin is aborted and fails the test), MathJax typesets every formula
without an error, every image has loaded and has alt text (the notebook's own, from the
``image/png`` output metadata; never nbconvert's default), no ``VBox(...)`` shows, every link to
another page of the site works, the page says how to open its notebook live, the animations
play, and axe-core (axe-playwright-python) finds no serious or critical violation.
"""

import functools
import http.server
import importlib.util
import json
import pathlib
import threading
import urllib.parse

import pytest

import browserkit as bk

BUILD_PY = bk.REPO / "site" / "build.py"

pytestmark = pytest.mark.browser


def _load_builder():
    spec = importlib.util.spec_from_file_location("vibelib_site_build", BUILD_PY)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


builder = _load_builder()
NOTEBOOKS = builder.find_notebooks(bk.notebook_dir())
PAGES = ["index.html"] + [p.stem + ".html" for p in NOTEBOOKS]


@pytest.fixture(scope="module")
def site_dir(browser_available, tmp_path_factory):
    out = tmp_path_factory.mktemp("site") / "site"
    builder.build(out, bk.notebook_dir(), quiet=True)
    return out


class _QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


@pytest.fixture(scope="module")
def site_url(site_dir):
    handler = functools.partial(_QuietHandler, directory=str(site_dir))
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    yield f"http://127.0.0.1:{server.server_address[1]}/"
    server.shutdown()
    server.server_close()


def _stored_alts(path):
    """The alt texts of a notebook's image outputs (its output metadata)."""
    nb = json.loads(path.read_text())
    alts = []
    for cell in nb["cells"]:
        for out in cell.get("outputs", []):
            if "image/png" in out.get("data", {}):
                alt = out.get("metadata", {}).get("image/png", {}).get("alt")
                if alt:
                    alts.append(alt)
    return alts


AXE_OPTIONS = {"resultTypes": ["violations"]}


def _open(browser, site_url, name, requests, off_site, errors):
    """The page ``name`` in a fresh context; off-site requests aborted and recorded."""
    context = browser.new_context(viewport=bk.VIEWPORT, service_workers="block")

    def route(r):
        url = r.request.url
        if url.startswith(site_url) or url.startswith(("data:", "blob:", "about:")):
            r.continue_()
        else:
            off_site.append(url)
            r.abort()
    context.route("**/*", route)
    page = context.new_page()
    page.set_default_timeout(60_000)
    page.on("request", lambda req: requests.append(req.url))
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.goto(site_url + name, wait_until="load")
    page.wait_for_function("() => window.MathJax && MathJax.startup && MathJax.startup.promise")
    page.evaluate("() => MathJax.startup.promise")
    return context, page


def _start_axe(page):
    """Start axe-core in the page without waiting (each page is its own renderer process, so
    the pages are checked side by side); :func:`_axe_violations` collects the result."""
    from axe_playwright_python.sync_playwright import Axe
    page.evaluate(Axe().axe_script)
    page.evaluate("(opts) => { window.__siteAxe = axe.run(document, opts); }", AXE_OPTIONS)


def _axe_violations(page):
    return page.evaluate("() => window.__siteAxe.then(r => r.violations.map(v => ({"
                         "id: v.id, impact: v.impact, n: v.nodes.length,"
                         "target: v.nodes[0].target, summary: v.nodes[0].failureSummary})))")


def _check(page, name, site_dir, requests, off_site, errors):
    """Everything but axe, on one open page: a list of problems (empty when all is well)."""
    problems = []
    # Offline: nothing but the site itself (the math font, the player's icons included).
    off_site = off_site + [u for u in requests
                           if not u.startswith((page.url.rsplit("/", 1)[0], "data:", "blob:",
                                                "about:"))]
    if off_site:
        problems.append(f"requests that leave the site: {sorted(set(off_site))[:5]}")
    if errors:
        problems.append(f"uncaught errors in the page: {errors[:3]}")

    # Math: typeset, no TeX error.
    math = page.evaluate("""() => ({
        typeset: document.querySelectorAll('mjx-container').length,
        errors: [...document.querySelectorAll('mjx-merror')].map(e => e.textContent).slice(0, 3),
    })""")
    if math["errors"]:
        problems.append(f"MathJax errors: {math['errors']}")
    stem = name.removesuffix(".html")
    source = next((p for p in NOTEBOOKS if p.stem == stem), None)
    has_math = source is not None and "$" in "".join(
        "".join(c["source"]) for c in json.loads(source.read_text())["cells"]
        if c["cell_type"] == "markdown")
    if has_math and math["typeset"] == 0:
        problems.append("the notebook has math but no formula was typeset")

    # Images: loaded, alt text on every one, the notebook's own alt texts used.
    images = page.evaluate("""() => [...document.images].map(i => ({
        alt: i.getAttribute('alt'), ok: i.complete && i.naturalWidth > 0}))""")
    bad_alt = [i for i in images if not (i["alt"] or "").strip()
               or "No description has been provided" in i["alt"]]
    if bad_alt:
        problems.append(f"{len(bad_alt)} images without alt text")
    if not all(i["ok"] for i in images):
        problems.append(f"{sum(not i['ok'] for i in images)} images did not load")
    if source is not None:
        shown = {i["alt"] for i in images}
        lost = [a for a in _stored_alts(source) if a not in shown]
        if lost:
            problems.append(f"stored alt texts not on the page: {lost[:2]}")

    # No widget placeholder text.
    text = page.inner_text("body")
    for placeholder in ("VBox(", "HBox(", "No description has been provided"):
        if placeholder in text:
            problems.append(f"the page shows {placeholder!r}")

    # Links between pages (and no .ipynb link left).
    hrefs = page.evaluate("() => [...document.querySelectorAll('a[href]')]"
                          ".map(a => a.getAttribute('href'))")
    for href in hrefs:
        path = urllib.parse.urlsplit(href).path
        if href.startswith(("http:", "https:", "#", "mailto:")) or not path:
            continue
        if path.endswith(".ipynb"):
            problems.append(f"a link to a notebook file: {href}")
        elif not (site_dir / path).is_file():
            problems.append(f"a broken link: {href}")
    if name != "index.html":
        if "index.html" not in hrefs:
            problems.append("no link back to the road map")
        if "./suite lab" not in text or f"./suite voila notebooks/{stem}.ipynb" not in text:
            problems.append("the page does not say how to open the notebook live")
    else:
        missing = [p for p in PAGES[1:] if p not in hrefs]
        if missing:
            problems.append(f"the road map does not link {missing}")

    # Animations play (matplotlib's HTML/JS player): Play changes the frame.
    for k in range(page.locator("div.animation").count()):
        anim = page.locator("div.animation").nth(k)
        img = anim.locator("img").first
        anim.scroll_into_view_if_needed()
        before = img.get_attribute("src")
        anim.get_by_role("button", name="Play", exact=True).click()
        try:
            page.wait_for_function("([el, src]) => el.src !== src",
                                   arg=[img.element_handle(), before], timeout=10_000)
        except Exception:
            problems.append(f"animation {k + 1} did not play")
        anim.get_by_role("button", name="Pause", exact=True).click()
    return problems


@pytest.fixture(scope="module")
def checked(browser, site_url, site_dir):
    """Every page opened and checked; axe runs in all of them at once. name -> problems."""
    opened, results = {}, {}
    try:
        for name in PAGES:
            requests, off_site, errors = [], [], []
            context, page = _open(browser, site_url, name, requests, off_site, errors)
            opened[name] = (context, page)
            results[name] = _check(page, name, site_dir, requests, off_site, errors)
            page.evaluate("() => window.scrollTo(0, 0)")
            _start_axe(page)
        for name, (context, page) in opened.items():
            for v in _axe_violations(page):
                if v["impact"] in ("serious", "critical"):
                    results[name].append(
                        f"axe {v['impact']} {v['id']} on {v['n']} elements, first "
                        f"{v['target']}: {(v['summary'] or '')[:200]}")
    finally:
        for context, _ in opened.values():
            context.close()
    return results


@pytest.mark.parametrize("page_name", PAGES)
def test_site_page(checked, page_name):
    problems = checked[page_name]
    assert not problems, f"{page_name}:\n  " + "\n  ".join(problems)
