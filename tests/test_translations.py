"""The Chinese edition: catalogs in step with the English, translations that keep what must
not change, and generated notebooks in step with both (translations/prose.py)."""

import importlib.util
import sys

import nbformat
import polib
import pytest
from servers import ROOT

sys.path.insert(0, str(ROOT / "translations"))
spec = importlib.util.spec_from_file_location("prose", ROOT / "translations" / "prose.py")
prose = importlib.util.module_from_spec(spec)
spec.loader.exec_module(prose)
traditional = sys.modules.get("traditional") or __import__("traditional")

SOURCES = list(prose.sources())
CATALOGUED = "zh_CN"  # zh_TW is made from it
LANGUAGES = [CATALOGUED, *prose.DERIVED]


def entries(source):
    return [entry for entry in polib.pofile(str(prose.catalog_path(CATALOGUED, source)), wrapwidth=0)
            if not entry.obsolete]


@pytest.mark.parametrize("name", prose.STRING_LISTS)
def test_each_string_list_has_a_current_translation(name):
    catalog = polib.pofile(str(prose.HERE / CATALOGUED / f"{name}.po"), wrapwidth=0)
    current = {entry.msgid for entry in catalog if entry.msgstr and not entry.fuzzy and not entry.obsolete}
    assert current == set(prose.string_list(name)), f"{name}: run `make translations` and translate the new strings"


@pytest.mark.parametrize("source", SOURCES, ids=str)
def test_each_catalog_holds_exactly_its_notebooks_paragraphs(source):
    """A paragraph added to, changed in or dropped from the English shows here until `make translations`."""
    expected = {(entry.msgctxt, entry.msgid) for entry in prose.template(source)}
    found = {(entry.msgctxt, entry.msgid) for entry in entries(source)}
    assert found == expected, (
        f"{source}'s catalog is out of step with it (run `make translations`):\n"
        f"  not in the catalog: {sorted(expected - found)[:3]}\n  no longer in the English: {sorted(found - expected)[:3]}")


@pytest.mark.parametrize("source", SOURCES, ids=str)
def test_every_paragraph_has_a_current_translation(source):
    missing = [entry.msgid[:60] for entry in entries(source) if not entry.msgstr or entry.fuzzy]
    assert not missing, f"{source}: {len(missing)} paragraphs untranslated or fuzzy, e.g. {missing[:3]}"


@pytest.mark.parametrize("source", SOURCES, ids=str)
def test_translations_keep_formulas_numbers_link_targets_and_code(source):
    problems = {entry.msgid[:60]: changed for entry in entries(source) if entry.msgstr
                if (changed := prose.changed_in_translation(entry.msgid, entry.msgstr))}
    assert not problems, f"{source}: (in the English only, in the translation only) {problems}"


def test_changed_in_translation_sees_a_dropped_number_an_edited_formula_and_a_moved_link():
    english = "See [chapter 2](02-hamiltons-algebra.ipynb): $q^*$ has 4 parts; `qe.slerp` turns."
    assert prose.changed_in_translation(english, "见[第 2 章](02-hamiltons-algebra.ipynb)：$q^*$ 有 4 个分量；`qe.slerp` 转动。") == {}
    assert set(prose.changed_in_translation(english, "见[第 2 章](02-hamiltons-algebra.ipynb)：$q^*$ 有四个分量；`qe.slerp`。")) == {"number"}
    assert set(prose.changed_in_translation(english, "见[第 2 章](02-hamiltons-algebra.ipynb)：$q^*$ 有 5 个分量；`qe.slerp`。")) == {"number"}
    assert prose.changed_in_translation("In October 1843.", "1843 年 10 月。") == {}  # a number added, none lost
    assert set(prose.changed_in_translation(english, "见[第 2 章](02-hamiltons-algebra.ipynb)：$q^{*}$ 有 4 个分量；`qe.slerp`。")) == {"formula"}
    assert set(prose.changed_in_translation(english, "见[第 2 章](02-algebra.ipynb)：$q^*$ 有 4 个分量；`qe.slerp`。")) == {"link target"}
    assert set(prose.changed_in_translation(english, "见[第 2 章](02-hamiltons-algebra.ipynb)：$q^*$ 有 4 个分量；qe.slerp。")) == {"code"}


def test_blocks_put_back_together_are_the_cell_and_keep_formulas_and_code_whole():
    for source in SOURCES:
        for _, text in prose.cells(source):
            assert "".join(block + separator for block, separator in prose.blocks(text)) == text
    cut = prose.blocks("Intro.\n\n$$\na\n\nb\n$$\n\n```python\nx = 1\n\ny = 2\n```\n\nEnd.")
    assert [block for block, _ in cut] == ["Intro.", "$$\na\n\nb\n$$", "```python\nx = 1\n\ny = 2\n```", "End."]


def _content(notebook):
    return [(cell.cell_type, cell.get("id"), cell.source) for cell in notebook.cells], notebook.metadata


NOTEBOOKS = [source for source in SOURCES if source.suffix == ".ipynb"]
COMMITTED_PAGES = [source for source in SOURCES if str(source) in prose.COMMITTED_MARKDOWN]


def _current(language, source):
    target = prose.target_path(language, source)
    if not target.exists():
        return False
    if source.suffix == ".md":
        return target.read_text(encoding="utf-8") == prose.translated(language, source)
    return _content(nbformat.read(target, as_version=4)) == _content(prose.translated(language, source))


@pytest.mark.parametrize("language", LANGUAGES)
def test_generated_notebooks_and_readme_are_current_with_their_source_and_catalog(language):
    stale = [str(source) for source in [*NOTEBOOKS, *COMMITTED_PAGES] if not _current(language, source)]
    assert not stale, f"out of date in {prose.FOLDERS[language]} (run `make translations`): {stale}"


def test_the_readme_links_its_translations_at_the_top():
    top = (ROOT / "README.md").read_text(encoding="utf-8").split("\n\n")[1]
    for language in LANGUAGES:
        assert f"README.{prose.FOLDERS[language]}.md" in top, language


@pytest.mark.parametrize("language", LANGUAGES)
def test_a_translated_notebooks_code_cells_are_its_sources_byte_for_byte(language):
    for source in NOTEBOOKS:
        english = nbformat.read(ROOT / source, as_version=4).cells
        translated = nbformat.read(prose.target_path(language, source), as_version=4).cells
        assert [(c.cell_type, c.id) for c in translated] == [(c.cell_type, c.id) for c in english], source
        assert [c.source for c in translated if c.cell_type == "code"] == \
            [c.source for c in english if c.cell_type == "code"], source


def test_taiwan_text_uses_the_tutorials_terms_where_opencc_chooses_others():
    assert traditional.to_traditional("四元数的标量部分，向量的点积，归一化，万向节死锁") == "四元數的純量部分，向量的內積，正規化，萬向鎖"
    # a one-character term is left to OpenCC: 模 (the norm) stays inside 模型 and 模拟
    assert traditional.to_traditional("模型与模拟") == "模型與模擬"


def test_taiwan_text_trades_row_and_column_and_fixes_opencc_misreadings():
    # Taiwan reads 列 as a row and 行 as a column: the two terms trade places in one pass, and
    # 平行向量 (parallel vectors) keeps its 行向量
    assert traditional.to_traditional("作用于列向量，而不是行向量；平行向量") == "作用於行向量，而不是列向量；平行向量"
    # where OpenCC's phrase table changes the meaning: half angle, mirror image, derive, local turn
    assert traditional.to_traditional("半角，镜像，推导出，局部转动") == "半角，鏡像，推導出，局部轉動"


def test_a_line_break_inside_a_chinese_paragraph_is_taken_out_and_structure_is_kept():
    text = "先预测。\n你的三个欧拉角\n- 列表项\n| 表 |\n`code` 之后\n下一行"
    assert prose._soft_breaks_joined(text) == "先预测。你的三个欧拉角\n- 列表项\n| 表 |\n`code` 之后下一行"
