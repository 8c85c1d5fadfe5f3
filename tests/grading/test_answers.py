"""An answer as the checker reads it (lib.grading.answers): equations in every form a student
may write them become residuals, symbols are matched by name in every spelling the book shows,
and whatever does not fit is refused with what was expected."""

import numpy as np
import pytest
import sympy as sp

from lib.grading import answers, checks
from lib.grading.answers import EX1, EX2, in_placeholders, matrix_of, residuals, scalar
from lib.grading.feedback import Wrong
from lib.symbols import ex1, fourbar, t

X, Y = ex1.x1.diff(t, 2), ex1.y1.diff(t, 2)


def test_equations_in_every_form_become_the_same_residuals():
    expected = [X - 1, Y]
    assert residuals([sp.Eq(X, 1), Y], "a", "e") == expected
    assert residuals((sp.Eq(X, 1), sp.Eq(Y, 0)), "a", "e") == expected
    assert residuals(sp.Matrix([X - 1, Y]), "a", "e") == expected
    assert residuals(sp.Eq(sp.Matrix([X, Y]), sp.Matrix([1, 0])), "a", "e") == expected
    assert residuals([sp.Eq(sp.Matrix([X]), sp.Matrix([1])), [Y]], "a", "e") == expected
    assert residuals(np.array([X - 1, Y], dtype=object), "a", "e") == expected
    assert residuals([X - 1, 0], "a", "e") == [X - 1, 0]  # a number as an entry is fine


@pytest.mark.parametrize("answer, says", [
    (None, "answer_1a is None — nothing was assigned yet; expected three equations"),
    (3, "answer_1a is the number 3"),
    ("F = m a", "answer_1a is a Python string ('F = m a')"),
    ([sp.Eq(X, X)], "sympy decided an equation at once"),
    ({"x": X}, "answer_1a is a dict with keys ['x']"),
    ([X < 1], "contains the relation"),
    (sp.Matrix([[X, Y], [Y, X]]), "a column of equations has one column"),
    (sp.Eq(sp.Matrix([X, Y]), sp.Matrix([1]), evaluate=False),
     "between a 2×1 matrix and a 1×1 matrix"),
    (sp.Eq(sp.Matrix([X, Y]), 1, evaluate=False), "between a 2×1 matrix and a scalar"),
    ([X] * (answers.MAX_ENTRIES + 1), "entries: too many"),
    ([[[[[[[[X]]]]]]]], "nested too deeply"),
    ([object()], "contains a object, which is not an equation"),
])
def test_malformed_answers_are_refused_with_what_was_expected(answer, says):
    with pytest.raises(Wrong) as wrong:
        residuals(answer, "answer_1a", "three equations")
    assert says in wrong.value.message


def test_scalars_and_matrices_are_taken_as_they_are():
    assert scalar(2, "x") == sp.Integer(2) and scalar(X, "x") == X
    assert matrix_of([[1, X]], (1, 2), "T") == [[1, X]]
    assert matrix_of(sp.Matrix([[1], [2]]), (2, 1), "T") == [[1], [2]]
    with pytest.raises(Wrong, match="T is 2×1; expected 1×2"):
        matrix_of(sp.Matrix([1, 2]), (1, 2), "T")
    with pytest.raises(Wrong, match="expected a sympy expression or a number"):
        matrix_of([["1", 2]], (1, 2), "T")  # text is never sympified


def test_the_placeholders_replace_coordinates_derivatives_and_parameters():
    plain = in_placeholders([ex1.m1 * X + ex1.theta.diff(t) + ex1.lam], EX1, "a")
    assert plain.used == {"m1", "x1_ddot", "theta_dot", "lam"}
    y = EX1.symbol
    assert plain.exprs == [y["m1"] * y["x1_ddot"] + y["theta_dot"] + y["lam"]]
    carried_out = in_placeholders([sp.Derivative(ex1.x1 * ex1.y1, t)], EX1, "a")
    assert carried_out.used == {"x1", "y1", "x1_dot", "y1_dot"}
    plain_tau = in_placeholders([sp.Symbol("tau") - fourbar.G], EX2, "a")  # τ needs no (t)
    assert plain_tau.used == {"tau", "G"}


@pytest.mark.parametrize("expr, says", [
    (sp.Symbol("q") * X, "the symbol q"),
    (sp.Symbol("x1") + X, "the plain symbol x1 (use ex1.x1, a function of time)"),
    (t * X, "t on its own"),
    (ex1.x1.diff(t, 3), "differentiated 3 times"),
    (ex1.lam.diff(t), "λ differentiated: it enters without derivatives"),
    (sp.Function("z")(t) + X, "the function z(t)"),
    (sp.Derivative(ex1.x1, ex1.y1), "the derivative"),
    (sp.Symbol("m3") * X, "a symbol of exercise 2, m3 (lib.symbols.fourbar.m3)"),
])
def test_what_the_exercise_does_not_have_is_named(expr, says):
    with pytest.raises(Wrong) as wrong:
        in_placeholders([expr], EX1, "answer_1a")
    assert says in wrong.value.message


def test_a_huge_answer_is_refused_before_any_work():
    huge = sp.Add(*[sp.Symbol(f"s{k}") * X for k in range(answers.MAX_SIZE // 3)])
    with pytest.raises(Wrong, match="too large to check"):
        in_placeholders([huge], EX1, "answer_1a")


def test_symbols_are_matched_by_name_not_identity():
    # the grader rebuilds answers from text: symbols may come back without assumptions
    m1, m2, h, g = sp.symbols("m1 m2 h g")
    f1x, f1y, f2x, f2y = sp.symbols("f_1x f_1y f_2x f_2y")
    x1, y1, th = (sp.Function(n)(t) for n in ("x1", "y1", "theta"))
    s, c, w, a = sp.sin(th), sp.cos(th), th.diff(t), th.diff(t, 2)
    answer = [(m1 + m2) * x1.diff(t, 2) - m2 * h * (s * a + c * w**2) - f1x - f2x,
              (m1 + m2) * (y1.diff(t, 2) + g) + m2 * h * (c * a - s * w**2) - f1y - f2y,
              m2 * h * (c * y1.diff(t, 2) - s * x1.diff(t, 2) + h * a + g * c)
              - h * (f2y * c - f2x * s)]
    assert checks.grade("1a", answer).verdict == "correct"


def test_every_book_spelling_of_a_symbol_is_accepted_and_unknown_ones_get_the_book_name():
    # the notation table's "in code" names (f1x), the sympy names (f_1x), Greek letters
    assert EX1.parameter("f1x") == EX1.parameter("f_1x") == "f1x"
    assert EX1.function("θ") == EX1.function("theta") == ("theta", 2)
    assert EX1.function("lam") == EX1.function("λ") == ("lam", 0)
    assert EX1.function("lam1") == ("lam", 0)  # sympy.physics.mechanics' multiplier
    assert EX2.parameter("FAx") == "F_Ax" and EX2.parameter("I_1") == "I1"
    assert EX2.parameter("g") == "g" and EX2.parameter("G") == "G"  # case counts
    assert EX1.parameter("G") is None
    for entry in ex1.table:  # every "in code" name of the notation page that the checks use
        if entry.name in EX1.label or entry.name in ("x1", "theta", "lam"):
            assert EX1.parameter(entry.name) or EX1.function(entry.name)
    assert "did you mean f_1x (lib.symbols.ex1.f1x)?" in answers._did_you_mean("F1x", EX1)
    assert "exercise 2" in answers._did_you_mean("m3", EX1)


def test_labels_are_the_book_s_notation():
    assert answers.labelled(EX1, ["x1_ddot", "theta_dot", "lam"]) == "ẍ1, θ̇, λ"
    assert answers.labelled(EX2, ["tau", "F_Ax"]) == "τ, F_Ax"
