"""lib.book.show: typeset output, and a proof display that refuses to show a false step."""

import pytest
import sympy as sp

from lib.book import show
from lib.exercise1.equivalence import Step
from lib.symbols import ex1, t


def test_dot_notation_for_time_derivatives():
    assert show.latex(ex1.theta.diff(t)) == r"\dot{\theta}"
    assert show.equation("q", ex1.x1).data == "q = x_{1}"


def test_proof_shows_true_steps_and_refuses_false_ones(capsys):
    true = Step("An identity.", sp.sin(ex1.theta) ** 2 + sp.cos(ex1.theta) ** 2, 1)
    show.proof([true])
    false = Step("Not an identity.", ex1.h, 2 * ex1.h)
    with pytest.raises(AssertionError, match="step 1 does not hold: Not an identity"):
        show.proof([false])


def test_symbol_table_lists_code_names_and_units():
    text = show.table(ex1.table[:2]).data
    assert "| $m_{1}$ | `m1` | mass of particle 1 | kg |" in text
