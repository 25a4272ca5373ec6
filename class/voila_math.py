"""Equations typeset on the server for ``./suite voila`` (issue 15: lecture pages that open at once).

Voila renders a notebook's markdown to HTML on the server and leaves the equations as TeX for
the browser, where JupyterLab's MathJax typesets them all before the page's widgets can be built:
1.4-1.8 s of the page's main thread for notebook 04, measured with a CPU profile. Here the
markdown renderer hands every equation to MathJax on the server instead (``class/tex2svg.js``,
one node process per Voila server, the same MathJax 3.2.2 as the course site), so the page
arrives with its equations drawn as SVG, their MathML beside them for screen readers. With a
warm pool this happens while the pool's kernels are being filled, not while a visitor waits.

Where node or MathJax (``class/node_modules``, installed by ``./suite voila``) is missing, or an
equation does not typeset, that equation is left as TeX and the browser typesets it as before; the
log says why, once.

The notebooks' TeX outputs (``text/latex``: sympy's expressions, IPython's ``Math``) would be
typeset in the browser too; notebook 01 has 18 of them. :func:`output_math` gives each the same
equation typeset here as ``text/html``, which the page's renderers prefer to ``text/latex`` (the
TeX stays in the output, for a reader that wants it).

``c.VoilaExporter.markdown_renderer_class = voila_math.MathRenderer`` and the template filter
``output_math`` (both in ``class/voila.py``, used by ``class/jupyter/voila/templates/vibelib``)
turn it on.
"""

import json
import logging
import pathlib
import re
import shutil
import subprocess
import threading

from voila.exporter import VoilaMarkdownRenderer

HERE = pathlib.Path(__file__).resolve().parent
SCRIPT = HERE / "tex2svg.js"
MATHJAX = HERE / "node_modules" / "mathjax"

log = logging.getLogger("voila.vibelib.math")


class Tex2Svg:
    """One ``node tex2svg.js`` process, started on first use, and a cache of its answers.

    Parameters
    ----------
    node : str or None
        The node executable (default: ``node`` on ``PATH``).
    timeout : float
        Seconds to wait for one equation before giving up on the process (default 20).
    """

    def __init__(self, node=None, timeout=20.0):
        self.node = node or shutil.which("node")
        self.timeout = float(timeout)
        self.cache = {}
        self.errors = {}             # (tex, display) -> MathJax's message, for the equations it refused
        self.failed = None           # why the server cannot typeset, once it is known
        self._lock = threading.Lock()
        self._proc = None

    def _start(self):
        if self.node is None:
            raise OSError("node is not on PATH")
        if not (MATHJAX / "package.json").exists():
            raise OSError(f"MathJax is not installed in {MATHJAX.parent} (./suite voila installs it)")
        proc = subprocess.Popen([self.node, str(SCRIPT)], stdin=subprocess.PIPE,
                                stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                                encoding="utf-8", bufsize=1, cwd=str(HERE))
        ready = self._read(proc)
        if "ready" not in ready:
            proc.kill()
            raise OSError(f"tex2svg.js did not start: {ready}")
        return proc

    def _read(self, proc):
        """One reply line of ``proc``, within the timeout."""
        reply = {}

        def read():
            line = proc.stdout.readline()
            if line:
                reply.update(json.loads(line))
            else:
                reply["error"] = "tex2svg.js ended: " + proc.stderr.read()[-500:]
        reader = threading.Thread(target=read, daemon=True)
        reader.start()
        reader.join(self.timeout)
        if reader.is_alive():
            proc.kill()
            raise OSError(f"tex2svg.js gave no answer in {self.timeout:g} s")
        return reply

    def convert(self, tex, display):
        """The equation as HTML (``<mjx-container>`` with SVG and MathML), or None.

        Parameters
        ----------
        tex : str
            The TeX between the delimiters (``\\omega_n = \\sqrt{k/m}``).
        display : bool
            A display equation (centred block) rather than one within a line.
        """
        key = (tex, bool(display))
        if key in self.cache:
            return self.cache[key]
        with self._lock:
            if self.failed is not None:
                return None
            try:
                if self._proc is None or self._proc.poll() is not None:
                    self._proc = self._start()
                self._proc.stdin.write(json.dumps({"tex": tex, "display": bool(display)}) + "\n")
                self._proc.stdin.flush()
                reply = self._read(self._proc)
            except (OSError, ValueError) as error:
                self.failed = str(error)
                log.warning("equations are typeset in the browser: %s", error)
                return None
        if "error" in reply:
            log.warning("equation left to the browser (%s): %s", reply["error"], tex[:200])
            self.errors[key] = reply["error"]
            html = None
        else:
            html = reply["html"]
        self.cache[key] = html
        return html

    def close(self):
        """End the node process."""
        with self._lock:
            if self._proc is not None and self._proc.poll() is None:
                self._proc.stdin.close()
                self._proc.wait(5)
            self._proc = None


#: The server's one converter (Voila renders every notebook in one process).
TYPESETTER = Tex2Svg()


class MathRenderer(VoilaMarkdownRenderer):
    """Voila's markdown renderer with its equations typeset on the server.

    Parameters
    ----------
    *args, **kwargs
        As for ``voila.exporter.VoilaMarkdownRenderer``.
    """

    def block_math(self, body):
        """``$$ ... $$`` as a display equation."""
        return TYPESETTER.convert(body, True) or super().block_math(body)

    def inline_math(self, body):
        """``$ ... $`` within a line."""
        return TYPESETTER.convert(body, False) or super().inline_math(body)

    def latex_environment(self, name, body):
        """``\\begin{align} ... \\end{align}`` and the like, as a display equation."""
        tex = f"\\begin{{{name}}}{body}\\end{{{name}}}"
        return TYPESETTER.convert(tex, True) or super().latex_environment(name, body)


#: A TeX output as IPython and sympy write it: ``$$...$$`` (display), ``$...$`` (within a
#: line; sympy's ``$\displaystyle ...$``), or a bare ``\begin{...}...\end{...}``.
_TEX_OUTPUT = re.compile(r"\A\s*(?:\$\$(?P<display>.+)\$\$|\$(?P<inline>[^$]+)\$"
                         r"|(?P<env>\\begin\{(?P<name>[^}]+)\}.*\\end\{(?P=name)\}))\s*\Z", re.S)


def output_math(output, typesetter=None):
    """The cell output with its TeX (``text/latex``) also typeset as HTML, when it has no HTML.

    The page renders an output's richest view, and prefers ``text/html`` to ``text/latex``: the
    equation arrives drawn, and the browser has nothing to typeset. An output that already has
    HTML, is not an equation, or does not typeset is returned as it was.

    Parameters
    ----------
    output : dict
        One output of a code cell (nbformat 4).
    typesetter : Tex2Svg, optional
        Default: the server's :data:`TYPESETTER`.

    Returns
    -------
    dict
        ``output`` itself, or a copy with ``data["text/html"]`` added.
    """
    data = output.get("data") if hasattr(output, "get") else None
    if not data or "text/latex" not in data or "text/html" in data:
        return output
    tex = data["text/latex"]
    tex = "".join(tex) if isinstance(tex, list) else tex
    match = _TEX_OUTPUT.match(tex) if isinstance(tex, str) else None
    if match is None:
        return output
    if match["inline"] is not None:
        body, display = match["inline"], False
    else:
        body, display = match["display"] or match["env"], True
    html = (typesetter or TYPESETTER).convert(body.strip(), display)
    if html is None:
        return output
    typeset = dict(output)
    typeset["data"] = dict(data, **{"text/html": html})
    return typeset
