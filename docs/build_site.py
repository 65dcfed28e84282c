"""Build the course as a book, readable offline: ``make site`` writes it to site/.

    python docs/build_site.py [OUTPUT]        (default: site/)

The book is made by Jupyter Book 1, on Sphinx. docs/book/ holds its configuration, its table
of contents, the landing page and the part for teachers. For each language of LANGUAGES the
build copies that folder into .site-cache/book/<language>/, beside the chapters and the bundled
front-end packages, and runs the stock ``jupyter-book build`` on it, which executes every
chapter in a fresh kernel. The pages go to OUTPUT/<language>/, and OUTPUT/index.html sends a
reader to the first language. Every page links to the same page in each other language.

Jupyter Book's pages would load MathJax, require.js and the widget renderer from CDNs, the
widget renderer would fetch ipympl's front end from one, and matplotlib's animations link Font
Awesome 4 from one. This script brings those from the npm registry once (cached in
.site-cache/), and the book's configuration points the pages at the copies, so no page needs
the network.
"""

import json
import re
import shutil
import subprocess
import sys
import tarfile
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parent.parent
BOOK = ROOT / "docs" / "book"
CACHE = ROOT / ".site-cache"
#: The languages of the book: its folder under OUTPUT, and its name in the switch on every page.
LANGUAGES = {"en": "English", "zh-CN": "简体中文", "zh-TW": "繁體中文"}
#: Where each language's chapters are (translations/prose.py writes the translated ones).
CHAPTERS = {"en": ROOT / "notebooks", "zh-CN": ROOT / "notebooks" / "zh-CN", "zh-TW": ROOT / "notebooks" / "zh-TW"}
#: Each language's name for gettext and Sphinx.
GETTEXT = {"zh-CN": "zh_CN", "zh-TW": "zh_TW"}
#: The book's own short strings, translated through translations/<language>/docs/book/strings.po.
BOOK_WORDS = ("The course", "Teaching with it", "Search the course…", "chapter",
              "quatedu: quaternions and 3D rotation", "Run it live:",
              "in a clone of the course, then open", "; or", "download this chapter's notebook",
              "(without outputs) and open it in a JupyterLab of your own.")


def _widget_front_ends():
    """The npm versions of the widget front ends, as the installed Python packages want them.

    ipywidgets names the widget renderer (html-manager) it was built for, and ipympl the
    jupyter-matplotlib it needs, so an upgrade of either moves the bundled JavaScript too.
    """
    from ipympl._version import js_semver
    from ipywidgets._version import __html_manager_version__

    return {
        f"@jupyter-widgets/html-manager@{__html_manager_version__}": "html-manager",
        f"jupyter-matplotlib@{js_semver}": "jupyter-matplotlib",  # ipympl's figures (chapter 12)
    }


#: npm package (a version or a semver range), the folder it becomes in the book's _static/
ASSETS = {
    **_widget_front_ends(),
    "requirejs@2.3.8": "requirejs",
    "mathjax@3.2.2": "mathjax",  # Sphinx's pages use MathJax 3
    "font-awesome@4.7.0": "font-awesome",  # the icons of matplotlib's animation controls
}
#: Which tarball in CACHE each package spec resolved to (npm resolves ranges once).
RESOLVED = CACHE / "resolved.json"
#: matplotlib's animations link Font Awesome 4 from a CDN; the pages use the bundled copy.
FONT_AWESOME_CDN = re.compile(r"https://[^\"']*font-awesome[^\"']*/css/font-awesome(\.min)?\.css")
FONT_AWESOME_LOCAL = "_static/font-awesome/css/font-awesome.min.css"
#: The line of the landing page that the chapter table replaces.
CHAPTER_TABLE_MARK = "<!-- the chapter table"


def _resolved():
    return json.loads(RESOLVED.read_text()) if RESOLVED.exists() else {}


def assets_are_cached():
    resolved = _resolved()
    return all(package in resolved and (CACHE / resolved[package]).exists() for package in ASSETS)


def fetch_assets(static):
    """Unpack the front-end packages into ``static``, downloading them once with npm."""
    CACHE.mkdir(exist_ok=True)
    resolved = _resolved()
    npm = shutil.which("npm")
    for package, folder in ASSETS.items():
        if package not in resolved or not (CACHE / resolved[package]).exists():
            if npm is None:
                raise RuntimeError(f"npm is needed once to fetch {package} (apt-get install npm)")
            packed = subprocess.run([npm, "pack", package, "--pack-destination", str(CACHE), "--json"],
                                    check=True, cwd=CACHE, capture_output=True, text=True)
            resolved[package] = json.loads(packed.stdout)[0]["filename"].replace("@", "").replace("/", "-")
            RESOLVED.write_text(json.dumps(resolved, indent=1) + "\n")
        target = static / folder
        if target.exists():
            shutil.rmtree(target)  # a version from an earlier build may differ
        with tarfile.open(CACHE / resolved[package]) as archive:
            archive.extractall(static / ".unpack", filter="data")
        (static / ".unpack" / "package").rename(target)
    shutil.rmtree(static / ".unpack", ignore_errors=True)


def title_of(notebook):
    """A chapter's title, from its opening heading ``# N. Title``."""
    first = "".join(json.loads(notebook.read_text())["cells"][0]["source"]).splitlines()[0]
    return first.lstrip("# ").strip()


def words(language):
    """The book's own strings in ``language``: {English: translation}."""
    if language not in GETTEXT:
        return {word: word for word in BOOK_WORDS}
    return prose().words(GETTEXT[language], BOOK_WORDS, "docs/book/strings")


def prose():
    """translations/prose.py, which translates the book's pages and strings."""
    import importlib.util

    spec = importlib.util.spec_from_file_location("prose", ROOT / "translations" / "prose.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def chapter_table(notebooks, say):
    rows = [f"| {n.name[:2].lstrip('0') or '0'} | [{title_of(n).split('. ', 1)[-1]}]({n.name}) |" for n in notebooks]
    return "\n".join([f"| | {say['chapter']} |", "|---|---|", *rows])


def run_live_cell(notebook, say, folder="notebooks"):
    """The line each chapter's page starts with: how to run it live, and its notebook to download."""
    lab = "make lab" if folder == "notebooks" else f"make lab-zh ZH={Path(folder).name}"
    download = say["download this chapter's notebook"]
    text = (
        "```{container} quatedu-run-live\n"
        f"**{say['Run it live:']}** `{lab}` {say['in a clone of the course, then open']} `{folder}/{notebook.name}`{say['; or']} "
        f"{{download}}`{download} <downloads/{notebook.name}>` "
        f"{say['(without outputs) and open it in a JupyterLab of your own.']}\n"
        "```"
    )
    return {"cell_type": "markdown", "id": "quatedu-run-live", "metadata": {}, "source": text}


def stage(language, target, static, executed=None):
    """The book's sources for ``language`` in ``target``: docs/book, the chapters, the front ends.

    With ``executed`` (the English book's executed chapters, by name), a translated chapter takes
    its outputs from there instead of running again: its code cells are the English ones byte for
    byte (tests/test_translations.py), and the course's own strings are not translated yet, so
    its kernel would print and draw exactly what the English one did.
    """
    if target.exists():
        shutil.rmtree(target)
    shutil.copytree(BOOK, target)
    shutil.copytree(static, target / "vendor")
    say = words(language)
    if language in GETTEXT:
        for page in prose().MARKDOWN:
            if page.startswith("docs/book/"):
                (target / Path(page).relative_to("docs/book")).write_text(
                    prose().translated(GETTEXT[language], Path(page)), encoding="utf-8")
    notebooks = sorted(CHAPTERS[language].glob("*.ipynb"))
    (target / "downloads").mkdir()
    for notebook in notebooks:
        shutil.copy(notebook, target / "downloads" / notebook.name)  # as committed: stripped
        chapter = json.loads(notebook.read_text())
        if executed is not None:
            _take_outputs(chapter, executed[notebook.name])
        chapter["cells"].insert(1, run_live_cell(notebook, say, str(CHAPTERS[language].relative_to(ROOT))))
        (target / notebook.name).write_text(json.dumps(chapter, indent=1, ensure_ascii=False) + "\n")
    shutil.copy(CHAPTERS[language] / "matplotlibrc", target / "matplotlibrc")  # the chapters' figure style
    intro = target / "intro.md"
    intro.write_text("\n".join(chapter_table(notebooks, say) if line.startswith(CHAPTER_TABLE_MARK) else line
                               for line in intro.read_text().splitlines()) + "\n")
    toc = yaml.safe_load((target / "_toc.yml").read_text())
    for part in toc["parts"]:
        part["caption"] = say[part["caption"]]
    (target / "_toc.yml").write_text(yaml.safe_dump(toc, allow_unicode=True, sort_keys=False))
    config = yaml.safe_load((target / "_config.yml").read_text())
    config["title"] = say[config["title"]]
    config["sphinx"]["config"]["language"] = GETTEXT.get(language, language)
    config["sphinx"]["config"]["html_theme_options"]["search_bar_text"] = say["Search the course…"]
    config["sphinx"]["config"]["html_context"] = {"quatedu_languages": list(LANGUAGES.items()), "quatedu_language": language}
    if executed is not None:
        config["execute"]["execute_notebooks"] = "off"  # (the outputs are in the chapters already)
    (target / "_config.yml").write_text(yaml.safe_dump(config, allow_unicode=True, sort_keys=False))


def _take_outputs(chapter, executed):
    """Give a translated chapter's code cells the outputs of the same cells, by id, in the English run."""
    outputs = {cell["id"]: cell for cell in executed["cells"] if cell["cell_type"] == "code"}
    for cell in chapter["cells"]:
        if cell["cell_type"] == "code":
            ran = outputs[cell["id"]]
            assert ran["source"] == cell["source"], f"{cell['id']}: not the English code"
            cell["outputs"], cell["execution_count"] = ran["outputs"], ran["execution_count"]
    chapter["metadata"]["widgets"] = executed["metadata"].get("widgets", chapter["metadata"].get("widgets"))


def build_book(source):
    """Run the stock ``jupyter-book build`` on a staged source; the HTML is in source/_build/html.

    A kernel that does not answer within nbclient's fixed 60 s start-up wait (myst-nb passes no
    longer one) stops the whole build; on a busy machine that is the load, not the book, so the
    build is run once more before it counts as failed.
    """
    jupyter_book = Path(sys.executable).with_name("jupyter-book")
    for attempt in (1, 2):
        result = subprocess.run([str(jupyter_book), "build", str(source), "--builder", "html", "--warningiserror", "--keep-going"],
                                capture_output=True, text=True, check=False)
        if result.returncode == 0:
            return source / "_build" / "html"
        output = result.stdout + result.stderr + _sphinx_traceback(result.stderr)
        if attempt == 1 and "Kernel didn't respond" in output:
            print(f"a kernel did not start within 60 s while building {source} (a busy machine?): building once more", file=sys.stderr)
            continue
        said = [line for line in output.splitlines() if re.search(r"\b(WARNING|ERROR|Error)\b|Error:", line)
                and "IPKernelApp" not in line]  # fmt: skip
        if not said:  # no warning of its own (killed, or crashed): the last words of both streams say where it stopped
            said = [*result.stdout.splitlines()[-10:], "--- stderr:", *result.stderr.splitlines()[-30:]]
        raise RuntimeError(f"jupyter-book build {source} failed (exit status {result.returncode}):\n" + "\n".join(said))


def _sphinx_traceback(stderr):
    """The end of the traceback Sphinx saved for a crash (it names the file in stderr), or ""."""
    found = re.search(r"(/\S*sphinx-err-\S+\.log)", stderr)
    if not found or not Path(found.group(1)).is_file():
        return ""
    return "\n" + "\n".join(Path(found.group(1)).read_text(errors="replace").splitlines()[-5:])


def localise_font_awesome(html):
    """Point matplotlib's animations at the bundled Font Awesome, from each page's own depth."""
    for page in html.rglob("*.html"):
        text = page.read_text()
        if FONT_AWESOME_CDN.search(text):
            up = "../" * (len(page.relative_to(html).parts) - 1)
            page.write_text(FONT_AWESOME_CDN.sub(up + FONT_AWESOME_LOCAL, text))


def build(output=ROOT / "site"):
    """Every language's book in output/<language>/; returns the chapter pages written."""
    output = Path(output)
    output.mkdir(parents=True, exist_ok=True)
    static = CACHE / "static"
    static.mkdir(parents=True, exist_ok=True)
    fetch_assets(static)
    pages = []
    executed = None
    for language in LANGUAGES:  # English first: the translations take its outputs
        source = CACHE / "book" / language
        stage(language, source, static, executed)
        html = build_book(source)
        if executed is None:
            executed = {path.name: json.loads(path.read_text()) for path in (source / "_build" / "jupyter_execute").glob("*.ipynb")}
        localise_font_awesome(html)
        target = output / language
        if target.exists():
            shutil.rmtree(target)
        shutil.copytree(html, target)
        pages += [target / f"{n.stem}.html" for n in sorted(CHAPTERS[language].glob("*.ipynb"))]
    first = next(iter(LANGUAGES))
    (output / "index.html").write_text(
        "<!DOCTYPE html>\n<html><head><meta charset='utf-8'>"
        f"<meta http-equiv='refresh' content='0; url={first}/index.html'><title>quatedu</title></head>\n"
        f"<body><a href='{first}/index.html'>quatedu: quaternions and 3D rotation</a></body></html>\n"
    )
    return pages


if __name__ == "__main__":
    target = Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT / "site"
    for page in build(target):
        print(page.relative_to(target.parent) if target.parent in page.parents else page)
    print(f"open {target / 'index.html'}")
