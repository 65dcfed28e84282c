"""The course's prose as gettext catalogs: English notebooks in, translated notebooks out.

The English notebooks are the source. Each markdown cell is cut into blocks (paragraphs,
list items, headings, tables, display formulas: whatever blank lines separate, a fenced
code block or a ``$$ … $$`` formula kept whole), and each block that holds words is one
message of a PO file, with the cell's id as its context. A translated notebook is the
English one with each markdown block replaced by its translation; its code cells are the
English ones, byte for byte. Paragraph-sized messages keep a translator's unit small (an
edited sentence makes one paragraph fuzzy, not a whole cell) and whole (a formula or a
link is never cut in two, so it can be checked to come through unchanged).

    python translations/prose.py update zh_CN   # write/refresh translations/zh_CN/*/NN-….po
    python translations/prose.py build zh_CN    # write notebooks/zh-CN/ and demos/zh-CN/
    python translations/prose.py build zh_TW    # the same from zh_CN through OpenCC (traditional.py)

(``make translations`` does all three.) Only zh_CN has catalogs: zh_TW is made from them.

``update`` keeps every translation whose English is unchanged; with GNU gettext's
``msgmerge`` on the PATH, a changed paragraph keeps its old translation marked fuzzy.
"""

import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import nbformat
import polib

sys.path.insert(0, str(Path(__file__).resolve().parent))  # (traditional.py, beside this file)

ROOT = Path(__file__).resolve().parents[1]
HERE = Path(__file__).resolve().parent
#: What is translated: the chapters and the presenter pages (every notebook of these folders) ...
SOURCES = ("notebooks", "demos")
#: ... the README, and the book's own pages (translated when the site is staged, not committed).
MARKDOWN = ("README.md", "docs/book/intro.md", "docs/book/teaching/index.md")
#: Markdown files whose translation is committed beside them (README.zh-CN.md).
COMMITTED_MARKDOWN = ("README.md",)
#: A language's folder name in the course (BCP 47, as Jupyter and the site spell it), by gettext's.
FOLDERS = {"zh_CN": "zh-CN", "zh_TW": "zh-TW"}

_FENCE = re.compile(r"^(```|~~~)")
_MATH = re.compile(r"\$\$.*?\$\$|\$[^$\n]+\$", re.S)


def blocks(markdown):
    """The markdown cut at blank lines, keeping fenced code and $$ formulas whole: [(block, separator)]."""
    lines = markdown.split("\n")
    out, current, fence, math = [], [], False, False
    for line in lines:
        if not fence and not math and line.strip() == "":
            if current:
                out.append(["\n".join(current), "\n\n"])
                current = []
            elif out:
                out[-1][1] += "\n"
            continue
        current.append(line)
        if _FENCE.match(line.strip()):
            fence = not fence
        elif not fence and line.strip().count("$$") % 2 == 1:
            math = not math
    if current:
        out.append(["\n".join(current), ""])
    elif out:
        out[-1][1] = out[-1][1][:-1]  # the text's own ending, kept
    return [tuple(pair) for pair in out]


def has_words(block):
    """Whether a block says anything to translate (not a bare formula, rule, code fence or HTML comment)."""
    if _FENCE.match(block.strip()):
        return False
    return re.search(r"[A-Za-z]{2,}", _MATH.sub("", re.sub(r"<!--.*?-->", "", block, flags=re.S))) is not None


#: What a translation must carry through unchanged: formulas, numbers in digits, link targets, code.
MUST_KEEP = {
    "formula": _MATH,
    "number": re.compile(r"(?<![A-Za-z0-9_.])[0-9]+(?:[.,][0-9]+)*"),  # (after a Chinese character too)
    "link target": re.compile(r"\]\(([^)\s]*)"),
    "code": re.compile(r"`[^`\n]+`"),
}


def changed_in_translation(english, translation):
    """What a translation dropped or altered, as {kind: (in the English only, in the translation only)}.

    Formulas, link targets and code come through exactly, as many times as in the English;
    a number may be added where the language writes one (a month), never dropped or changed.
    """
    from collections import Counter

    problems = {}
    for kind, pattern in MUST_KEEP.items():
        source_text, target_text = english, translation
        if kind != "formula":  # (numbers and code inside a formula are the formula's)
            source_text, target_text = _MATH.sub(" ", english), _MATH.sub(" ", translation)
        ours, theirs = Counter(pattern.findall(source_text)), Counter(pattern.findall(target_text))
        dropped, added = ours - theirs, theirs - ours
        if kind == "number":  # a number may be added (1843 年 10 月 for "October 1843"), not lost or changed
            added = Counter()
        if dropped or added:
            problems[kind] = (sorted(dropped.elements()), sorted(added.elements()))
    return problems


def sources():
    """Every English notebook and page the course translates, as paths relative to the repository."""
    for folder in SOURCES:
        yield from (path.relative_to(ROOT) for path in sorted((ROOT / folder).glob("*.ipynb")))
    yield from map(Path, MARKDOWN)


def cells(source):
    """A source's markdown as (context, text) pairs: a notebook's markdown cells by id, a page whole."""
    if source.suffix == ".md":
        return [(source.stem, (ROOT / source).read_text(encoding="utf-8"))]
    notebook = nbformat.read(ROOT / source, as_version=4)
    return [(cell.id, cell.source) for cell in notebook.cells if cell.cell_type == "markdown"]


def catalog_path(language, source):
    return HERE / language / source.parent / (source.stem + ".po")


#: Lists of short strings with catalogs of their own: {catalog: (the file that holds the list, its name)}.
STRING_LISTS = {"docs/book/strings": ("docs/build_site.py", "BOOK_WORDS")}


def string_list(name):
    """The strings of a STRING_LISTS entry, read from its file without running it."""
    import ast

    path, variable = STRING_LISTS[name]
    for node in ast.parse((ROOT / path).read_text(encoding="utf-8")).body:
        if isinstance(node, ast.Assign) and any(getattr(t, "id", None) == variable for t in node.targets):
            return list(ast.literal_eval(node.value))
    raise LookupError(f"{variable} not found in {path}")


def string_template(name):
    pot = polib.POFile(wrapwidth=0)
    pot.metadata = {"Content-Type": "text/plain; charset=UTF-8", "Content-Transfer-Encoding": "8bit"}
    for text in string_list(name):
        pot.append(polib.POEntry(msgid=text, msgstr="", occurrences=[(STRING_LISTS[name][0], STRING_LISTS[name][1])]))
    return pot


def words(language, strings, name):
    """A list of short strings (a book's captions, say) in ``language``, from the catalog
    translations/<language>/<name>.po, which ``update`` keeps in step with ``strings``."""
    if language in DERIVED:
        base, module = DERIVED[language]
        convert = __import__(module).to_traditional
        return {english: convert(text) for english, text in words(base, strings, name).items()}
    path = HERE / language / f"{name}.po"
    found = {} if not path.exists() else {entry.msgid: entry.msgstr for entry in polib.pofile(str(path))
                                          if entry.msgstr and not entry.fuzzy and not entry.obsolete}
    return {english: found.get(english, english) for english in strings}


def template(source):
    """The PO template of one source: every block with words, its cell's id (a page's name) as context."""
    pot = polib.POFile(wrapwidth=0)
    pot.metadata = {"Content-Type": "text/plain; charset=UTF-8", "Content-Transfer-Encoding": "8bit"}
    seen = set()
    for context, text in cells(source):
        for block, _ in blocks(text):
            if has_words(block) and (context, block) not in seen:
                seen.add((context, block))
                pot.append(polib.POEntry(msgctxt=context, msgid=block, msgstr="",
                                         occurrences=[(str(source), context)]))
    return pot


def update(language):
    """Write or refresh each notebook's catalog from its English (msgmerge's fuzzy matching if present)."""
    catalogs = [(template(source), catalog_path(language, source)) for source in sources()]
    catalogs += [(string_template(name), HERE / language / f"{name}.po") for name in STRING_LISTS]
    for pot, path in catalogs:
        path.parent.mkdir(parents=True, exist_ok=True)
        if not path.exists():
            pot.metadata["Language"] = language
            pot.save(str(path))
        elif shutil.which("msgmerge"):
            with tempfile.NamedTemporaryFile("w", suffix=".pot", delete=False) as file:
                file.write(str(pot))
            subprocess.run(["msgmerge", "--quiet", "--update", "--backup=none", "--no-wrap",
                            "--previous", str(path), file.name], check=True)
            Path(file.name).unlink()
        else:
            po = polib.pofile(str(path), wrapwidth=0)
            po.merge(pot)
            po.save(str(path))


#: Languages made from another's catalogs, and how.
DERIVED = {"zh_TW": ("zh_CN", "traditional")}


def translations(language, source):
    """{(cell id, English block): translation} of the current, non-fuzzy entries."""
    if language in DERIVED:
        base, module = DERIVED[language]
        convert = __import__(module).to_traditional
        return {key: convert(text) for key, text in translations(base, source).items()}
    po = polib.pofile(str(catalog_path(language, source)), wrapwidth=0)
    return {(entry.msgctxt, entry.msgid): _soft_breaks_joined(entry.msgstr) for entry in po
            if entry.msgstr and not entry.fuzzy and not entry.obsolete}


_CJK = "\u3000-\u303f\u3400-\u9fff\uff00-\uffef"
_SOFT_BREAK = re.compile(f"(?<=[{_CJK}])\n(?=[{_CJK}])")


def _soft_breaks_joined(text):
    """A line break between two Chinese characters taken out: Markdown turns a line break inside a
    paragraph into a space, which English needs between words and Chinese does not have (“。 你”).
    A break before a list item, a heading or Latin text stays."""
    return _SOFT_BREAK.sub("", text)


def _translate(text, context, table):
    return "".join(table.get((context, block), block) + separator for block, separator in blocks(text))


def translated(language, source):
    """The notebook with its prose translated (untranslated blocks stay English), code untouched;
    for a markdown page, its translated text."""
    table = translations(language, source)
    if source.suffix == ".md":
        text = _translate((ROOT / source).read_text(encoding="utf-8"), source.stem, table)
        for folder in SOURCES:  # a page's links to chapters and presenter pages go to the translated ones
            text = text.replace(f"]({folder}/", f"]({folder}/{FOLDERS[language]}/")
        return text
    notebook = nbformat.read(ROOT / source, as_version=4)
    for cell in notebook.cells:
        if cell.cell_type == "markdown":
            cell.source = _translate(cell.source, cell.id, table)
    return notebook


def target_path(language, source):
    """Where a translation is committed: a notebook beside its source, in the language's folder;
    README.md as README.zh-CN.md. (None for the book's pages, translated as the site is staged.)"""
    if source.suffix == ".md":
        name = f"{source.stem}.{FOLDERS[language]}.md"
        return ROOT / source.parent / name if str(source) in COMMITTED_MARKDOWN else None
    return ROOT / source.parent / FOLDERS[language] / source.name


def build(language):
    """Write every translated notebook, and the figure style beside them (matplotlib reads it
    from the notebook's folder)."""
    for source in sources():
        target = target_path(language, source)
        if target is None:
            continue
        target.parent.mkdir(parents=True, exist_ok=True)
        if source.suffix == ".md":
            target.write_text(translated(language, source), encoding="utf-8")
        else:
            nbformat.write(translated(language, source), target)
    for folder in SOURCES:
        style = ROOT / folder / "matplotlibrc"
        if style.exists():
            shutil.copyfile(style, ROOT / folder / FOLDERS[language] / "matplotlibrc")


if __name__ == "__main__":
    command, language = sys.argv[1:3]
    {"update": update, "build": build}[command](language)
