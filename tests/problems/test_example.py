"""The instructor's walkthrough, run as the page tells it (lib/problems/example.py holds the
text the page shows): a new problem's file in a folder of one's own, its fingerprints built by
the command, the student's check cell, and answers graded — right, right in another form,
multiplied by cos θ, a named mistake and malformed."""

import subprocess
import sys

import pytest
import sympy as sp

from lib.grading import checks, practice, registry
from lib.problems import example, loader
from tests.conftest import ROOT


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    folder = tmp_path_factory.mktemp("my_problems")
    (folder / example.FILE_NAME).write_text(example.PROBLEM_FILE)
    out = folder / "practice.json"
    command = [*example.BUILD.split()[1:], "--out", str(out)]
    command[command.index("my_problems")] = str(folder)
    done = subprocess.run([sys.executable, *command], cwd=ROOT, capture_output=True, text=True,
                          timeout=300)
    assert done.returncode == 0, done.stderr
    assert f"{len(loader.problems()) + 1} problems" in done.stdout  # the book's and the new one
    return out


@pytest.fixture
def student(built, monkeypatch):
    """The student's side, reading the instructor's fingerprints file."""
    monkeypatch.setattr(practice, "PATH", built)
    namespace = {}
    exec(example.CHECK_CELL.replace(f'check("{example.KEY}", answer_{example.KEY})', ""),
         namespace)
    return namespace


def test_the_walkthrough_file_is_short_and_the_commands_name_the_key():
    assert example.PROBLEM_FILE.count("\n") <= 40
    assert example.KEY in example.GRADE and "--folder my_problems" in example.BUILD


def test_the_check_cell_prints_a_tick(student, capsys):
    checks.check(example.KEY, student[f"answer_{example.KEY}"])
    assert capsys.readouterr().out.startswith(f"✓ {example.KEY} — 10/10 points.")


def test_the_problem_is_a_part_like_any_other(student):
    assert registry.entry(example.KEY).points == 10
    assert registry.entry(example.KEY).kind == "motion"


def test_another_form_is_right(student):
    eqs = student[f"answer_{example.KEY}"]
    theta = student["theta"]
    shifted = sp.cos(theta - sp.pi / 2)
    other = [sp.expand(-3 * (eqs[1].lhs - eqs[1].rhs)).subs(sp.sin(theta), shifted),
             sp.Eq(2 * eqs[0].lhs, 2 * eqs[0].rhs)]
    assert checks.grade(example.KEY, other).verdict == "correct"


def test_an_equation_multiplied_by_cos_theta_is_refused_with_the_state(student):
    eqs = student[f"answer_{example.KEY}"]
    theta = student["theta"]
    result = checks.grade(example.KEY, [eqs[0], sp.cos(theta) * (eqs[1].lhs - eqs[1].rhs)])
    assert result.verdict == "wrong"
    assert "θ = π/2" in result.feedback


def test_the_named_mistake_is_recognised(student):
    ns = student
    t = practice.t
    r, theta, m, k, r0, I, g, tau = (ns[n] for n in ("r", "theta", "m", "k", "r0", "I", "g",
                                                     "tau"))
    T = I * theta.diff(t)**2 / 2 + m * r.diff(t)**2 / 2
    L = T - k * (r - r0)**2 / 2 - m * g * r * sp.sin(theta)
    wrong = [L.diff(q.diff(t)).diff(t) - L.diff(q) - Q for q, Q in ((r, 0), (theta, tau))]
    result = checks.grade(example.KEY, wrong)
    assert result.mistakes == (f"{example.KEY}.turning_speed",)
    assert "turns with the rod" in result.feedback


def test_a_malformed_answer_is_feedback_not_a_traceback(student, capsys):
    checks.check(example.KEY, {"r": 1})
    out = capsys.readouterr().out
    assert out.startswith(f"✗ {example.KEY} — 0/10 points.") and "Traceback" not in out
