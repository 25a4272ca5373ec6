"""The layers of vibelib: imports go down only, and no module reaches into another's privates.

core (numpy, scipy) -> topics (numbers only) -> presentation (matplotlib) -> widgets, exercises.
Checked two ways: statically, every import statement of every module (those inside functions
included) against what its layer may import; and dynamically, importing each numerics and topic
module in a fresh interpreter and looking at what got loaded.
"""

import ast
import json
import pathlib
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1] / "vibelib"

# What each layer may import from vibelib (by subpackage) and which GUI/plotting libraries.
LAYERS = {
    "core": {"vibelib": {"core"}, "gui": False, "sympy": False},
    "topics": {"vibelib": {"core", "topics"}, "gui": False, "sympy": True},
    # presentation draws (matplotlib) and shows (IPython.display), but builds no widgets.
    "presentation": {"vibelib": {"core", "topics", "presentation"}, "gui": "matplotlib",
                     "sympy": True},
    "widgets": {"vibelib": {"core", "topics", "presentation", "widgets"}, "gui": True,
                "sympy": True},
    "exercises": {"vibelib": {"core", "topics", "presentation", "exercises"}, "gui": True,
                  "sympy": True},
}
GUI = ("matplotlib", "ipywidgets", "IPython", "ipympl", "mpl_toolkits", "PIL", "cycler")


def modules():
    return sorted(p for p in ROOT.rglob("*.py") if p.parent != ROOT)


def layer_of(path):
    return path.relative_to(ROOT).parts[0]


def imports(path):
    """(line, absolute module name) of every import in the file, nested ones included."""
    rel = path.relative_to(ROOT.parent).with_suffix("")
    package = list(rel.parts[:-1]) if rel.name != "__init__" else list(rel.parts[:-1])
    out = []
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            out += [(node.lineno, a.name) for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package[:len(package) - node.level + 1]
                mod = ".".join(base + ([node.module] if node.module else []))
                if node.module is None:
                    out += [(node.lineno, f"{mod}.{a.name}") for a in node.names]
                    continue
            else:
                mod = node.module
            out.append((node.lineno, mod))
    return out


def _ids(paths):
    return [str(p.relative_to(ROOT)) for p in paths]


@pytest.mark.parametrize("path", modules(), ids=_ids(modules()))
def test_imports_go_down_only(path):
    rules = LAYERS[layer_of(path)]
    bad = []
    for line, mod in imports(path):
        top = mod.split(".")[0]
        if top == "vibelib":
            parts = mod.split(".")
            sub = parts[1] if len(parts) > 1 else None
            if sub is None or sub not in rules["vibelib"]:
                bad.append(f"line {line}: {mod}")
        elif top in GUI:
            allowed = rules["gui"]
            if allowed is False or (allowed == "matplotlib" and top not in
                                    ("matplotlib", "mpl_toolkits", "cycler", "PIL", "IPython")):
                bad.append(f"line {line}: {mod}")
        elif top == "sympy" and not rules["sympy"]:
            bad.append(f"line {line}: {mod}")
    assert not bad, f"{path.relative_to(ROOT)} imports above its layer: {bad}"


NUMERICS = [p for p in modules() if layer_of(p) in ("core", "topics")]


def test_numerics_and_topics_load_no_gui():
    names = [".".join(p.relative_to(ROOT.parent).with_suffix("").parts).removesuffix(".__init__")
             for p in NUMERICS]
    code = (
        "import importlib, json, sys\n"
        f"names = {names!r}\n"
        "out = {}\n"
        "for name in names:\n"
        "    importlib.import_module(name)\n"
        "out = sorted(m for m in sys.modules if m.split('.')[0] in "
        "('matplotlib', 'ipywidgets', 'IPython', 'ipympl', 'vibelib.presentation', "
        "'vibelib.widgets', 'vibelib.exercises') or m.startswith(('vibelib.presentation', "
        "'vibelib.widgets', 'vibelib.exercises')))\n"
        "print(json.dumps(out))\n")
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True, cwd=ROOT.parent)
    loaded = json.loads(res.stdout.strip().splitlines()[-1])
    assert loaded == [], f"importing core and topics loaded {loaded}"


def test_import_vibelib_is_light():
    code = ("import sys, json, vibelib\n"
            "print(json.dumps(sorted(m for m in ('sympy', 'matplotlib', 'ipywidgets', "
            "'IPython') if m in sys.modules)))\n")
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True, cwd=ROOT.parent)
    assert json.loads(res.stdout.strip().splitlines()[-1]) == []


# Modules allowed to touch matplotlib's and ipympl's private attributes: only this one.
COMPAT = ROOT / "presentation" / "compat.py"


def private_reach_ins(path):
    """Uses of ``x._name`` where x is not self/cls, and imports of another module's _names."""
    tree = ast.parse(path.read_text(), str(path))
    own_classes = {n.name for n in ast.walk(tree) if isinstance(n, ast.ClassDef)}
    found = []
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            for a in node.names:
                if a.name.startswith("_") and not a.name.startswith("__"):
                    found.append(f"line {node.lineno}: imports {node.module}.{a.name}")
            if node.module and any(part.startswith("_") and not part.startswith("__")
                                   for part in node.module.split(".")):
                # A private module of the package itself (exercises._feedback) is one module's
                # own business only if it is imported by its package's siblings.
                if not (node.level == 1 and path.parent.name == "exercises"):
                    found.append(f"line {node.lineno}: imports private module {node.module}")
        elif isinstance(node, ast.Attribute):
            name = node.attr
            if not name.startswith("_") or name.startswith("__"):
                continue
            base = node.value
            if isinstance(base, ast.Name) and base.id in ("self", "cls"):
                continue
            if isinstance(base, ast.Call) and isinstance(base.func, ast.Name) \
                    and base.func.id == "super":
                continue
            if isinstance(base, ast.Name) and base.id in own_classes:
                continue
            found.append(f"line {node.lineno}: .{name}")
    return found


def test_private_reach_ins_only_in_compat():
    bad = {}
    for path in modules() + [ROOT / "__init__.py"]:
        if path == COMPAT:
            continue
        found = private_reach_ins(path)
        # A module may use its own instances' privates (another object of its own class).
        found = [f for f in found if not _own_instance(path, f)]
        if found:
            bad[str(path.relative_to(ROOT))] = found
    assert not bad, f"private names used outside their module: {bad}"


def _own_instance(path, finding):
    # `out._set(...)` on a new object of the same class, inside that class's module: the only
    # allowed form, spelled with the attribute defined in the same file.
    name = finding.rsplit(".", 1)[-1]
    if not finding.split(": ", 1)[1].startswith("."):
        return False
    text = path.read_text()
    return f"def {name}(" in text or f"self.{name} =" in text or f"self.{name}=" in text
