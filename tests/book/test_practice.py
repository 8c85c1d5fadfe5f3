"""lib.book.practice: what a chapter shows of a practice problem. Its solution, typeset from the
reference derivation, is an answer the checker accepts — for every problem."""

import pytest
import sympy as sp

from lib.book import practice
from lib.grading import practice as student
from lib.grading.checks import grade

KEYS = student.keys()


def test_there_are_practice_problems():
    assert len(KEYS) >= 8, KEYS


@pytest.mark.parametrize("key", KEYS)
def test_the_solution_shown_is_an_answer_the_checker_accepts(key):
    result = grade(key, practice.reference_answer(key))
    assert result.verdict == "correct", result.feedback
    assert result.points == result.max_points


@pytest.mark.parametrize("key", KEYS)
def test_the_solution_is_typeset_math(key):
    text = practice.solution(key).data
    assert text.count("$$") >= 2 and text.count("$$") % 2 == 0
    assert "Derivative(" not in text and "(t)" not in text  # dots, not sympy's text


@pytest.mark.parametrize("key", KEYS)
def test_the_statement_names_the_symbols_points_and_answer(key):
    entry = student.problem(key)
    text = practice.statement(key).data
    assert entry["title"] in text and f"({entry['max_points']:g} points)" in text
    assert practice.symbols_line(key) in text and f"answer_{key}" in text
    names = practice.symbols_line(key).split(" = ")[0].split(", ")
    assert names == [str(s.func) if hasattr(s, "func") and s.args else str(s)
                     for s in student.symbols(key)]


def test_generalized_forces_of_a_force_and_a_torque():
    from lib.problems import loader

    problem = loader.load("slider_crank_torque")
    (q,) = problem.symbols.of("angles")
    Q = practice.generalized_forces(problem)[q]
    tau, P, a, b, sigma = (getattr(problem.symbols, n) for n in ("tau", "P", "a", "b", "sigma"))
    x = a * sp.cos(q) + sigma * sp.sqrt(b**2 - a**2 * sp.sin(q) ** 2)  # the piston's position
    assert sp.simplify(Q - (tau - P * x.diff(q))) == 0


def test_a_wrong_solution_would_be_refused():
    """The page's assertion can fail: a reference answer with its sign of gravity flipped is
    judged wrong (the same check the notebooks make on each solution they show)."""
    answer = practice.reference_answer("cart_pendulum_lagrange")
    g = student.symbols("cart_pendulum_lagrange")[5]
    assert grade("cart_pendulum_lagrange", [e.subs(g, -g) for e in answer]).verdict == "wrong"


def test_a_closed_value_is_written_as_its_letter_after_the_way_there():
    text = practice.solution("cart_pendulum_frequency").data
    assert r"\begin{aligned} \omega ={}" in text
    assert text.startswith("Linearized")  # the problem's hint: how to get there
    assert r"\lambda^*" in practice.solution("pendulum_multiplier").data
