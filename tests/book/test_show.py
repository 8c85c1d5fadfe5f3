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


def test_written_keeps_the_order_a_person_writes_and_only_there():
    x1, x2, h, lam = sp.symbols("x_1 x_2 h lambda")
    c = show.written((x1 - x2) ** 2, -h**2)
    assert show.equation("c", c).data == r"c = \left(x_{1} - x_{2}\right)^{2} - h^{2}"
    assert show.equation("c", lam * c).data.endswith(
        r"\left(x_{1} - x_{2}\right)^{2} - h^{2}\right)")
    assert sp.simplify(c - ((x1 - x2) ** 2 - h**2)) == 0  # the same sum, only displayed in order
    # everything else prints in sympy's usual order
    assert show.equation("c", (x1 - x2) ** 2 - h**2).data.startswith("c = - h^{2}")


def test_multiline_breaks_a_sum_after_every_per_line_terms_and_keeps_its_value():
    x, y, z, w = sp.symbols("x y z w")
    shown = show.multiline("s", x + 2 * y - z - w, per_line=2).data
    lines = shown.removeprefix(r"\begin{aligned} s ={} & ").removesuffix(r" \end{aligned}")
    rows = lines.split(r" \\ & ")
    assert len(rows) == 2
    # the printer's order, with every sign kept between the terms
    assert rows == ["- w + x", "+ 2 y - z"]
    assert show.multiline("s", [x, -y], per_line=1).data == \
        r"\begin{aligned} s ={} & x \\ & - y \end{aligned}"


@pytest.mark.parametrize("rhs,per_line,message", [
    ([], 2, "rhs has no terms"), ([sp.Symbol("x")], 0, "per_line must be at least 1")])
def test_multiline_rejects_what_it_cannot_break(rhs, per_line, message):
    with pytest.raises(ValueError, match=message):
        show.multiline("s", rhs, per_line=per_line)
