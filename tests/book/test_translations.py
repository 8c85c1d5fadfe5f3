"""The Chinese edition's catalogs (lib.book.translations): what a translation must keep, the
counts, and the state of the committed catalogs — every page translated, nothing fuzzy, and
in step with the English pages (the slow test extracts the pages' messages again)."""

import os
import shutil
import sys
from pathlib import Path

import pytest
from babel.messages.catalog import Catalog
from babel.messages.pofile import write_po

from lib.book import translations
from lib.tasks import ROOT

TOC = ROOT / "_toc.yml"


def write_catalog(path: Path, entries, locale="zh_CN") -> Path:
    """A .po file of (English, translation, fuzzy) entries."""
    catalog = Catalog(locale=locale)
    for english, translated, fuzzy in entries:
        catalog.add(english, translated, flags=["fuzzy"] if fuzzy else [])
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "wb") as file:
        write_po(file, catalog, width=0)
    return path


# --- what a translation keeps ---------------------------------------------------------------------
@pytest.mark.parametrize("text, expected", [
    ("plain prose", ()),
    ("$a$ and $$b = c$$", ("$$b = c$$", "$a$")),
    (r"escaped \$5 and $x$", ("$x$",)),
    ("`code` and ``two `ticks` ``", ("`code`", "`two `ticks` `")),
    ("{eq}`eq-a1` {numref}`fig-1` {cite:t}`goldstein2002`",
     ("{cite:t}goldstein2002", "{eq}eq-a1", "{numref}fig-1")),
    ("{doc}`the statement <statement>` and {doc}`approach1`",
     ("{doc}approach1", "{doc}statement")),
    ("{glue:text}`a1-rate:.3f`", ("{glue:text}a1-rate:.3f",)),
    ("[Lynch & Park](https://hades.mech.northwestern.edu/)",
     ("link https://hades.mech.northwestern.edu/",)),
])
def test_markup_finds_what_both_editions_share(text, expected):
    assert translations.markup(text) == expected


@pytest.mark.parametrize("english, translated, problem", [
    ("mass $m_1$", "质量 $m_2$", "math $m_1$ is missing from the translation"),
    ("mass $m_1$", "质量 $m_1$ 和 $h$", "math $h$ is in the translation but not in the English"),
    ("see {eq}`eq-a1`", "见 {eq}`eq-a2`", "reference {eq}eq-a1 is missing from the translation"),
    ("run `check(\"1a\")`", "运行 `check('1a')`",
     "code `check(\"1a\")` is missing from the translation"),
    ("[book](https://a.org/x)", "[书](https://a.org/y)",
     "link https://a.org/x is missing from the translation"),
    ("{doc}`statement`", "{doc}`题目 <notation>`",
     "reference {doc}statement is missing from the translation"),
    ("twice $x$ and $x$", "一次 $x$", "math $x$ is missing from the translation"),
])
def test_a_translation_that_changes_shared_markup_is_named(english, translated, problem):
    assert problem in translations.markup_problems(english, translated)


@pytest.mark.parametrize("english, translated", [
    ("mass $m_1$ and {eq}`eq-a1`", "{eq}`eq-a1` 中质点的质量 $m_1$"),  # reordered
    ("{doc}`the statement <statement>`", "{doc}`作业题目 <statement>`"),  # a title translated
    ("[the book](https://a.org)", "[这本书](https://a.org)"),
])
def test_a_translation_may_reword_and_reorder_around_the_markup(english, translated):
    assert translations.markup_problems(english, translated) == []


@pytest.mark.parametrize("message, alone", [
    ("$m_{1}$", True), (r"$$\ddot q = 0$$", True), ("`lib.fourbar`", True), ("1.5 s", True),
    ("$m_1$, $m_2$", True), ("the mass $m_1$", False), ("kg", False), ("{doc}`statement`", True),
])
def test_only_markup_needs_no_translation(message, alone):
    assert translations.needs_no_translation(message) is alone


# --- counting and checking a catalog --------------------------------------------------------------
def test_statistics_count_fuzzy_and_untranslated_as_not_done(tmp_path):
    path = write_catalog(tmp_path / "page.po", [
        ("One.", "一。", False), ("Two.", "二。", True), ("Three.", "", False),
        ("Four.", "四。", False)])
    counted = translations.statistics(path)
    assert (counted.translated, counted.fuzzy, counted.untranslated, counted.total) == (2, 1, 1, 4)
    assert counted.share == 0.5
    assert "2/4 translated (50.0 %), 1 fuzzy, 1 untranslated" in counted.line()


def test_problems_name_each_message_that_is_not_ready(tmp_path):
    path = write_catalog(tmp_path / "page.po", [
        ("Changed paragraph.", "旧译文。", True), ("New paragraph.", "", False),
        ("Mass $m$.", "质量 $M$。", False), ("Fine $g$.", "很好 $g$。", False)])
    found = translations.problems(path)
    assert len(found) == 4  # fuzzy, untranslated, and the math lost and added
    assert any("fuzzy" in line and "Changed paragraph." in line for line in found)
    assert any("untranslated" in line and "New paragraph." in line for line in found)
    assert any("math $m$ is missing" in line for line in found)


def test_fill_markup_only_translates_formulas_as_themselves_and_nothing_else(tmp_path):
    path = write_catalog(tmp_path / "page.po", [
        ("$m_{1}$", "", False), ("the mass", "", False), ("$h$", "", True)])
    assert translations.fill_markup_only(path) == 1
    strings = {m.id: m.string for m in translations.read_catalog(path) if m.id}
    assert strings == {"$m_{1}$": "$m_{1}$", "the mass": "", "$h$": ""}


def test_the_command_line_fails_on_a_catalog_that_is_not_ready(tmp_path, capsys):
    ready = write_catalog(tmp_path / "ready.po", [("One.", "一。", False)])
    fuzzy = write_catalog(tmp_path / "fuzzy.po", [("Two.", "二。", True)])
    assert translations.main(["--check", str(ready)]) == 0
    assert translations.main(["--check", str(ready), str(fuzzy)]) == 1
    assert "fuzzy (its English changed): 'Two.'" in capsys.readouterr().err


def test_a_changed_english_paragraph_makes_its_translation_fuzzy(tmp_path):
    """sphinx-intl's merge (what `python3 -m lib.tasks translations` runs) of a page whose
    paragraph changed: the old translation is kept, marked fuzzy, and the check fails."""
    locale = tmp_path / "locale"
    write_catalog(locale / "zh_CN" / "LC_MESSAGES" / "page.po", [
        ("The rod is rigid, so particle 2 sits at a fixed distance $h$.",
         "杆是刚性的，因此质点 2 位于固定距离 $h$ 处。", False),
        ("Unchanged.", "不变。", False), ("A paragraph since removed.", "已删除的段落。", False)])
    templates = tmp_path / "gettext"
    template = Catalog()
    template.add("The rod is rigid, so particle 2 sits at the fixed distance $h$.")
    template.add("Unchanged.")
    templates.mkdir()
    with open(templates / "page.pot", "wb") as file:
        write_po(file, template, width=0)
    sphinx_intl = Path(sys.executable).parent / "sphinx-intl"
    assert translations.merge(sphinx_intl, templates, "zh_CN", locale) == 0
    [path] = translations.catalogs("zh_CN", locale)
    counted = translations.statistics(path)
    assert (counted.translated, counted.fuzzy, counted.untranslated) == (1, 1, 0)
    assert any("fuzzy" in line and "The rod is rigid" in line
               for line in translations.problems(path))
    # the removed paragraph is not kept as an obsolete entry (git keeps the history)
    assert "已删除的段落" not in path.read_text()


# --- the committed catalogs -----------------------------------------------------------------------
def toc_pages() -> list[str]:
    import yaml

    toc = yaml.safe_load(TOC.read_text())
    pages = [toc["root"]]
    for part in toc["parts"]:
        pages += [chapter["file"] for chapter in part["chapters"]]
    return pages


def test_every_page_of_the_book_has_a_chinese_catalog():
    have = {path.relative_to(translations.catalog_folder()).with_suffix("").as_posix()
            for path in translations.catalogs()}
    assert have == set(toc_pages())


def test_the_chinese_edition_is_translated_and_nothing_is_fuzzy():
    counts = [translations.statistics(path) for path in translations.catalogs()]
    translated, total = sum(c.translated for c in counts), sum(c.total for c in counts)
    assert total > 1000 and translated / total >= translations.REQUIRED_SHARE
    assert [c.catalog for c in counts if c.fuzzy] == []
    assert [c.catalog for c in counts if c.share < translations.REQUIRED_SHARE] == []


def test_every_translation_keeps_the_math_code_and_references_of_its_english():
    found = [line for path in translations.catalogs() for line in translations.problems(path)
             if "untranslated" not in line]
    assert found == []


def test_the_glossary_terms_are_the_chinese_editions_terms():
    """The glossary page's Chinese words are the ones the translations use (a sample of the
    central terms: each appears in the chapters' catalogs, its rejected alternatives do not)."""
    strings = " ".join(m.string for path in translations.catalogs()
                       for m in translations.read_catalog(path) if m.id)
    for term in ("力旋量", "运动旋量", "拉格朗日乘子", "广义坐标", "运动方程", "四连杆机构"):
        assert term in strings, term
    for rejected in ("扭量", "力螺旋", "拉格朗日系数"):
        assert rejected not in strings, rejected


@pytest.mark.book
def test_the_catalogs_are_in_step_with_the_english_pages(tmp_path):
    """Extract every page's messages as they are now and merge them into a copy of the
    catalogs: a paragraph whose English changed since its translation comes out fuzzy (or a new
    one untranslated), and this test names it. Fix: `python3 -m lib.tasks translations`, then
    translate what it reports."""
    jupyter_book = Path(sys.executable).parent / "jupyter-book"
    output = tmp_path / "gettext"
    # the HTML build's notebook outputs are reused: the messages of a cell's output are English
    environment = {**os.environ, "BOOK_LANGUAGE": "en"}
    assert translations.extract(jupyter_book, output, environment=environment) == 0
    locale = tmp_path / "locale"
    shutil.copytree(translations.LOCALE, locale)
    sphinx_intl = Path(sys.executable).parent / "sphinx-intl"
    assert translations.merge(sphinx_intl, output / "_build" / "gettext", "zh_CN", locale) == 0
    behind = [line for path in translations.catalogs("zh_CN", locale)
              for line in translations.problems(path)]
    assert behind == [], "\n".join(behind)
