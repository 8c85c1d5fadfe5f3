"""Build the Chinese edition as README's `python3 -m lib.tasks book --language zh_CN` does, and
check it: no warning, every page in Chinese with the English pages' math, a link on every page to
the English edition, the checker's feedback in Chinese, and — in Chromium — CJK glyphs drawn by
a CJK font (no tofu boxes).

The build runs into a temporary folder with a cold execution cache (every notebook executed,
with BOOK_LANGUAGE=zh_CN, as the command runs them)."""

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from lib.book import editions
from lib.tasks import vendor
from tests.conftest import ROOT
from tests.test_book import Visit, _pages, assert_no_warnings, serve

pytestmark = pytest.mark.book
CJK = re.compile(r"[\u4e00-\u9fff]")


@pytest.fixture(scope="module")
def built(tmp_path_factory, artifacts):
    vendor()
    out = tmp_path_factory.mktemp("book-zh")
    work = out / "edition-zh_CN"
    jupyter_book = Path(sys.executable).parent / "jupyter-book"
    result = subprocess.run(
        [jupyter_book, *editions.build_command("zh_CN", work)],
        cwd=ROOT, capture_output=True, text=True, timeout=1800,
        env={**os.environ, "BOOK_LANGUAGE": "zh_CN"})
    log = result.stdout + result.stderr
    (artifacts / "book-zh-build.log").write_text(log)
    assert result.returncode == 0, log[-4000:]
    html = editions.publish(work, out / "_build" / "html-zh_CN")
    yield html, log
    shutil.rmtree(out, ignore_errors=True)


def text_of(html: str) -> str:
    body = re.sub(r"(?s)<(script|style)\b.*?</\1>", " ", html)
    return re.sub(r"<[^>]+>", " ", body)


def test_the_chinese_build_has_no_warnings(built):
    assert_no_warnings(built[1])


def test_every_page_is_in_chinese_with_its_language_declared(built):
    html, _ = built
    pages = _pages(html)
    assert len(pages) >= 18
    for name in pages:
        page = (html / name).read_text()
        assert '<html lang="zh-CN"' in page or "<html lang='zh-CN'" in page, name
        [title] = re.findall(r"(?s)<h1>(.*?)</h1>", page)[:1]
        assert CJK.search(title), (name, title)
        words = text_of(page)
        assert len(CJK.findall(words)) > 100, name  # prose, not only a translated title


def test_every_page_links_to_the_same_page_of_the_english_edition(built):
    html, _ = built
    for path in sorted(html.rglob("*.html")):
        name = path.relative_to(html).as_posix()
        if name.startswith(("_static/", "_sources/")) or 'http-equiv="Refresh"' in \
                path.read_text()[:2000]:
            continue
        page = path.read_text()
        assert editions.switch_link(name, "zh_CN") in page, name


def test_the_table_of_contents_and_the_theme_speak_chinese(built):
    html, _ = built
    page = (html / "book" / "approach1.html").read_text()
    for caption in ("习题 1", "习题 2", "作业"):
        assert f"<span class=\"caption-text\">{caption}" in page, caption
    assert editions.EDITIONS["zh_CN"].title in page
    assert "显示代码单元" in page and "Show code cell" not in page


def test_math_and_code_are_the_english_pages(built):
    """The math of a translated paragraph is its English's, character for character."""
    html, _ = built
    page = (html / "book" / "approach1.html").read_text()
    assert r"\(q = (x_1, y_1, \theta)\)" in page
    code = '<code class="docutils literal notranslate"><span class="pre">lib.exercise1.approach1'
    assert code in page


def test_the_homework_page_checks_its_answers_in_chinese(built):
    html, _ = built
    page = (html / "book" / "assignments" / "homework.html").read_text()
    outputs = re.findall(r'(?s)<div class="cell_output docutils container">(.*?)</div>\s*</div>',
                         page)
    checks = [text_of(o) for o in outputs if "1a —" in text_of(o) or "1b —" in text_of(o)]
    assert checks, "no check cell's output on the homework page"
    for output in checks:
        assert CJK.search(output) and "points" not in output, output[:300]


# --- in a real browser ----------------------------------------------------------------------------
@pytest.fixture(scope="module")
def served(built):
    with serve(built[0]) as url:
        yield url


def cjk_font_families() -> set[str]:
    """The families fontconfig says can write Chinese."""
    listed = subprocess.run(["fc-list", ":lang=zh", "family"], capture_output=True, text=True)
    return {name.strip() for line in listed.stdout.splitlines() for name in line.split(",")}


def glyphs_by_font(page, selector: str) -> dict[str, int]:
    """How many glyphs of the first ``selector``'s text each platform font drew (Chromium's
    DevTools protocol: the fonts it actually used, after its fallback)."""
    client = page.context.new_cdp_session(page)
    client.send("DOM.enable")
    client.send("CSS.enable")
    root = client.send("DOM.getDocument", {"depth": -1})["root"]["nodeId"]
    node = client.send("DOM.querySelector", {"nodeId": root, "selector": selector})["nodeId"]
    fonts = client.send("CSS.getPlatformFontsForNode", {"nodeId": node})["fonts"]
    client.detach()
    return {font["familyName"]: font["glyphCount"] for font in fonts}


DIRECT_TEXT = """element => Array.from(element.childNodes)
    .filter(node => node.nodeType === Node.TEXT_NODE).map(node => node.textContent).join('')"""


@pytest.mark.parametrize("name, selector", [
    ("index.html", "article p"),  # the preface's prose
    ("book/approach1.html", "article h1"),
    ("book/assignments/homework.html", "div.cell_output pre"),  # the checker's feedback
])
def test_chinese_pages_draw_their_characters_with_a_cjk_font(browser, served, name, selector):
    families = cjk_font_families()
    assert families, "no CJK font installed (Debian: fonts-noto-cjk): Chinese would be tofu"
    visit = Visit(browser, served, name)
    try:
        assert not visit.problems(), visit.problems()
        # the fonts reported are those of the element's own text, not of its children's
        text = visit.page.locator(selector).first.evaluate(DIRECT_TEXT)
        wanted = len(CJK.findall(text))
        assert wanted > 3, text
        used = glyphs_by_font(visit.page, selector)
        drawn = sum(count for family, count in used.items() if family in families)
        # every Chinese character drawn by a font that has it (other glyphs: Latin, digits)
        assert drawn >= wanted, (used, wanted)
    finally:
        visit.page.close()
