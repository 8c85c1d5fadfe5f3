"""The instructor's grader on a corpus of submitted notebooks (tests/grading/corpus/
submissions.py): run as an instructor runs it, ``python -m lib.grade FOLDER --out grades.csv``,
it gives every notebook its exact score and the reasons, and neither crashes nor hangs — on
syntax errors, endless loops, memory blow-ups, enormous output, forged answers, attempts to read
the reference solutions or start processes, dying kernels and files that are no notebooks."""

import argparse
import csv
import hashlib
import json
import os
import subprocess
import sys
import time
from pathlib import Path

import pytest

from lib import grade
from lib.grading import report
from tests.conftest import ROOT
from tests.grading.corpus import submissions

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


def test_the_review_column_lists_undecided_parts(tmp_path):
    parts = {k: grade._zero(k, "wrong", "") for k in grade.PART_KEYS}
    parts["1d"] = {**grade._zero("1d", "undecided", "time limit"), "points": 0.0}
    record = grade._record("ann", "ann.ipynb", parts, ["cell 3: NameError: x"], 1.0)
    report.write_csv(tmp_path / "g.csv", [record])
    row = next(csv.DictReader(open(tmp_path / "g.csv")))
    assert row["review"] == "1d" and row["errors"] == "cell 3: NameError: x"


def _notebook_folder(tmp_path) -> Path:
    folder = tmp_path / "hand-in"
    folder.mkdir()
    (folder / "ann.ipynb").write_text("{}")
    return folder


def test_without_the_sandbox_it_refuses_to_grade(tmp_path, monkeypatch, capsys):
    """Exit status 3 and what to do, before any notebook runs."""
    from lib.grading import isolation

    monkeypatch.setattr(isolation, "unavailable", lambda: "bubblewrap is not installed "
                                                          "(apt-get install bubblewrap)")
    monkeypatch.setattr(grade, "grade_all", lambda *a, **k: pytest.fail("graded anyway"))
    out = tmp_path / "g.csv"
    assert grade.main([str(_notebook_folder(tmp_path)), "--out", str(out)]) == 3
    assert capsys.readouterr().err.strip() == (
        "cannot grade: bubblewrap is not installed (apt-get install bubblewrap). Fix that, or "
        "pass --unsafe-no-isolation to grade without isolation (unsafe with students' code).")
    assert not out.exists()


def test_unsafe_no_isolation_grades_and_says_so_everywhere(tmp_path, monkeypatch, capsys):
    from lib.grading import isolation

    monkeypatch.setattr(isolation, "unavailable", lambda: "no cgroups here")
    calls = []

    def fake_grade_all(paths, ids, **options):
        calls.append(options)
        return [grade.failed_record(i, p, "cell 1: NameError")
                for p, i in zip(paths, ids, strict=True)]

    monkeypatch.setattr(grade, "grade_all", fake_grade_all)
    out = tmp_path / "g.csv"
    folder = _notebook_folder(tmp_path)
    assert grade.main([str(folder), "--out", str(out), "--unsafe-no-isolation"]) == 0
    assert "WARNING" in capsys.readouterr().err
    assert calls[0]["unsafe"] is True
    row = next(csv.DictReader(open(out)))
    assert row["errors"].split("; ")[0] == "WARNING: graded without isolation " \
                                           "(--unsafe-no-isolation)"
    document = json.loads(out.with_suffix(".json").read_text())
    assert document["settings"]["isolation"] is False
    assert document["students"]["ann"]["file"] == str(folder / "ann.ipynb")
    assert "--unsafe-no-isolation" in grade.worker_command(1, 1, 100, True)
    assert "--unsafe-no-isolation" not in grade.worker_command(1, 1, 100)
    assert "--unsafe-no-isolation" in grade._parser().format_help()


def test_grade_notebook_judges_each_text_and_passes_isolation_down(monkeypatch):
    from lib.grading import runner

    seen = {}

    def fake_run(path, **options):
        seen.update(options)
        return runner.Submission("ann", texts={"answer_1a": "TEXT-1a", "answer_2b": "TEXT-2b"},
                                 reasons={n: "not defined" for n in runner.ANSWER_NAMES
                                          if n not in ("answer_1a", "answer_2b")})

    class FakeJudge:
        def grade(self, key, text):
            return {"verdict": "correct", "points": float(grade.MAX_POINTS[key]),
                    "max_points": grade.MAX_POINTS[key], "feedback": text, "mistakes": []}

    monkeypatch.setattr(runner, "run_submission", fake_run)
    record = grade.grade_notebook("ann.ipynb", timeout=1, cell_timeout=1, memory_mb=100,
                                  judge=FakeJudge(), isolate=False)
    assert seen["isolate"] is False
    assert record["parts"]["1a"]["feedback"] == "TEXT-1a" and record["total"] == 30
    assert record["parts"]["1b"] == grade._zero("1b", "missing", "not defined")


def test_an_assignment_of_practice_problems_goes_through_the_same_grader(monkeypatch):
    """--parts lists homework parts and problem keys alike: the runner takes out their
    variables, the judge grades each text by its key, the record and the CSV follow."""
    from lib.grading import runner

    keys = grade.parts_argument("cart_pendulum_lagrange,1a")
    seen = {}

    def fake_run(path, **options):
        seen.update(options)
        return runner.Submission("ann", texts={"answer_cart_pendulum_lagrange": "TEXT"},
                                 reasons={"answer_1a": "not defined"})

    class FakeJudge:
        def grade(self, key, text):
            return {"verdict": "correct", "points": 10.0, "max_points": 10,
                    "feedback": f"{key}:{text}", "mistakes": []}

    monkeypatch.setattr(runner, "run_submission", fake_run)
    record = grade.grade_notebook("ann.ipynb", timeout=1, cell_timeout=1, memory_mb=100,
                                  judge=FakeJudge(), isolate=False, parts=keys)
    assert seen["names"] == ("answer_cart_pendulum_lagrange", "answer_1a")
    assert record["parts"]["cart_pendulum_lagrange"]["feedback"] == "cart_pendulum_lagrange:TEXT"
    assert record["parts"]["1a"]["verdict"] == "missing" and record["max_total"] == 20
    assert "--parts" in grade.worker_command(1, 1, 100, parts=keys)


def test_parts_must_be_known_keys():
    with pytest.raises(argparse.ArgumentTypeError, match="must be distinct keys among 1a"):
        grade.parts_argument("1a,no_such_problem")


def test_the_judge_grades_a_practice_problem_from_its_text():
    from lib.grading import judge, practice, wire

    x, _theta, *_ = practice.symbols("cart_pendulum_lagrange")
    with judge.Judge(seconds=20) as j:
        record = j.grade("cart_pendulum_lagrange", wire.dumps([x.diff(practice.t, 2)]))
    assert record["verdict"] == "wrong" and record["max_points"] == 10


def test_odd_names_links_and_text_still_give_whole_files(tmp_path):
    """The folder as a hostile class hands it in, through the real command: a link to a
    classmate's notebook and to /etc/shadow, a FIFO, a .IPYNB, a name that is not UTF-8, a
    name that is a formula, and an answer whose feedback holds a lone surrogate. Every entry
    has its row; the CSV and the JSON are whole, UTF-8 and parseable; nothing was followed."""
    folder = tmp_path / "hand-in"
    folder.mkdir()
    outside = tmp_path / "classmate.ipynb"
    submissions.write(submissions.Notebook("classmate", (submissions.CORRECT["1a"],)),
                      tmp_path, ROOT, tmp_path / "never")
    surrogate = submissions.Notebook("=HYPERLINK(1)", (
        "import sympy as sp\nfrom lib.symbols import ex1, t\n"
        "answer_1a = [sp.Symbol('\\ud800') * ex1.x1.diff(t, 2), ex1.y1.diff(t, 2), "
        "ex1.theta.diff(t, 2)]\n",))
    submissions.write(surrogate, folder, ROOT, tmp_path / "never")
    (folder / "LOUD.IPYNB").write_bytes(outside.read_bytes())
    (folder / os.fsdecode(b"caf\xe9.ipynb")).write_bytes(outside.read_bytes())
    os.symlink(outside, folder / "copycat.ipynb")
    os.symlink("/etc/shadow", folder / "shadow.ipynb")
    os.mkfifo(folder / "pipe.ipynb")
    out = tmp_path / "grades.csv"
    run = subprocess.run([sys.executable, "-m", "lib.grade", str(folder), "--out", str(out),
                          "--jobs", "2", "--timeout", "60"],
                         cwd=ROOT, capture_output=True, timeout=600)
    assert run.returncode == 0, run.stderr[-3000:]
    with open(out, newline="", encoding="utf-8", errors="strict") as table:
        rows = {row["student"]: row for row in csv.DictReader(table)}
    assert set(rows) == {"'=HYPERLINK(1)", "LOUD", "caf\\udce9", "copycat", "shadow", "pipe"}
    assert float(rows["LOUD"]["1a"]) == 10  # graded like .ipynb
    assert float(rows["copycat"]["total"]) == 0 and "symbolic link" in rows["copycat"]["errors"]
    assert "FIFO" in rows["pipe"]["errors"]
    document = json.loads(out.with_suffix(".json").read_bytes().decode("utf-8"))
    assert len(document["students"]) == 6
    assert "root:" not in out.with_suffix(".json").read_text()
    feedback = document["students"]["=HYPERLINK(1)"]["parts"]["1a"]["feedback"]
    assert "the symbol \\ud800." in feedback  # escaped visibly: the file is UTF-8


# ----------------------------------------------------------------------------- the pool
def test_a_hung_or_crashed_worker_costs_one_notebook_not_the_run(tmp_path, monkeypatch):
    notebooks = [tmp_path / f"s{i}.ipynb" for i in range(3)]
    for path in notebooks:
        path.write_text("{}")
    ids = [p.stem for p in notebooks]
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
        code, "answer_1b = lambda q: q\n", "import lib.exercise1.approach1\n",
        f"open('{ROOT}/lib/exercise1/approach1.py').read()\n",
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
    assert "No module named 'lib.exercise1'" in errors
    assert f"No such file or directory: '{ROOT}/lib/exercise1/approach1.py'" in errors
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
