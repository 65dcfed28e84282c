"""The course as a book (make site): every chapter has its page, in order, with next and previous,
an offline search, a language switch and a download; no page shows an error or names a CDN."""

import json
import re
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parent.parent
CHAPTERS = sorted(p.stem for p in (ROOT / "notebooks").glob("*.ipynb"))
ERROR_OUTPUT = re.compile(r'class="[^"]*\boutput (stderr|traceback)\b')
EXTERNAL_ASSET = re.compile(r'<(?:script|link)[^>]+(?:src|href)="(https?:)?//', re.IGNORECASE)
CDN = re.compile(r"cdn\.jsdelivr|unpkg\.com|cdnjs\.|bootstrapcdn|googleapis|mathjax\.org|cdn\.plot\.ly|binder", re.IGNORECASE)


LANGUAGES = ("en", "zh-CN", "zh-TW")


def pages(built_site):
    """The books' pages, every language's: not the theme's HTML fragments in _static, nor anything Sphinx copies."""
    found = (p for language in LANGUAGES for p in (built_site / language).rglob("*.html")
             if not p.relative_to(built_site / language).parts[0].startswith("_"))
    return sorted(p for p in found if 'http-equiv="Refresh"' not in p.read_text()[:2000])  # not index.html, a redirect


def text_of(html):
    """A page's words, without its tags: code spans split words into one element each."""
    return re.sub(r"\s+", " ", re.sub(r"<[^>]+>", "", html))


def test_the_table_of_contents_lists_every_chapter_in_order_then_the_teachers_part():
    toc = yaml.safe_load((ROOT / "docs" / "book" / "_toc.yml").read_text())
    course, teaching = toc["parts"]
    assert [c["file"] for c in course["chapters"]] == CHAPTERS
    assert [c["file"] for c in teaching["chapters"]] == ["teaching/index"]


def test_every_chapter_has_a_page_linked_from_the_landing_pages_table(built_site):
    landing = (built_site / "en" / "intro.html").read_text()
    for chapter in CHAPTERS:
        assert (built_site / "en" / f"{chapter}.html").exists(), chapter
        assert f'href="{chapter}.html"' in landing, f"the landing page's table does not link {chapter}"
    assert "en/index.html" in (built_site / "index.html").read_text()  # the site's door opens on the book
    assert (built_site / "en" / "teaching" / "index.html").exists()


def test_each_chapter_links_its_previous_and_next_page(built_site):
    order = ["intro", *CHAPTERS, "teaching/index"]
    for before, chapter, after in zip(order, order[1:], order[2:]):
        page = (built_site / "en" / f"{chapter}.html").read_text()
        previous = re.search(r'<a class="left-prev"\s+href="([^"]+)"', page)
        following = re.search(r'<a class="right-next"\s+href="([^"]+)"', page)
        assert previous and previous.group(1) == f"{before}.html", chapter
        assert following and following.group(1) == f"{after}.html", chapter


def test_the_sidebar_lists_every_chapter_on_every_chapter_page(built_site):
    for chapter in CHAPTERS:
        page = (built_site / "en" / f"{chapter}.html").read_text()
        sidebar = page[page.index("bd-docs-nav") :]
        for other in set(CHAPTERS) - {chapter}:  # the page itself is the current entry, with no link
            assert f'href="{other}.html"' in sidebar, f"{chapter}'s sidebar does not link {other}"


def test_the_search_index_finds_the_chapters_by_their_words(built_site):
    index = (built_site / "en" / "searchindex.js").read_text()
    documents = json.loads(index[index.index("(") + 1 : index.rindex(")")])
    names = documents["docnames"]
    for word, chapter in (("gimbal", "06-gimbal-lock"), ("slerp", "09-interpolation")):
        found = set()
        for where in ("terms", "titleterms"):  # a word in a heading is indexed as a title term
            hits = documents[where].get(word, [])
            found |= set(hits if isinstance(hits, list) else [hits])
        assert names.index(chapter) in found, f"searching '{word}' does not find {chapter}"


def test_no_page_shows_error_output(built_site):
    for page in pages(built_site):
        assert not ERROR_OUTPUT.search(page.read_text()), f"{page.name} has error output"


def test_animations_come_with_their_controls(built_site):
    for chapter in CHAPTERS:
        source = (ROOT / "notebooks" / f"{chapter}.ipynb").read_text()
        if "show_animation" in source:
            page = (built_site / "en" / f"{chapter}.html").read_text()
            assert 'class="anim-controls"' in page and "Next frame" in page, chapter


def test_no_page_loads_from_the_network_or_names_a_cdn(built_site):
    for page in pages(built_site):
        text = page.read_text()
        assert not EXTERNAL_ASSET.search(text), f"{page.name} loads a script or style from the network"
        assert not CDN.search(text), f"{page.name} names a CDN: {CDN.search(text).group(0)}"
    for chapter in CHAPTERS:
        page = (built_site / "en" / f"{chapter}.html").read_text()
        assert "_static/mathjax/es5/tex-chtml.js" in page, f"{chapter} does not use the bundled MathJax"
    for asset in ("requirejs/require.js", "mathjax/es5/tex-chtml.js", "html-manager/dist/embed-amd.js",
                  "font-awesome/css/font-awesome.min.css", "jupyter-matplotlib/dist/index.js", "require-paths.js"):  # fmt: skip
        assert (built_site / "en" / "_static" / asset).exists(), asset


def test_widget_pages_load_the_bundled_renderer(built_site):
    page = (built_site / "en" / "01-complex-numbers-and-2d-rotation.html").read_text()
    assert "application/vnd.jupyter.widget-state+json" in page
    for script in ("_static/requirejs/require.js", "_static/require-paths.js", "_static/html-manager/dist/embed-amd.js"):
        assert f'src="{script}' in page, script


def test_every_page_has_a_language_switch_to_the_same_page(built_site):
    languages = sorted(folder.name for folder in built_site.iterdir() if (folder / "intro.html").exists())
    assert languages == sorted(LANGUAGES)
    for page in pages(built_site):
        language = page.relative_to(built_site).parts[0]
        name = page.relative_to(built_site / language)
        switch = re.search(r'<nav class="quatedu-languages".*?</nav>', page.read_text(), re.DOTALL)
        assert switch, f"{name} has no language switch"
        links = dict(re.findall(r'href="([^"]+)" hreflang="([^"]+)"', switch.group(0)))
        assert sorted(links.values()) == languages, (name, links)
        for link, language in links.items():
            assert (page.parent / link).resolve() == (built_site / language / name).resolve(), (name, link)


def test_each_chapter_says_how_to_run_it_live_and_offers_its_stripped_notebook(built_site):
    for chapter in CHAPTERS:
        page = (built_site / "en" / f"{chapter}.html").read_text()
        assert f"Run it live: make lab in a clone of the course, then open notebooks/{chapter}.ipynb" in text_of(page), chapter
        link = re.search(rf'href="(_downloads/[^"]+/{re.escape(chapter)}\.ipynb)"', page)
        assert link, f"{chapter} has no download link for its notebook"
        downloaded = json.loads((built_site / "en" / link.group(1)).read_text())
        assert downloaded == json.loads((ROOT / "notebooks" / f"{chapter}.ipynb").read_text()), "the download is the committed notebook"


TRANSLATED = {"zh-CN": ("课程", "下载本章的笔记本", "万向节死锁"), "zh-TW": ("課程", "下載本章的筆記本", "萬向鎖")}


def test_each_translated_book_has_every_chapter_in_its_language_with_the_english_figures(built_site):
    for language, (caption, download, gimbal_lock) in TRANSLATED.items():
        landing = (built_site / language / "intro.html").read_text()
        assert caption in landing, f"{language}'s sidebar caption is not translated"
        for chapter in CHAPTERS:
            page = (built_site / language / f"{chapter}.html").read_text()
            english = (built_site / "en" / f"{chapter}.html").read_text()
            assert f'href="{chapter}.html"' in landing, (language, chapter)
            assert download in text_of(page), (language, chapter)
            assert f"make lab-zh ZH={language} in" in text_of(page) or f"make lab-zh ZH={language}" in text_of(page), (language, chapter)
            # the English run's outputs (the code is the same): as many outputs and figures, none missing
            for mark in ('class="cell_output', "<img", "application/vnd.jupyter.widget-view+json"):
                assert page.count(mark) == english.count(mark), (language, chapter, mark)
        assert sum((built_site / language / f"{c}.html").read_text().count("<img") for c in CHAPTERS) >= 20, language  # (24 on 2026-12-22)
        page = (built_site / language / "06-gimbal-lock.html").read_text()
        assert gimbal_lock in text_of(page), f"{language}'s chapter 6 does not say {gimbal_lock}"


def test_the_chinese_search_finds_a_chapter_by_a_chinese_word(built_site):
    index = (built_site / "zh-CN" / "searchindex.js").read_text()
    documents = json.loads(index[index.index("(") + 1 : index.rindex(")")])
    found = set()
    for where in ("terms", "titleterms"):
        hits = documents[where].get("死锁", [])
        found |= set(hits if isinstance(hits, list) else [hits])
    assert documents["docnames"].index("06-gimbal-lock") in found, "searching 死锁 does not find chapter 6"


def satisfies_caret(version, caret_range):
    """npm's ^X.Y.Z (or ^X.Y): the same first non-zero part, and not older."""
    wanted = [int(p) for p in caret_range.lstrip("^").split(".")]
    have = [int(p) for p in version.split("-")[0].split(".")]
    leading = next((n for n, p in enumerate(wanted) if p != 0), len(wanted) - 1)
    return have[: leading + 1] == wanted[: leading + 1] and have[: len(wanted)] >= wanted


def test_the_bundled_widget_javascript_is_what_the_installed_packages_want(built_site):
    from ipympl._version import js_semver
    from ipywidgets._version import __html_manager_version__

    for folder, wanted in (("html-manager", __html_manager_version__), ("jupyter-matplotlib", js_semver)):
        version = json.loads((built_site / "en" / "_static" / folder / "package.json").read_text())["version"]
        assert satisfies_caret(version, wanted), f"{folder} {version} does not satisfy {wanted}"
