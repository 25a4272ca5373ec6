"""Build the static course site: ``build/site/`` from the stored, executed notebooks.

``./suite site`` runs this file (after the suite's set-up). It

1. installs MathJax from npm (``site/package.json`` and its lock file) into
   ``build/site-npm/`` with ``npm ci``, once: skipped while the lock file is unchanged;
2. converts every ``notebooks/NN_*.ipynb`` with nbconvert's HTML exporter and the template
   ``site/templates/vibesite`` (it extends JupyterLab's ``lab`` template) from its stored
   outputs -- no kernel runs unless ``--execute`` is given;
3. writes ``index.html`` (the road map), ``site.css`` and the one MathJax file the pages use.

What the pages get that a plain ``jupyter nbconvert --to html`` does not (issue 14):

* live figures (ipywidgets) as the still image stored beside the widget view, with its alt text
  (the ``alt`` of the ``image/png`` output metadata); a widget output without a stored image
  shows a note instead of ``VBox(...)``;
* alt text on every image; matplotlib's JavaScript animations keep playing (their buttons are
  drawn with glyphs by ``vibelib.plotting.animation_html``, not an icon font from a CDN);
* nothing fetched from another site (no require.js, widget embedder, mermaid, MathJax or
  font from a CDN): the pages work offline;
* colours of code, prompts and stored outputs with enough contrast (WCAG AA), landmarks, a skip
  link, ``lang``; links between notebooks rewritten from ``.ipynb`` to ``.html``;
* on every page, how to open that notebook live (JupyterLab, Voila).

Run ``python site/build.py --help`` for the options.
"""

import argparse
import colorsys
import copy
import html
import json
import pathlib
import re
import shutil
import subprocess
import sys
import time

SITE = pathlib.Path(__file__).resolve().parent
REPO = SITE.parent
TEMPLATES = SITE / "templates"
NPM_DIR = REPO / "build" / "site-npm"
MATHJAX_FILE = "tex-svg-full.js"

SITE_TITLE = "Vibrations of a mass-spring-damper chain"
INTRO = ("A course in notebooks on the free and forced vibration of a six-mass "
         "mass-spring-damper chain, built from one student report: Lagrange's equations, natural "
         "frequencies and modes, modal analysis with proportional damping, pulse responses, other "
         "excitation and damping models, the report checked, and the subjects a vibrations "
         "course takes next.")
FOOTER = "The notebooks and vibelib are the suite's; this page needs no network."

WIDGET_VIEW = "application/vnd.jupyter.widget-view+json"
NOTEBOOK_NAME = re.compile(r"^(\d\d)_[A-Za-z0-9_]+\.ipynb$")
# text/plain reprs of widgets (what a reader without a kernel would see instead of a figure)
WIDGET_REPR = re.compile(r"^\s*(VBox|HBox|Box|GridBox|Output|Canvas|interactive|Tab|Accordion)\(")
NBCONVERT_DEFAULT_ALT = "No description has been provided for this image"



# ---------------------------------------------------------------------------------------------
# MathJax from npm
# ---------------------------------------------------------------------------------------------

def install_mathjax(npm_dir=NPM_DIR, quiet=False):
    """``npm ci`` of site/package-lock.json into ``npm_dir``, unless already done; the file path.

    Idempotent: a stamp holds the lock file's text, and nothing runs while it matches and the
    MathJax file is there. node_modules stays under build/ (git-ignored).
    """
    lock = (SITE / "package-lock.json").read_text()
    target = npm_dir / "node_modules" / "mathjax" / "es5" / MATHJAX_FILE
    stamp = npm_dir / ".site-installed"
    if target.is_file() and stamp.is_file() and stamp.read_text() == lock:
        return target
    npm = shutil.which("npm")
    if npm is None:
        sys.exit("site/build.py: npm is needed once to install MathJax (site/package.json); "
                 "install Node.js and npm (apt-get install npm) and run ./suite site again")
    npm_dir.mkdir(parents=True, exist_ok=True)
    for name in ("package.json", "package-lock.json"):
        shutil.copyfile(SITE / name, npm_dir / name)
    if not quiet:
        print(f"site: npm ci (MathJax) in {npm_dir.relative_to(REPO)}", flush=True)
    subprocess.run([npm, "ci", "--no-audit", "--no-fund", "--loglevel=error"], cwd=npm_dir,
                   check=True)
    if not target.is_file():
        sys.exit(f"site/build.py: npm ci did not install {target}")
    stamp.write_text(lock)
    return target


# ---------------------------------------------------------------------------------------------
# The notebooks
# ---------------------------------------------------------------------------------------------

def find_notebooks(directory):
    """The course notebooks of ``directory``, ``NN_name.ipynb``, in reading order."""
    return sorted(p for p in pathlib.Path(directory).glob("*.ipynb") if NOTEBOOK_NAME.match(p.name))


def _source(cell):
    s = cell.get("source", "")
    return s if isinstance(s, str) else "".join(s)


def _text(data):
    return data if isinstance(data, str) else "".join(data)


def notebook_info(nb, path):
    """Number, title, subtitle and objectives (HTML) of a notebook, from its first markdown cell."""
    from nbconvert.filters import markdown2html
    from bs4 import BeautifulSoup

    number = path.name[:2]
    title, subtitle, objectives = path.stem, "", ""
    first = next((c for c in nb.cells if c.cell_type == "markdown"), None)
    if first is not None:
        soup = BeautifulSoup(markdown2html(_source(first)), "html.parser")
        h1 = soup.find(["h1", "h2"])
        if h1 is not None:
            title = h1.get_text(" ", strip=True).rstrip("\u00b6").strip()
            title = re.sub(r"^\d\d\s*[\u00b7.:-]?\s*", "", title)
        for p in soup.find_all("p"):
            em = p.find("em")
            if em is not None and p.get_text(strip=True) == em.get_text(strip=True):
                subtitle = em.get_text(" ", strip=True)
                break
        for lst in soup.find_all(["ul", "ol"]):
            before = lst.find_previous(["p", "h2", "h3"])
            cue = before.get_text(" ", strip=True).lower() if before is not None else ""
            if any(w in cue for w in ("you can", "you will", "learn", "objective")):
                objectives = str(lst)
                break
    return {"number": number, "title": title, "subtitle": subtitle.rstrip("."),
            "objectives": objectives}


def static_outputs(nb, filename, number):
    """Make the notebook readable without a kernel, in place; the number of live figures.

    * a widget view with a stored image keeps the image (and its alt text) and loses the view;
    * a widget view without one becomes a short note (never ``VBox(...)``);
    * the notebook's widget state is dropped (the site embeds no widget manager).
    """
    nb.metadata.pop("widgets", None)
    note = ("<p class=\"site-live-note\"><strong>Live figure.</strong> It needs a running Python "
            "kernel, and no still image of it is stored in this notebook yet. Open the notebook "
            f"live to see it: <code>./suite voila notebooks/{html.escape(filename)}</code>, or "
            "<code>./suite lab</code>.</p>")
    live = 0
    for cell in nb.cells:
        if cell.cell_type != "code":
            continue
        for out in cell.get("outputs", []):
            data = out.get("data")
            if data is None:
                continue
            plain = _text(data.get("text/plain", ""))
            is_widget = WIDGET_VIEW in data or (
                set(data) <= {"text/plain"} and WIDGET_REPR.match(plain))
            if not is_widget:
                continue
            live += 1
            data.pop(WIDGET_VIEW, None)
            if "image/png" in data:
                out.setdefault("metadata", {})["site_live"] = True
            else:
                out["data"] = {"text/html": note}
    return live


def executed(nb, path, timeout):
    """A copy of ``nb`` run top to bottom in ``path``'s folder (the file is not touched)."""
    from nbconvert.preprocessors import ExecutePreprocessor
    nb = copy.deepcopy(nb)
    ExecutePreprocessor(timeout=timeout, kernel_name="python3").preprocess(
        nb, {"metadata": {"path": str(path.parent)}})
    return nb


# ---------------------------------------------------------------------------------------------
# Accessible colours of stored outputs
# ---------------------------------------------------------------------------------------------

def _luminance(rgb):
    def lin(c):
        return c / 12.92 if c <= 0.04045 else ((c + 0.055) / 1.055) ** 2.4
    r, g, b = (lin(c) for c in rgb)
    return 0.2126 * r + 0.7152 * g + 0.0722 * b


def contrast(rgb1, rgb2=(1.0, 1.0, 1.0)):
    """WCAG contrast ratio of two colours (0..1 components)."""
    a, b = sorted((_luminance(rgb1), _luminance(rgb2)), reverse=True)
    return (a + 0.05) / (b + 0.05)


def readable_hex(value, minimum=4.6):
    """``value`` (#rgb or #rrggbb) darkened, same hue, until it reads on white; None if it does."""
    h = value.lstrip("#")
    if len(h) == 3:
        h = "".join(c * 2 for c in h)
    rgb = tuple(int(h[i:i + 2], 16) / 255 for i in (0, 2, 4))
    if contrast(rgb) >= minimum:
        return None
    hue, light, sat = colorsys.rgb_to_hls(*rgb)
    while contrast(rgb) < minimum and light > 0:
        light = max(0.0, light - 0.01)
        # rounded to whole 0..255 steps each time, so the colour written is the one checked
        rgb = tuple(round(c * 255) / 255 for c in colorsys.hls_to_rgb(hue, light, sat))
    return "#" + "".join(f"{round(c * 255):02x}" for c in rgb)


_STYLE_COLOR = re.compile(r"(?<![-\w])(color\s*:\s*)(#[0-9a-fA-F]{6}|#[0-9a-fA-F]{3})\b")


def darken_inline_colours(soup):
    """Inline text colours in stored outputs (e.g. exercise feedback) made AA-readable on white."""
    changed = 0
    for el in soup.select(".jp-OutputArea-output [style], .jp-OutputArea-output[style]"):
        style = el.get("style", "")

        def fix(m):
            nonlocal changed
            new = readable_hex(m.group(2))
            if new is None:
                return m.group(0)
            changed += 1
            return m.group(1) + new
        el["style"] = _STYLE_COLOR.sub(fix, style)
    return changed


# ---------------------------------------------------------------------------------------------
# One page
# ---------------------------------------------------------------------------------------------

def is_external(url):
    return bool(re.match(r"^([a-z][a-z0-9+.-]*:)?//", url.strip(), re.I)) and not url.startswith("data:")


def _animation_alt(output_div):
    """Alt text for an animation: the first sentence of the markdown just before its cell."""
    cell = output_div.find_parent(class_="jp-Cell")
    prev = cell.find_previous_sibling(class_="jp-MarkdownCell") if cell is not None else None
    if prev is not None:
        text = prev.get_text(" ", strip=True).replace("\u00b6", "")
        text = re.sub(r"\$+([^$]*)\$+", r"\1", text)
        text = re.sub(r"[\\{}_^*`]", "", text)
        sentence = re.split(r"(?<=[.!?])\s", text, maxsplit=1)[0].strip()
        if sentence:
            return "Animation: " + sentence
    return "Animation: play it with the buttons below"


def postprocess(page_html, pages_on_site, missing_alt):
    """Rewrite links, drop off-site assets, fix the animation player and output colours."""
    from bs4 import BeautifulSoup
    soup = BeautifulSoup(page_html, "html.parser")
    report = {"dropped": [], "unlinked": []}

    for a in soup.find_all("a", href=True):
        href = a["href"]
        if is_external(href) or href.startswith(("#", "mailto:")):
            continue
        path, _, frag = href.partition("#")
        if path.endswith(".ipynb"):
            name = pathlib.PurePosixPath(path).name
            if name in pages_on_site:
                a["href"] = name[:-len(".ipynb")] + ".html" + ("#" + frag if frag else "")
            else:       # a notebook not written yet: keep the words, say so, no broken link
                span = soup.new_tag("span", attrs={"class": "site-not-yet"})
                span.string = a.get_text() + " (not on the site yet)"
                a.replace_with(span)
                report["unlinked"].append(href)

    for tag, attr in (("link", "href"), ("script", "src"), ("img", "src"), ("iframe", "src"),
                      ("source", "src"), ("video", "src"), ("audio", "src")):
        for el in soup.find_all(tag):
            url = el.get(attr)
            if url and is_external(url):
                report["dropped"].append(url)
                el.decompose()

    for anim in soup.select("div.animation"):
        img = anim.find("img")
        if img is not None and not img.get("alt"):
            img["alt"] = _animation_alt(anim)
        for slider in anim.select("input[type=range]"):
            if not slider.get("aria-label"):
                slider["aria-label"] = "Animation frame"
        for form in anim.find_all("form"):
            if not form.get("aria-label"):
                form["aria-label"] = "When the animation ends"

    for img in soup.find_all("img"):
        alt = img.get("alt")
        if not alt or alt.strip() == NBCONVERT_DEFAULT_ALT:
            img["alt"] = missing_alt

    report["colours"] = darken_inline_colours(soup)
    return str(soup), report


def build_page(exporter, nb, path, info, site, out_dir):
    nb.metadata["title"] = f"{info['number']} · {info['title']} · {SITE_TITLE}"
    resources = {"site": site, "metadata": {"name": path.stem}}
    body, _ = exporter.from_notebook_node(nb, resources=resources)
    missing_alt = site["missing_alt"]
    body, report = postprocess(body, site["pages_on_site"], missing_alt)
    (out_dir / (path.stem + ".html")).write_text(body, encoding="utf-8")
    return report


def make_exporter():
    from nbconvert import HTMLExporter
    exporter = HTMLExporter(template_name="vibesite", extra_template_basedirs=[str(TEMPLATES)],
                            theme="light", embed_images=True, exclude_input_prompt=False)
    return exporter


def build(out_dir, notebooks_dir, execute=False, timeout=600, quiet=False, only=None):
    """Build the site into ``out_dir``; a summary dict (pages, timings, what was changed)."""
    import jinja2
    import nbformat

    start = time.perf_counter()
    mathjax = install_mathjax(quiet=quiet)
    out_dir = pathlib.Path(out_dir)
    if out_dir.exists():
        shutil.rmtree(out_dir)
    (out_dir / "mathjax").mkdir(parents=True)
    shutil.copyfile(mathjax, out_dir / "mathjax" / MATHJAX_FILE)
    shutil.copyfile(SITE / "site.css", out_dir / "site.css")

    paths = find_notebooks(notebooks_dir)
    if only:
        paths = [p for p in paths if any(p.name.startswith(o) for o in only)]
    if not paths:
        sys.exit(f"site/build.py: no NN_name.ipynb notebooks in {notebooks_dir}")
    notebooks = [nbformat.read(p, as_version=4) for p in paths]
    infos = [notebook_info(nb, p) for nb, p in zip(notebooks, paths)]
    pages_on_site = {p.name for p in paths}
    exporter = make_exporter()
    summary = {"pages": [], "out": str(out_dir)}
    for i, (nb, path, info) in enumerate(zip(notebooks, paths, infos)):
        t0 = time.perf_counter()
        if execute:
            nb = executed(nb, path, timeout)
        info["live_count"] = static_outputs(nb, path.name, info["number"])
        info["href"] = path.stem + ".html"

        def link(j):
            if 0 <= j < len(paths):
                return {"href": paths[j].stem + ".html",
                        "title": f"{infos[j]['number']} {infos[j]['title']}"}
            return None
        site = {"root": "", "site_title": SITE_TITLE, "filename": path.name, "footer": FOOTER,
                "prev": link(i - 1), "next": link(i + 1), "live_count": info["live_count"],
                "pages_on_site": pages_on_site,
                "missing_alt": (f"A figure of notebook {info['number']} (no description is "
                                "stored with it yet; the text around it explains it)")}
        report = build_page(exporter, nb, path, info, site, out_dir)
        report.update(page=info["href"], seconds=round(time.perf_counter() - t0, 2),
                      live=info["live_count"])
        summary["pages"].append(report)
        if not quiet:
            extra = ""
            if report["unlinked"]:
                extra += f"; links to notebooks not on the site: {sorted(set(report['unlinked']))}"
            if report["dropped"]:
                extra += f"; off-site assets dropped: {len(report['dropped'])}"
            print(f"site: {info['href']} ({report['seconds']} s, {info['live_count']} live "
                  f"figures{extra})", flush=True)

    env = jinja2.Environment(loader=jinja2.FileSystemLoader(str(TEMPLATES)), autoescape=True)
    for info in infos:
        info["objectives"] = jinja2.utils.markupsafe.Markup(info["objectives"])
    missing = sorted(set(n for r in summary["pages"] for n in r["unlinked"]))
    index = env.get_template("course_index.html.j2").render(
        language="en", site_title=SITE_TITLE, intro=INTRO, footer=FOOTER, pages=infos,
        missing=[m.removesuffix(".ipynb") for m in missing],
        resources={"site": {"root": ""}})
    (out_dir / "index.html").write_text(index, encoding="utf-8")
    summary["seconds"] = round(time.perf_counter() - start, 2)
    if not quiet:
        print(f"site: {len(paths)} notebooks and index.html in {out_dir} "
              f"({summary['seconds']} s); open {out_dir / 'index.html'}", flush=True)
    return summary


def main(argv=None):
    parser = argparse.ArgumentParser(
        prog="./suite site",
        description="Build the static course site (build/site/) from the stored notebooks.")
    parser.add_argument("--out", default=str(REPO / "build" / "site"),
                        help="output folder (default build/site; it is replaced)")
    parser.add_argument("--notebooks", default=str(REPO / "notebooks"),
                        help="folder of the NN_name.ipynb notebooks (default notebooks/)")
    parser.add_argument("--execute", action="store_true",
                        help="run each notebook first (in memory; the files are not changed) "
                             "instead of using its stored outputs")
    parser.add_argument("--timeout", type=float, default=600,
                        help="seconds per cell with --execute (default 600)")
    parser.add_argument("--only", action="append", metavar="NN",
                        help="build only the notebooks whose names start with NN (repeatable)")
    parser.add_argument("--json", action="store_true", help="print a JSON summary at the end")
    parser.add_argument("--quiet", action="store_true")
    args = parser.parse_args(argv)
    summary = build(args.out, args.notebooks, execute=args.execute, timeout=args.timeout,
                    quiet=args.quiet, only=args.only)
    if args.json:
        print(json.dumps(summary, indent=1, default=sorted))
    return 0


if __name__ == "__main__":
    sys.exit(main())
