"""The student edition: what a student needs to do the homework, and nothing that answers it.

``python -m lib.grading.edition OUT`` writes a folder (or, when ``OUT`` ends in ``.zip``, a zip
file) with the assignment notebook, the checker, the symbols, the fingerprints, a README and the
requirements — the files listed in :data:`STUDENT_FILES`, the same set the grader's sandbox lets
a submission import. The reference derivations (``lib.exercise1.approach1``, ``lib.fourbar``, the
mistakes modules, the worked chapters) stay out; :func:`build` refuses to write an edition whose
files import any module of ``lib`` outside that set.

>>> "lib/grading/checks.py" in STUDENT_FILES and "lib/exercise1/approach1.py" not in STUDENT_FILES
True
"""

from __future__ import annotations

import argparse
import ast
import json
import re
import shutil
import sys
import tempfile
import zipfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]

#: Paths relative to the repository (and to the edition): everything a student's notebook may
#: import or read. The grader's sandbox exposes exactly these to a submission.
#: The practice problems come in as lib/grading/practice.py, problem_kinds.py and registry.py
#: (their checks) and book/assignments/practice.json (their statements and fingerprints): never
#: lib/problems/ (their files and reference derivations).
STUDENT_FILES = (
    "lib/__init__.py",
    "lib/symbols.py",
    "lib/homework.py",
    "lib/book/__init__.py",
    "lib/book/show.py",
    "lib/grading/__init__.py",
    "lib/grading/checks.py",
    "lib/grading/answers.py",
    "lib/grading/evaluation.py",
    "lib/grading/equations.py",
    "lib/grading/proofs.py",
    "lib/grading/forces.py",
    "lib/grading/feedback.py",
    "lib/grading/timelimit.py",
    "lib/grading/fourbar_models.py",
    "lib/grading/wire.py",
    "lib/grading/sympy_text.py",
    "lib/grading/number_sizes.py",
    "lib/grading/practice.py",
    "lib/grading/problem_kinds.py",
    "lib/grading/registry.py",
    "lib/grading/language.py",  # the feedback's language, and its Chinese catalog (babel reads it)
    "lib/grading/locale/zh_CN/LC_MESSAGES/feedback.po",
    "book/assignments/fingerprints.json",
    "book/assignments/practice.json",
    "book/assignments/homework.ipynb",
)

_STUDENT_MODULES = {
    ".".join(Path(p).with_suffix("").parts).removesuffix(".__init__")
    for p in STUDENT_FILES if p.endswith(".py")
}

README = """\
# Planar multibody dynamics — homework, student edition

The homework notebook is `book/assignments/homework.ipynb`. Each part has an answer cell and a
check cell; the check tells you at once whether your answer is right, its points, and — for the
common mistakes — which mistake it is. Equations are judged by what they mean, so any
equivalent form is accepted.

## Set up (once)

You need Python 3.10 or newer:

    python3 -m venv .venv
    .venv/bin/pip install -r requirements.txt

## Work

    .venv/bin/jupyter lab book/assignments/homework.ipynb

## Hand in

Run *Kernel → Restart Kernel and Run All Cells*, save, and hand in the notebook named after
yourself (for example `jdoe.ipynb`). It is graded by running it from the top in a fresh kernel
with a time limit; only the `answer_…` variables count.
"""

PYPROJECT = """\
[project]
name = "planar-multibody-homework"
version = "1.0"
requires-python = ">=3.10"

[tool.setuptools]
packages = ["lib", "lib.grading"]
"""


def _requirements() -> str:
    """The book's own pins for what the student edition needs."""
    wanted = ("sympy", "numpy", "ipython", "ipykernel", "jupyterlab", "babel")
    pins = [line.strip() for line in (ROOT / "requirements.txt").read_text().splitlines()
            if line.split("==")[0].strip().lower() in wanted]
    return "\n".join([*pins, "-e ."]) + "\n"


def _plain_markdown(notebook_text: str) -> str:
    """Jupyter Book cross-references ({doc}`text <target>`) read as plain words outside the
    book."""
    return re.sub(r"\{doc\}`([^`<]+?)\s*<[^`>]+>`", r"\1 (in the book)", notebook_text)


def _lib_imports(source: str) -> set[str]:
    """The modules of ``lib`` that Python source imports (``from lib import x`` counts as
    ``lib.x``)."""
    found = set()
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Import):
            found |= {alias.name for alias in node.names}
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            found.add(node.module)
            found |= {f"{node.module}.{alias.name}" for alias in node.names}
    return {name for name in found if name.split(".")[0] == "lib"}


def _repository_modules() -> set[str]:
    """Every module and package of the repository's ``lib``, by dotted name."""
    return {".".join(path.relative_to(ROOT).with_suffix("").parts).removesuffix(".__init__")
            for path in (ROOT / "lib").rglob("*.py")}


def check_imports(folder: Path, shipped_modules: set[str] | None = None) -> None:
    """Refuse an edition whose modules or notebook import a part of ``lib`` it does not ship
    (``from lib.symbols import ex1`` is fine: ``lib.symbols.ex1`` is not a module).
    ``shipped_modules``: the dotted names of what ``folder`` ships (by default the student
    edition's; :mod:`lib.grading.gradescope` checks its autograder with its own)."""
    shipped_modules = _STUDENT_MODULES if shipped_modules is None else shipped_modules
    sources = {path: path.read_text() for path in folder.rglob("*.py")}
    for path in folder.rglob("*.ipynb"):
        cells = json.loads(path.read_text())["cells"]
        sources[path] = "\n".join("".join(c["source"]) for c in cells
                                   if c["cell_type"] == "code")
    every_module = _repository_modules()
    for path, source in sources.items():
        for module in sorted(_lib_imports(source)):
            if module in every_module:  # a module (``from lib.book import show`` names one)
                shipped = module in shipped_modules
            else:  # a name inside a module: ``from lib.symbols import ex1``
                shipped = module.rsplit(".", 1)[0] in shipped_modules
            if not shipped:
                raise RuntimeError(f"{path.relative_to(folder)} imports {module}, which the "
                                   "student edition does not ship")


def build(out: Path) -> Path:
    """Write the student edition to the folder ``out`` (or the zip file ``out`` if it ends in
    ``.zip``) and return its path. An existing ``out`` is replaced."""
    out = Path(out)
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp) / "student-edition"
        for name in STUDENT_FILES:
            source, target = ROOT / name, folder / name
            target.parent.mkdir(parents=True, exist_ok=True)
            if name.endswith(".ipynb"):
                target.write_text(_plain_markdown(source.read_text()))
            else:
                shutil.copyfile(source, target)
        (folder / "README.md").write_text(README)
        (folder / "requirements.txt").write_text(_requirements())
        (folder / "pyproject.toml").write_text(PYPROJECT)
        check_imports(folder)
        if out.suffix == ".zip":
            out.unlink(missing_ok=True)
            with zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as archive:
                for path in sorted(p for p in folder.rglob("*") if p.is_file()):
                    archive.write(path, Path("student-edition") / path.relative_to(folder))
        else:
            if out.exists():
                shutil.rmtree(out)
            shutil.copytree(folder, out)
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m lib.grading.edition", description=(
        "Write the student edition of the homework (no reference solutions)."))
    parser.add_argument("out", type=Path, help="a folder to create, or a file ending in .zip")
    args = parser.parse_args(argv)
    print(f"student edition written to {build(args.out)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
