"""How every chapter teaches (issue #14): it opens with learning objectives and ends with a
summary, stays under about 3,000 words, folds the code that only computes or checks (the
mathematics is on the page; a student need not open a cell), keeps each of the worked
solution's mistakes in its own collapsed "Common mistake" box, and cites where its ideas come
from.

Each rule is a function over one notebook that returns what it finds wrong; the tests run it
on every chapter (nothing found) and on a planted notebook (the fault is found), so no rule
passes vacuously.
"""

from __future__ import annotations

import re

import nbformat
import pytest
import yaml

from tests.conftest import ROOT

MAX_WORDS = 3000
# A code cell a reader sees by default must be the method being taught (sympy.physics.mechanics
# written out, a call the chapter is about); it says so with this tag. Every other cell is
# folded (its output shows, its code is one click away) or removed.
FOLDED = {"hide-input", "hide-cell", "remove-input", "remove-cell"}
METHOD = "method"
# The student's own cells of a practice problem (the answer and its check) are shown.
PRACTICE = "practice"
MIN_PRACTICE = 2
BIBLIOGRAPHY = ROOT / "book" / "references.bib"


def chapters() -> list[str]:
    """The chapters of both exercises, in the order of _toc.yml (the homework's statement,
    notation, glossary, references and the assignment pages are reference material)."""
    toc = yaml.safe_load((ROOT / "_toc.yml").read_text())
    return [chapter["file"] for part in toc["parts"] if part["caption"].startswith("Exercise")
            for chapter in part["chapters"]]


def _markdown(nb) -> list[str]:
    return [cell.source for cell in nb.cells if cell.cell_type == "markdown"]


def _admonitions(text: str):
    """(title, classes) of every ``:::{admonition}`` or ```` ```{admonition} ```` in a cell."""
    for match in re.finditer(r"^(:{3,}|`{3,})\{admonition\}\s*(.*)\n((?::\w[^\n]*\n)*)", text,
                             re.MULTILINE):
        options = dict(re.findall(r"^:(\w+):\s*(.*)$", match.group(3), re.MULTILINE))
        yield match.group(2).strip(), set(options.get("class", "").split())


def missing_objectives_or_summary(nb) -> list[str]:
    """The first markdown cell must hold a "Learning objectives" admonition; one of the last two
    markdown cells before the practice problems ("## Practice problems", the chapter's end)
    must be the summary (a "Summary" heading or admonition)."""
    text = _markdown(nb)
    for k, cell in enumerate(text):
        if re.match(r"#+ Practice problems", cell.strip()):
            text = text[:k]
            break
    bad = []
    if not text or not any(title.startswith("Learning objectives")
                           for title, _ in _admonitions(text[0])):
        bad.append("no 'Learning objectives' admonition in the first cell")
    tail = "\n".join(text[-2:])
    if not (re.search(r"^#+ Summary", tail, re.MULTILINE)
            or any(title.startswith("Summary") for title, _ in _admonitions(tail))):
        bad.append("no 'Summary' at the end")
    return bad


def words(nb) -> int:
    """The words a reader reads: markdown, without math, directives' options or link targets."""
    text = "\n".join(_markdown(nb))
    text = re.sub(r"\$\$.*?\$\$|\$[^$\n]*\$", " ", text, flags=re.DOTALL)
    text = re.sub(r"^:\w+:.*$", " ", text, flags=re.MULTILINE)
    text = re.sub(r"\]\([^)]*\)", "]", text)
    return len(re.findall(r"[A-Za-z][A-Za-z'’-]*", text))


def too_long(nb, limit: int = MAX_WORDS) -> list[str]:
    n = words(nb)
    return [f"{n} words (more than {limit}): split the chapter"] if n > limit else []


def unfolded_code(nb) -> list[str]:
    """Code cells shown by default that are not tagged as the method being taught."""
    bad = []
    for number, cell in enumerate(nb.cells):
        tags = set(cell.get("metadata", {}).get("tags", []))
        if cell.cell_type == "code" and cell.source.strip() and \
                not tags & (FOLDED | {METHOD, PRACTICE}):
            first = cell.source.strip().splitlines()[0][:60]
            bad.append(f"cell {number} ({first!r}) is shown: tag it hide-input, or '{METHOD}' "
                       "if the code is what the chapter teaches")
    return bad


def mistakes_not_collapsed(nb) -> list[str]:
    """Every "Common mistake" box is collapsed (class dropdown), one box per mistake (no two
    with the same title), and never a bare paragraph: the argument reads straight through."""
    bad, seen = [], set()
    for text in _markdown(nb):
        for title, classes in _admonitions(text):
            if not title.startswith("Common mistake"):
                continue
            if "dropdown" not in classes:
                bad.append(f"{title!r} is not collapsed (add 'dropdown' to its :class:)")
            if title in seen:
                bad.append(f"{title!r} twice: one box per mistake")
            seen.add(title)
        for line in text.splitlines():
            if re.match(r"\s*\**Common mistake", line):
                bad.append(f"'Common mistake' outside a box: {line.strip()[:60]!r}")
    return bad


def _keys() -> set[str]:
    return set(re.findall(r"^@\w+\{([^,]+),", BIBLIOGRAPHY.read_text(), re.MULTILINE))


def uncited(nb) -> list[str]:
    """A chapter cites at least one reference, and only references the bibliography has."""
    text = "\n".join(_markdown(nb))
    cited = {key.strip() for group in re.findall(r"\{cite(?::\w+)?\}`([^`]*)`", text)
             for key in group.split(",")}
    bad = [] if cited else ["cites no reference ({cite:t}`key` from book/references.bib)"]
    return bad + [f"cites {key!r}, which book/references.bib lacks" for key in
                  sorted(cited - _keys())]


def _practice_keys() -> set[str]:
    from lib.grading import practice

    return set(practice.keys())


def practice_missing(nb, known=None) -> list[str]:
    """The chapter ends with at least two practice problems on systems it has not solved: each
    its statement (from the problem file), the student's check cell (tagged practice) and,
    after it, its solution in a collapsed box ("Solution" admonition, class dropdown)."""
    known = _practice_keys() if known is None else known
    bad, checked, solutions = [], [], 0
    for cell in nb.cells:
        tags = set(cell.get("metadata", {}).get("tags", []))
        if cell.cell_type == "code" and PRACTICE in tags:
            for key in re.findall(r"""\bcheck\(\s*["']([a-z0-9_]+)["']""", cell.source):
                if key not in known:
                    bad.append(f"check({key!r}): no practice problem has that key")
                checked.append(key)
        elif cell.cell_type == "markdown" and checked:
            solutions += sum(1 for title, classes in _admonitions(cell.source)
                             if title.startswith("Solution") and "dropdown" in classes)
    if len(set(checked)) < MIN_PRACTICE:
        bad.append(f"{len(set(checked))} practice problem(s) checked in cells tagged "
                   f"{PRACTICE!r}; at least {MIN_PRACTICE}")
    if solutions < len(set(checked)):
        bad.append(f"{solutions} collapsed 'Solution' box(es) after {len(set(checked))} "
                   "practice problems: one each")
    return bad


RULES = [missing_objectives_or_summary, too_long, unfolded_code, mistakes_not_collapsed, uncited,
         practice_missing]


def test_both_exercises_have_their_chapters():
    assert len(chapters()) == 11, chapters()


@pytest.mark.parametrize("rule", RULES, ids=lambda r: r.__name__)
@pytest.mark.parametrize("chapter", chapters())
def test_every_chapter_keeps_the_rule(chapter, rule):
    nb = nbformat.read(ROOT / f"{chapter}.ipynb", as_version=4)
    assert rule(nb) == []


GOOD = [
    nbformat.v4.new_markdown_cell(
        "# A chapter\n\n:::{admonition} Learning objectives\n:class: tip\n- one\n:::\n"),
    nbformat.v4.new_code_cell("x = 1", metadata={"tags": ["hide-input"]}),
    nbformat.v4.new_code_cell("lagrange(L)", metadata={"tags": [METHOD]}),
    nbformat.v4.new_markdown_cell(
        "As {cite:t}`goldstein2002` shows.\n\n:::{admonition} Common mistake: a sign\n"
        ":class: warning dropdown\nThe sign.\n:::\n"),
    nbformat.v4.new_markdown_cell("## Summary\n\n- it works"),
    nbformat.v4.new_markdown_cell("## Practice problems\n\n### Problem 1"),
    nbformat.v4.new_code_cell('answer_p1 = None\ncheck("p1", answer_p1)',
                              metadata={"tags": [PRACTICE]}),
    nbformat.v4.new_markdown_cell(":::{admonition} Solution\n:class: dropdown\nThe answer.\n:::"),
    nbformat.v4.new_code_cell('check("p2", answer_p2)', metadata={"tags": [PRACTICE]}),
    nbformat.v4.new_markdown_cell(":::{admonition} Solution\n:class: dropdown\nThe answer.\n:::"),
]
KNOWN = {"p1", "p2"}

PLANTED = {
    missing_objectives_or_summary: [
        lambda cells: cells.pop(0),
        lambda cells: cells.pop(4),  # no summary before the practice problems
    ],
    too_long: [lambda cells: cells.append(nbformat.v4.new_markdown_cell("word " * 3001))],
    unfolded_code: [lambda cells: cells[1].metadata.update(tags=[])],
    mistakes_not_collapsed: [
        lambda cells: setattr(cells[3], "source", cells[3].source.replace(" dropdown", "")),
        lambda cells: cells.insert(3, nbformat.v4.new_markdown_cell(cells[3].source)),
        lambda cells: cells.insert(3, nbformat.v4.new_markdown_cell("**Common mistake.** x")),
    ],
    practice_missing: [
        lambda cells: cells.pop(8),  # one problem only
        lambda cells: cells.pop(9),  # a problem without its solution
        lambda cells: setattr(cells[6], "source", cells[6].source.replace("p1", "p9")),
        lambda cells: setattr(cells[9], "source", cells[9].source.replace(":class: dropdown\n",
                                                                          "")),
    ],
    uncited: [
        lambda cells: setattr(cells[3], "source", cells[3].source.replace("{cite:t}", "")),
        lambda cells: setattr(cells[3], "source", cells[3].source.replace("goldstein", "gold")),
    ],
}


def _notebook(change=None):
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.from_dict(nbformat.v4.new_markdown_cell(c.source)) if c.cell_type ==
                "markdown" else nbformat.v4.new_code_cell(c.source, metadata={
                    "tags": list(c.metadata["tags"])}) for c in GOOD]
    if change:
        change(nb.cells)
    return nb


def _run(rule, nb):
    return rule(nb, KNOWN) if rule is practice_missing else rule(nb)


@pytest.mark.parametrize("rule", RULES, ids=lambda r: r.__name__)
def test_a_good_chapter_keeps_every_rule(rule):
    assert _run(rule, _notebook()) == []


@pytest.mark.parametrize("rule,change", [(rule, change) for rule, changes in PLANTED.items()
                                         for change in changes],
                         ids=lambda x: getattr(x, "__name__", ""))
def test_each_rule_finds_its_planted_fault(rule, change):
    assert _run(rule, _notebook(change)) != []


def test_words_leave_out_math_and_options():
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_markdown_cell(
        "Two words $a + b = c$ and\n:class: tip\n[a link](https://example.org/x-y-z)\n"
        "$$\nM \\ddot q\n$$")]
    assert words(nb) == 5  # Two, words, and, a, link
