"""Typeset sympy results in the notebooks: one look for every chapter.

Time derivatives print with dots (ẋ₁, θ̈) and functions of time without their ``(t)``, as in
sympy.physics.mechanics' ``vlatex``; each output is a ``text/latex`` display that MathJax
typesets in the live notebook and in the HTML book alike.

>>> from lib.symbols import ex1, t
>>> latex(ex1.theta.diff(t, 2) + ex1.x1)
'x_{1} + \\\\ddot{\\\\theta}'
"""

from __future__ import annotations

import sympy as sp
from IPython.display import Markdown, Math
from sympy.physics.vector.printing import vlatex

__all__ = ["equation", "latex", "proof", "table"]


def latex(expr) -> str:
    """LaTeX of a sympy object with dot notation for time derivatives."""
    return vlatex(expr)


def equation(lhs, rhs, *more) -> Math:
    """Display ``lhs = rhs (= more ...)``; lhs may be a LaTeX string or a sympy object.

    >>> import sympy as sp
    >>> equation("J", sp.Matrix([[0, -1], [1, 0]])).data
    'J = \\\\left[\\\\begin{matrix}0 & -1\\\\\\\\1 & 0\\\\end{matrix}\\\\right]'
    """
    parts = [lhs if isinstance(lhs, str) else latex(lhs), *(latex(x) for x in (rhs, *more))]
    return Math(" = ".join(parts))


def table(entries) -> Markdown:
    """A Markdown table of :class:`lib.symbols.Entry` rows: symbol, code name, meaning, unit."""
    lines = ["| symbol | in code | meaning | unit |", "| --- | --- | --- | --- |"]
    for e in entries:
        lines.append(f"| ${latex(e.symbol)}$ | `{e.name}` | {e.meaning} | {e.unit} |")
    return Markdown("\n".join(lines))


def proof(steps, *, largest: int = 120) -> None:
    """Display the steps of a machine-checked proof (:class:`lib.exercise1.equivalence.Step`): each
    claim, the two sides when they are short enough to read (at most ``largest`` operations),
    and the residual lhs − rhs the computer reduced — 0 when the step holds.

    Raises AssertionError if a step does not hold, so a page can never show a false step as
    true: the notebook (and the book build) fails instead.
    """
    from IPython.display import display

    for number, step in enumerate(steps, 1):
        display(Markdown(f"**Step {number}.** {step.claim}"))
        small = all(sp.count_ops(sp.sympify(side)) <= largest for side in (step.lhs, step.rhs))
        if small:
            display(equation(step.lhs, step.rhs))
        residual = step.residual
        verdict = r"\quad\checkmark" if step.holds else r"\quad\text{(does not hold)}"
        display(Math(r"\text{left} - \text{right} = " + latex(residual) + verdict))
        if not step.holds:
            raise AssertionError(f"step {number} does not hold: {step.claim}")
