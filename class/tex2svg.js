// TeX to SVG on the server, for ./suite voila (class/voila_math.py starts this once per server).
//
// Why: a lecture page of a notebook holds a hundred or more equations. Typeset in the browser,
// they kept the page's main thread busy for 1.4-1.8 s before the widgets could be built (measured
// with a CPU profile, issue 15). Typeset here once, when Voila renders the notebook for its warm
// pool, the page arrives with its equations already drawn.
//
// Protocol: one JSON object per line on stdin, {"tex": "...", "display": true|false}; one per line
// on stdout, {"html": "<mjx-container ...>"} or {"error": "message"}. The output is MathJax's own
// SVG (the same MathJax 3.2.2 as the course site), with the equation's MathML beside it for screen
// readers, and its few style rules inline, so the page needs no MathJax stylesheet or font.
"use strict";

const readline = require("readline");

// Inline styles: MathJax's SVG stylesheet rules that matter for a page without MathJax.
const HIDDEN = "position:absolute;top:0;left:0;clip:rect(1px,1px,1px,1px);padding:1px 0 0 0;" +
  "border:0;display:block;width:auto;overflow:hidden;user-select:none";
const DISPLAY = "display:block;text-align:center;margin:1em 0;position:relative";
const INLINE = "display:inline-block;position:relative";

require("mathjax").init({
  loader: {load: ["input/tex-full", "output/svg", "a11y/assistive-mml"]},
  // The same delimiters and environments as JupyterLab's typesetter, whose place this takes.
  // noundefined off: an unknown macro is an error to report, not red text on a lecture slide.
  tex: {processEscapes: true, processEnvironments: true, packages: {"[-]": ["noundefined"]}},
  svg: {fontCache: "none"},        // every equation stands alone: no shared <defs> to keep
  startup: {typeset: false},
}).then((MathJax) => {
  const adaptor = MathJax.startup.adaptor;
  const convert = (tex, display) => {
    const node = MathJax.tex2svg(tex, {display});
    const error = adaptor.tags(node, "merror")[0] || adaptor.tags(node, "mjx-merror")[0];
    if (error) {
      return {error: adaptor.getAttribute(error, "data-mjx-error") || adaptor.textContent(error)};
    }
    adaptor.setAttribute(node, "style", display ? DISPLAY : INLINE);
    for (const mml of adaptor.tags(node, "mjx-assistive-mml")) adaptor.setAttribute(mml, "style", HIDDEN);
    return {html: adaptor.outerHTML(node)};
  };
  const lines = readline.createInterface({input: process.stdin, terminal: false});
  lines.on("line", (line) => {
    let reply;
    try {
      const request = JSON.parse(line);
      reply = convert(String(request.tex), Boolean(request.display));
    } catch (e) {
      reply = {error: String(e && e.message || e)};
    }
    process.stdout.write(JSON.stringify(reply) + "\n");
  });
  process.stdout.write(JSON.stringify({ready: MathJax.version}) + "\n");
}).catch((e) => {
  process.stderr.write(`tex2svg: MathJax did not start: ${e && e.message || e}\n`);
  process.exit(1);
});
