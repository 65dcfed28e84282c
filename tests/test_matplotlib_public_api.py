"""The course uses matplotlib (and ipympl) through their public API only (issue #30).

A private attribute (``._name``) of a matplotlib object, or a method of one replaced by
assignment (``canvas.draw = ...``), holds only for the version it was written against:
each release may rename or rework it without a word. These tests read the code of quatedu/,
tests/, benchmarks/, docs/ and the notebooks' code cells, and fail on either.

What is private to matplotlib is read off matplotlib itself: every ``_name`` its classes
have (``dir``), and every ``self._name`` its own source (and mpl_toolkits' and ipympl's)
sets or reads, which covers the attributes an instance gets in ``__init__``. An access is
not matplotlib's when its receiver is ``self`` or ``cls`` in a class of ours that derives
from nothing of matplotlib's, or a name bound by importing a quatedu module, class or
function (a test reading a checker's own ``chapter._reference``).
"""

import ast
import functools
import importlib.util
import inspect
import json
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
READ = ["quatedu", "tests", "benchmarks", "docs"]


def _package_sources(name):
    spec = importlib.util.find_spec(name)
    if spec is None:
        return []
    folders = list(spec.submodule_search_locations or [Path(spec.origin).parent])
    return [path for folder in folders for path in Path(folder).rglob("*.py")]


def _matplotlib_classes():
    import matplotlib

    matplotlib.use("Agg")
    import ipympl.backend_nbagg
    import matplotlib.animation
    import matplotlib.axes
    import matplotlib.backend_bases
    import matplotlib.backends.backend_agg
    import matplotlib.backends.backend_webagg_core
    import matplotlib.cbook
    import matplotlib.collections
    import matplotlib.figure
    import matplotlib.legend
    import matplotlib.lines
    import matplotlib.patches
    import matplotlib.table
    import matplotlib.text
    import matplotlib.transforms
    import mpl_toolkits.mplot3d.art3d
    import mpl_toolkits.mplot3d.axes3d

    modules = [matplotlib.animation, matplotlib.axes, matplotlib.backend_bases, matplotlib.backends.backend_agg,
               matplotlib.backends.backend_webagg_core, matplotlib.cbook, matplotlib.collections, matplotlib.figure,
               matplotlib.legend, matplotlib.lines, matplotlib.patches, matplotlib.table, matplotlib.text,
               matplotlib.transforms, mpl_toolkits.mplot3d.art3d, mpl_toolkits.mplot3d.axes3d, ipympl.backend_nbagg]
    classes = {cls for module in modules for _, cls in inspect.getmembers(module, inspect.isclass)
               if cls.__module__.split(".")[0] in ("matplotlib", "mpl_toolkits", "ipympl")}
    return classes


@functools.cache
def matplotlib_private_names():
    """Every ``_name`` (not a dunder) that matplotlib's, mpl_toolkits' or ipympl's objects have."""
    names = {name for cls in _matplotlib_classes() for name in dir(cls)}
    for package in ("matplotlib", "mpl_toolkits", "ipympl"):
        for path in _package_sources(package):
            names.update(re.findall(r"\bself\.(_\w+)", path.read_text(encoding="utf-8", errors="replace")))
    return {name for name in names if name.startswith("_") and not name.startswith("__")}


@functools.cache
def matplotlib_method_names():
    """The names of the methods of matplotlib's and ipympl's classes (``draw``, ``legend``, ``blit``, ...)."""
    import warnings

    with warnings.catch_warnings():  # (reading every member of ipympl's widgets reads deprecated ones too)
        warnings.simplefilter("ignore", DeprecationWarning)
        return {name for cls in _matplotlib_classes() for name, value in inspect.getmembers(cls)
                if not name.startswith("__") and inspect.isroutine(value)}


def _sources():
    """(where, Python source) for every file read: .py files, and each notebook's code cells."""
    for top in READ:
        for path in sorted((ROOT / top).rglob("*.py")):
            if ".venv" not in path.parts:
                yield path.relative_to(ROOT), path.read_text(encoding="utf-8")
    for path in sorted([*(ROOT / "notebooks").glob("*.ipynb"), *(ROOT / "demos").glob("*.ipynb")]):
        cells = json.loads(path.read_text(encoding="utf-8"))["cells"]
        code = "\n".join("".join(cell["source"]) for cell in cells if cell["cell_type"] == "code")
        code = "\n".join("pass" if line.lstrip().startswith(("%", "!")) else line for line in code.splitlines())
        yield path.relative_to(ROOT), code


def _ours(tree):
    """Names the module binds by importing from quatedu (modules, classes, functions of ours)."""
    ours = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and (node.level > 0 or (node.module or "").startswith("quatedu")):
            ours.update(alias.asname or alias.name for alias in node.names)
        elif isinstance(node, ast.Import):
            ours.update(alias.asname or alias.name.split(".")[0] for alias in node.names if alias.name.startswith("quatedu"))
    return ours


def _own_classes_methods(tree):
    """The functions defined in classes of ours that derive from no matplotlib class: there ``self`` is ours."""
    mpl_bases = {cls.__name__ for cls in _matplotlib_classes()}
    functions = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ClassDef):
            bases = {ast.unparse(base).split(".")[-1] for base in node.bases}
            if not bases & mpl_bases:
                functions.update(id(child) for child in ast.walk(node) if isinstance(child, ast.FunctionDef | ast.AsyncFunctionDef))
    return functions


def findings(where, source):
    """``where:line: what`` for each private matplotlib attribute read and each matplotlib method assigned."""
    tree = ast.parse(source)
    private, methods, ours, own = matplotlib_private_names(), matplotlib_method_names(), _ours(tree), _own_classes_methods(tree)
    found = []

    def visit(node, function):
        if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef):
            function = node
        if isinstance(node, ast.Attribute):
            receiver = node.value.id if isinstance(node.value, ast.Name) else None
            mine = receiver in ours or (receiver in ("self", "cls") and function is not None and id(function) in own)
            if node.attr in private and not mine:
                found.append(f"{where}:{node.lineno}: {ast.unparse(node)} (a private attribute of matplotlib's)")
            if isinstance(node.ctx, ast.Store) and node.attr in methods and receiver != "self":
                found.append(f"{where}:{node.lineno}: {ast.unparse(node)} = ... (replaces a matplotlib method)")
        for child in ast.iter_child_nodes(node):
            visit(child, function)

    visit(tree, None)
    return found


def test_the_names_it_looks_for_include_the_ones_issue_30_removed():
    assert {"_autotitlepos", "_suptitle", "_remove_method", "_loc", "_ncols", "_box_aspect", "_axis3don",
            "_png_is_old", "_id_drag", "_fig", "_func", "_draw_was_started", "_process"} <= matplotlib_private_names()
    assert {"draw", "legend", "draw_idle", "blit"} <= matplotlib_method_names()


def test_the_reader_finds_what_it_is_meant_to_and_leaves_what_is_ours():
    bad = ("from quatedu.course import kit as chapter\n"
           "def f(axes, canvas, animation):\n"
           "    axes._autotitlepos = False\n"
           "    canvas.draw = lambda: None\n"
           "    return animation._fig, chapter._reference\n"
           "class Mine:\n"
           "    def g(self):\n"
           "        return self._fig\n")
    assert [line.split(": ", 1)[0] for line in findings("x.py", bad)] == ["x.py:3", "x.py:4", "x.py:5"]


@pytest.mark.parametrize(("where", "source"), list(_sources()), ids=lambda value: str(value) if isinstance(value, Path) else "")
def test_no_code_reaches_into_matplotlib_private_state(where, source):
    found = findings(where, source)
    assert not found, "matplotlib's private state, which a release may change:\n" + "\n".join(found)
