"""Build the whole book as README's `python3 -m lib.tasks book` does, and check the HTML.

The build runs into a temporary folder with a cold execution cache, so every notebook is
executed; any notebook error or Sphinx warning fails it (-W -n --keep-going).
"""

import contextlib
import functools
import http.server
import os
import re
import shutil
import subprocess
import sys
import threading
from pathlib import Path

import pytest
import yaml

from lib.tasks import BUILD_COMMAND, vendor
from tests.book.test_hosting import book_theme_options, links, page_buttons
from tests.conftest import ROOT

pytestmark = pytest.mark.book
# The build names a repository, so that its buttons are there to check (lib.book.hosting
# takes it from BOOK_REPOSITORY); a build without one is checked below, without a build.
EXAMPLE_REPOSITORY = "example-owner/planar-multibody-book"


@pytest.fixture(scope="module")
def built(tmp_path_factory, artifacts):
    vendor()  # the JavaScript the book serves itself, as `python3 -m lib.tasks book` fetches it
    out = tmp_path_factory.mktemp("book")
    jupyter_book = Path(sys.executable).parent / "jupyter-book"
    result = subprocess.run(
        [jupyter_book, *BUILD_COMMAND, "--path-output", out],
        cwd=ROOT, capture_output=True, text=True, timeout=1800,
        env={**os.environ, "BOOK_REPOSITORY": EXAMPLE_REPOSITORY},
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


def assert_no_warnings(log: str) -> None:
    """The build succeeded without a warning (the kernels' own "running over TCP" notice is
    not one of the build's)."""
    warnings = [line for line in log.splitlines()
                if "WARNING" in line and "IPKernelApp" not in line]
    assert not warnings, "\n".join(warnings)
    assert "build succeeded" in log


def test_build_has_no_warnings(built):
    assert_no_warnings(built[1])


def test_every_toc_page_is_built(built):
    html, _ = built
    toc = yaml.safe_load((ROOT / "_toc.yml").read_text())
    from tests.test_notebooks import toc_entries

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


def test_every_page_links_to_the_same_page_of_the_chinese_edition(built):
    from lib.book.editions import switch_link

    html, _ = built
    for path in sorted(html.rglob("*.html")):
        name = path.relative_to(html).as_posix()
        if name.startswith(("_static/", "_sources/")) or \
                'http-equiv="Refresh"' in path.read_text()[:2000]:
            continue
        assert switch_link(name, "en") in path.read_text(), name


def test_glossary_terms_are_linkable(built):
    html, _ = built
    text = page(html, "book/glossary")
    assert 'id="term-augmented-Lagrangian"' in text
    assert "增广拉格朗日函数" in text
    assert 'href="#term-augmented-Lagrangian"' in text


def test_references_page_lists_the_texts_and_chapters_link_to_it(built):
    """The References page lists the texts issue #14 names, and a chapter's citation is a link
    to its entry there (sphinxcontrib-bibtex; an unknown key fails the build, -W)."""
    html, _ = built
    text = re.sub(r"<[^>]+>", "", page(html, "book/references"))
    for title in ("Classical Mechanics", "Principles of Dynamics", "Modern Robotics",
                  "Rigid Body Dynamics Algorithms", "Learn Multibody Dynamics",
                  "Underactuated Robotics", "Design of Machinery"):
        assert title in text, title
    cited = [name for name in ("approach1", "fourbar_kinematics", "newton_euler")
             if 'href="references.html#id' in page(html, f"book/{name}")]
    assert cited == ["approach1", "fourbar_kinematics", "newton_euler"], cited


def test_grading_page_shows_the_tested_recipe_for_a_new_problem_verbatim(built):
    """The instructor's walkthrough on the page is the text tests/problems/test_example.py
    runs (lib.problems.example, shown by the lib-text directive): every line of it."""
    import html as entities

    from lib.problems import example

    html, _ = built
    text = entities.unescape(re.sub(r"<[^>]+>", "", page(html, "book/assignments/grading")))
    for constant in (example.PROBLEM_FILE, example.BUILD, example.CHECK_CELL, example.GRADE):
        for line in constant.splitlines():
            assert line.strip() in text, line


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
    # no stray still figure beside the player (a figure left open under to_jshtml): the
    # player's cell shows the player and nothing else; the page's other figures are its own
    cells = re.split(r'<div class="cell[^"]*docutils container"', text)
    player = [cell for cell in cells if "_anim_img" in cell]
    assert len(player) == 1 and "../_images/" not in player[0]



def test_live_pages_launch_in_jupyterlab_and_say_the_explorers_run_in_the_page(built):
    html, log = built
    # the repository and branch the build used, as lib.book.hosting logged them
    used = re.search(r"lib\.book\.hosting: buttons point at https://github\.com/(\S+), "
                     r"branch (\S+) \(from BOOK_REPOSITORY\)", log)
    assert used, "the build did not say which repository its buttons point at"
    slug, branch = used.groups()
    assert slug == EXAMPLE_REPOSITORY
    text = page(html, "book/fourbar_motion")
    assert (f'href="https://mybinder.org/v2/gh/{slug}/{branch}?urlpath=lab/tree/'
            'book/fourbar_motion.ipynb"') in text
    assert f'href="https://github.com/{slug}"' in text  # the repository button
    for path in html.rglob("*.html"):  # no button points at a placeholder or elsewhere
        built_page = path.read_text()
        targets = re.findall(r'href="https://(?:mybinder\.org/v2/gh|colab\.research\.google'
                             r'\.com/github)/([\w.-]+/[\w.-]+)/', built_page)
        targets += re.findall(r'href="https://github\.com/([^"]+)"[^>]*'
                              r'class="btn btn-sm btn-source-repository-button"', built_page)
        assert "OWNER" not in built_page and set(targets) <= {slug}, path
    words = re.sub(r"<[^>]+>", "", text)
    assert "needs a live kernel" not in words and "with no kernel" in words
    # the explorers' front end is served by the book itself
    assert (html / "_static" / "anywidget" / "dist" / "index.js").is_file()


def test_a_build_without_a_repository_has_no_repository_or_launch_buttons():
    # what lib.book.hosting makes of this book's _config.yml in an environment that names no
    # repository, drawn by sphinx-book-theme's own button code (no second build)
    options = book_theme_options(None)
    assert "repository_url" not in options and options["launch_buttons"] == {}
    assert page_buttons(options) == [] and links(page_buttons(options)) == {}


def test_the_assignment_page_lists_the_answer_variables_and_runs_its_checks(built):
    html, _ = built
    words = re.sub(r"<[^>]+>", "", page(html, "book/assignments/homework"))
    for part in ("1a", "1b", "1c", "1d", "1e", "2a", "2b"):
        assert f"answer_{part}" in words
        assert f"✗ {part} — 0/" in words  # its check cell ran in the build: no answer yet
    assert "Grading a class" in page(html, "book/assignments/grading")


# --- In a real browser -------------------------------------------------------------------------
# Headless Chromium (Debian's `chromium`; .ci/run installs it) driven by playwright, on the
# built book served from 127.0.0.1 with every other request refused: what a reader sees offline.

@contextlib.contextmanager
def serve(html: Path):
    """A built book over http://127.0.0.1:<port>/ (the URL), as long as the block runs."""

    class Quiet(http.server.SimpleHTTPRequestHandler):
        def log_message(self, *args):
            pass

    server = http.server.ThreadingHTTPServer(
        ("127.0.0.1", 0), functools.partial(Quiet, directory=str(html)))
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    try:
        yield f"http://127.0.0.1:{server.server_port}/"
    finally:
        server.shutdown()


@pytest.fixture(scope="module")
def served(built):
    """The built book over http://127.0.0.1:<port>/."""
    with serve(built[0]) as url:
        yield url


class Visit:
    """One page in a fresh browser tab, with what went wrong while it loaded."""

    def __init__(self, browser, base: str, name: str, width: int = 1400):
        self.page = browser.new_page(viewport={"width": width, "height": 1000})
        self.errors, self.remote, self.missing, self.loaded = [], [], [], []
        self.warnings = []
        self.page.on("console", lambda m: m.type == "error" and self.errors.append(m.text))
        self.page.on("console", lambda m: m.type == "warning" and self.warnings.append(m.text))
        self.page.on("pageerror", lambda e: self.errors.append(str(e)))
        self.page.on("response", lambda r: (self.missing if r.status >= 400 else self.loaded)
                     .append(r.url))

        def local_only(route):
            if route.request.url.startswith(base):
                route.continue_()
            else:
                self.remote.append(route.request.url)
                route.abort()

        self.page.route("**/*", local_only)
        self.page.goto(base + name, wait_until="networkidle")
        self.page.wait_for_timeout(300)  # scripts that run after the load event

    # The one warning the page logs: the widget manager's JSON-schema validator (ajv, in
    # @jupyter-widgets/html-manager 1.0.15) about its own schema of the embedded widget state,
    # before any widget renders. The explorers themselves must log none.
    MANAGER_WARNING = "strict mode: use allowUnionTypes to allow union type keyword"

    def widget_warnings(self) -> list:
        return [w for w in self.warnings if not w.startswith(self.MANAGER_WARNING)]

    def problems(self) -> dict:
        return {k: v for k, v in (("console errors", self.errors), ("remote requests", self.remote),
                                  ("missing files", self.missing)) if v}


def test_four_bar_page_explorer_computes_offline_and_is_lib_animation_plays_no_errors(
        browser, served, artifacts):
    from tests.book.explorers.test_fourbar import View, check_physics_at_random_linkages, lib_tau
    from tests.book.test_javascript import RTOL, _relative

    visit = Visit(browser, served, "book/fourbar_motion.html")
    page = visit.page
    try:
        # The explorer, rendered by anywidget from the embedded widget state, no kernel
        page.wait_for_selector(".pmb-fourbar .pmb-linkage", state="visible", timeout=30_000)
        assert any("/_static/anywidget/dist/index.js" in url for url in visit.loaded)
        view = View(page, ".pmb-fourbar")
        assert view.text("label").startswith("crank-rocker;")
        # the page's own generated code against lib at 200 random linkages, both branches
        check_physics_at_random_linkages(view)
        # dragging a slider changes the figure, and what it shows is lib's
        before, tau_before = view.coupler(), view.shown()["tau"]
        view.drag("h", 3.3)
        shown = view.shown()
        assert view.coupler() != before and shown["tau"] != tau_before
        assert _relative(shown["tau"], lib_tau(shown)["tau"]) <= RTOL
        # an impossible linkage: the message, in place of the figure
        view.drag("g", 9.0)
        assert "cannot be assembled at any crank angle" in view.text("message")
        assert not page.locator(".pmb-fourbar .pmb-figures").is_visible()
        view.drag("g", 3.0)
        assert page.locator(".pmb-fourbar .pmb-linkage").is_visible()
        # MathJax typeset the page's math
        assert page.locator("mjx-container").count() > 0
        # the explorer fits the desktop column: nothing wider than the article, nothing clipped
        assert _fits_its_column(page, ".pmb-fourbar")

        # The static animation: pressing its Play button moves to other frames.
        image = page.locator("img[id^=_anim_img]")
        first = image.get_attribute("src")
        page.locator(".anim-buttons button[title=Play]").click()
        page.wait_for_function(
            "src => document.querySelector('img[id^=_anim_img]').src !== src", arg=first,
            timeout=10_000)
        page.wait_for_timeout(500)
        slider = page.locator("input[id^=_anim_slider]")
        assert int(slider.input_value()) > 0
        page.locator(".anim-buttons button[title=Pause]").click()
        page.locator(".pmb-fourbar").scroll_into_view_if_needed()
        page.screenshot(path=artifacts / "fourbar_motion.png", full_page=True)

        assert not visit.problems(), visit.problems()
        assert visit.widget_warnings() == [], visit.warnings
    finally:
        page.close()


def test_simulation_page_explorer_integrates_offline_and_is_lib(browser, served):
    from tests.book.explorers.test_exercise1 import check_against_lib
    from tests.book.explorers.test_fourbar import View

    visit = Visit(browser, served, "book/simulation.html")
    page = visit.page
    try:
        page.wait_for_selector(".pmb-exercise1 .pmb-plot", state="visible", timeout=30_000)
        view = View(page, ".pmb-exercise1")
        check_against_lib(view)
        before = page.locator("polyline[data-name=approach1-1]").get_attribute("points")
        view.drag("f1x", -4.0)
        check_against_lib(view, {"f1x": -4.0})
        assert page.locator("polyline[data-name=approach1-1]").get_attribute("points") != before
        assert _fits_its_column(page, ".pmb-exercise1")
        assert not visit.problems(), visit.problems()
        assert visit.widget_warnings() == [], visit.warnings
    finally:
        page.close()


def _fits_its_column(page, selector) -> bool:
    """The explorer's box and every element in it end inside the page's article column, and
    no HTML element in it overflows its own box (text clipped or spilling into the next
    control; inside an SVG only the boxes count)."""
    bad = page.evaluate("""selector => {
        const explorer = document.querySelector(selector);
        const column = explorer.closest("article") || document.body;
        const right = column.getBoundingClientRect().right + 0.5;
        return [explorer, ...explorer.querySelectorAll("*")].filter(e =>
            e.getBoundingClientRect().right > right ||
            (!e.ownerSVGElement && e.scrollWidth > e.clientWidth + 1 && e.clientWidth > 0))
          .map(e => e.outerHTML.slice(0, 120));
    }""", selector)
    assert bad == [], bad
    return True


@pytest.mark.parametrize("name", ["book/fourbar_motion.html", "book/simulation.html"])
def test_explorer_pages_need_no_sideways_scrolling_on_a_phone(browser, served, name, artifacts):
    visit = Visit(browser, served, name, width=390)
    page = visit.page
    try:
        page.wait_for_selector(".pmb-explorer svg", state="visible", timeout=30_000)
        page.wait_for_timeout(300)
        width = page.evaluate("document.scrollingElement.scrollWidth")
        assert width <= 390, width
        assert _fits_its_column(page, ".pmb-explorer")
        page.locator(".pmb-explorer").scroll_into_view_if_needed()
        page.screenshot(path=artifacts / f"{name.split('/')[-1][:-5]}-390.png")
    finally:
        page.close()


@pytest.mark.parametrize("name", [
    "index.html", "book/statement.html", "book/notation.html", "book/approach1.html",
    "book/equivalence_ab.html", "book/simulation.html", "book/fourbar_newton_euler.html",
    "book/assignments/homework.html", "book/assignments/grading.html",
])
def test_pages_load_offline_without_console_errors(browser, served, name):
    visit = Visit(browser, served, name)
    try:
        assert not visit.problems(), visit.problems()
    finally:
        visit.page.close()


def _pages(html: Path) -> list[str]:
    """Every page of the book, without the index, the search page and redirects (index.html
    only forwards to the first chapter)."""
    return sorted(p.relative_to(html).as_posix() for p in html.rglob("*.html")
                  if p.parent.name not in ("_static", "_sources") and p.name not in
                  ("genindex.html", "search.html")
                  and 'http-equiv="Refresh"' not in p.read_text()[:2000])


def test_no_displayed_equation_is_wider_than_the_text_column_at_1280_px(browser, served, built):
    from tests.page_checks import DESKTOP, wide_equations

    html, _ = built
    wide = {}
    for name in _pages(html):
        visit = Visit(browser, served, name, width=DESKTOP)
        try:
            if found := wide_equations(visit.page):
                wide[name] = [f"{e['wide']:.0f} px > {e['column']:.0f} px: {e['tex'][:60]}"
                              for e in found]
        finally:
            visit.page.close()
    assert wide == {}, wide


def test_a_too_wide_equation_is_found(browser, served):
    """The check above can fail: a display equation of 40 terms planted in a page is found."""
    from tests.page_checks import DESKTOP, wait_for_math, wide_equations

    visit = Visit(browser, served, "book/approach1.html", width=DESKTOP)
    page = visit.page
    try:
        wait_for_math(page)
        assert wide_equations(page) == []
        page.evaluate("""() => {
            const div = document.createElement("div");
            div.className = "math notranslate nohighlight";
            div.textContent = "\\\\[" + Array.from({length: 40}, (_, k) => "x_{" + k + "}")
                                          .join(" + ") + "\\\\]";
            document.querySelector("article.bd-article section").appendChild(div);
            return MathJax.typesetPromise([div]);
        }""")
        assert len(wide_equations(page)) == 1
    finally:
        page.close()
