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


def test_in_order_collects_by_keys_and_keeps_the_sum():
    x, y, a, b = sp.symbols("x y a b")
    expr = a * y + b * x + 3 + a * x + sp.sin(a)
    terms = show.in_order(expr, [x, y])
    assert terms[:2] == [x * (a + b), a * y]
    assert sp.expand(sum(terms) - expr) == 0
    with pytest.raises(ValueError, match="not in keys"):
        show.in_order(x**2 + y, [x, y])  # x² is a power of a key, not a multiple of one


def test_fitted_puts_fewer_terms_on_a_line_after_a_long_left_side():
    terms = list(sp.symbols("a_1:13"))
    short = show.fitted("s", terms).data.count(r"\\")
    long = show.fitted("s_{" + "x" * 30 + "}", terms).data.count(r"\\")
    assert short < long
    # every line but the last is as full as the budget allows
    assert show.glyphs(show.fitted("s", terms).data.split(r"\\")[0]) <= show.LINE_GLYPHS + 8


def test_proof_shows_a_combination_row_by_row(monkeypatch):
    from lib.exercise1 import equivalence

    shown = []
    monkeypatch.setattr("IPython.display.display", lambda obj: shown.append(obj))
    step = equivalence.b_implies_a()[0]
    show.proof([step], keys=[ex1.x1.diff(t, 2)], row_names={"E_a": list(equivalence.E_A)})
    texts = [getattr(obj, "data", "") for obj in shown]
    assert texts[0].startswith("**Step 1.**")
    assert any(r"\begin{aligned}" in text for text in texts) == (step.combination is not None)
    assert texts[-1].endswith(r"\checkmark")
