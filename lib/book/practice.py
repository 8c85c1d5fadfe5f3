"""A chapter's practice problems on its page: the statement, the student's cells, the solution.

Each problem is defined once, in its file under ``lib/problems/practice/`` (:mod:`lib.problems`).
A chapter shows, per problem:

- :func:`statement` — the title, the points and the statement, from the fingerprints' public
  description (what the student's own checker reads), with the line that gives its symbols;
- the student's answer cell and check cell (``check("<key>", answer_<key>)``, the homework's own
  check: ✓/✗, the points, the hint that names a common mistake);
- :func:`solution` — the solution in a collapsed box, typeset from the problem's **reference
  derivation** (never in the graded homework, nor in the student edition, which has no
  :mod:`lib.problems`);
- :func:`reference_answer` — the same solution as an answer, so that the page checks that what
  it shows passes the checker (``grade(key, reference_answer(key)).verdict == "correct"``).

>>> from lib.grading.checks import grade
>>> grade("slider_crank_closure", reference_answer("slider_crank_closure")).verdict
'correct'
>>> "\\\\sigma" in solution("slider_crank_closure").data
True
"""

from __future__ import annotations

import functools

import sympy as sp
from IPython.display import Markdown

from lib.book import show
from lib.grading import practice as student
from lib.problems import lagrange, loader, newton_euler
from lib.problems.spec import Bodies, Closed, Equivalence, Lagrangian
from lib.symbols import t

__all__ = ["reference_answer", "solution", "statement", "symbols_line"]


def symbols_line(key: str) -> str:
    """The line of code that gives a problem's symbols, in the order its statement declares
    them: ``x, theta, M, m, l, g, F = symbols("cart_pendulum_lagrange")``."""
    names = [entry["name"] for entry in student.problem(key)["symbols"]]
    return f'{", ".join(names)} = symbols("{key}")'


def statement(key: str) -> Markdown:
    """The problem as the student reads it: title, points, statement, and where the answer
    goes."""
    entry = student.problem(key)
    return Markdown(
        f"**{entry['title']}** ({entry['max_points']:g} points)\n\n{entry['statement']}\n\n"
        f"Your symbols: `{symbols_line(key)}` (from `lib.grading.practice`); your answer: "
        f"`answer_{key}`, checked by `check(\"{key}\", answer_{key})`.")


# =========================================================================== the solution
def _accelerations(symbols) -> list:
    return [q.diff(t, 2) for q in symbols.of("angles", "coordinates")]


def _moves(term) -> bool:
    """Whether a term has a rate or an acceleration of a coordinate (the motion's side)."""
    return any(isinstance(d, sp.Derivative) for d in term.atoms(sp.Derivative))


def _equation(residual, symbols) -> str:
    """A residual as a person writes it: the motion's terms (accelerations first, collected)
    on the left, the applied forces and gravity on the right, broken to fit the column."""
    keys = _accelerations(symbols) + [q.diff(t) ** 2 for q in symbols.of("angles")]
    terms = show.in_order(residual, [k for k in keys if residual.has(k)])
    left = _fitting([term for term in terms if _moves(term)])
    right = _fitting([-term for term in terms if not _moves(term)])
    if left is None or right is None:
        return None
    return show.sides(left, right).data


def _shown_equation(residual, symbols) -> str:
    tex = _equation(residual, symbols)
    return _display(tex) if tex is not None else _too_long("0", residual).replace(
        "$0$ written out", "This equation written out")


def _fitting(terms) -> list | None:
    """The terms, each narrow enough for a line of the column: a term too wide is multiplied
    out into its own terms; None when even those do not fit (then the page says so rather
    than run off the column)."""
    out = []
    for term in terms:
        if show.glyphs(show.latex(term)) <= show.LINE_GLYPHS - 8:
            out.append(term)
            continue
        parts = list(sp.Add.make_args(sp.expand(term)))
        if any(show.glyphs(show.latex(p)) > show.LINE_GLYPHS - 8 for p in parts):
            return None
        out += parts
    return out


def _too_long(name: str, expr) -> str:
    return (f"(${name}$ written out has {sp.count_ops(expr)} operations, too long for a line "
            "of this page; the check cell takes it as sympy computes it.)")


def _display(tex: str) -> str:
    return f"$$\n{tex}\n$$"


#: A result longer than this many operations is not written out on the page: the solution
#: shows what it is made of (the energies, the generalized forces) and the equation it solves.
SHOWN_OPS = 400


def _written(name: str, expr) -> str:
    """``name = expr`` as the problem file writes it (not expanded), broken to fit."""
    terms = _fitting(list(expr.args) if isinstance(expr, sp.Add) else [expr])
    return _too_long(name, expr) if terms is None else _display(show.fitted(name, terms).data)


def generalized_forces(problem) -> dict:
    """Q_q of the problem's loads for each coordinate q: a force f at the point p gives
    f · ∂p/∂q, a torque τ on the angle α gives τ ∂α/∂q."""
    from lib.problems.spec import Force, Torque

    out = {}
    for q in problem.symbols.of("angles", "coordinates"):
        total = sp.S.Zero
        for load in problem.system.loads:
            if isinstance(load, Force):
                total += sum(f * sp.diff(p, q) for f, p in zip(load.f, load.at, strict=True))
            elif isinstance(load, Torque):
                total += load.value * sp.diff(load.angle, q)
        out[q] = total
    return out


def _lagrangian_solution(problem) -> list[str]:
    s, system = problem.symbols, problem.system
    bar = r"\bar L = T - V + \lambda c" if system.constraints else "L = T - V"
    lines = [f"The energies, ${bar}$, and the Euler–Lagrange equations "
             r"$\frac{\mathrm d}{\mathrm dt}\frac{\partial L}{\partial\dot q}"
             r" - \frac{\partial L}{\partial q} = Q_q$:",
             _written("T", system.T), _written("V", system.V)]
    lines += [_display(show.equation("c", c).data + r" = 0") for c in system.constraints]
    for q, Q in generalized_forces(problem).items():
        lines.append(_display(show.equation(f"Q_{{{show.latex(q)}}}", Q).data))
    residuals = lagrange.equations(system, s)
    if all(sp.count_ops(r) <= SHOWN_OPS for r in residuals):
        lines.append("Carried out:")
        lines += [_shown_equation(r, s) for r in residuals]
    else:
        lines.append(f"(Carried out, the equations have up to "
                     f"{max(sp.count_ops(r) for r in residuals)} operations: the check cell "
                     "takes them as sympy computes them from $L$.)")
    return lines


def _bodies_solution(problem) -> list[str]:
    s, system = problem.symbols, problem.system
    lines = ["The Newton–Euler equations of each body (force $x$, force $y$, moment about the "
             "origin $O$: the book's wrenches), linear in the unknown forces:"]
    equations = newton_euler.equations(system, s)
    for body, rows in zip(system.bodies, _chunks(equations, 3), strict=False):
        lines.append(f"*{body.name}:*")
        lines += [_shown_equation(_trig_tidy(r), s) for r in rows if r != 0]
    return lines


def _trig_tidy(expr):
    """sin² + cos² = 1 in a short residual (what a person would do before writing it)."""
    return sp.trigsimp(expr) if sp.count_ops(expr) <= SIMPLIFY_OPS else expr


def _chunks(items, n):
    return [items[k:k + n] for k in range(0, len(items), n)]


@functools.lru_cache(maxsize=32)
def _solved(key: str) -> dict:
    """The quantities a problem determines, as expressions: solved from its reference
    equations (those the problem names with a formula, e.g. N = −2lλ, after solving for λ)."""
    problem = loader.load(key)
    system, s = problem.system, problem.symbols
    if isinstance(system, Closed):
        return dict(system.values)
    if isinstance(system, Bodies):
        equations = [e for e in newton_euler.equations(system, s) if sp.expand(e) != 0]
        unknowns = newton_euler.unknowns_of(system, s)
    else:
        equations = lagrange.equations(system, s)
        equations += [c.diff(t, 2) for c in system.constraints]
        unknowns = [*s.of("unknowns"), *system.multipliers]
        if isinstance(problem.determine, dict):
            unknowns += _accelerations(s)
    A, b = sp.linear_eq_to_matrix([sp.expand(e) for e in equations], unknowns)
    solution = dict(zip(unknowns, A.LUsolve(b), strict=True))
    determine = problem.determine
    if isinstance(determine, dict):
        return {name: _tidy(expr.subs(solution)) for name, expr in determine.items()}
    by_name = {str(u): solution[u] for u in solution}
    out = {}
    for name in determine:
        parts = [by_name[n] for n in (f"{name}x", f"{name}y") if n in by_name]
        out[name] = tuple(_tidy(p) for p in parts) if parts else _tidy(by_name[name])
    return out


#: Expressions up to this many operations are simplified for the page; longer ones are shown
#: as the equations give them (simplify's time grows too fast for the book build).
SIMPLIFY_OPS = 300


def _tidy(expr):
    expr = sp.together(expr) if sp.count_ops(expr) <= SIMPLIFY_OPS else expr
    return sp.simplify(expr) if sp.count_ops(expr) <= SIMPLIFY_OPS else expr


def _quantities_lines(key: str) -> list[str]:
    lines = []
    for name, value in _solved(key).items():
        size = sum(sp.count_ops(v) for v in (value if isinstance(value, tuple) else (value,)))
        if size > SHOWN_OPS:
            lines.append(f"(${_label(name)}$ written out has {size} operations; it follows from "
                         "the equations above, which are linear in it.)")
            continue
        label = name.replace("_", "_{", 1) + "}" if "_" in name else name
        rows = [(f"{label}_{{{axis}}}" if "_" not in name else f"{label[:-1]}{axis}}}", part)
                for axis, part in zip("xy", value, strict=False)] \
            if isinstance(value, tuple) else [(_label(name), value)]
        for shown, part in rows:
            terms = _fitting(show.in_order(part, []) or [sp.S.Zero])
            lines.append(_too_long(shown, part) if terms is None
                         else _display(show.fitted(shown, terms).data))
    return lines


#: Quantities' names that are spelled out in code and written as a letter on the page.
LETTERS = {"lam": r"\lambda^*"}


def _label(name: str) -> str:
    """A quantity's name as the page writes it: ``omega`` → ω, ``w_x`` → w_x, ``lam`` → λ*,
    ``x_prime`` → x′."""
    if name.endswith("_prime"):
        return show.latex(sp.Symbol(name.removesuffix("_prime"))) + "'"
    return LETTERS.get(name) or sp.latex(sp.Symbol(name))


def _root(values):
    """The square root the values share (a closure's √(b² − a² sin² θ)), if one: its base."""
    bases = {p.base for v in values for p in sp.sympify(v).atoms(sp.Pow)
             if isinstance(p.base, sp.Add) and p.exp.is_Rational and p.exp.q == 2}
    return bases.pop() if len(bases) == 1 else None


def _closed_lines(problem) -> list[str]:
    """A Closed problem's values as its file writes them (its terms, not expanded), a shared
    square root named r (a branch's σ² = 1); a term too wide for the column is multiplied out."""
    values = problem.system.values
    base, r = _root(values.values()), sp.Symbol("r", positive=True)
    lines = []
    for name, value in values.items():
        if base is not None:
            value = value.replace(lambda e: e.is_Pow and e.base == base and e.exp.is_Rational
                                  and e.exp.q == 2, lambda e: r ** (2 * e.exp))
            value = value.xreplace({base: r**2})
        terms = list(sp.Add.make_args(value))
        if any(show.glyphs(show.latex(term)) > show.LINE_GLYPHS - 8 for term in terms):
            terms = list(sp.Add.make_args(sp.expand(value)))
        for sign in (n for n, spec in problem.ranges.items() if spec == [-1, 1]):
            terms = [term.subs(getattr(problem.symbols, sign) ** 2, 1) for term in terms]
        fitting = _fitting(terms)
        lines.append(_too_long(_label(name), value) if fitting is None
                     else _display(show.fitted(_label(name), fitting).data))
    if base is not None:
        lines.append(_display(show.equation("r", sp.sqrt(base)).data))
    return lines


def _solved_lines(key: str) -> list[str]:
    """What the problem asks for, solved from the equations above, when sympy solves them
    in a form short enough to read."""
    try:
        lines = _quantities_lines(key)
    except ValueError:  # an over-determined system sympy cannot reduce symbolically
        return []
    return ["Solved for what the problem asks:", *lines] if lines else []


def _equivalence_lines(problem) -> list[str]:
    a, b = loader.load(problem.system.a), loader.load(problem.system.b)
    J = _map_jacobian(problem)
    return [f"With the map of *{b.title}* into *{a.title}* — "
            + ", ".join(f"${show.latex(k)} = {show.latex(v)}$"
                        for k, v in problem.system.map.items())
            + r" — every coordinate of $b$ is a function of $a$'s, $q_b = q_b(q_a)$, with the "
              r"Jacobian",
            _display(show.equation("J", J).data),
            r"The constraint holds identically along the map, so $J^{\mathsf T}\,\partial c/"
            r"\partial q_b = 0$: the multiplier's force does no work on $a$'s coordinates, "
            r"and the chain rule turns $b$'s Euler–Lagrange equations into $a$'s, "
            r"$E_a = J^{\mathsf T} E_b$ (the combination $T = J^{\mathsf T}$, with a zero "
            r"column for the constraint). Conversely $E_b(\lambda^*) = C\,E_a$ with "
            r"$C = M_b J M_a^{-1}$, $\lambda^*$ the multiplier at $a$'s accelerations:",
            _display(show.fitted(r"\lambda^*", show.in_order(_equivalence(problem.key)["lam"],
                                                             []) or [sp.S.Zero]).data)]


def _map_jacobian(problem):
    a = loader.load(problem.system.a)
    qa = sp.Matrix(a.symbols.of("angles", "coordinates"))
    b = loader.load(problem.system.b)
    qb = sp.Matrix([problem.system.map.get(q, q) for q in b.symbols.of("angles", "coordinates")])
    return qb.jacobian(qa)


@functools.lru_cache(maxsize=8)
def _equivalence(key: str) -> dict:
    """The reference answer of an equivalence problem: both formulations' equations, T = Jᵀ
    and (λ*, C), derived symbolically from the two problems' references."""
    problem = loader.load(key)
    a, b = loader.load(problem.system.a), loader.load(problem.system.b)
    Ea = sp.Matrix(lagrange.equations(a.system, a.symbols))
    Eb = sp.Matrix(lagrange.equations(b.system, b.symbols))
    J = _map_jacobian(problem)
    qa = a.symbols.of("angles", "coordinates")
    Ma = Ea.jacobian([q.diff(t, 2) for q in qa])
    qb = b.symbols.of("angles", "coordinates")
    Mb = Eb.jacobian([q.diff(t, 2) for q in qb])
    mapping = {**problem.system.map}
    moved = {}
    for q, expr in mapping.items():
        moved[q.diff(t, 2)] = expr.diff(t, 2)
        moved[q.diff(t)] = expr.diff(t)
        moved[q] = expr
    lam = b.system.multipliers[0]
    Eb_on_map = Eb.xreplace(moved).subs(moved)
    C = sp.simplify(Mb.xreplace(moved).subs(moved) * J * Ma.inv())
    # λ*: the value of λ that makes E_b on the map a combination of E_a (its one free row)
    residual = Eb_on_map - C * Ea
    lam_star = sp.simplify(sp.solve(residual[list(residual).index(next(
        r for r in residual if r.has(lam)))], lam)[0])
    T = J.T  # b's answer is its Euler–Lagrange equations, without the constraint
    return {"a": list(Ea), "b": list(Eb), "b_implies_a": T,
            "a_implies_b": {"lam": lam_star, "C": C}, "lam": lam_star}


def solution(key: str) -> Markdown:
    """The solution of a practice problem, typeset from its reference derivation: the energies
    and equations it starts from, and the quantities it asks for."""
    problem = loader.load(key)
    system = problem.system
    if isinstance(system, Equivalence):
        lines = _equivalence_lines(problem)
    elif isinstance(system, Closed):  # the way there (the problem's hint), then the values
        lines = [*([problem.hint] if problem.hint else []), *_closed_lines(problem)]
    elif isinstance(system, Bodies):
        lines = [*_bodies_solution(problem), *_solved_lines(key)]
    elif isinstance(system, Lagrangian) and problem.determine == "accelerations":
        lines = _lagrangian_solution(problem)
    else:
        lines = [*_lagrangian_solution(problem), *_solved_lines(key)]
    return Markdown("\n\n".join(lines))


def reference_answer(key: str):
    """The reference solution as an answer the checker reads (the page asserts that it is
    judged correct, so a solution shown is a solution the checker accepts)."""
    problem = loader.load(key)
    system = problem.system
    if isinstance(system, Equivalence):
        found = _equivalence(key)
        return {k: found[k] for k in ("a", "b", "b_implies_a", "a_implies_b")}
    if isinstance(system, Lagrangian) and problem.determine == "accelerations":
        return lagrange.equations(system, problem.symbols)
    if isinstance(system, Lagrangian) and not isinstance(problem.determine, dict):
        return lagrange.equations(system, problem.symbols)  # linear in the unknown torques
    if isinstance(system, Bodies):  # linear in the pin forces, the reactions and torques
        return [e for e in newton_euler.equations(system, problem.symbols) if e != 0]
    return _solved(key)
