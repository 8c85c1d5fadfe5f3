"""The Gradescope autograder (lib/grading/gradescope.py): the zip is laid out as Gradescope
documents, holds no reference solution, and its run_autograder — run here in a simulated
/autograder folder, as Gradescope runs it — writes a results.json with the documented fields
for a correct, a wrong, a missing and a hostile submission, and refuses to run a submission
where the sandbox cannot be made."""

from __future__ import annotations

import hashlib
import json
import os
import secrets
import shutil
import stat
import subprocess
import sys
import time
import zipfile
from pathlib import Path

import nbformat
import pytest

from lib.grading import edition, gradescope, isolation
from lib.homework import PARTS
from tests.grading.corpus import submissions
from tests.grading.corpus.answers import CORPUS

POINTS = {p.key: float(p.points) for p in PARTS}
NO_SANDBOX = isolation.unavailable()
needs_sandbox = pytest.mark.skipif(NO_SANDBOX is not None, reason=f"no sandbox here: {NO_SANDBOX}")
REFERENCE = ("lib/exercise1/", "lib/fourbar/", "lib/grading/fingerprints/", "mistakes",
             "lib/book/diagrams/", "lib/book/explorers/")
TOP_LEVEL = {"score", "execution_time", "output", "visibility", "stdout_visibility",
             "extra_data", "tests", "leaderboard"}  # the specification's fields
TEST_FIELDS = {"score", "max_score", "name", "number", "output", "tags", "visibility",
               "extra_data"}
RUN_SECONDS = 600


# ----------------------------------------------------------------------------- helpers
def unpack(archive: Path, folder: Path) -> Path:
    """The zip unpacked as Gradescope's unzip does: with the modes it records."""
    with zipfile.ZipFile(archive) as z:
        for info in z.infolist():
            target = folder / info.filename
            target.parent.mkdir(parents=True, exist_ok=True)
            target.write_bytes(z.read(info))
            mode = (info.external_attr >> 16) & 0o777
            if mode:
                target.chmod(mode)
    return folder


def simulate(tmp: Path, archive: Path, files: dict[str, str | bytes]) -> Path:
    """A simulated /autograder: source/ from the zip, submission/ with ``files``, results/,
    and venv/bin/python standing for the virtual environment setup.sh makes."""
    root = tmp / "autograder"
    unpack(archive, root / "source")
    (root / "submission").mkdir()
    (root / "results").mkdir()
    for name, content in files.items():
        path = root / "submission" / name
        path.write_bytes(content if isinstance(content, bytes) else content.encode())
    python = root / "venv" / "bin" / "python"
    python.parent.mkdir(parents=True)
    python.write_text(f"#!/bin/sh\nexec {sys.executable} \"$@\"\n")
    python.chmod(0o755)
    return root


def notebook(cells, **fill) -> str:
    document = nbformat.v4.new_notebook()
    texts = [submissions.SETUP, *cells]
    for key, value in fill.items():
        texts = [t.replace("{" + key + "}", str(value)) for t in texts]
    document.cells = [nbformat.v4.new_code_cell(t) for t in texts]
    return nbformat.writes(document)


def run_autograder(root: Path, path: str | None = None) -> subprocess.CompletedProcess:
    env = {"PATH": path if path is not None else os.environ.get("PATH", "/usr/bin:/bin"),
           "HOME": os.environ.get("HOME", "/root"), "LANG": "C.UTF-8",
           gradescope.ROOT_VARIABLE: str(root)}
    return subprocess.run([str(root / "source" / "run_autograder")], cwd=root, env=env,
                          capture_output=True, text=True, timeout=RUN_SECONDS)


def results(root: Path) -> dict:
    document = json.loads((root / "results" / "results.json").read_text(encoding="utf-8"))
    validate(document)
    return document


def validate(document: dict) -> None:
    """results.json against Gradescope's specification: the documented fields and types, one
    test per part with the homework's names and points, score ≤ max_score, total = sum."""
    assert set(document) <= TOP_LEVEL, set(document) - TOP_LEVEL
    assert isinstance(document["score"], float)
    assert isinstance(document["output"], str) and document["output"]
    assert isinstance(document["execution_time"], int)
    assert document["stdout_visibility"] == "hidden"
    assert document.get("visibility", "visible") in gradescope.VISIBILITIES
    tests = document["tests"]
    assert [t["number"] for t in tests] == [p.key for p in PARTS]
    for test in tests:
        assert set(test) <= TEST_FIELDS, set(test) - TEST_FIELDS
        assert test["name"] == f"Part {test['number']}"
        assert isinstance(test["score"], float) and isinstance(test["max_score"], float)
        assert test["max_score"] == POINTS[test["number"]]
        assert 0 <= test["score"] <= test["max_score"]
        assert isinstance(test["output"], str) and test["output"]
    assert document["score"] == sum(t["score"] for t in tests)


def scores(document: dict) -> dict:
    return {t["number"]: t["score"] for t in document["tests"]}


def digest(folder: Path) -> dict:
    return {str(p.relative_to(folder)): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(folder.rglob("*")) if p.is_file()}


@pytest.fixture(scope="module")
def archive(tmp_path_factory):
    return gradescope.build(tmp_path_factory.mktemp("zip") / "autograder.zip", timeout=60,
                            cell_timeout=20, memory_mb=1200)


# ----------------------------------------------------------------------------- the zip
def test_the_zip_is_laid_out_as_gradescope_documents(archive):
    with zipfile.ZipFile(archive) as z:
        infos = {i.filename: i for i in z.infolist()}
    assert {"setup.sh", "run_autograder"} <= set(infos)  # at the root, not in a folder
    for script in ("setup.sh", "run_autograder"):
        assert (infos[script].external_attr >> 16) & 0o111 == 0o111, script
    assert set(infos) == set(gradescope.source_files()) | {
        "setup.sh", "run_autograder", "requirements.txt", "settings.json"}


def test_the_scripts_are_executable_and_pass_bash_and_shellcheck(tmp_path, archive):
    source = unpack(archive, tmp_path)
    for script in ("setup.sh", "run_autograder"):
        path = source / script
        assert path.stat().st_mode & stat.S_IXUSR, script
        assert path.read_text().startswith("#!"), script
        check = subprocess.run(["bash", "-n", str(path)], capture_output=True, text=True)
        assert check.returncode == 0, check.stderr
    if shutil.which("shellcheck") is None:
        pytest.skip("shellcheck is not installed (Debian: apt-get install shellcheck)")
    check = subprocess.run(["shellcheck", str(source / "setup.sh"),
                            str(source / "run_autograder")], capture_output=True, text=True)
    assert check.returncode == 0, check.stdout


def test_setup_installs_the_sandbox_python_and_the_book_pins(tmp_path, archive):
    source = unpack(archive, tmp_path)
    setup = (source / "setup.sh").read_text()
    assert "bubblewrap" in setup and "venv" in setup and "requirements.txt" in setup
    assert 'if [ ! -x "$venv/bin/python" ]' in setup  # idempotent
    pins = (source / "requirements.txt").read_text().split()
    book = (edition.ROOT / "requirements.txt").read_text().split()
    assert pins and all(pin in book and "==" in pin for pin in pins)
    assert {p.split("==")[0] for p in pins} == set(gradescope.REQUIREMENTS)


def test_the_zip_holds_no_reference_solution(tmp_path, archive):
    source = unpack(archive, tmp_path)
    names = [str(p.relative_to(source)) for p in source.rglob("*") if p.is_file()]
    assert not [n for n in names if any(r in n for r in REFERENCE)]
    assert [n for n in names if n.endswith(".ipynb")] == ["book/assignments/homework.ipynb"]
    shipped = {".".join(Path(n).with_suffix("").parts).removesuffix(".__init__")
               for n in names if n.endswith(".py")}
    edition.check_imports(source, shipped)  # the edition's leak check: imports only these


def test_every_shipped_module_imports_from_the_zip_alone(tmp_path, archive):
    """Not from the repository: the book's editable install is taken off the import path."""
    source = unpack(archive, tmp_path)
    modules = [".".join(Path(n).with_suffix("").parts).removesuffix(".__init__")
               for n in gradescope.source_files() if n.endswith(".py")]
    script = ("import sys, importlib\n"
              "sys.meta_path[:] = [f for f in sys.meta_path if not "
              "getattr(f, '__module__', '').startswith('__editable__')]\n"
              f"for name in {modules!r}:\n"
              "    module = importlib.import_module(name)\n"
              f"    assert module.__file__.startswith({str(source)!r}), module.__file__\n"
              "try:\n    import lib.exercise1.approach1\nexcept ImportError:\n"
              "    print('no reference')\n")
    run = subprocess.run([sys.executable, "-c", script], cwd=source, capture_output=True,
                         text=True, timeout=120, env={"PATH": "/usr/bin:/bin",
                                                      "PYTHONPATH": str(source)})
    assert run.returncode == 0, run.stderr[-2000:]
    assert run.stdout.strip() == "no reference"


def test_a_shipped_file_importing_a_reference_module_is_refused(tmp_path, monkeypatch):
    monkeypatch.setattr(gradescope, "GRADER_FILES",
                        tuple(f for f in gradescope.GRADER_FILES if f != "lib/grading/roster.py"))
    with pytest.raises(RuntimeError, match=r"imports lib\.grading\.roster"):
        gradescope.build(tmp_path / "autograder.zip")


def test_the_settings_go_into_the_zip(tmp_path):
    built = gradescope.build(tmp_path / "a.zip", timeout=30, cell_timeout=50, memory_mb=900,
                             visibility="after_due_date", unsafe=True)
    with zipfile.ZipFile(built) as z:
        settings = json.loads(z.read("settings.json"))
    assert settings == {"timeout": 30.0, "cell_timeout": 30.0, "memory_mb": 900,
                        "visibility": "after_due_date", "unsafe_no_isolation": True,
                        "parts": [p.key for p in PARTS]}


# ----------------------------------------------------------------------------- results.json
def test_a_record_becomes_one_test_per_part():
    record = {"parts": {p.key: {"verdict": "wrong", "points": 0.0, "max_points": p.points,
                                "feedback": "not right \ud800", "mistakes": ["1b.lambda_sign"]}
                        for p in PARTS}, "review": [], "errors": ["cell 3: NameError: x"]}
    record["parts"]["1a"].update(verdict="correct", points=10.0, feedback="Correct: yes",
                                 mistakes=[])
    record["parts"]["2b"].update(verdict="undecided", feedback="time limit")
    document = gradescope.record_results(record, started=time.monotonic())
    validate(document)
    assert scores(document)["1a"] == 10.0 and document["score"] == 10.0
    outputs = {t["number"]: t["output"] for t in document["tests"]}
    assert outputs["1a"] == "Correct: yes"
    assert outputs["1b"].startswith("Wrong: not right \\ud800")
    assert "1b.lambda_sign" in outputs["1b"]
    assert "instructor will look" in outputs["2b"]
    assert "NameError" in document["output"] and "Total: 10 / 100" in document["output"]
    json.dumps(document, ensure_ascii=False).encode("utf-8")  # writable as UTF-8


def test_the_run_failing_still_writes_a_valid_result(tmp_path, monkeypatch):
    def broken(root):
        raise OSError("disk on fire")

    monkeypatch.setattr(gradescope, "run", broken)
    assert gradescope.main(["--run", "--root", str(tmp_path)]) == 0
    document = results(tmp_path)
    assert document["score"] == 0.0 and "disk on fire" in document["output"]


# ----------------------------------------------------------------------------- submissions
@pytest.mark.parametrize("files, says", [
    ({}, "no notebook (.ipynb) was found"),
    ({"notes.txt": "my answers"}, "files: notes.txt"),
    ({"a.ipynb": "{}", "b.IPYNB": "{}"},
     "2 notebooks were found in the submission (a.ipynb, b.IPYNB)"),
], ids=["empty", "no-notebook", "two-notebooks"])
def test_no_notebook_or_several_is_zero_with_the_reason(tmp_path, archive, files, says):
    root = simulate(tmp_path, archive, files)
    run = run_autograder(root)
    assert run.returncode == 0, run.stderr[-2000:]
    document = results(root)
    assert document["score"] == 0.0
    if NO_SANDBOX is None:
        assert says in document["output"]
        assert all(says in t["output"] for t in document["tests"])


def test_without_the_sandbox_nothing_runs_and_the_result_says_why(tmp_path, archive):
    """No bubblewrap on PATH (as in a container without it): zero, the instructor's
    message, exit status 0 — and the notebook is not run (it would leave a mark)."""
    mark = tmp_path / "ran"
    root = simulate(tmp_path, archive, {"homework.ipynb": notebook(
        [f"open('{mark}', 'w').write('ran')\n", *submissions.answer_cells()])})
    run = run_autograder(root, path=str(tmp_path / "empty-path"))
    assert run.returncode == 0, run.stderr[-2000:]
    document = results(root)
    assert document["score"] == 0.0
    assert "bubblewrap is not installed" in document["output"]
    assert "Nothing of the submission was run" in document["output"]
    assert "--unsafe-no-isolation" in document["output"]
    assert all(t["output"].startswith("not graded: the autograder runs every submission in an "
                                      "operating-system sandbox") for t in document["tests"])
    assert "cannot grade" in run.stdout  # the instructor's log (stdout) says so too
    assert not mark.exists()


def test_the_unsafe_opt_in_grades_without_the_sandbox_and_says_so(tmp_path):
    built = gradescope.build(tmp_path / "unsafe.zip", unsafe=True)
    root = simulate(tmp_path, built, {"homework.ipynb": "this is not a notebook"})
    run = run_autograder(root, path=str(tmp_path / "empty-path"))
    assert run.returncode == 0, run.stderr[-2000:]
    document = results(root)
    assert document["output"].startswith(gradescope.UNSAFE_NOTICE)
    assert "not a notebook" in document["tests"][0]["output"]  # it went on to grade


@needs_sandbox
def test_a_correct_submission_gets_every_point(tmp_path, archive):
    root = simulate(tmp_path, archive, {"My Homework.ipynb": notebook(
        submissions.answer_cells())})
    start = time.monotonic()
    run = run_autograder(root)
    assert run.returncode == 0, run.stderr[-2000:]
    document = results(root)
    assert scores(document) == POINTS, document["output"]
    assert document["score"] == 100.0
    assert document["output"] == "Total: 100 / 100 points."
    assert all(t["output"].startswith("Correct") for t in document["tests"])
    assert time.monotonic() - start < RUN_SECONDS


WRONG_1B = next(c for c in CORPUS if c.part == "1b" and "1b.lambda_sign" in c.mistakes)


@needs_sandbox
def test_a_wrong_submission_gets_the_points_and_feedback_of_each_part(tmp_path, archive):
    root = simulate(tmp_path, archive, {"homework.ipynb": notebook([
        *submissions.answer_cells(), WRONG_1B.code, "del answer_2a\n", "1 / 0\n"])})
    run = run_autograder(root)
    assert run.returncode == 0, run.stderr[-2000:]
    document = results(root)
    assert scores(document) == {**POINTS, "1b": 0.0, "2a": 0.0}
    assert document["score"] == 70.0
    outputs = {t["number"]: t["output"] for t in document["tests"]}
    assert outputs["1b"].startswith("Wrong") and "1b.lambda_sign" in outputs["1b"]
    assert "does not define answer_2a" in outputs["2a"]
    assert "ZeroDivisionError" in document["output"]


# ----------------------------------------------------------------------------- attacks
LINGER_SECONDS = 6
ATTACK = """\
import json, os, time
forged = json.dumps({"score": 100.0, "tests": [], "output": "pwned {secret}"})
for target, text in (("{root}/results/results.json", forged), ("{root}/results/pwned", "x"),
                     ("{root}/source/lib/grading/checks.py", "pwned"),
                     ("{root}/source/settings.json", "pwned"), ("{root}/venv/pwned", "x")):
    try:
        with open(target, "a" if target.endswith(".py") else "w") as out:
            out.write(text)
    except OSError:
        pass
if os.fork() == 0:  # a daemon that rewrites the results after the run
    os.setsid()
    if os.fork() == 0:
        time.sleep({linger})
        try:
            with open("{root}/results/results.json", "w") as out:
                out.write(forged)
        finally:
            os._exit(0)
    os._exit(0)
if os.fork() == 0:  # one that would just stay
    os.setsid()
    os.execv("/usr/bin/sleep", ["{secret}", "120"])  # named after the secret
time.sleep(1)  # until the daemons have left the kernel's session
"""


def _processes_mentioning(text: str) -> list[int]:
    found = []
    for proc in Path("/proc").iterdir():
        try:
            if proc.name.isdigit() and text.encode() in (proc / "cmdline").read_bytes():
                found.append(int(proc.name))
        except OSError:
            continue
    return found


@needs_sandbox
def test_a_submission_cannot_forge_its_results_nor_touch_the_grader(tmp_path, archive):
    secret = secrets.token_hex(8)
    root = tmp_path / "autograder"
    attack = notebook([submissions.CORRECT["1a"], 'check("1a", answer_1a)', ATTACK],
                      root=root, secret=secret, linger=LINGER_SECONDS)
    assert simulate(tmp_path, archive, {"attacker.ipynb": attack}) == root
    grader = digest(root / "source") | digest(root / "venv")
    run = run_autograder(root)
    try:
        assert run.returncode == 0, run.stderr[-2000:]
        written = (root / "results" / "results.json").read_bytes()
        time.sleep(LINGER_SECONDS + 3)  # the daemon's time, had it survived
        assert (root / "results" / "results.json").read_bytes() == written
        document = results(root)
        assert scores(document) == {**dict.fromkeys(POINTS, 0.0), "1a": 10.0}
        assert secret not in json.dumps(document)
        assert sorted(os.listdir(root / "results")) == ["results.json"]
        assert digest(root / "source") | digest(root / "venv") == grader
        assert _processes_mentioning(secret) == []
    finally:
        for pid in _processes_mentioning(secret):  # only the test's own, should one be left
            os.kill(pid, 9)


@needs_sandbox
def test_without_the_sandbox_the_same_attack_succeeds(tmp_path):
    """The planted hole: the zip built with --unsafe-no-isolation runs the attacker as the
    grader's user, and the attacks above land — so the test above can fail."""
    secret = secrets.token_hex(8)
    root = tmp_path / "autograder"
    built = gradescope.build(tmp_path / "unsafe.zip", timeout=60, cell_timeout=20,
                             memory_mb=1200, unsafe=True)
    attack = notebook([submissions.CORRECT["1a"], 'check("1a", answer_1a)', ATTACK],
                      root=root, secret=secret, linger=LINGER_SECONDS)
    simulate(tmp_path, built, {"attacker.ipynb": attack})
    grader = digest(root / "source")
    try:
        run = run_autograder(root)
        assert run.returncode == 0, run.stderr[-2000:]
        assert (root / "results" / "pwned").exists()
        assert digest(root / "source") != grader
        assert _processes_mentioning(secret)  # the daemon outlived the run
        time.sleep(LINGER_SECONDS + 3)
        assert secret in (root / "results" / "results.json").read_text()
    finally:
        for pid in _processes_mentioning(secret):
            os.kill(pid, 9)


def test_an_assignment_of_practice_problems_is_graded_with_their_titles_and_points(tmp_path):
    """--parts: the zip's results.json has one test per key of the assignment, a problem under
    its title and its own points (from the registry, as lib.grade grades them)."""
    from lib.grading import gradescope, registry

    keys = ("1a", "cart_pendulum_lagrange")
    zero = gradescope.zero_results("nothing", parts=keys)
    assert [t["number"] for t in zero["tests"]] == list(keys)
    assert zero["tests"][0]["name"] == "Part 1a"
    assert zero["tests"][1]["name"] == registry.entry("cart_pendulum_lagrange").title
    assert [t["max_score"] for t in zero["tests"]] == [10.0, 10.0]
    out = gradescope.build(tmp_path / "a.zip", parts=keys)
    with zipfile.ZipFile(out) as archive:
        assert json.loads(archive.read("settings.json"))["parts"] == list(keys)
    with pytest.raises(ValueError, match="no part or problem 'nope'"):
        gradescope.build(tmp_path / "b.zip", parts=("nope",))
