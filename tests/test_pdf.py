"""Build both PDFs as `python3 -m lib.tasks pdf` does (lib.book.pdf), into a temporary folder
with a cold notebook cache, and read them back with poppler's pdfinfo, pdftotext and pdfimages.

Without TeX (no xelatex, latexmk, xindy or make on PATH) the tests skip, naming the Debian
packages to install; with BOOK_REQUIRE_TEX=1 (CI, where .ci/run installed them) they fail
instead. lib.book.pdf's own functions are tested in tests/book/test_pdf.py, without TeX.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import nbformat
import pytest
import yaml

from lib.book import pdf
from tests.conftest import ROOT
from tests.test_notebooks import toc_entries

pytestmark = pytest.mark.book
READERS = ("pdfinfo", "pdftotext", "pdfimages")  # Debian's poppler-utils
# measured: the book 149 pages, the hand-out 4
BOOK_PAGES = range(110, 250)
HANDOUT_PAGES = range(2, 7)


def tex_or_skip() -> None:
    missing = pdf.missing_tools() + [tool for tool in READERS if shutil.which(tool) is None]
    if missing:
        message = pdf.missing_tex_message(missing)
        if os.environ.get("BOOK_REQUIRE_TEX") == "1":
            pytest.fail(f"BOOK_REQUIRE_TEX=1, but {message}")
        pytest.skip(message)


@pytest.fixture(scope="module")
def built(tmp_path_factory, artifacts):
    tex_or_skip()
    out = tmp_path_factory.mktemp("pdf")
    jupyter_book = Path(sys.executable).parent / "jupyter-book"
    try:
        pdf.build_all(jupyter_book, ROOT, out)
    except SystemExit as failed:  # lib.book.pdf ends a failed step with its log's tail
        pytest.fail(str(failed))
    finally:
        for log in out.glob("latex-work/*/*.log"):
            shutil.copyfile(log, artifacts / f"pdf-{log.parent.name}-{log.name}")
    yield out
    shutil.rmtree(out, ignore_errors=True)


def pages(path: Path) -> int:
    info = subprocess.run(["pdfinfo", path], capture_output=True, text=True, check=True).stdout
    return int(re.search(r"^Pages:\s+(\d+)", info, re.M)[1])


def text_of(path: Path) -> str:
    """The PDF's text, its lines joined by single spaces (a title may wrap)."""
    text = subprocess.run(["pdftotext", path, "-"], capture_output=True, text=True,
                          check=True).stdout
    return " ".join(text.split())


def images(path: Path) -> int:
    listing = subprocess.run(["pdfimages", "-list", path], capture_output=True, text=True,
                             check=True).stdout.splitlines()[2:]
    return sum(1 for line in listing if line.split()[2] == "image")


def first_heading(entry: str) -> str:
    """A toc entry's title: its page's first ``# `` heading."""
    notebook = ROOT / f"{entry}.ipynb"
    if notebook.is_file():
        cells = nbformat.read(notebook, as_version=4).cells
        source = "\n".join(c.source for c in cells if c.cell_type == "markdown")
    else:
        source = (ROOT / f"{entry}.md").read_text(encoding="utf-8")
    return next(line[2:].strip() for line in source.splitlines() if line.startswith("# "))


@pytest.fixture(scope="module")
def book_text(built):
    return text_of(pdf.pdf_path("book", built))


@pytest.fixture(scope="module")
def handout_text(built):
    return text_of(pdf.pdf_path("homework", built))


def test_both_pdfs_have_a_sensible_number_of_pages(built):
    assert pages(pdf.pdf_path("book", built)) in BOOK_PAGES
    assert pages(pdf.pdf_path("homework", built)) in HANDOUT_PAGES


def test_every_chapter_and_part_of_the_toc_is_in_the_book(book_text):
    toc = yaml.safe_load((ROOT / "_toc.yml").read_text())
    chapters = [entry for entry in toc_entries(toc) if entry != toc["root"]]
    assert len(chapters) == 17
    missing = [title for title in map(first_heading, chapters) if title not in book_text]
    assert not missing, missing
    for part in toc["parts"]:
        assert part["caption"] in book_text, part["caption"]
    # the root page, the preface, opens the book (sphinx-jupyterbook-latex drops its title)
    assert "This book teaches planar multibody dynamics through a single homework" in book_text


def test_equations_and_figures_are_numbered_and_their_references_resolved(book_text):
    # eq-newton-euler is the fifth equation of chapter 2 (Notation), referred to across pages
    assert "Equation (2.5) is the one both Newton–Euler chapters solve" in book_text
    assert re.search(r"of \(2\.5\), with", book_text)
    assert "Fig. 1.1: The system of exercise 1" in book_text
    assert "Fig. 1.2: The four-bar linkage of exercise 2" in book_text
    assert "Two particles on a massless rigid rod (Fig. 1.1)" in book_text
    assert "??" not in book_text  # LaTeX's mark of an unresolved reference


def test_the_glossary_chinese_is_typeset(built, book_text):
    for term in ("力旋量", "广义坐标", "拉格朗日乘子"):
        assert term in book_text, term
    log = (pdf.latex_folder(pdf.work_folder("book", built)) / "book.log").read_text(
        encoding="utf-8", errors="replace")
    assert "Missing character" not in log  # every glyph had a font: CJK, ✗, ⇔, ᵀ


def test_the_handout_is_the_statement_with_both_figures_and_the_points(built, handout_text):
    assert images(pdf.pdf_path("homework", built)) == 2
    assert "Fig. 1: The system of exercise 1" in handout_text
    assert "Fig. 2: The four-bar linkage of exercise 2" in handout_text
    for points in ("Exercise 1 (60 points)", "Exercise 2 (40 points)", "(d) 15 points",
                   "(a) 20 points"):
        assert points in handout_text, points
    assert "In Fig. 1 the rod angle" in handout_text
    # the statement alone: no code, no other chapter
    assert "exercise1_figure" not in handout_text
    assert first_heading("book/approach1") not in handout_text
    assert "??" not in handout_text
