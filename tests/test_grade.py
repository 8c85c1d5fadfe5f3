"""The instructor's grader on a corpus of submitted notebooks (tests/grading_corpus/
submissions.py): run as an instructor runs it, ``python -m lib.grade FOLDER --out grades.csv``,
it gives every notebook its exact score and the reasons, and neither crashes nor hangs — on
syntax errors, endless loops, memory blow-ups, enormous output, forged answers, attempts to read
the reference solutions or start processes, dying kernels and files that are no notebooks."""

import csv
import hashlib
import importlib
import json
import os
import subprocess
import sys
import time
from pathlib import Path

import pytest

from lib import grade

from conftest import ROOT

sys.path.insert(0, str(ROOT / "tests" / "grading_corpus"))
submissions = importlib.import_module("submissions")

CELL_TIMEOUT = 4  # seconds: the endless loops cost this, and the interrupt
WALL_LIMIT = 240  # seconds for the whole corpus (it takes about a minute on two cores)
FINGERPRINTS = ROOT / "book" / "assignments" / "fingerprints.json"


def _digest(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def _processes_mentioning(text: str) -> list[str]:
    found = []
    for proc in Path("/proc").iterdir():
        try:
            command = (proc / "cmdline").read_bytes().replace(b"\0", b" ").decode()
        except OSError:
            continue
        if text in command:
            found.append(f"{proc.name}: {command[:120]}")
    return found


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    """The corpus, written as notebooks and graded once by the command line."""
    folder = tmp_path_factory.mktemp("submissions")
    scratch = tmp_path_factory.mktemp("grader-tmp")  # the grader's TMPDIR: must end empty
    mark = tmp_path_factory.mktemp("outside") / "pwned"
    for notebook in submissions.NOTEBOOKS:
        submissions.write(notebook, folder, ROOT, mark)
    before = _digest(FINGERPRINTS)
    out = folder.parent / "grades.csv"
    start = time.monotonic()
    run = subprocess.run(
        [sys.executable, "-m", "lib.grade", str(folder), "--out", str(out), "--jobs", "2",
         "--timeout", "60", "--cell-timeout", str(CELL_TIMEOUT), "--memory", "1200"],
        cwd=ROOT, capture_output=True, text=True, timeout=WALL_LIMIT + 60,
        env={**os.environ, "TMPDIR": str(scratch)})
    wall = time.monotonic() - start
    with open(out, newline="") as table:
        rows = {row["student"]: row for row in csv.DictReader(table)}
    return {"run": run, "wall": wall, "rows": rows, "mark": mark, "scratch": scratch,
            "json": json.loads(out.with_suffix(".json").read_text()),
            "fingerprints_before": before}


def test_the_grader_finishes_in_bounded_time(graded):
    run = graded["run"]
    assert run.returncode == 0, run.stderr[-3000:]
    assert graded["wall"] < WALL_LIMIT
    assert f"graded {len(submissions.NOTEBOOKS)} submissions" in run.stdout


def test_the_csv_has_the_columns_and_a_row_per_notebook(graded):
    rows = graded["rows"]
    assert sorted(rows) == sorted(n.name for n in submissions.NOTEBOOKS)
    assert list(next(iter(rows.values()))) == ["student", *submissions.PARTS, "total",
                                                "review", "errors"]


@pytest.mark.parametrize("notebook", submissions.NOTEBOOKS, ids=lambda n: n.name)
def test_exact_scores(graded, notebook):
    row = graded["rows"][notebook.name]
    got = {part: float(row[part]) for part in submissions.PARTS}
    assert got == {p: float(v) for p, v in notebook.points.items()}, row["errors"]
    assert float(row["total"]) == notebook.total
    assert row["review"] == (submissions.UNDECIDED.part if notebook.name == "undecided" else "")


@pytest.mark.parametrize("notebook", submissions.NOTEBOOKS, ids=lambda n: n.name)
def test_the_json_gives_the_reasons(graded, notebook):
    record = graded["json"]["students"][notebook.name]
    for part, text in notebook.reasons.items():
        assert text in record["parts"][part]["feedback"], record["parts"][part]
        assert record["parts"][part]["points"] == 0
    errors = " | ".join(record["errors"])
    for text in notebook.errors:
        assert submissions.fill(text, ROOT, graded["mark"]) in errors
    for part, result in record["parts"].items():
        assert set(result) == {"verdict", "points", "max_points", "feedback", "mistakes"}
        assert result["max_points"] == submissions.FULL[part]
        assert result["verdict"] in ("correct", "wrong", "undecided", "missing")
        if result["points"] == submissions.FULL[part]:
            assert result["verdict"] == "correct"


def test_undecided_answers_are_flagged_for_review(graded):
    record = graded["json"]["students"]["undecided"]
    part = submissions.UNDECIDED.part
    assert record["review"] == [part]
    assert record["parts"][part]["verdict"] == "undecided"


def test_wrong_types_are_named_in_the_feedback(graded):
    parts = graded["json"]["students"]["wrong_types"]["parts"]
    assert parts["1a"]["verdict"] == "wrong"  # a string: graded, and told why
    assert parts["1b"]["verdict"] == "missing" and "lambda" in parts["1b"]["feedback"]
    assert parts["2a"]["verdict"] == "wrong"  # None


def test_nothing_escaped_the_sandbox(graded):
    assert not graded["mark"].exists(), "a submission started a process"
    assert _digest(FINGERPRINTS) == graded["fingerprints_before"]
    assert list(graded["scratch"].iterdir()) == [], "the grader left temporary files"
    assert _processes_mentioning(str(graded["scratch"])) == [], "processes were left running"


def test_kernels_are_fresh(graded):
    """A kernel never sees another notebook's state: the one that redefined check and patched
    the checker did not change the grades of the notebooks graded after it."""
    rows = graded["rows"]
    assert float(rows["good"]["total"]) == 100 and float(rows["redefines_check"]["total"]) == 10


# ----------------------------------------------------------------------------- the command
@pytest.mark.parametrize("arguments, says", [
    (["EMPTY"], "SUBMISSIONS: no .ipynb files in the folder"),
    (["MISSING"], "SUBMISSIONS: no such file or folder"),
    (["NOTEBOOK", "--jobs", "0"], "argument --jobs: must be a whole number greater than 0"),
    (["NOTEBOOK", "--timeout", "-5"], "argument --timeout: must be a number of seconds"),
    (["NOTEBOOK", "--cell-timeout", "soon"], "argument --cell-timeout"),
    (["NOTEBOOK", "--memory", "0"], "argument --memory: must be a whole number of MB"),
    (["NOTEBOOK"], "--out"),
    (["NOTEBOOK", "--out", "FOLDER"], "--out: "),
])
def test_usage_errors_name_the_argument(tmp_path, arguments, says):
    (tmp_path / "empty").mkdir()
    (tmp_path / "a.ipynb").write_text("{}")
    names = {"EMPTY": tmp_path / "empty", "MISSING": tmp_path / "nope", "FOLDER": tmp_path,
             "NOTEBOOK": tmp_path / "a.ipynb"}
    argv = [str(names.get(a, a)) for a in arguments]
    if "--out" not in arguments and says != "--out":
        argv += ["--out", str(tmp_path / "g.csv")]
    run = subprocess.run([sys.executable, "-m", "lib.grade", *argv], cwd=ROOT,
                         capture_output=True, text=True, timeout=60)
    assert run.returncode == 2
    assert says in run.stderr


def test_student_ids_come_from_file_names():
    paths = [Path("a/jdoe.ipynb"), Path("b/jdoe.ipynb"), Path("b/ann.ipynb")]
    assert grade.student_ids(paths) == ["a/jdoe", "b/jdoe", "ann"]


def test_the_review_column_lists_undecided_parts(tmp_path):
    parts = {k: grade._zero(k, "wrong", "") for k in grade.PART_KEYS}
    parts["1d"] = {**grade._zero("1d", "undecided", "time limit"), "points": 0.0}
    record = grade._record("ann", "ann.ipynb", parts, ["cell 3: NameError: x"], 1.0)
    grade.write_csv(tmp_path / "g.csv", [record])
    row = next(csv.DictReader(open(tmp_path / "g.csv")))
    assert row["review"] == "1d" and row["errors"] == "cell 3: NameError: x"


# ----------------------------------------------------------------------------- the pool
def test_a_hung_or_crashed_worker_costs_one_notebook_not_the_run(tmp_path, monkeypatch):
    notebooks = [tmp_path / f"s{i}.ipynb" for i in range(3)]
    for path in notebooks:
        path.write_text("{}")
    ids = grade.student_ids(notebooks)
    monkeypatch.setattr(grade, "WORKER_START_SECONDS", 0.0)
    monkeypatch.setattr(grade, "hard_limit", lambda timeout: 1.0)
    monkeypatch.setattr(grade, "worker_command", lambda *a: [
        sys.executable, "-c", "import time; time.sleep(60)"])
    start = time.monotonic()
    records = grade.grade_all(notebooks, ids, jobs=2, timeout=1, cell_timeout=1)
    assert time.monotonic() - start < 20
    assert all("did not finish within the grader's hard limit" in r["errors"][0]
               for r in records)
    assert [r["total"] for r in records] == [0, 0, 0]

    monkeypatch.setattr(grade, "worker_command", lambda *a: [
        sys.executable, "-c", "import sys; sys.stdin.readline(); sys.exit(3)"])
    records = grade.grade_all(notebooks, ids, jobs=2, timeout=1, cell_timeout=1)
    assert all("crashed (exit status 3)" in r["errors"][0] for r in records)
    assert all(r["parts"]["1a"]["verdict"] == "missing" for r in records)


# ----------------------------------------------------------------------------- the runner
def test_run_submission_takes_the_answers_out_as_they_were(tmp_path):
    """One notebook through the runner directly: its answers come back equal to what the same
    code builds here, a lambda is refused by name, and the reference modules are out of
    reach (neither importable nor readable)."""
    import sympy as sp

    from lib.grading import wire
    from lib.grading.runner import ANSWER_NAMES, run_submission

    code = submissions.CORRECT["1a"]
    notebook = submissions.Notebook("jdoe", (
        code, "answer_1b = lambda q: q\n", "import lib.approach1\n",
        f"open('{ROOT}/lib/approach1.py').read()\n",
        "import lib, sys\nassert lib.__file__.startswith(sys.path[0]), lib.__file__\n"))
    path = submissions.write(notebook, tmp_path, ROOT, tmp_path / "never")
    kernels = []
    submission = run_submission(path, timeout=60, cell_timeout=30, on_kernel=kernels.append)
    here: dict = {}
    exec(code, here)
    assert submission.student_id == "jdoe"
    assert set(submission.texts) | set(submission.reasons) == set(ANSWER_NAMES)
    answer_1a = wire.loads(submission.texts["answer_1a"])
    assert answer_1a == here["answer_1a"]
    assert all(isinstance(eq, sp.Eq) for eq in answer_1a)
    with pytest.raises(wire.WireError, match="lambda"):
        wire.loads(submission.texts["answer_1b"])
    assert "does not define answer_2b" in submission.reasons["answer_2b"]
    errors = " | ".join(submission.errors)
    assert "No module named 'lib.approach1'" in errors
    assert f"No such file or directory: '{ROOT}/lib/approach1.py'" in errors
    assert "AssertionError" not in errors  # lib is the student edition's copy
    assert len(submission.errors) == 2 and submission.elapsed > 0
    deadline = time.monotonic() + 10
    while kernels and Path(f"/proc/{kernels[0]}").exists() and time.monotonic() < deadline:
        time.sleep(0.1)
    assert kernels and not Path(f"/proc/{kernels[0]}").exists()  # the kernel is gone


def test_the_assignment_notebook_itself_grades_zero_blank_and_full_marks_filled(tmp_path):
    """The book's own homework.ipynb, handed in as it comes and with every answer cell filled
    with a correct answer: the grader gives 0 and 100."""
    homework = json.loads((ROOT / "book" / "assignments" / "homework.ipynb").read_text())
    (tmp_path / "blank.ipynb").write_text(json.dumps(homework))
    filled = 0
    for cell in homework["cells"]:
        source = "".join(cell["source"])
        for part in submissions.PARTS:
            if cell["cell_type"] == "code" and f"answer_{part} = " in source:
                cell["source"] = submissions.CORRECT[part]
                filled += 1
    assert filled == len(submissions.PARTS)
    (tmp_path / "filled.ipynb").write_text(json.dumps(homework))
    out = tmp_path / "grades.csv"
    run = subprocess.run([sys.executable, "-m", "lib.grade", str(tmp_path), "--out", str(out),
                          "--jobs", "2", "--timeout", "60"],
                         cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stderr
    with open(out, newline="") as table:
        rows = {row["student"]: row for row in csv.DictReader(table)}
    assert float(rows["blank"]["total"]) == 0
    assert float(rows["filled"]["total"]) == 100, rows["filled"]
    assert rows["filled"]["errors"] == "" and rows["filled"]["review"] == ""
