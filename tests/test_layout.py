"""The tree shows the architecture: a library that never needs the course, and a course
whose chapters import the library and the shared kit, never each other."""

import ast
import json
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
PACKAGE = ROOT / "quatedu"
COURSE_SHARED = {"kit", "demo", "exercise", "source_tutorial"}


def module_name(path):
    return ".".join(path.relative_to(ROOT).with_suffix("").parts).removesuffix(".__init__")


def imported_modules(path):
    """The quatedu modules that ``path`` imports, anywhere in its code, as dotted names."""
    tree = ast.parse(path.read_text())
    here = module_name(path).split(".")
    package = here if path.name == "__init__.py" else here[:-1]
    found = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found |= {alias.name for alias in node.names if alias.name.startswith("quatedu")}
        elif isinstance(node, ast.ImportFrom):
            base = package[: len(package) - node.level + 1] if node.level else []
            target = ".".join(base + ([node.module] if node.module else []))
            if not target.startswith("quatedu"):
                continue
            for alias in node.names:
                candidate = f"{target}.{alias.name}"
                found.add(candidate if (ROOT / (candidate.replace(".", "/") + ".py")).exists()
                          or (ROOT / candidate.replace(".", "/")).is_dir() else target)
    return found - {module_name(path)}


MODULES = {module_name(p): imported_modules(p) for p in PACKAGE.rglob("*.py")}


def test_no_import_cycle_inside_quatedu():
    def visit(name, trail):
        if name in trail:
            pytest.fail("import cycle: " + " -> ".join([*trail[trail.index(name):], name]))
        for other in MODULES.get(name, ()):
            if other != "quatedu" and not name.startswith(other + "."):  # a package's own __init__
                visit(other, [*trail, name])

    for name in MODULES:
        visit(name, [])


def test_the_library_never_imports_the_course():
    for name, imports in MODULES.items():
        if not name.startswith("quatedu.course"):
            assert not any(i.startswith("quatedu.course") for i in imports), name


def test_chapter_modules_import_the_library_and_the_kit_never_each_other():
    for name, imports in MODULES.items():
        if name.startswith("quatedu.course.") and name.split(".")[-1] not in COURSE_SHARED:
            course = {i.split(".")[2] for i in imports if i.startswith("quatedu.course.")}
            assert course <= COURSE_SHARED, f"{name} imports {course - COURSE_SHARED}"


def test_import_quatedu_loads_no_plotting_widgets_or_sympy():
    code = "import sys, quatedu; print(sorted(m for m in ('matplotlib', 'ipywidgets', 'sympy', 'scipy') if m in sys.modules))"
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert result.stdout.strip() == "[]"


def chapter_module_of(notebook):
    """The course module a notebook's imports name (``from quatedu.course import X``)."""
    code = "\n".join("".join(c["source"]) for c in json.loads(notebook.read_text())["cells"] if c["cell_type"] == "code")
    return re.findall(r"^from quatedu\.course import (\w+)", code, re.MULTILINE), code


@pytest.mark.parametrize("folder", ["notebooks", "demos"])
def test_each_notebook_imports_the_library_and_its_own_chapter_module_only(folder):
    from quatedu.course import CHAPTERS

    for notebook in sorted((ROOT / folder).glob("*.ipynb")):
        modules, code = chapter_module_of(notebook)
        assert len(modules) == 1, f"{notebook.name} imports {modules}"
        assert modules[0] in CHAPTERS, f"{notebook.name} imports {modules[0]}, which is no chapter"
        # a chapter and its presenter page share one name, and import the chapter's module
        assert CHAPTERS[modules[0]] == notebook.stem, f"{notebook.name} imports {modules[0]}"
        assert not re.search(r"quatedu\.course\.(kit|demo|exercise)|from quatedu\.course\.", code), notebook.name


def test_each_chapter_has_one_name_for_its_notebook_and_presenter_page_and_one_module():
    """quatedu.course's table names each chapter's notebook, presenter page, module and test file;
    every one of them exists, and every notebook, page and chapter module is in it."""
    import quatedu.course

    rows = re.findall(r"^ (\d+) +(\d\d-[\w-]+) +(—|yes) +``(\w+)``$", quatedu.course.__doc__, re.MULTILINE)
    assert [(module, name) for _, name, _, module in rows] == list(quatedu.course.CHAPTERS.items())
    for number, name, page, module in rows:
        assert int(name[:2]) == int(number), name
        assert (ROOT / "notebooks" / f"{name}.ipynb").is_file(), name
        assert (ROOT / "demos" / f"{name}.ipynb").is_file() == (page == "yes"), f"demos/{name}.ipynb"
        assert (PACKAGE / "course" / f"{module}.py").is_file(), module
        assert (ROOT / "tests" / "course" / f"test_{module}.py").is_file(), f"test_{module}.py"
    with_pages = {name for _, name, page, _ in rows if page == "yes"}
    assert {p.stem for p in (ROOT / "notebooks").glob("*.ipynb")} == {name for _, name, _, _ in rows}
    assert {p.stem for p in (ROOT / "demos").glob("*.ipynb")} == with_pages
    course = {p.stem for p in (PACKAGE / "course").glob("*.py") if not p.stem.startswith("_")}
    assert course - COURSE_SHARED == {module for *_, module in rows}


def test_the_readme_module_table_and_the_package_docstring_match_the_tree():
    import quatedu
    import quatedu.course

    readme = (ROOT / "README.md").read_text()
    library = sorted(p.stem for p in PACKAGE.glob("*.py") if not p.stem.startswith("_"))
    course = sorted(p.stem for p in (PACKAGE / "course").glob("*.py") if not p.stem.startswith("_"))
    for name in library:
        assert f"`{name}`" in readme, f"README's module table lacks {name}"
        assert f"``{name}``" in quatedu.__doc__, f"quatedu's docstring lacks {name}"
    for name in course:
        assert f"`{name}`" in readme, f"README's course table lacks {name}"
        assert f"``{name}``" in quatedu.course.__doc__, f"quatedu.course's docstring lacks {name}"
    assert sorted(quatedu.course.CHAPTERS) == sorted(set(course) - COURSE_SHARED)
    assert sorted(quatedu.course.CHAPTERS.values()) == sorted(p.stem for p in (ROOT / "notebooks").glob("*.ipynb"))


def test_every_chapter_opens_with_its_number_title_and_goals():
    for notebook in sorted((ROOT / "notebooks").glob("*.ipynb")):
        first = json.loads(notebook.read_text())["cells"][0]
        text = "".join(first["source"])
        assert first["cell_type"] == "markdown" and text.startswith(f"# {int(notebook.name[:2])}. "), notebook.name
        assert "**After this chapter you can**" in text, notebook.name


def test_each_chapter_links_to_the_next_one():
    chapters = sorted((ROOT / "notebooks").glob("*.ipynb"))
    for chapter, following in zip(chapters, chapters[1:]):
        text = "".join("".join(c["source"]) for c in json.loads(chapter.read_text())["cells"][-3:])
        assert f"]({following.name})" in text, f"{chapter.name} does not end with a link to {following.name}"


def test_every_chapter_says_which_earlier_chapters_it_uses():
    """The opening cell says what the chapter builds on, so nothing is used before it is taught:
    a line ``**This chapter uses** …`` linking only to earlier chapters (or saying none is needed)."""
    for notebook in sorted((ROOT / "notebooks").glob("*.ipynb")):
        text = "".join(json.loads(notebook.read_text())["cells"][0]["source"])
        uses = [line for line in text.splitlines() if line.startswith("**This chapter uses**")]
        assert len(uses) == 1, f"{notebook.name} has no line '**This chapter uses** …' in its opening cell"
        for target in re.findall(r"\]\((\d\d)-[\w-]+\.ipynb", uses[0]):
            assert int(target) < int(notebook.name[:2]), f"{notebook.name} says it uses chapter {target}, which comes later"


def test_every_chapter_test_file_lists_the_answers_its_checkers_must_refuse():
    from quatedu.course import CHAPTERS

    for module in sorted(CHAPTERS):
        source = (ROOT / "tests" / "course" / f"test_{module}.py").read_text()
        assert "refusal_laws(chapter," in source, f"test_{module}.py does not bind refusal_laws to its checkers"
