"""The student edition: everything a student needs, nothing that answers the homework."""

import json
import subprocess
import sys
import zipfile

import pytest

from lib.grading import edition

EXTRA = {"README.md", "requirements.txt", "pyproject.toml"}

# Run code as a student's machine would, with only the edition importable: the book's venv has
# the repository's lib installed in editable mode, whose finder would still find the reference
# modules, so it is taken off sys.meta_path first.
ISOLATED = """\
import sys
sys.meta_path[:] = [f for f in sys.meta_path
                    if not getattr(f, "__module__", "").startswith("__editable__")]
"""


@pytest.fixture(scope="module")
def folder(tmp_path_factory):
    return edition.build(tmp_path_factory.mktemp("edition") / "student-edition")


def files(root):
    return {str(p.relative_to(root)) for p in root.rglob("*") if p.is_file()}


def test_the_edition_holds_exactly_the_student_files(folder):
    assert files(folder) == set(edition.STUDENT_FILES) | EXTRA
    assert not any(name.startswith("lib/") and name not in edition.STUDENT_FILES
                   for name in files(folder))


def test_the_zip_holds_the_same_files(tmp_path, folder):
    archive = edition.build(tmp_path / "homework.zip")
    with zipfile.ZipFile(archive) as z:
        names = {n.removeprefix("student-edition/") for n in z.namelist()}
    assert names == files(folder)


def test_the_notebook_reads_as_plain_markdown_outside_the_book(folder):
    text = (folder / "book/assignments/homework.ipynb").read_text()
    assert "{doc}" not in text
    assert "statement page (in the book)" in text


def test_requirements_pin_what_the_notebook_needs(folder):
    lines = (folder / "requirements.txt").read_text().split()
    assert any(line.startswith("sympy==") for line in lines)
    assert any(line.startswith("jupyterlab==") for line in lines)
    assert "-e" in lines


def test_an_edition_importing_a_reference_module_is_refused(tmp_path, monkeypatch):
    monkeypatch.setattr(edition, "_STUDENT_MODULES", edition._STUDENT_MODULES - {"lib.book.show"})
    with pytest.raises(RuntimeError, match=r"imports lib\.book\.show"):
        edition.build(tmp_path / "out")


def test_the_notebook_runs_and_checks_with_only_the_edition(folder):
    notebook = json.loads((folder / "book/assignments/homework.ipynb").read_text())
    code = "\n".join("".join(c["source"]) for c in notebook["cells"] if c["cell_type"] == "code")
    script = ISOLATED + code + """
try:
    import lib.exercise1.approach1
except ModuleNotFoundError:
    print("no reference modules")
print(lib.__file__)
"""
    result = subprocess.run([sys.executable, "-c", script], cwd=folder / "book" / "assignments",
                            capture_output=True, text=True, timeout=120,
                            env={"PATH": "/usr/bin:/bin", "PYTHONPATH": str(folder)})
    assert result.returncode == 0, result.stderr
    out = result.stdout
    assert "no reference modules" in out
    assert str(folder / "lib" / "__init__.py") in out
    assert out.count("1a") >= 2 and "2b" in out  # every check cell printed its verdict


@pytest.mark.parametrize("source, refused", [
    ("from lib.symbols import ex1\n", None),
    ("from lib.book import show\n", None),
    ("from lib.exercise1 import approach1\n", "lib.exercise1"),
    ("from lib import fourbar\n", "lib.fourbar"),
    ("import lib.grading.fingerprints.exercise1\n", "lib.grading.fingerprints"),
    ("from lib.fourbar.numeric import closure\n", "lib.fourbar.numeric"),
    ("def f():\n    from lib.book.explorers import fourbar\n", "lib.book.explorers"),
])
def test_a_reference_module_is_refused_however_it_is_imported(tmp_path, source, refused):
    """A module (not a name inside one) must be shipped, whether it is named in the import,
    after ``import`` of its package, or inside a function."""
    (tmp_path / "cell.py").write_text(source)
    if refused is None:
        edition.check_imports(tmp_path)
    else:
        with pytest.raises(RuntimeError, match=f"imports {refused}"):
            edition.check_imports(tmp_path)


def test_the_edition_has_no_problem_file_nor_reference_derivation(folder):
    names = files(folder)
    assert not any(n.startswith("lib/problems") for n in names)
    assert {"lib/grading/practice.py", "lib/grading/problem_kinds.py", "lib/grading/registry.py",
            "book/assignments/practice.json"} <= names


def test_the_practice_fingerprints_hold_values_and_words_only(folder):
    data = json.loads((folder / "book/assignments/practice.json").read_text())
    text = json.dumps({k: {f: v for f, v in p.items() if f not in ("statement", "hint",
                                                                     "title")}
                       for k, p in data["problems"].items()})
    for marker in ("sqrt", "Symbol", "sin(", "cos(", "**", "Derivative"):
        assert marker not in text
    for problem in data["problems"].values():
        for mistake in problem.get("mistakes", []):
            assert set(mistake) == {"id", "name", "hint", "values"}


def test_a_practice_problem_is_checked_with_only_the_edition(folder):
    script = ISOLATED + """
from lib.grading.checks import check
from lib.grading.practice import symbols, t
x, theta, M, m, l, g, F = symbols("cart_pendulum_lagrange")
check("cart_pendulum_lagrange", [x.diff(t, 2)])
try:
    import lib.problems
except ModuleNotFoundError:
    print("no problem files")
"""
    result = subprocess.run([sys.executable, "-c", script], cwd=folder, capture_output=True,
                            text=True, timeout=120,
                            env={"PATH": "/usr/bin:/bin", "PYTHONPATH": str(folder)})
    assert result.returncode == 0, result.stderr
    assert "✗ cart_pendulum_lagrange — 0/10 points." in result.stdout
    assert "no problem files" in result.stdout
