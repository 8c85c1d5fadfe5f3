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

__all__ = ["Written", "equation", "latex", "multiline", "proof", "table", "written"]


def latex(expr, **settings) -> str:
    """LaTeX of a sympy object with dot notation for time derivatives; ``settings`` go to the
    printer (``order="none"`` keeps the order of :func:`written`)."""
    return vlatex(expr, **settings)


class Written(sp.Add):
    """A sum whose terms print in the order they were given (see :func:`written`)."""


def written(*terms) -> Written:
    r"""A sum kept in the order a person writes it, for display only (``evaluate=False``);
    :func:`equation` and :func:`multiline` print it in that order (any other expression in
    sympy's usual order).

    >>> x, h, lam = sp.symbols("x h lambda")
    >>> equation("c", written(x**2, -h**2)).data
    'c = x^{2} - h^{2}'
    >>> equation("c", x**2 - h**2).data
    'c = - h^{2} + x^{2}'
    >>> equation("L", lam * written(x**2, -h**2)).data
    'L = \\lambda \\left(x^{2} - h^{2}\\right)'
    """
    return Written(*terms, evaluate=False)


def _tex(x) -> str:
    if isinstance(x, str):
        return x
    written_order = any(isinstance(e, Written) for e in sp.preorder_traversal(x))
    return latex(x, order="none") if written_order else latex(x)


def equation(lhs, rhs, *more) -> Math:
    r"""Display ``lhs = rhs (= more ...)``; lhs may be a LaTeX string or a sympy object. A sum
    built by :func:`written` keeps its order.

    >>> import sympy as sp
    >>> equation("J", sp.Matrix([[0, -1], [1, 0]])).data
    'J = \\left[\\begin{matrix}0 & -1\\\\1 & 0\\end{matrix}\\right]'
    """
    return Math(" = ".join(_tex(x) for x in (lhs, rhs, *more)))


def multiline(lhs, rhs, *, per_line: int = 3) -> Math:
    r"""Display ``lhs = rhs`` with a long sum broken after every ``per_line`` terms and aligned
    on the equals sign, so that it fits the text column. ``rhs`` is a sympy expression (its
    terms are split) or a list of terms in the order a person writes them.

    >>> x, y, z = sp.symbols("x y z")
    >>> print(multiline("s", [x, y, -z], per_line=2).data)
    \begin{aligned} s ={} & x + y \\ & - z \end{aligned}
    """
    if isinstance(rhs, (list, tuple)):
        terms = list(rhs)
    else:  # in the order the printer writes the sum (a Written sum: its own)
        terms = list(rhs.args) if isinstance(rhs, Written) else rhs.as_ordered_terms()
    if not terms:
        raise ValueError("multiline: rhs has no terms")
    if per_line < 1:
        raise ValueError(f"multiline: per_line must be at least 1, got {per_line}")
    signed = []
    for k, term in enumerate(terms):
        tex = _tex(term)
        if k > 0:  # the sign between terms, spaced as a person writes it
            tex = "- " + tex[1:].lstrip() if tex.startswith("-") else "+ " + tex
        signed.append(tex)
    lines = [" ".join(signed[k:k + per_line]) for k in range(0, len(signed), per_line)]
    return Math(rf"\begin{{aligned}} {_tex(lhs)} ={{}} & " + r" \\ & ".join(lines)
                + r" \end{aligned}")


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
