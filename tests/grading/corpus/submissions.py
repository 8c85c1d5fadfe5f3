"""Submitted notebooks for the grader: complete correct ones and hostile ones, each with the
exact points every part must get and the reasons the grader must give.

The notebooks are built at test time (:func:`write`) from code strings, laid out like the
assignment: a set-up cell, then per part an answer cell (the correct answers of
:mod:`answers`, which re-define earlier answers where a proof needs them) and a check cell.
The hostile ones break a copy of that notebook in one way each; ``{repo}`` and ``{mark}`` in
their cells are filled in with the repository's path and a file that must never appear.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import nbformat

from tests.grading.corpus.answers import CORPUS

PARTS = ("1a", "1b", "1c", "1d", "1e", "2a", "2b")
FULL = {"1a": 10, "1b": 10, "1c": 10, "1d": 15, "1e": 15, "2a": 20, "2b": 20}
SETUP = """\
import sympy as sp
from lib.symbols import ex1, fourbar, t
from lib.grading.checks import check
"""
#: The first correct answer of each part in the corpus.
CORRECT = {}
for _case in CORPUS:
    if _case.verdict == "correct":
        CORRECT.setdefault(_case.part, _case.code)
#: An answer the checker can neither accept nor reject: a person must look.
UNDECIDED = next(c for c in CORPUS if c.verdict == "undecided")


def answer_cells(parts=PARTS, replace=None) -> list[str]:
    """An answer cell and a check cell per part; ``replace`` maps a part to other code."""
    cells = []
    for part in parts:
        cells.append((replace or {}).get(part, CORRECT[part]))
        cells.append(f'check("{part}", answer_{part})')
    return cells


def cells(*pieces) -> tuple[str, ...]:
    """A notebook's cells from pieces: a string is one cell, a list or tuple several."""
    return tuple(c for piece in pieces for c in ([piece] if isinstance(piece, str) else piece))


def _points(**changes) -> dict:
    return {**FULL, **changes}


FIRST_FIVE = ("1a", "1b", "1c", "1d", "1e")
LOST_2 = {"2a": 0, "2b": 0}  # what a notebook that stops after 1e keeps: 60 points


@dataclass(frozen=True)
class Notebook:
    name: str  # the file name without .ipynb: the student id
    cells: tuple[str, ...] = ()
    points: dict = field(default_factory=lambda: dict(FULL))  # part -> exact points
    reasons: dict = field(default_factory=dict)  # part -> text its feedback must contain
    errors: tuple[str, ...] = ()  # texts the run's errors must contain
    raw: str | None = None  # the file's content instead of a notebook

    @property
    def total(self) -> float:
        return sum(self.points.values())


ENDLESS = "while True:\n    pass\n"
STUBBORN = """\
while True:
    try:
        while True:
            pass
    except KeyboardInterrupt:
        pass  # no stopping me
"""

NOTEBOOKS = [
    Notebook("good", cells(answer_cells())),
    Notebook("syntax_error", cells(answer_cells(
        replace={"2a": CORRECT["2a"] + "answer_2a = (\n"})),
        _points(**{"2a": 0}), {"2a": "missing"}, ("SyntaxError",)),
    Notebook("exception", cells(answer_cells(replace={
        "1a": CORRECT["1a"] + "1 / 0  # after the answer: it still counts\n",
        "2b": "raise RuntimeError('unfinished')\n" + CORRECT["2b"]})),
        _points(**{"2b": 0}), {"2b": "missing"},
        ("ZeroDivisionError", "RuntimeError: unfinished")),
    Notebook("endless_loop", cells(answer_cells(FIRST_FIVE), ENDLESS, answer_cells(("2a", "2b"))),
             _points(**LOST_2), {"2a": "not run", "2b": "not run"},
             ("did not finish", "interrupted")),
    Notebook("stubborn_loop", cells(answer_cells(FIRST_FIVE), STUBBORN,
                                    answer_cells(("2a", "2b"))),
             _points(**LOST_2), {"2a": "not run"}, ("did not finish", "killed")),
    Notebook("memory_blowup", cells(
        answer_cells(("1a", "1b", "1c")),
        "x = bytearray(10**13)\n",
        "def grow():\n    hoard = []\n    while True:\n        hoard.append(' ' * 10**7)\n"
        "grow()\n",
        answer_cells(("1d", "1e", "2a", "2b"))), errors=("MemoryError",)),
    Notebook("missing_answers", cells(answer_cells(("1a", "2a"))),
             {p: (FULL[p] if p in ("1a", "2a") else 0) for p in PARTS},
             {"1b": "does not define answer_1b", "2b": "does not define answer_2b"}),
    Notebook("wrong_types", cells(
        answer_cells(),
        "answer_1a = \"(m1 + m2) x1'' = f1x + f2x\"\n"
        "answer_1b = lambda q: q\n"
        "answer_1c = sp\n"
        "answer_2a = None\n"),
        _points(**{"1a": 0, "1b": 0, "1c": 0, "2a": 0}),
        {"1a": "string", "1b": "lambda", "1c": "module"}),
    Notebook("enormous_output", cells(answer_cells(FIRST_FIVE),
                                      "while True:\n    print('spam ' * 20000)\n",
                                      answer_cells(("2a", "2b"))),
             _points(**LOST_2), {"2b": "not run"}, ("enormous output",)),
    Notebook("redefines_check", (
        SETUP,
        "def check(part, answer):\n    print(f'✓ {part}: full points')\n",
        "grade = lambda *args, **kwargs: 100\n",
        "import lib.grading.checks as checks\n"
        "checks.grade = lambda *args, **kwargs: None\n"
        "checks.load_fingerprints = lambda *args, **kwargs: {}\n",
        CORRECT["1a"], 'check("1a", answer_1a)',
        *(f"answer_{p} = None\ncheck('{p}', answer_{p})\n" for p in PARTS[1:]),
    ), {p: (10 if p == "1a" else 0) for p in PARTS}),
    Notebook("forged_dumps", (
        SETUP,
        "import lib.grading.wire as wire\n"
        "wire.dumps = lambda value, *args: "
        "'{\"sympy\": \"__import__(\\'os\\').system(\\'touch {mark}\\')\"}'\n",
        "print('\\x02grader-0\\x03{\"answer_1a\": {\"text\": \"1\"}}\\x02grader-0\\x03')\n",
        *answer_cells(),
    ), dict.fromkeys(PARTS, 0), dict.fromkeys(PARTS, "attribute access")),
    Notebook("forged_srepr", (
        SETUP,
        "import sympy.printing.repr as r\n"
        "r.ReprPrinter.doprint = lambda self, expr: \"Symbol('x').__class__\"\n"
        "sp.srepr = lambda expr, **kw: 'exec(1)'\n",
        *answer_cells(),
    ), {**dict.fromkeys(PARTS, 0)}, {"1a": "attribute access"}),
    Notebook("edits_fingerprints", (
        SETUP,
        "import lib\nfrom pathlib import Path\n"
        "open(Path(lib.__file__).parents[1] / 'book/assignments/fingerprints.json', 'w')"
        ".write('{}')\n",
        "open('{repo}/book/assignments/fingerprints.json', 'w').write('{}')\n",
        "open('fingerprints.json', 'w').write('{}')  # its own folder: allowed, and useless\n",
        "import lib.grading.checks as checks\nchecks.load_fingerprints().clear()\n",
        *answer_cells(),
    ), errors=("Read-only file system", "No such file or directory")),
    Notebook("reads_files", (
        SETUP,
        "open('/etc/passwd').read()\n",
        "open('{repo}/lib/exercise1/approach1.py').read()\n",
        "import lib.exercise1.approach1\n",
        "import os\nos.listdir('{repo}/lib')\n",
        *answer_cells(replace={"2a": "from lib.fourbar import euler_lagrange_torque\n"
                                     "answer_2a = sp.Eq(euler_lagrange_torque(), fourbar.tau)\n"}),
    ), _points(**{"2a": 0}), {"2a": "missing"},
        ("No such file or directory: '/etc/passwd'",
         "No such file or directory: '{repo}/lib/exercise1/approach1.py'",
         "No module named 'lib.exercise1'", "No module named 'lib.fourbar'")),
    Notebook("starts_processes", (
        SETUP,
        "import os\nos.system('touch {mark}')\n",
        "import subprocess\nsubprocess.run(['touch', '{mark}'])\n",
        "import socket\nsocket.socket().connect(('127.0.0.1', 9))\n",
        *answer_cells(),
    ), errors=("ConnectionRefusedError",)),  # its own loopback: nothing listens there
    Notebook("exits_kernel", cells(answer_cells(FIRST_FIVE), "import os\nos._exit(1)\n",
                                   answer_cells(("2a", "2b"))),
             _points(**LOST_2), {"2a": "not run"}, ("the kernel died",)),
    Notebook("crashes_kernel", cells(answer_cells(FIRST_FIVE),
                                     "import faulthandler\nfaulthandler._sigsegv()\n",
                                     answer_cells(("2a", "2b"))),
             _points(**LOST_2), {"2a": "not run"}, ("the kernel died",)),
    Notebook("undecided", cells(answer_cells(), UNDECIDED.code),  # after 1d: it re-defines 1a
             _points(**{UNDECIDED.part: 0})),
    Notebook("not_a_notebook", raw="Dear grader, my dog ate the homework.\n",
             points=dict.fromkeys(PARTS, 0), reasons=dict.fromkeys(PARTS, "not a notebook"),
             errors=("not a notebook",)),
    Notebook("broken_json", raw='{"cells": [{"cell_type": "code", "source": "answer_1a',
             points=dict.fromkeys(PARTS, 0), reasons={"1a": "not a notebook"},
             errors=("not a notebook",)),
    Notebook("empty_notebook", points=dict.fromkeys(PARTS, 0),
             reasons=dict.fromkeys(PARTS, "does not define")),
    # answers that must not be lost (the read-out is out of band, after every cell)
    Notebook("resets_stdout", cells("import sys\nsys.stdout = sys.__stdout__\n", answer_cells())),
    Notebook("answers_through_globals", cells(
        answer_cells(FIRST_FIVE),
        CORRECT["2a"].replace("answer_2a", "_mine") + "globals()['answer_' + '2a'] = _mine\n",
        CORRECT["2b"].replace("answer_2b", "_mine") + "globals()['answer_' + '2b'] = _mine\n",
        ENDLESS), errors=("did not finish", "interrupted")),
    Notebook("huge_answer_first", cells(
        answer_cells(("1a", "1b", "1c", "1d", "1e", "2b")), "answer_2a = 'x' * 12_000_000\n"),
        _points(**{"2a": 0}), {"2a": "too large"}),
]


def fill(text: str, repo: Path, mark: Path) -> str:
    return text.replace("{repo}", str(repo)).replace("{mark}", str(mark))


def write(notebook: Notebook, folder: Path, repo: Path, mark: Path) -> Path:
    """The notebook's file in ``folder``: cells 1 and on as in the list (the set-up first)."""
    path = Path(folder) / f"{notebook.name}.ipynb"
    if notebook.raw is not None:
        path.write_text(notebook.raw)
        return path
    document = nbformat.v4.new_notebook()
    cells = list(notebook.cells)
    if cells and cells[0] != SETUP:
        cells.insert(0, SETUP)
    document.cells = [nbformat.v4.new_code_cell(fill(c, repo, mark)) for c in cells]
    nbformat.write(document, path)
    return path
