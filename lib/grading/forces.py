"""Part 2b judged: the actuation torque and the four pin forces, solved (a dict) or as the nine
Newton–Euler equations of the links.

Each quantity is judged on its own and earns its own credit (τ 8, each pin force 3), in the
inertia model that gives the most; the verdict follows the points. The keys of a dict are
matched by spelling (:func:`_quantities_of`), and keys that name nothing are ignored with a
note; pin forces of the opposite sign are named with the pin's meaning.

>>> from lib.grading import checks
>>> result = grade_2b({"tau": 0, "F_X": (0, 0)}, checks.load_fingerprints())
>>> result.verdict, result.points, "Ignored keys" in result.feedback
('wrong', 0.0, True)
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
import sympy as sp
from sympy.core.function import AppliedUndef

from lib.grading import fourbar_models
from lib.grading.answers import (
    EX2,
    EXPECTED,
    PINS,
    in_placeholders,
    labelled,
    residuals,
    scalar,
    spelling_of,
)
from lib.grading.equations import model_note_wrong
from lib.grading.evaluation import (
    agreement,
    check_rank,
    compare,
    compile_answer,
    linear_system,
    matches,
    model_fits,
    solve,
)
from lib.grading.feedback import Result, Wrong, describe, state_text, text_of
from lib.grading.language import _

__all__ = ["grade_2b"]

_QUANTITIES = {"tau": ("tau",), "F_O": ("F_Ox", "F_Oy"), "F_A": ("F_Ax", "F_Ay"),
               "F_B": ("F_Bx", "F_By"), "F_C": ("F_Cx", "F_Cy")}
_CREDIT = {"tau": 8, "F_O": 3, "F_A": 3, "F_B": 3, "F_C": 3}
def _meaning(pin: str) -> str:
    """What a pin force is, for the feedback."""
    return {"F_O": _("the force of the ground on link 1 at O"),
            "F_A": _("the force of link 1 on link 2 at A"),
            "F_B": _("the force of link 2 on link 3 at B"),
            "F_C": _("the force of the ground on link 3 at C")}[pin]


def grade_2b(answer, fp) -> Result:
    """2b: τ and the four pin forces, a dict of solved values or the nine equations, credited
    quantity by quantity."""
    points = fp["exercise2"]["points"]
    n = len(points["theta"])
    if isinstance(answer, Mapping):
        values, problems, used = _solved_form(answer, points, n)
    else:
        values, problems, used = _equation_form(answer, points, n)
    return _score_2b(values, problems, used, fp, n)


def _key_spelling(key) -> str:
    """A dict key as the quantity it names: "F_A", "FA", "f_a", "τ" and fourbar.tau all spell
    "fa" or "tau" (no two quantities of 2b share a spelling, so case does not matter here)."""
    if isinstance(key, AppliedUndef):
        key = key.func.__name__
    elif isinstance(key, sp.Symbol):
        key = key.name
    return spelling_of(text_of(key)).replace(" ", "").casefold()


def _quantities_of(answer: Mapping):
    """{quantity: (how it was given, value)} of a mapping answer, matching keys by their
    spelling and accepting a pin force as two component keys ("F_Ox", "F_Oy"); and the keys
    that name nothing (ignored, with a note)."""
    keys = list(answer)
    by_spelling = {}
    for key in keys:
        by_spelling.setdefault(_key_spelling(key), []).append(key)
    found, used = {}, set()
    for quantity, components in _QUANTITIES.items():
        exact = [k for k in keys if isinstance(k, str) and k == quantity]
        same = exact or by_spelling.get(_key_spelling(quantity), [])
        if same:
            found[quantity] = (same[0], answer[same[0]])
            used.add(id(same[0]))
            continue
        parts = [by_spelling.get(_key_spelling(c), []) for c in components]
        if quantity != "tau" and all(parts):
            found[quantity] = (" and ".join(map(repr, (p[0] for p in parts))),
                               (answer[parts[0][0]], answer[parts[1][0]]))
            used.update(id(p[0]) for p in parts)
    extra = sorted(text_of(k) for k in keys if id(k) not in used)
    return found, extra


def _solved_form(answer: Mapping, points, n):
    """The mapping form: each quantity an expression (τ) or a pair of them, judged on its own
    so that one broken entry costs only its own points. Keys that name no quantity are
    ignored, with a note."""
    name = "answer_2b"
    problems, values, used = {}, {}, set()
    found, extra = _quantities_of(answer)
    for quantity, keys in _QUANTITIES.items():
        label = f"{name}[{quantity!r}]"
        if quantity not in found:
            problems[quantity] = _("{name} has no {quantity}").format(name=name,
                                                                      quantity=repr(quantity))
            continue
        try:
            value = found[quantity][1]
            entries = [scalar(value, label)] if quantity == "tau" else _pair(value, label)
            plain = in_placeholders(entries, EX2, label)
            unknown = sorted(plain.used & {"tau", *PINS})
            if unknown:
                raise Wrong(_("{label} still contains the unknowns {unknowns}: in the mapping "
                              "form every value is solved (in θ, φ, ψ, their rates and the "
                              "parameters)").format(label=label, unknowns=", ".join(unknown)))
            table = compile_answer(plain, EX2)(points, n)
        except Wrong as wrong:
            problems[quantity] = wrong.message.rstrip(".。")
            continue
        used |= plain.used
        values |= dict(zip(keys, table, strict=True))
    if extra:
        problems["extra"] = _("(Ignored keys, which name no quantity of 2b: {keys}.)").format(
            keys=", ".join(extra))
    return values, problems, used


def _pair(value, name):
    if isinstance(value, sp.MatrixBase):
        entries = list(value) if 1 in value.shape else None
    elif isinstance(value, np.ndarray):
        entries = list(np.ravel(value)) if value.size == 2 else None
    elif isinstance(value, (list, tuple, sp.Tuple)):
        entries = list(value)
        if len(entries) == 2 and all(isinstance(x, (list, tuple)) and len(x) == 1
                                     for x in entries):
            entries = [x[0] for x in entries]  # a column [[Fx], [Fy]]
    else:
        entries = None
    if entries is None or len(entries) != 2:
        raise Wrong(_("{name} is {what}; expected a pair (Fx, Fy).").format(
            name=name, what=describe(value)))
    return [scalar(x, name) for x in entries]


def _equation_form(answer, points, n):
    """The nine Newton–Euler equations in τ and the pin forces, solved at every point."""
    name = "answer_2b"
    exprs = residuals(answer, name, EXPECTED["2b"])
    plain = in_placeholders(exprs, EX2, name)
    unknowns = [k for k in ("tau", *PINS) if k in plain.used]
    if not unknowns:
        raise Wrong(_("{name} contains neither τ nor a pin force (fourbar.tau, fourbar.F_Ox, "
                      "...): the nine equations are in these unknowns.").format(name=name))
    linear = linear_system(compile_answer(plain, EX2), points, unknowns, n)
    if linear.nonlinear:
        raise Wrong(_("{name} is not linear in {unknowns}: Newton–Euler equations are linear "
                      "in the torque and the pin forces.").format(
                          name=name, unknowns=labelled(EX2, linear.nonlinear)))
    solution = solve(linear.A, linear.b)
    if solution.zero_rows:
        rows = ", ".join(map(str, solution.zero_rows))
        raise Wrong(_("Equation {rows} of {name} contains no unknown and is not zero at the "
                      "test states.").format(rows=rows, name=name))
    if not solution.consistent.all():
        raise Wrong(_("{name} is inconsistent at {count} of {total} test points: no torque and "
                      "pin forces satisfy all of its equations.").format(
                          name=name, count=int((~solution.consistent).sum()), total=n))
    if solution.unbounded.any():
        check_rank(solution, unknowns, points, EX2, name, _("τ and the pin forces"))
    problems, values = {}, {}
    for j, key in enumerate(unknowns):
        if solution.determined[j]:
            values[key] = solution.u[:, j]
    for quantity, keys in _QUANTITIES.items():
        absent = [k for k in keys if k not in plain.used]
        loose = [k for k in keys if k in plain.used and k not in values]
        if absent:
            text = _("{unknowns} does not appear in your equations") if len(absent) == 1 else \
                _("{unknowns} do not appear in your equations")
            problems[quantity] = text.format(unknowns=labelled(EX2, absent))
        elif loose:
            problems[quantity] = _("your equations do not determine {unknowns}{where}").format(
                unknowns=labelled(EX2, loose), where=_where_rank_is_lost(
                    solution, [unknowns.index(k) for k in loose], points))
    if len(exprs) < 9:
        problems["count"] = _("({count} equations: the three links give nine)").format(
            count=len(exprs))
    return values, problems, plain.used


def _where_rank_is_lost(solution, columns, points) -> str:
    """" at θ = π/2 (multiplied by cos θ?)" when the equations lose rank at some states only."""
    lost = ~solution.determined_at[:, columns].all(axis=1)
    if lost.all() or not lost.any():
        return ""
    at, guess = state_text(points, int(np.nonzero(lost)[0][0]))
    return _(" at {state}{guess}: they lose rank there ({count} of {total} test states)").format(
        state=at, guess=guess, count=int(lost.sum()), total=len(lost))


_NOTES_2B = ("count", "extra")


def _score_2b(values, problems, used, fp, n) -> Result:
    """Credit per quantity, in the inertia model that gives the most (point masses or uniform
    rods for an answer without I_i); the verdict follows the points: correct exactly when
    every quantity is credited and nothing is undecided."""
    models = fourbar_models.candidate_models(used)
    scored = [_score_2b_in(model, values, problems, fp, n) for model in models]
    points, lines, mistakes, undecided, model = max(scored, key=lambda r: (r[0], bool(r[2])))
    verdict = "undecided" if undecided else "correct" if points == 20 else "wrong"
    if verdict == "correct":
        fully = all(_branch_of(values, fp, model, k) == "both" for k in _QUANTITIES)
        head = _("Correct: τ and all four pin forces are right at all {total} test points.") \
            .format(total=n) if fully else _("Correct: {sentence}").format(sentence=" ".join(lines))
        notes = [problems[k] for k in _NOTES_2B if k in problems]
        return Result("2b", "correct", 20, 20, " ".join(
            x for x in (head, *notes, fourbar_models.MODEL_NOTES[model]) if x), mistakes)
    lines += [problems[k] for k in _NOTES_2B if k in problems]
    lines += [fourbar_models.MODEL_NOTES[model]] if points > 0 or len(models) == 1 else \
        model_note_wrong(models)
    return Result("2b", verdict, points, 20, " ".join(x for x in lines if x), mistakes)


def _branch_of(values, fp, model, quantity):
    keys = _QUANTITIES[quantity]
    if not all(k in values for k in keys):
        return None
    fits = model_fits({k: values[k] for k in keys}, fp, model)
    return fourbar_models.branch_fit(np.all([fits[k] for k in keys], axis=0),
                              fp["exercise2"]["points"]["branch"])


def _score_2b_in(model, values, problems, fp, n):
    """(points, feedback lines, mistake ids, undecided, model) of 2b in one inertia model."""
    reference = fp["exercise2"]["reference"][model]
    tol = fp["tolerance"]
    branches = fp["exercise2"]["points"]["branch"]
    comparison = compare(values, reference, tol)
    points, lines, wrong_keys, undecided, other = 0.0, [], [], False, []
    for quantity, keys in _QUANTITIES.items():
        label = "τ" if quantity == "tau" else quantity
        if quantity in problems:
            lines.append(_("{quantity}: 0 — {problem}.").format(quantity=label,
                                                                 problem=problems[quantity]))
            continue
        states = [comparison[k][0] for k in keys]
        branch = _branch_of(values, fp, model, quantity)
        if branch in ("both", fourbar_models.STATED_BRANCH):
            points += _CREDIT[quantity]
            # the branch is STATED_BRANCH, "open"
            text = _("{quantity} right (+{credit}).") if branch == "both" else \
                _("{quantity} right for the open assembly (+{credit}).")
            lines.append(text.format(quantity=label, credit=_CREDIT[quantity]))
        elif branch == fourbar_models.OTHER_BRANCH:
            other.append(label)
            lines.append(_("{quantity}: right for the crossed assembly only (0/{credit}).")
                         .format(quantity=label, credit=_CREDIT[quantity]))
        elif "wrong" not in states:
            undecided = True
            lines.append(_("{quantity}: nearly right — flagged for a human.").format(
                quantity=label))
        else:
            wrong_keys.extend(k for k in keys if comparison[k][0] != "right")
            lines.append(_("{quantity}: wrong (0/{credit}).").format(quantity=label,
                                                                    credit=_CREDIT[quantity]))
    mistakes, hints = _mistakes_2b(values, wrong_keys, fp, model, reference)
    on_branch = [q for q in _QUANTITIES if q not in problems
                 and _branch_of(values, fp, model, q) == fourbar_models.STATED_BRANCH]
    if on_branch:
        first = _QUANTITIES[on_branch[0]][0]
        ok = model_fits({first: values[first]}, fp, model)[first]
        hints.append(fourbar_models.branch_sentence(_("Your values are"), ok, branches))
    if other:
        mistakes = (*mistakes, "2b.other_branch")
        what = _("{quantities} is") if len(other) == 1 else _("{quantities} are")
        hints.append(fourbar_models.other_branch_sentence(
            what.format(quantities=", ".join(other)), branches))
    return points, lines + hints, tuple(mistakes), undecided, model


def _mistakes_2b(values, wrong_keys, fp, model, reference):
    """Name what explains the wrong quantities: pin forces of the opposite sign (the pin's
    meaning), and a mistake whose fingerprint matches every wrong quantity."""
    if not wrong_keys:
        return (), []
    tol = fp["tolerance"]
    hints, mistakes, rest = [], [], []
    flipped = []
    for key in wrong_keys:
        if key != "tau" and agreement(-values[key], reference[key], tol["relative"])[0].all():
            flipped.append(key)
        else:
            rest.append(key)
    pins = sorted({k[:3] for k in flipped})
    if pins:
        mistakes.append("2b.pin_sign")
        meaning = "; ".join(_("{pin} is {meaning}").format(pin=p, meaning=_meaning(p))
                            for p in pins)
        text = _("✗ {components} has the opposite sign: {meaning}.") if len(flipped) == 1 else \
            _("✗ {components} have the opposite sign: {meaning}.")
        hints.append(text.format(components=", ".join(flipped), meaning=meaning))
    if rest:
        subset = {k: values[k] for k in rest}
        for mistake in fp["parts"]["2b"]["mistakes"]:
            if matches(subset, mistake["values"][model], tol):
                mistakes.append(mistake["id"])
                hints.append(_("✗ Recognised a common mistake: {name}. {hint}").format(
                    name=_(mistake["name"]), hint=_(mistake["hint"])))
                break
    return tuple(mistakes), hints
