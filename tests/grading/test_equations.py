"""Equations of motion judged (lib.grading.equations): what an exercise 1 answer determines at
the points, the statement's kinematics added where the answer alone does not fix the
accelerations, λ's convention named, and 2a's torque coefficient watched at every state. The
corpus (test_checks) judges whole answers; these tests look at the steps."""

import numpy as np
import pytest
import sympy as sp

from lib.grading import checks, equations, fourbar_models
from lib.grading.equations import grade_2a, grade_motion, model_note_wrong, q2_ddot
from lib.grading.feedback import Wrong
from lib.symbols import ex1, t
from tests.grading.corpus.answers import answer_of

FINGERPRINTS = checks.load_fingerprints()



def test_q2_ddot_is_the_second_derivative_of_the_coordinate_map():
    x1, y1, th, h = ex1.x1, ex1.y1, ex1.theta, ex1.h
    x2 = (x1 + h * sp.cos(th)).diff(t, 2)
    y2 = (y1 + h * sp.sin(th)).diff(t, 2)
    rng = np.random.default_rng(3)
    for _ in range(5):
        hv, thv, w, ax, ay, a = rng.uniform(-2, 2, 6)
        values = {h: hv, th.diff(t, 2): a, th.diff(t): w, x1.diff(t, 2): ax,
                  y1.diff(t, 2): ay}
        expected = [float(e.subs(values).subs(th, thv)) for e in (x2, y2)]
        assert np.allclose(q2_ddot(hv, thv, w, ax, ay, a), expected)


def test_a_correct_answer_gets_the_points_of_its_part_and_names_its_accelerations():
    result = grade_motion("1a", answer_of("1a: reference form: three Eq, as derived"),
                          FINGERPRINTS)
    assert (result.verdict, result.points, result.max_points) == ("correct", 10, 10)
    assert "the right ẍ1, ÿ1, θ̈ at all" in result.feedback
    result = grade_motion("1b", answer_of("1b: four Cartesian Eq, the book's λ convention"),
                          FINGERPRINTS)
    assert "the right ẍ1, ÿ1, ẍ2, ÿ2 at all" in result.feedback


def test_the_rod_s_constraint_is_added_only_when_the_answer_needs_it():
    # four Cartesian equations leave five unknowns (with λ): c̈ = 0 from the statement is added
    for label in ("1b: four Cartesian Eq, the book's λ convention",
                  "1b: with the constraint itself (c = 0) as a fifth"):
        result = grade_motion("1b", answer_of(label), FINGERPRINTS)
        assert result.verdict == "correct" and "c̈ = 0, was added" in result.feedback, label
    result = grade_motion("1b", answer_of("1b: with c̈ = 0 as a fifth equation"), FINGERPRINTS)
    assert result.verdict == "correct" and "was added" not in result.feedback


@pytest.mark.parametrize("factor, per_length, says", [
    (1.0, False, "the book's convention"), (-1.0, False, "opposite sign"),
    (2.0, False, "twice the book's"), (-2.0, False, "−2 times"), (0.5, False, "half the book's"),
    (-0.5, False, "−½ times"), (2.0, True, "2h times"), (-2.0, True, "−2h times"),
])
def test_the_multiplier_s_convention_is_named(factor, per_length, says):
    lam = FINGERPRINTS["exercise1"]["reference"]["lam"]
    h = FINGERPRINTS["exercise1"]["points"]["h"]
    text = equations._lambda_convention(factor * lam * (h if per_length else 1.0), FINGERPRINTS)
    assert says in text
    assert ("accepted" in text) == (factor != 1.0 or per_length)


def test_a_state_dependent_multiplier_is_accepted_as_another_constraint_function():
    lam = FINGERPRINTS["exercise1"]["reference"]["lam"]
    theta = FINGERPRINTS["exercise1"]["points"]["theta"]
    text = equations._lambda_convention(lam * (2 + np.sin(theta)), FINGERPRINTS)
    assert "state-dependent multiple" in text


@pytest.mark.parametrize("part, answer, says", [
    ("1a", [ex1.x1.diff(t, 2)] * 2, "has 2 equations; expected three equations"),
    ("1b", [ex1.x1.diff(t, 2)] * 3, "the four Cartesian equations"),
    ("1a", [ex1.x1.diff(t, 2), ex1.y1.diff(t, 2), ex1.theta.diff(t, 2) + ex1.lam],
     "there is no multiplier here: Approach 1's coordinates"),
    ("1c", [ex1.x1.diff(t, 2), ex1.y1.diff(t, 2), ex1.theta.diff(t, 2) + ex1.lam],
     "the rod's force is internal"),
    ("1a", [ex1.x1, ex1.y1, ex1.theta], "contains no acceleration"),
    ("1a", [ex1.x1.diff(t, 2), ex1.x1.diff(t, 2) + 1, ex1.x1.diff(t, 2) + 2],
     "does not contain ÿ1, θ̈"),
    ("1a", [ex1.x1.diff(t, 2) ** 2, ex1.y1.diff(t, 2), ex1.theta.diff(t, 2)],
     "is not linear in ẍ1"),
    ("1a", [ex1.x1.diff(t, 2), ex1.y1.diff(t, 2), ex1.theta.diff(t, 2), ex1.g],
     "Equation 4 of answer_1a contains no acceleration"),
    ("1a", [ex1.x1.diff(t, 2), ex1.y1.diff(t, 2), ex1.theta.diff(t, 2),
            ex1.x1.diff(t, 2) - 1], "is inconsistent"),
])
def test_answers_that_are_no_equations_of_motion_are_wrong_with_the_reason(part, answer, says):
    with pytest.raises(Wrong) as wrong:
        grade_motion(part, answer, FINGERPRINTS)
    assert says in wrong.value.message


def test_a_wrong_answer_gets_cheap_hints_about_what_is_missing():
    answer = [ex1.x1.diff(t, 2), ex1.y1.diff(t, 2), ex1.theta.diff(t, 2)]
    with pytest.raises(Wrong) as wrong:
        grade_motion("1a", answer, FINGERPRINTS)
    message = wrong.value.message
    assert "differ from the reference" in message and "g does not appear" in message
    assert "m1, m2 do not appear" in message


def test_2a_s_torque_coefficient_must_not_vanish_or_blow_up_at_a_state():
    points = {"theta": np.array([0.3, np.pi / 2, 1.0, 2.0])}
    with pytest.raises(Wrong, match=r"zero at 1 of 4 test points \(at θ = π/2 \(multiplied"):
        equations._check_coefficient(np.array([1.0, 1e-14, 2.0, 1.5]), points, "answer_2a")
    with pytest.raises(Wrong, match="At θ = π/2 answer_2a is unbounded"):
        equations._check_coefficient(np.array([1.0, 1e12, 2.0, 1.5]), points, "answer_2a")
    equations._check_coefficient(np.array([1.0, 3.0, 2.0, 1.5]), points, "answer_2a")


def test_2a_refuses_pin_forces_and_an_equation_without_tau():
    from lib.symbols import fourbar

    with pytest.raises(Wrong, match="contains the pin forces F_Ax"):
        grade_2a(fourbar.tau + fourbar.F_Ax, FINGERPRINTS)
    with pytest.raises(Wrong, match="does not contain τ"):
        grade_2a(fourbar.theta.diff(t, 2), FINGERPRINTS)
    with pytest.raises(Wrong, match="not linear in τ"):
        grade_2a(fourbar.tau ** 2 + fourbar.theta.diff(t, 2), FINGERPRINTS)


def test_the_model_note_of_a_wrong_answer_without_inertias():
    assert model_note_wrong(("point_mass", "uniform_rod")) == [fourbar_models.NEITHER_MODEL]
    assert model_note_wrong(("rigid",)) == []
