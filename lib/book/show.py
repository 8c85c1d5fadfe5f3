"""Typeset sympy results in the notebooks: one look for every chapter.

Time derivatives print with dots (ẋ₁, θ̈) and functions of time without their ``(t)``, as in
sympy.physics.mechanics' ``vlatex``; each output is a ``text/latex`` display that MathJax
typesets in the live notebook and in the HTML book alike.

>>> from lib.symbols import ex1, t
>>> latex(ex1.theta.diff(t, 2) + ex1.x1)
'x_{1} + \\\\ddot{\\\\theta}'
"""

from __future__ import annotations

import re

import sympy as sp
from IPython.display import Markdown, Math
from sympy.physics.vector.printing import vlatex

__all__ = ["LINE_GLYPHS", "Written", "equation", "fitted", "glyphs", "in_order", "latex",
           "multiline", "proof", "sides", "table", "written"]


# A multiplier a problem file names "lam" (Python has no λ keyword to spare: `lambda`) is λ on
# the page, as "lam1" or "lam_1" is λ₁.
_MULTIPLIER_NAME = re.compile(r"lam(?:_?(\d+))?")


def latex(expr, **settings) -> str:
    r"""LaTeX of a sympy object with dot notation for time derivatives; ``settings`` go to the
    printer (``order="none"`` keeps the order of :func:`written`). A symbol named ``lam``
    (``lam1``, ``lam_1``) is written λ (λ₁).

    >>> latex(2 * sp.Symbol("lam") * sp.Symbol("x") + sp.Symbol("lam_1"))
    '2 \\lambda x + \\lambda_{1}'
    """
    names = {}
    for symbol in getattr(expr, "free_symbols", ()):
        match = _MULTIPLIER_NAME.fullmatch(getattr(symbol, "name", ""))
        if match:
            names[symbol] = r"\lambda" + (f"_{{{match[1]}}}" if match[1] else "")
    if names:
        settings = {**settings, "symbol_names": {**names, **settings.get("symbol_names", {})}}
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


def in_order(expr, keys) -> list:
    """The terms of ``expr`` as a person writes them: those in each of ``keys`` collected, in the
    keys' order, then the rest (forces, gravity) in the printer's order. Their sum is ``expr``.

    >>> x, y, a, b = sp.symbols("x y a b")
    >>> in_order(a * y + b * x + 3 + a * x, [x, y])
    [x*(a + b), a*y, 3]
    """
    expr = sp.expand(expr)
    collected = sp.collect(expr, list(keys), evaluate=False)
    terms = [sp.factor_terms(collected.pop(k)) * k for k in keys if k in collected]
    rest = collected.pop(sp.S.One, sp.S.Zero)
    if collected:
        raise ValueError(f"in_order: terms in {sorted(map(str, collected))} are not in keys")
    terms += list(sp.Add.make_args(rest)) if rest != 0 else []
    return terms


def glyphs(tex: str) -> int:
    """About how many characters a LaTeX string shows: the measure :func:`fitted` breaks
    lines by (\\sin counts 3, another command 1, braces and the marks of scripts 0).

    >>> glyphs(r"\\sin{\\left(\\theta \\right)} x_{1}^{2}")  # sin(θ)x12
    9
    """
    tex = re.sub(r"\\(left|right|mathsf|text|big)\b", "", tex)
    tex = re.sub(r"\\(sin|cos)\b", "sin", tex)
    tex = re.sub(r"\\[a-zA-Z]+", "x", tex)
    return len(re.sub(r"[{}_^\s]", "", tex))


#: Glyphs that fit one line of a displayed equation in the text column at 1280 px
#: (688 px; tests/test_book.py measures the rendered widths).
LINE_GLYPHS = 52


def fitted(lhs, terms, *, budget: int = LINE_GLYPHS) -> Math:
    """:func:`multiline` with as many terms on a line as fit the column (about ``budget``
    glyphs, :func:`glyphs`): ``lhs = t₁ + t₂ + …`` broken where it must be.

    >>> x, y = sp.symbols("x y")
    >>> fitted("s", [x, y]).data
    '\\\\begin{aligned} s ={} & x + y \\\\end{aligned}'
    """
    terms = list(terms)
    if not terms:
        raise ValueError("fitted: terms is empty")
    widths = [glyphs(_tex(term)) + 2 for term in terms]
    per_line = 1
    while per_line < len(terms) and glyphs(_tex(lhs)) + max(
            sum(widths[k:k + per_line + 1]) for k in range(len(terms))) <= budget:
        per_line += 1
    return multiline(lhs, terms, per_line=per_line)


def _rows(x) -> list:
    return list(x) if isinstance(x, sp.MatrixBase) else [x]


def proof(steps, *, keys=(), row_names=None, largest: int = 40) -> None:
    """Display the steps of a machine-checked proof (:class:`lib.exercise1.equivalence.Step`) as a
    person writes them: each claim; for a step that combines rows (``step.combination``), row
    by row what the combination comes to (its terms :func:`in_order` of ``keys``, broken to
    fit) and the name of the residual it is (``row_names[step.rhs_name]``, else the name
    itself); otherwise the two sides when they are short enough to read (at most ``largest``
    operations); then the residual lhs − rhs the computer reduced — 0 when the step holds.

    Raises AssertionError if a step does not hold, so a page can never show a false step as
    true: the notebook (and the book build) fails instead.
    """
    from IPython.display import display

    row_names = row_names or {}
    for number, step in enumerate(steps, 1):
        display(Markdown(f"**Step {number}.** {step.claim}"))
        if not step.holds:
            raise AssertionError(f"step {number} does not hold: {step.claim}")
        if step.combination is not None:
            names = row_names.get(step.rhs_name, [step.rhs_name])
            for combination, name, result in zip(_rows(step.combination), names,
                                                 _rows(step.result), strict=True):
                terms = in_order(result, keys) if result != 0 else [sp.S.Zero]
                display(fitted(combination, terms))
                display(equation(combination, name))
        elif all(sp.count_ops(sp.sympify(side)) <= largest for side in (step.lhs, step.rhs)):
            display(equation(step.lhs, step.rhs))
        display(Math(r"\text{left} - \text{right} = " + latex(step.residual)
                     + r"\quad\checkmark"))


def sides(left, right, *, budget: int = LINE_GLYPHS) -> Math:
    r"""Display ``left = right`` (each a list of terms, in the order given): on one line when it
    fits the column (about ``budget`` glyphs), else the left side broken over aligned lines
    and the right side after an aligned equals sign.

    >>> x, y, F = sp.symbols("x y F")
    >>> sides([x, y], [F]).data
    'x + y = F'
    >>> sides(sp.symbols("a_1:30"), [F]).data.count(r"\\")  # three lines of a's, then = F
    4
    """
    left, right = list(left) or [sp.S.Zero], list(right) or [sp.S.Zero]
    one_line = f"{_signed(left)} = {_signed(right)}"
    if glyphs(one_line) <= budget:
        return Math(one_line)
    rows, row, width = [], [], 0
    for tex in _signed(left, joined=False):
        w = glyphs(tex) + 2
        if row and width + w > budget:
            rows.append(" ".join(row))
            row, width = [], 0
        row.append(tex)
        width += w
    rows.append(" ".join(row))
    rest = fitted("", right, budget=budget).data
    rest = rest.removeprefix(r"\begin{aligned}  ={} & ").removesuffix(r" \end{aligned}")
    return Math(r"\begin{aligned} & " + r" \\ & ".join(rows) + r" \\ ={} & "
                + rest + r" \end{aligned}")


def _signed(terms, joined: bool = True):
    """The terms' TeX with the signs between them, as :func:`multiline` writes them."""
    out = []
    for k, term in enumerate(terms):
        tex = _tex(term)
        if k > 0:
            tex = "- " + tex[1:].lstrip() if tex.startswith("-") else "+ " + tex
        out.append(tex)
    return " ".join(out) if joined else out
