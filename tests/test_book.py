"""Build the whole book as README's `python3 -m lib.tasks book` does, and check the HTML.

The build runs into a temporary folder with a cold execution cache, so every notebook is
executed; any notebook error or Sphinx warning fails it (-W -n --keep-going).
"""

import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from lib.tasks import BUILD_COMMAND, vendor

from conftest import ROOT

pytestmark = pytest.mark.book


@pytest.fixture(scope="module")
def built(tmp_path_factory, artifacts):
    vendor()  # the JavaScript the book serves itself, as `python3 -m lib.tasks book` fetches it
    out = tmp_path_factory.mktemp("book")
    jupyter_book = Path(sys.executable).parent / "jupyter-book"
    result = subprocess.run(
        [jupyter_book, *BUILD_COMMAND, "--path-output", out],
        cwd=ROOT, capture_output=True, text=True, timeout=1800,
    )
    log = result.stdout + result.stderr
    (artifacts / "book-build.log").write_text(log)
    assert result.returncode == 0, log[-4000:]
    yield out / "_build" / "html", log
    shutil.rmtree(out, ignore_errors=True)


def page(html: Path, name: str) -> str:
    return (html / f"{name}.html").read_text()


def test_jupyter_book_is_version_1():
    import jupyter_book

    # Version 2 ignores _config.yml and _toc.yml, builds nothing and still exits 0.
    assert jupyter_book.__version__.startswith("1."), jupyter_book.__version__


def test_build_has_no_warnings(built):
    _, log = built
    warnings = [line for line in log.splitlines()
                if "WARNING" in line and "IPKernelApp" not in line]
    assert not warnings, "\n".join(warnings)
    assert "build succeeded" in log


def test_every_toc_page_is_built(built):
    html, _ = built
    toc = yaml.safe_load((ROOT / "_toc.yml").read_text())
    from test_notebooks import toc_entries

    for entry in toc_entries(toc):
        assert (html / f"{Path(entry).with_suffix('')}.html").is_file(), entry
    assert (html / "index.html").is_file()


def test_statement_shows_both_figures_as_numbered_images(built):
    html, _ = built
    text = page(html, "book/statement")
    figures = re.findall(r'<figure[^>]*id="(fig-[a-z0-9-]+)".*?</figure>', text, re.S)
    assert figures == ["fig-exercise1", "fig-fourbar"]
    images = re.findall(r'<img[^>]*src="\.\./(_images/[^"]+)"', text)
    assert len(images) == 2
    for image in images:
        data = (html / image).read_text()
        assert "<svg" in data and len(data) > 10_000  # a drawing, not an empty canvas
    assert "Fig. 1" in text and "Fig. 2" in text
    assert "&lt;Figure size" not in text  # the text repr would mean the figure did not display
    for points in ("(60 points)", "(40 points)", "<em>15 points.</em>", "<em>20 points.</em>"):
        assert points in text


def test_sympy_output_is_typeset_math_and_equations_are_numbered(built):
    html, _ = built
    text = page(html, "book/notation")
    # sympy's text/latex output, rendered as MathJax display math inside the output areas
    outputs = re.findall(r'<div class="cell_output docutils container">(.*?)</div>\n</div>',
                         text, re.S)
    assert outputs and any('class="math notranslate nohighlight"' in o for o in outputs)
    assert not any("<img" in o for o in outputs)
    for label in ("eq-cross", "eq-twist", "eq-wrench", "eq-spatial-inertia", "eq-newton-euler"):
        assert f'id="equation-{label}"' in text
    assert re.search(r'<a class="reference internal" href="#equation-eq-newton-euler">'
                     r'<span class="std std-ref">\(5\)</span>', text) or \
        'href="#equation-eq-newton-euler"' in text
    assert '<span class="eqno">(5)' in text
    # a cross-page figure reference resolved to its number
    assert "Fig. 1" in text


def test_symbol_tables_render_from_lib(built):
    html, _ = built
    text = page(html, "book/notation")
    assert "<table" in text
    for meaning in ("length of the massless rigid rod", "actuation torque applied to the crank"):
        assert meaning in text


def test_each_notebook_page_offers_its_notebook_for_download(built):
    html, _ = built
    for name in ("statement", "notation"):
        text = page(html, f"book/{name}")
        assert f"_sources/book/{name}.ipynb" in text
        assert (html / "_sources" / "book" / f"{name}.ipynb").is_file()


def test_glossary_terms_are_linkable(built):
    html, _ = built
    text = page(html, "book/glossary")
    assert 'id="term-augmented-Lagrangian"' in text
    assert "增广拉格朗日函数" in text
    assert 'href="#term-augmented-Lagrangian"' in text


def test_build_output_stays_out_of_the_sources(built):
    assert not (ROOT / "book" / "_build").exists()


def test_pages_load_no_script_from_the_network(built):
    html, _ = built
    for path in sorted(html.rglob("*.html")):
        sources = re.findall(r'<script[^>]*\ssrc="([^"]+)"', path.read_text())
        remote = [s for s in sources if re.match(r"(https?:)?//", s)]
        assert not remote, f"{path.relative_to(html)} loads {remote}"
    text = page(html, "book/notation")
    assert '<script defer="defer" src="../_static/mathjax/es5/tex-mml-chtml.js' in text
    if shutil.which("npm") is None:
        pytest.skip("npm is not installed, so the build fell back to loading MathJax from a CDN")
    mathjax = (html / "_static" / "mathjax" / "es5" / "tex-mml-chtml.js").read_text()
    assert "MathJax" in mathjax and len(mathjax) > 500_000  # the real file, not the CDN stub


def test_animation_page_plays_every_frame_and_stays_under_5_mb(built):
    html, _ = built
    path = html / "book" / "fourbar_motion.html"
    text = path.read_text()
    assert len(re.findall(r"frames\[\d+\] = ", text)) == 60
    assert path.stat().st_size < 5_000_000
    assert "../_images/" not in text  # no stray still figure beside the player
