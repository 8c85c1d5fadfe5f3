"""The practice problems' judges, one per kind, on the homework's machinery: an answer read by
:func:`~lib.grading.answers.residuals` and :func:`~lib.grading.answers.in_placeholders` in the
problem's own :class:`~lib.grading.answers.Exercise`, solved at the points by
:mod:`lib.grading.evaluation` and compared with the fingerprints.

- ``motion`` (:func:`grade_motion`): equations that determine the accelerations (and the
  multipliers, in any convention — a constant multiple of the reference's, either sign); the
  constraints at acceleration level are added when an answer in Cartesian coordinates leaves
  them out, as for the homework's 1b.
- ``quantities`` (:func:`grade_quantities`): named values (pin forces, torques, a tension, a
  closure) as a dict ``{"F_O": (Fx, Fy), "N": ...}`` (keys matched by spelling), one bare
  expression for a problem of one quantity, or equations linear in the unknowns; each quantity
  earns its share of the points.
- ``equivalence`` (:func:`grade_equivalence`): two answers and the matrices that combine one's
  equations into the other's, checked at random points of every variable; half the points per
  direction, each credited only if both answers are right.

Every wrong answer says why; a recognised mistake is named with its hint (``Result.mistakes``:
``"<key>.<id>"``); an equation multiplied by a factor that vanishes at some state loses rank
at the special angles, and the state is named.

>>> from lib.grading import practice
>>> x, theta, *_others = practice.symbols("cart_pendulum_lagrange")
>>> try:
...     grade_motion("cart_pendulum_lagrange", [x.diff(t)], practice.load())
... except Wrong as wrong:
...     print(wrong.message[:60])
answer_cart_pendulum_lagrange contains no acceleration (no s
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
import sympy as sp
from sympy.core.function import AppliedUndef

from lib.grading.answers import in_placeholders, labelled, matrix_of, residuals, scalar, spelling_of
from lib.grading.evaluation import (
    check_rank,
    compare,
    compile_answer,
    linear_system,
    matches,
    solve,
)
from lib.grading.feedback import Result, Undecided, Wrong, describe, text_of
from lib.grading.language import _
from lib.grading.practice import exercise, problem
from lib.symbols import t

__all__ = ["JUDGES", "grade_equivalence", "grade_motion", "grade_quantities", "t"]



def _equations() -> str:
    """What an answer of equations should be, for the feedback."""
    return _("a list of equations (sp.Eq, or expressions meaning \"= 0\"), a column Matrix, or "
             "one Eq between matrices")


def _recognised_text(mistake) -> str:
    return _("✗ Recognised a common mistake: {name}. {hint}").format(
        name=_(mistake["name"]), hint=_(mistake["hint"]))


def _recognised(values, entry, tol):
    for mistake in entry.get("mistakes", []):
        if matches(values, mistake["values"], tol):
            return mistake
    return None


# =========================================================================== motion
def _coordinates(entry):
    return [e["name"] for e in entry["symbols"] if e["role"] in ("angles", "coordinates")]


def _with_constraints(A, b, unknowns, entry, n):
    """Append c̈ = 0 (numbers per point, from the fingerprints) when the answer alone does
    not determine its unknowns: the statement's constraint, not an answer."""
    rows = entry.get("constraints") or []
    if not rows or solve(A, b).rank >= len(unknowns):
        return A, b, unknowns, ""
    keys = list(unknowns)
    for row in rows:
        keys += [k for k in row["A"] if k not in keys]
    extended = np.zeros((n, A.shape[1] + len(rows), len(keys)))
    extended[:, :A.shape[1], :len(unknowns)] = A
    rhs = np.zeros((n, len(rows)))
    for i, row in enumerate(rows):
        for key, values in row["A"].items():
            extended[:, A.shape[1] + i, keys.index(key)] = values
        rhs[:, i] = row["b"]
    return extended, np.concatenate([b, rhs], axis=1), keys, \
        _("(The constraint at acceleration level, c̈ = 0, was added.)")


def motion_values(key, answer, data, name=None):
    """(the accelerations, the multipliers' values, the answer's placeholders, a note) of an
    answer of equations of motion at the problem's points; raises Wrong."""
    entry, ex = problem(key, data), exercise(key, data)
    name = name or f"answer_{key}"
    plain = in_placeholders(residuals(answer, name, _equations()), ex, name)
    accelerations = [c + "_ddot" for c in _coordinates(entry)]
    multipliers = entry["multipliers"]
    if not plain.used & set(accelerations):
        raise Wrong(_("{name} contains no acceleration (no second time derivative such as "
                      "q.diff(t, 2)): equations of motion determine the accelerations.").format(
                          name=name))
    points = entry["points"]
    n = len(next(iter(points.values())))
    unknowns = [k for k in (*accelerations, *multipliers) if k in plain.used]
    linear = linear_system(compile_answer(plain, ex), points, unknowns, n)
    if linear.nonlinear:
        raise Wrong(_("{name} is not linear in {unknowns}: equations of motion are linear in "
                      "the accelerations (and the multipliers).").format(
                          name=name, unknowns=labelled(ex, linear.nonlinear)))
    A, b, unknowns, note = _with_constraints(linear.A, linear.b, unknowns, entry, n)
    solution = solve(A, b)
    if solution.zero_rows:
        raise Wrong(_("Equation {rows} of {name} contains no acceleration and is not zero at "
                      "the test states: it is not an equation of motion.").format(
                          rows=", ".join(map(str, solution.zero_rows)), name=name))
    check_rank(solution, unknowns, points, ex, name, _("the accelerations"))
    if not solution.consistent.all():
        raise Wrong(_("{name} is inconsistent: no accelerations satisfy all of its equations at "
                      "{count} of {total} test points.").format(
                          name=name, count=int((~solution.consistent).sum()), total=n))
    values = dict(zip(unknowns, solution.u.T, strict=True))
    missing = [k for k in accelerations if k not in values]
    if missing:
        raise Wrong(_("{name} does not determine {unknowns}: the equations must determine "
                      "every coordinate's acceleration.").format(
                          name=name, unknowns=labelled(ex, missing)))
    lam = {k: values.pop(k) for k in multipliers if k in values}
    return values, lam, plain, note


def _convention(lam, entry, ex) -> str:
    notes = []
    for key, value in lam.items():
        k = labelled(ex, [key])
        reference = entry["reference"][key]
        usable = np.abs(reference) > 1e-6 * (np.sqrt(np.mean(reference**2)) + 1e-12)
        ratio = value[usable] / reference[usable]
        if usable.any() and np.allclose(ratio, ratio[0], rtol=1e-6):
            factor = float(ratio[0])
            notes.append(_("{multiplier} has the problem's convention (L̄ = T − V + λc).")
                         .format(multiplier=k) if abs(factor - 1) < 1e-6 else
                         _("{multiplier} is {factor} times the problem's (L̄ = T − V + λc): "
                           "another sign or scaling of the constraint, accepted.").format(
                               multiplier=k, factor=f"{factor:.4g}"))
        else:
            notes.append(_("{multiplier} is a state-dependent multiple of the problem's: fine, "
                           "the accelerations decide.").format(multiplier=k))
    return " ".join(notes)


def grade_motion(key, answer, data) -> Result:
    """The accelerations the answer determines, against the reference's at every point."""
    entry, ex = problem(key, data), exercise(key, data)
    values, lam, _plain, note = motion_values(key, answer, data)
    tol = data["tolerance"]
    comparison = compare(values, entry["reference"], tol)
    n = len(next(iter(entry["points"].values())))
    states = {state for state, _count in comparison.values()}
    if states == {"right"}:
        text = [_("Correct: your equations give the right {unknowns} at all {total} test "
                  "points.").format(unknowns=labelled(ex, list(values)), total=n),
                _convention(lam, entry, ex) if lam else "", note]
        return Result(key, "correct", entry["max_points"], entry["max_points"],
                      " ".join(x for x in text if x))
    if "wrong" not in states:
        raise Undecided(_("Your accelerations agree with the reference at most test points or "
                          "nearly: rounded numbers? A human will look at it."))
    mistake = _recognised(values, entry, tol)
    if mistake:
        raise Wrong(_recognised_text(mistake), (mistake["id"],))
    wrong = [k for k, (state, _count) in comparison.items() if state != "right"]
    text = _("Your equations solve for the accelerations, but {unknowns} differs from the "
             "reference at {count} of {total} test points. {hint}") if len(wrong) == 1 else \
        _("Your equations solve for the accelerations, but {unknowns} differ from the "
          "reference at {count} of {total} test points. {hint}")
    raise Wrong(text.format(unknowns=labelled(ex, wrong), total=n, hint=_(entry["hint"]),
                            count=max(comparison[k][1] for k in wrong)))


# =========================================================================== quantities
def _spelled(key) -> str:
    if isinstance(key, AppliedUndef):
        key = key.func.__name__
    elif isinstance(key, sp.Symbol):
        key = key.name
    return spelling_of(text_of(key)).casefold()


def _entries(value, count, label):
    if count == 1:
        if isinstance(value, (list, tuple)) and len(value) == 1:
            value = value[0]
        return [scalar(value, label)]
    if isinstance(value, sp.MatrixBase):
        value = list(value)
    if not isinstance(value, (list, tuple, np.ndarray)) or len(value) != count:
        raise Wrong(_("{name} is {what}; expected a pair (x, y) of components").format(
            name=label, what=describe(value)))
    return [scalar(v, label) for v in value]


def _mapping_values(key, answer: Mapping, entry, ex, points, n):
    """{component: values} of a dict answer, keys matched by spelling (a pair may be two
    keys); problems per quantity, and the keys that name nothing."""
    name = f"answer_{key}"
    by_spelling = {}
    for k in answer:
        by_spelling.setdefault(_spelled(k), []).append(k)
    values, problems, used = {}, {}, set()
    unknowns = {e["name"] for e in entry["symbols"] if e["role"] in ("unknowns", "multipliers")}
    for quantity, components in entry["quantities"].items():
        label = f"{name}[{quantity!r}]"
        given = by_spelling.get(_spelled(quantity))
        parts = [by_spelling.get(_spelled(c)) for c in components]
        if given:
            raw, keys_used = answer[given[0]], [given[0]]
        elif len(components) > 1 and all(parts):
            raw, keys_used = [answer[p[0]] for p in parts], [p[0] for p in parts]
        else:
            problems[quantity] = _("{name} has no {quantity}").format(name=name,
                                                                      quantity=repr(quantity))
            continue
        used.update(map(id, keys_used))
        try:
            plain = in_placeholders(_entries(raw, len(components), label), ex, label)
            left = sorted(plain.used & unknowns)
            if left:
                raise Wrong(_("{label} still contains the unknowns {unknowns}: in a dict every "
                              "value is solved").format(label=label, unknowns=", ".join(left)))
            table = compile_answer(plain, ex)(points, n)
        except Wrong as wrong:
            problems[quantity] = wrong.message.rstrip(".。")
            continue
        values |= dict(zip(components, table, strict=True))
    extra = sorted(text_of(k) for k in answer if id(k) not in used)
    return values, problems, extra


def _equation_values(key, answer, entry, ex, points, n):
    """{component: values} of equations linear in the unknowns, solved at every point."""
    name = f"answer_{key}"
    plain = in_placeholders(residuals(answer, name, _equations()), ex, name)
    declared = [e["name"] for e in entry["symbols"] if e["role"] in ("unknowns", "multipliers")]
    unknowns = [k for k in declared if k in plain.used]
    asked = [c for cs in entry["quantities"].values() for c in cs]
    if not unknowns or not set(asked) & set(unknowns):
        raise Wrong(_("{name} contains none of the unknowns {unknowns}; expected a dict "
                      "{{{keys}: ...}} or equations in the unknowns.").format(
                          name=name, unknowns=", ".join(asked),
                          keys=", ".join(repr(q) for q in entry["quantities"])))
    linear = linear_system(compile_answer(plain, ex), points, unknowns, n)
    if linear.nonlinear:
        raise Wrong(_("{name} is not linear in {unknowns}.").format(
            name=name, unknowns=labelled(ex, linear.nonlinear)))
    solution = solve(linear.A, linear.b)
    if solution.zero_rows:
        raise Wrong(_("Equation {rows} of {name} contains no unknown and is not zero at the "
                      "test states.").format(rows=", ".join(map(str, solution.zero_rows)),
                                             name=name))
    wanted = [k for k in unknowns if k in asked]
    determined = dict(zip(unknowns, solution.determined, strict=True))
    if not all(determined[k] for k in wanted) or \
            (solution.unbounded is not None and solution.unbounded.any()):
        check_rank(solution, unknowns, points, ex, name, _("them"))
    if not solution.consistent.all():
        raise Wrong(_("{name} is inconsistent at {count} of {total} test points.").format(
            name=name, count=int((~solution.consistent).sum()), total=n))
    values = dict(zip(unknowns, solution.u.T, strict=True))
    problems = {q: _("{name} does not contain {components}").format(
        name=name, components=", ".join(cs))
        for q, cs in entry["quantities"].items() if not all(c in values for c in cs)}
    return {k: values[k] for k in wanted}, problems, []


def grade_quantities(key, answer, data) -> Result:
    """Each determined quantity against the reference, with its share of the points."""
    entry, ex = problem(key, data), exercise(key, data)
    points = entry["points"]
    n = len(next(iter(points.values())))
    quantities = entry["quantities"]
    if isinstance(answer, Mapping):
        values, problems, extra = _mapping_values(key, answer, entry, ex, points, n)
    elif len(quantities) == 1 and isinstance(answer, (sp.Expr, int, float)) and not \
            (in_placeholders([scalar(answer, "answer")], ex, f"answer_{key}").used &
             {e["name"] for e in entry["symbols"] if e["role"] == "unknowns"}):
        values, problems, extra = _mapping_values(key, {next(iter(quantities)): answer}, entry,
                                                  ex, points, n)
    else:
        values, problems, extra = _equation_values(key, answer, entry, ex, points, n)
    tol = data["tolerance"]
    comparison = compare(values, entry["reference"], tol)
    share = entry["max_points"] / len(quantities)
    right, close, wrong, texts = [], [], [], []
    for quantity, components in quantities.items():
        if quantity in problems:
            wrong.append(quantity)
            texts.append(_("{quantity}: {problem}.").format(quantity=quantity,
                                                             problem=problems[quantity]))
            continue
        states = {comparison[c][0] for c in components}
        (right if states == {"right"} else wrong if "wrong" in states else close).append(
            quantity)
    score = share * len(right)
    if right:
        texts.insert(0, _("{quantities}: right at all {total} test points.").format(
            quantities=", ".join(right), total=n))
    if wrong and not problems.keys() & set(wrong):
        off = {c: values[c] for q in wrong for c in quantities[q]}
        mistake = _recognised(off, entry, tol)
        if mistake:
            texts.append(_recognised_text(mistake))
            return Result(key, "wrong", score, entry["max_points"], " ".join(texts),
                          (mistake["id"],))
        text = _("{quantities}: differs from the reference. {hint}") if len(wrong) == 1 else \
            _("{quantities}: differ from the reference. {hint}")
        texts.append(text.format(quantities=", ".join(wrong), hint=_(entry["hint"])))
    if close:
        texts.append(_("{quantities}: right at most test points or nearly — a human will look "
                       "at it.").format(quantities=", ".join(close)))
    if extra:
        texts.append(_("(Ignored keys, which name no quantity: {keys}.)").format(
            keys=", ".join(extra)))
    verdict = "undecided" if close else "correct" if not wrong else "wrong"
    if verdict == "correct":
        texts[0] = _("Correct: {sentence}").format(sentence=texts[0])
    return Result(key, verdict, score, entry["max_points"], " ".join(texts))


# =========================================================================== equivalence
def _own(sub, answer, label, data, P, n):
    """(verdict, why, residual values at the identity points or None) of an answer inside a
    proof, judged as the answer to its own problem."""
    try:
        result = grade_motion(sub, answer, data)
        verdict, why = result.verdict, result.feedback
    except Wrong as wrong:
        verdict, why = "wrong", wrong.message
    except Undecided as undecided:
        verdict, why = "undecided", str(undecided)
    try:
        plain = in_placeholders(residuals(answer, label, _equations()), exercise(sub, data),
                                label)
        return verdict, why, plain, compile_answer(plain, exercise(sub, data))(P, n)
    except Wrong as wrong:
        return "wrong", wrong.message, None, None


def _identity(terms, rhs, tol):
    total = terms.sum(axis=1) - rhs
    scale = np.abs(terms).sum(axis=1) + np.abs(rhs)
    ok = np.abs(total) <= tol * scale + 1e-12
    if ok.all():
        return ""
    row = int(np.nonzero(~ok.all(axis=1))[0][0])
    return _("row {row} fails at {count} of {total} test points").format(
        row=row + 1, count=int((~ok[row]).sum()), total=ok.shape[1])


def _matrix(value, shape, label, ex, P, n):
    flat = [x for row in matrix_of(value, shape, label) for x in row]
    plain = in_placeholders(flat, ex, label)
    return compile_answer(plain, ex)(P, n).reshape(shape[0], shape[1], n)


def grade_equivalence(key, answer, data) -> Result:
    """Both directions of the proof, half the points each."""
    entry, ex = problem(key, data), exercise(key, data)
    name = f"answer_{key}"
    wanted = ("a", "b", "b_implies_a", "a_implies_b")
    if not isinstance(answer, Mapping):
        raise Wrong(_("{name} is {what}; expected a dict with the keys {keys}.").format(
            name=name, what=describe(answer), keys=", ".join(map(repr, wanted))))
    P = entry["identity_points"]
    n = len(next(iter(P.values())))
    own = {}
    for side in ("a", "b"):
        if side not in answer:
            own[side] = ("wrong", _("{name} has no key {key}").format(name=name, key=repr(side)),
                         None, None)
        else:
            own[side] = _own(entry[side], answer[side], f"{name}[{side!r}]", data, P, n)
    half, tol = entry["max_points"] / 2, data["tolerance"]["identity"]
    total, texts, undecided = 0.0, [], False
    for title, direction in (("(b) ⇒ (a), T·E_b = E_a", "b_implies_a"),
                             ("(a) ⇒ (b), E_b(λ*) = C·E_a", "a_implies_b")):
        broken = [s for s, o in own.items() if o[3] is None]
        if broken:
            texts.append(_("{title}: cannot be checked — {why}").format(
                title=title, why=own[broken[0]][1]))
            continue
        if direction not in answer:
            texts.append(_("{title}: 0 — {name} has no {key}.").format(
                title=title, name=name, key=repr(direction)))
            continue
        try:
            why = _direction(direction, answer[direction], own, entry, ex, P, n, tol, name, data)
        except Wrong as wrong:
            texts.append(_("{title}: 0 — {why}").format(title=title, why=wrong.message))
            continue
        if why:
            texts.append(_("{title}: 0 — the identity does not hold ({why}).").format(
                title=title, why=why))
            continue
        bad = [s for s, o in own.items() if o[0] != "correct"]
        if bad:
            undecided |= own[bad[0]][0] == "undecided"
            texts.append(_("{title}: 0 — the identity holds, but your {key} is not right as the "
                           "answer to {problem}: {why}.").format(
                               title=title, key=repr(bad[0]), problem=entry[bad[0]],
                               why=own[bad[0]][1].split(". ")[0]))
            continue
        total += half
        texts.append(_("{title}: holds (numerically, at {total} random points), {points} "
                       "points.").format(title=title, total=n, points=f"{half:g}"))
    verdict = "undecided" if undecided else "correct" if total == entry["max_points"] else "wrong"
    return Result(key, verdict, total, entry["max_points"], " ".join(texts))


def _direction(direction, value, own, entry, ex, P, n, tol, name, data):
    E_a, E_b = own["a"][3], own["b"][3]
    label = f"{name}[{direction!r}]"
    if direction == "b_implies_a":
        T = _matrix(value, (len(E_a), len(E_b)), label, ex, P, n)
        return _identity(T * E_b[None], E_a, tol)
    if not isinstance(value, Mapping) or not {"lam", "C"} <= set(value):
        raise Wrong(_("{name} must be a dict {{\"lam\": λ*, \"C\": C}}; got {what}.").format(
            name=label, what=describe(value)))
    multipliers = [e["name"] for e in entry["symbols"] if e["role"] == "multipliers"]
    plain = in_placeholders([scalar(value["lam"], f"{label}['lam']")], ex, f"{label}['lam']")
    lam = compile_answer(plain, ex)(P, n)[0]
    b_ex = exercise(entry["b"], data)
    E_star = compile_answer(own["b"][2], b_ex)(dict(P) | {multipliers[0]: lam}, n)
    C = _matrix(value["C"], (len(E_star), len(E_a)), f"{label}['C']", ex, P, n)
    return _identity(C * E_a[None], E_star, tol)


JUDGES = {"motion": grade_motion, "quantities": grade_quantities,
          "equivalence": grade_equivalence}
