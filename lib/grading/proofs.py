"""The proofs of 1d and 1e: identities between the student's own equations, checked at random
points and confirmed symbolically.

Each direction of a proof (T·E_b = E_a, E_b(λ*) = C·E_a, M·E_c = E_a, W·E_a = E_c) is evaluated
at points of every variable of exercise 1, drawn with the seed the fingerprints give
(:func:`_identity_points`), and, when it holds there, confirmed symbolically under a short time
limit of its own (:data:`CONFIRM_TIME`). A direction earns 7.5 points when it holds and the
equations it combines are right as answers to their own parts.

>>> from lib.grading import checks
>>> result = grade_1d({"a": None}, checks.load_fingerprints())
>>> result.verdict, result.points
('wrong', 0.0)
"""

from __future__ import annotations

import functools
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np
import sympy as sp
from sympy.polys.fields import sfield

from lib import homework
from lib.grading.answers import EX1, EXPECTED, Plain, in_placeholders, matrix_of, residuals, scalar
from lib.grading.equations import grade_motion, q2_ddot
from lib.grading.evaluation import compile_answer
from lib.grading.feedback import Result, Undecided, Wrong, describe
from lib.grading.language import _
from lib.grading.timelimit import TimeLimit, time_is_up, time_limit

__all__ = ["CONFIRM_TIME", "grade_1d", "grade_1e"]

#: Seconds for the symbolic confirmation of one identity of 1d or 1e.
CONFIRM_TIME = 0.3


@functools.lru_cache(maxsize=4)
def _identity_points(seed: int, n: int) -> dict:
    """Random values of every variable of exercise 1 — accelerations and λ independent of the
    state — with particle 2 on the coordinate map (up to its accelerations)."""
    rng = np.random.default_rng(seed)
    P = {"m1": rng.uniform(0.5, 3, n), "m2": rng.uniform(0.5, 3, n),
         "h": rng.uniform(0.4, 2, n), "g": rng.uniform(5, 15, n)}
    for key in ("x1", "y1", "x1_dot", "y1_dot", "theta_dot", "f1x", "f1y", "f2x", "f2y",
                "x1_ddot", "y1_ddot", "theta_ddot", "lam"):
        P[key] = rng.uniform(-3, 3, n)
    P["theta"] = rng.uniform(-np.pi, np.pi, n)
    h, s, c, w = P["h"], np.sin(P["theta"]), np.cos(P["theta"]), P["theta_dot"]
    P |= {"x2": P["x1"] + h * c, "y2": P["y1"] + h * s,
          "x2_dot": P["x1_dot"] - h * s * w, "y2_dot": P["y1_dot"] + h * c * w}
    P["x2_ddot"], P["y2_ddot"] = q2_ddot(h, P["theta"], w, P["x1_ddot"], P["y1_ddot"],
                                         P["theta_ddot"])
    return P


@dataclass
class _Own:
    """answer_1a/1b/1c inside a proof: its verdict as in its own part, and its residuals."""

    verdict: str  # as in its own part: "correct", "wrong" or "undecided"
    why: str
    plain: Plain | None = None  # None: it cannot even be evaluated
    E: np.ndarray | None = None  # the residuals at the identity points, (equations, n)


def _own(sub: str, answer, name: str, P, n, fp) -> _Own:
    try:
        result = grade_motion(sub, answer, fp)
        verdict, why = result.verdict, result.feedback
    except Wrong as wrong:
        verdict, why = "wrong", wrong.message
    except Undecided as undecided:
        verdict, why = "undecided", str(undecided)
    try:
        plain = in_placeholders(residuals(answer, name, EXPECTED[sub]), EX1, name)
        return _Own(verdict, why, plain, compile_answer(plain, EX1)(P, n))
    except Wrong as wrong:
        return _Own("wrong", wrong.message)


def _values(exprs: list, name: str, P, n):
    """Expressions of exercise 1 (entries of a matrix, λ*) in placeholders, and their values at
    the identity points."""
    plain = in_placeholders(exprs, EX1, name)
    return plain.exprs, compile_answer(plain, EX1)(P, n)


def _identity(terms, rhs, tol) -> tuple[bool, str]:
    """Whether Σ_j terms[i, j] = rhs[i] at every point, relative to the size of the terms:
    terms (rows, columns, n), rhs (rows, n)."""
    total = terms.sum(axis=1) - rhs
    scale = np.abs(terms).sum(axis=1) + np.abs(rhs)
    ok = np.abs(total) <= tol * scale + 1e-12
    if ok.all():
        return True, ""
    row = int(np.nonzero(~ok.all(axis=1))[0][0])
    return False, _("row {row} fails at {count} of {total} test points").format(
        row=row + 1, count=int((~ok[row]).sum()), total=ok.shape[1])


def _grade_proof(part, answer, fp) -> Result:
    """1d and 1e: two identities between the student's own equations, each 7.5 points when it
    holds and the equations it combines are right."""
    spec = _PROOFS[part]
    max_points = homework.part(part).points
    name = f"answer_{part}"
    if not isinstance(answer, Mapping):
        raise Wrong(_("{name} is {what}; expected a dict with the keys {keys}.").format(
            name=name, what=describe(answer), keys=", ".join(map(repr, spec["keys"]))))
    P = _identity_points(int(fp["parts"][part]["identity_seed"]),
                         int(fp["parts"][part]["identity_points"]))
    n = len(P["m1"])
    own = {}
    for key, sub in spec["equations"].items():
        label = f"{name}[{key!r}]"
        own[key] = _own(sub, answer[key], label, P, n, fp) if key in answer else \
            _Own("wrong", _("{name} has no key {key} (your {answer} belongs there)").format(
                name=name, key=repr(key), answer=f"answer_{sub}"))
    points, feedback, undecided = 0.0, [], False
    for title, key, holds in spec["directions"]:
        credit, text, open_ = _direction(part, title, key, holds, answer, own, P, n, fp)
        points += credit
        feedback.append(text)
        undecided |= open_
    verdict = "undecided" if undecided else "correct" if points == max_points else "wrong"
    return Result(part, verdict, points, max_points, " ".join(feedback))


def _direction(part, title, key, holds_for, answer, own, P, n, fp):
    """(points, feedback, undecided) of one direction of a proof."""
    name = f"answer_{part}[{key!r}]"
    broken = [k for k, o in own.items() if o.E is None]
    if broken:
        return 0.0, _("{title}: cannot be checked — {why}").format(
            title=title, why=_first_sentence(own[broken[0]].why)), False
    if key not in answer:
        return 0.0, _("{title}: 0 — {name} is missing.").format(title=title, name=name), False
    try:
        holds, why, symbolic = holds_for(answer[key], own, P, n, fp["tolerance"]["identity"],
                                         name)
    except Wrong as wrong:
        return 0.0, _("{title}: 0 — {why}").format(title=title, why=wrong.message), False
    if not holds:
        return 0.0, _("{title}: 0 — the identity does not hold ({why}).").format(
            title=title, why=why), False
    how = _("confirmed symbolically") if symbolic else _("confirmed numerically")
    for verdict in ("wrong", "undecided"):
        bad = [k for k, o in own.items() if o.verdict == verdict]
        if bad:
            sub = _PROOFS[part]["equations"][bad[0]]
            text = _("{title}: 0 — the identity holds ({how}), but your {answer} is wrong: "
                     "{why} Fix {part} first.") if verdict == "wrong" else \
                _("{title}: 0 — the identity holds ({how}), but your {answer} could not be "
                  "decided: {why}")
            return 0.0, text.format(title=title, how=how, answer=f"answer_{sub}", part=sub,
                                    why=_first_sentence(own[bad[0]].why)), \
                verdict == "undecided"
    return 7.5, _("{title}: holds ({how}), 7.5 points.").format(title=title, how=how), False


def _first_sentence(text: str) -> str:
    head = text.split(". ")[0].rstrip(".")
    return head[:300] + "."


def _matrix_values(value, shape, name, P, n):
    """A matrix answer's entries in placeholders (rows) and values, (rows, columns, n)."""
    flat, values = _values([x for row in matrix_of(value, shape, name) for x in row], name, P, n)
    rows = [flat[i * shape[1]:(i + 1) * shape[1]] for i in range(shape[0])]
    return rows, values.reshape(shape[0], shape[1], n)


def _b_implies_a(value, own, P, n, tol, name):
    """T·E_b = E_a with q2 on the coordinate map, λ free."""
    E_a, E_b = own["a"].E, own["b"].E
    T, T_values = _matrix_values(value, (3, len(E_b)), name, P, n)
    holds, why = _identity(T_values * E_b[None], E_a, tol)
    return holds, why, holds and _confirm(lambda: _symbolic_product(T, own["b"], own["a"]))


def _a_implies_b(value, own, P, n, tol, name):
    """E_b(λ = λ*) = C·E_a with q2 on the coordinate map."""
    if not isinstance(value, Mapping) or not {"lam", "C"} <= set(value):
        raise Wrong(_("{name} must be a dict {{\"lam\": λ*, \"C\": C}}; got {what}.").format(
            name=name, what=describe(value)))
    (lam,), (lam_values,) = _values([scalar(value["lam"], f"{name}['lam']")],
                                    f"{name}['lam']", P, n)
    E_b_star = compile_answer(own["b"].plain, EX1)(dict(P) | {"lam": lam_values}, n)
    C, C_values = _matrix_values(value["C"], (len(E_b_star), 3), f"{name}['C']", P, n)
    holds, why = _identity(C_values * own["a"].E[None], E_b_star, tol)
    return holds, why, holds and _confirm(lambda: _symbolic_a_implies_b(lam, C, own))


def _c_implies_a(value, own, P, n, tol, name):
    """M·E_c = E_a."""
    M, M_values = _matrix_values(value, (3, len(own["c"].E)), name, P, n)
    holds, why = _identity(M_values * own["c"].E[None], own["a"].E, tol)
    return holds, why, holds and _confirm(lambda: _symbolic_product(M, own["c"], own["a"]))


def _a_implies_c(value, own, P, n, tol, name):
    """W·E_a = E_c."""
    W, W_values = _matrix_values(value, (len(own["c"].E), 3), name, P, n)
    holds, why = _identity(W_values * own["a"].E[None], own["c"].E, tol)
    return holds, why, holds and _confirm(lambda: _symbolic_product(W, own["a"], own["c"]))


_PROOFS = {
    "1d": {"keys": ("a", "b", "b_implies_a", "a_implies_b"),
           "equations": {"a": "1a", "b": "1b"},
           "directions": (("(b) ⇒ (a), T·E_b = E_a", "b_implies_a", _b_implies_a),
                          ("(a) ⇒ (b), E_b(λ*) = C·E_a", "a_implies_b", _a_implies_b))},
    "1e": {"keys": ("a", "c", "c_implies_a", "a_implies_c"),
           "equations": {"a": "1a", "c": "1c"},
           "directions": (("(c) ⇒ (a), M·E_c = E_a", "c_implies_a", _c_implies_a),
                          ("(a) ⇒ (c), W·E_a = E_c", "a_implies_c", _a_implies_c))},
}


# --------------------------------------------------------------------------- symbolic check
def _confirm(compute) -> bool:
    """Run a symbolic confirmation under its own short time limit: True when it proves the
    identity, False when it cannot (too slow, or a form it does not reduce)."""
    try:
        with time_limit(CONFIRM_TIME):
            return bool(compute())
    except TimeLimit:
        if time_is_up():
            raise  # the whole check is out of time, not just the confirmation
        return False
    except (Exception, RecursionError):
        return False


_S, _C = sp.Dummy("S"), sp.Dummy("C")


def _on_the_map(expr):
    """Particle 2 by the coordinate map, with its rates and accelerations."""
    y = EX1.symbol
    h, th, w, a = y["h"], y["theta"], y["theta_dot"], y["theta_ddot"]
    s, c = sp.sin(th), sp.cos(th)
    return expr.xreplace({
        y["x2"]: y["x1"] + h * c, y["y2"]: y["y1"] + h * s,
        y["x2_dot"]: y["x1_dot"] - h * s * w, y["y2_dot"]: y["y1_dot"] + h * c * w,
        y["x2_ddot"]: y["x1_ddot"] - h * (c * w**2 + s * a),
        y["y2_ddot"]: y["y1_ddot"] - h * (s * w**2 - c * a)})


def _vanishes(expr) -> bool:
    """Whether an expression in the placeholders is identically zero: as a rational function of
    the variables with sin θ, cos θ as two more (sympy's sparse fields, exact and fast), whose
    numerator must be a multiple of sin² θ + cos² θ − 1."""
    th = EX1.symbol["theta"]
    kinds = (sp.sin, sp.cos, sp.tan, sp.cot, sp.sec, sp.csc)
    if any(f.args[0] != th for f in expr.atoms(*kinds)):
        expr = sp.expand_trig(expr)
    trig = {sp.sin(th): _S, sp.cos(th): _C, sp.tan(th): _S / _C, sp.cot(th): _C / _S,
            sp.sec(th): 1 / _C, sp.csc(th): 1 / _S}
    expr = expr.xreplace(trig)
    if th in expr.free_symbols:
        return False
    if expr == 0:
        return True
    f = sfield(expr)[1]
    numerator = f.numer
    ring = numerator.ring
    if _S not in ring.symbols or _C not in ring.symbols:
        return numerator == 0
    circle = ring(_S) ** 2 + ring(_C) ** 2 - 1
    return numerator.rem([circle]) == 0


def _symbolic_product(K, source: _Own, target: _Own) -> bool:
    """K·E_source − E_target ≡ 0, entry by entry."""
    E_s = [_on_the_map(e) for e in source.plain.exprs]
    E_t = [_on_the_map(e) for e in target.plain.exprs]
    K = [[_on_the_map(x) for x in row] for row in K]
    return all(_vanishes(sum((k * e for k, e in zip(row, E_s, strict=True)), sp.S.Zero) - E_t[i])
               for i, row in enumerate(K))


def _symbolic_a_implies_b(lam, C, own) -> bool:
    """E_b(λ*) − C·E_a ≡ 0, entry by entry."""
    lam = _on_the_map(lam)
    E_b = [_on_the_map(e).xreplace({EX1.symbol["lam"]: lam}) for e in own["b"].plain.exprs]
    E_a = [_on_the_map(e) for e in own["a"].plain.exprs]
    C = [[_on_the_map(x) for x in row] for row in C]
    return all(_vanishes(E_b[i] - sum((c * e for c, e in zip(row, E_a, strict=True)),
                                      sp.S.Zero))
               for i, row in enumerate(C))


def grade_1d(answer, fp):
    """1d: the proof that (a) and (b) are equivalent."""
    return _grade_proof("1d", answer, fp)


def grade_1e(answer, fp):
    """1e: the proof that (a) and (c) are equivalent."""
    return _grade_proof("1e", answer, fp)
