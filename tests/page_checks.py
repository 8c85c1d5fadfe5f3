"""Checks of a rendered book page in a browser, shared by tests/test_book.py and usable alone
while writing a chapter:

    .venv/bin/python -m tests.page_checks _build/html/book/approach1.html [more pages]

prints every displayed equation wider than the text column at 1280 px (the width of a laptop
screen), with its width, the column's and the start of its TeX.
"""

from __future__ import annotations

import sys
from pathlib import Path

DESKTOP = 1280  # px: "no displayed equation wider than the text column at 1280 px" (issue #14)

# For every typeset display equation (MathJax's <mjx-container display="true">, in the page's
# text or in a cell's output): its rendered width, the width of the article column it sits in,
# and whether its box had to scroll. Inline math wraps with the text, so only displays count.
WIDE_EQUATIONS = """() => {
    const column = document.querySelector("article.bd-article") || document.body;
    const style = getComputedStyle(column);
    const width = column.clientWidth - parseFloat(style.paddingLeft)
                  - parseFloat(style.paddingRight);
    return [...document.querySelectorAll('mjx-container[display="true"]')].map(c => {
        const math = c.querySelector("mjx-math") || c;
        const box = c.closest("div.math, .cell_output, .output") || c.parentElement;
        const wide = math.getBoundingClientRect().width;
        const tex = (box.textContent || "").trim().slice(0, 90);
        return {wide, column: width, scrolls: box.scrollWidth > box.clientWidth + 1, tex};
    }).filter(e => e.wide > e.column + 0.5 || e.scrolls);
}"""


def wait_for_math(page) -> None:
    """Until MathJax has typeset the page (its startup promise resolves); a page without math
    loads no MathJax."""
    if not page.evaluate("() => !!document.querySelector('script[src*=mathjax]')"):
        return
    page.wait_for_function("() => window.MathJax && MathJax.startup && MathJax.startup.promise",
                           timeout=30_000)
    page.evaluate("() => MathJax.startup.promise")


def wide_equations(page) -> list[dict]:
    """Displayed equations of a loaded page that do not fit its text column."""
    wait_for_math(page)
    return page.evaluate(WIDE_EQUATIONS)


def main(paths) -> int:
    from playwright.sync_api import sync_playwright

    from tests.conftest import BROWSER_FLAGS, _chromium

    found = 0
    with sync_playwright() as playwright:
        browser = playwright.chromium.launch(executable_path=_chromium(), args=BROWSER_FLAGS)
        for path in paths:
            page = browser.new_page(viewport={"width": DESKTOP, "height": 1000})
            page.goto(Path(path).resolve().as_uri(), wait_until="load")
            for e in wide_equations(page):
                found += 1
                print(f"{path}: {e['wide']:.0f} px in a {e['column']:.0f} px column"
                      f"{' (scrolls)' if e['scrolls'] else ''}: {e['tex']!r}")
            page.close()
        browser.close()
    print(f"{found} displayed equation(s) too wide at {DESKTOP} px")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
