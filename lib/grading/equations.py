"""Equations of motion judged by what they determine: parts 1a, 1b and 1c (exercise 1's
accelerations, and λ) and 2a (the four-bar's equation in θ, which determines τ).

An answer is solved at the fingerprint points for its unknowns (:func:`_motion`; τ for 2a) and
compared with the reference there; a recognised mistake is named with its hint, a multiplier's
convention (1b) is described. What the statement itself says about the accelerations — the
rod's constant length, the coordinate map (:func:`q2_ddot`) — is added when an answer alone
does not fix them. A wrong answer raises :class:`~lib.grading.feedback.Wrong`:

>>> from lib.grading import checks
>>> from lib.symbols import ex1, t
>>> try:
...     grade_motion("1a", [ex1.x1.diff(t, 2)], checks.load_fingerprints())
... except Wrong as wrong:
...     print(wrong.message)
answer_1a has 1 equation; expected three equations, one per coordinate x1, y1, θ.
>>> [float(x) for x in q2_ddot(1.0, 0.0, 0.0, 0.0, 0.0, 1.0)]  # turning from rest at θ = 0
[0.0, 1.0]
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from lib import homework
from lib.grading import fourbar_models
from lib.grading.answers import (
    EX1,
    EX2,
    EXPECTED,
    PINS,
    Plain,
    in_placeholders,
    labelled,
    residuals,
)
from lib.grading.evaluation import (
    COLLAPSE,
    check_rank,
    compare,
    compile_answer,
    linear_system,
    matches,
    model_fits,
    solve,
)
from lib.grading.feedback import Result, Undecided, Wrong, state_text
from lib.grading.language import _

__all__ = ["grade_2a", "grade_motion", "model_note_wrong", "q2_ddot"]


# =========================================================================== exercise 1
_Q_DDOT = ("x1_ddot", "y1_ddot", "theta_ddot", "x2_ddot", "y2_ddot")


@dataclass
class _Motion:
    """What an answer of equations of motion determines at the points."""

    values: dict  # the five accelerations (those known), each (n,)
    lam: np.ndarray | None  # λ, if the answer has it and determines it
    notes: list  # sentences for the feedback
    plain: Plain


def _motion(part: str, answer, fp, name=None) -> _Motion:
    """Solve an exercise 1 answer (1a, 1b or 1c) for its accelerations at the fingerprint
    points. Raises Wrong for malformed or inconsistent answers."""
    name = name or f"answer_{part}"
    exprs = residuals(answer, name, EXPECTED[part])
    _check_count(part, len(exprs), name)
    plain = in_placeholders(exprs, EX1, name)
    _check_variables(part, plain.used, name)
    points = fp["exercise1"]["points"]
    n = len(points["m1"])
    unknowns = [k for k in (*_Q_DDOT, "lam") if k in plain.used]
    linear = linear_system(compile_answer(plain, EX1), points, unknowns, n)
    if linear.nonlinear:
        raise Wrong(_("{name} is not linear in {unknowns}: equations of motion are linear in "
                      "the accelerations (and in λ). Look for a product or a power of them.")
                    .format(name=name, unknowns=labelled(EX1, linear.nonlinear)))
    A, b, unknowns, notes = _with_kinematics(linear.A, linear.b, unknowns, points, part)
    solution = solve(A, b)
    if solution.zero_rows:
        rows = ", ".join(map(str, solution.zero_rows))
        raise Wrong(_("Equation {rows} of {name} contains no acceleration and is not zero at "
                      "the test states: it is not an equation of motion.").format(
                          rows=rows, name=name))
    check_rank(solution, unknowns, points, EX1, name, _("the accelerations"))
    if not solution.consistent.all():
        raise Wrong(_("{name} is inconsistent: no accelerations satisfy all of its equations at "
                      "{count} of {total} test points (one of them contradicts the others).")
                    .format(name=name, count=int((~solution.consistent).sum()), total=n))
    values = dict(zip(unknowns, solution.u.T, strict=True))
    lam = values.pop("lam", None)
    return _Motion(_five(values, points), lam, notes, plain)


def _check_count(part, count, name):
    need = 4 if part == "1b" else 3
    if count < need:
        what = _("the four Cartesian equations (one per coordinate x1, y1, x2, y2)") \
            if part == "1b" else _("three equations, one per coordinate x1, y1, θ")
        text = _("{name} has {count} equation; expected {what}.") if count == 1 else \
            _("{name} has {count} equations; expected {what}.")
        raise Wrong(text.format(name=name, count=count, what=what))


def _check_variables(part, used, name):
    if part in ("1a", "1c") and "lam" in used:
        why = _("Approach 1's coordinates satisfy the constraint by construction") \
            if part == "1a" else _("the rod's force is internal to the body and cancels")
        raise Wrong(_("{name} contains λ, but there is no multiplier here: {why}.").format(
            name=name, why=why))
    if not used & set(_Q_DDOT):
        raise Wrong(_("{name} contains no acceleration (no second time derivative such as "
                      "ex1.x1.diff(t, 2)): equations of motion determine the accelerations.")
                    .format(name=name))
    need = ("x1_ddot", "y1_ddot") if part == "1b" else ("x1_ddot", "y1_ddot", "theta_ddot")
    missing = [k for k in need if k not in used]
    if part == "1b" and "theta_ddot" not in used and not {"x2_ddot", "y2_ddot"} <= used:
        missing += [k for k in ("x2_ddot", "y2_ddot") if k not in used]
    if missing:
        raise Wrong(_("{name} does not contain {unknowns}: the equations must determine "
                      "every coordinate's acceleration.").format(
                          name=name, unknowns=labelled(EX1, missing)))


def _with_kinematics(A, b, unknowns, P, part):
    """Append what the problem statement itself says about the accelerations when the answer
    alone does not fix them: the rod's length is constant (c̈ = 0, for Cartesian unknowns) or
    q̈2 is the second derivative of the coordinate map (when θ̈ and q̈2 both appear). Neither
    is an answer: both are the statement's constraint."""
    if solve(A, b).rank >= len(unknowns):
        return A, b, unknowns, []
    rows, rhs, notes = [], [], []
    h, th, w = P["h"], P["theta"], P["theta_dot"]
    s, c = np.sin(th), np.cos(th)
    cartesian = [k for k in ("x2_ddot", "y2_ddot") if k in unknowns]
    if "theta_ddot" in unknowns and cartesian:
        keys = list(unknowns)
        for k in ("x1_ddot", "y1_ddot"):
            if k not in keys:
                keys.append(k)
        if "x2_ddot" in cartesian:
            rows.append({"x2_ddot": 1.0, "x1_ddot": -1.0, "theta_ddot": h * s})
            rhs.append(-h * c * w**2)
        if "y2_ddot" in cartesian:
            rows.append({"y2_ddot": 1.0, "y1_ddot": -1.0, "theta_ddot": -h * c})
            rhs.append(-h * s * w**2)
        notes.append(_("(q̈2 by the second derivative of q2 = q1 + h (cos θ, sin θ) was "
                       "added.)"))
    elif cartesian and part == "1b":
        keys = list(unknowns)
        for k in ("x1_ddot", "y1_ddot", "x2_ddot", "y2_ddot"):
            if k not in keys:
                keys.append(k)
        dx, dy = P["x1"] - P["x2"], P["y1"] - P["y2"]
        vx, vy = P["x1_dot"] - P["x2_dot"], P["y1_dot"] - P["y2_dot"]
        rows.append({"x1_ddot": dx, "y1_ddot": dy, "x2_ddot": -dx, "y2_ddot": -dy})
        rhs.append(-(vx**2 + vy**2))
        notes.append(_("(The rod's constraint at acceleration level, c̈ = 0, was added as the "
                       "fifth equation.)"))
    else:
        return A, b, unknowns, []
    n = A.shape[0]
    extended = np.zeros((n, A.shape[1] + len(rows), len(keys)))
    extended[:, :A.shape[1], :len(unknowns)] = A
    for i, r in enumerate(rows):
        for key, coefficient in r.items():
            extended[:, A.shape[1] + i, keys.index(key)] = coefficient
    b = np.concatenate([b, np.array([np.broadcast_to(x, (n,)) for x in rhs]).T], axis=1)
    return extended, b, keys, notes


def _five(values: dict, P) -> dict:
    """Complete the five accelerations where the others determine them: θ̈ from q̈2 − q̈1 across
    the rod, q̈2 from θ̈ by the coordinate map."""
    v = dict(values)
    h, s, c, w = P["h"], np.sin(P["theta"]), np.cos(P["theta"]), P["theta_dot"]
    cartesian = ("x1_ddot", "y1_ddot", "x2_ddot", "y2_ddot")
    if "theta_ddot" not in v and all(k in v for k in cartesian):
        v["theta_ddot"] = (-s * (v["x2_ddot"] - v["x1_ddot"]) + c * (v["y2_ddot"] - v["y1_ddot"])
                           ) / h
    if all(k in v for k in ("x1_ddot", "y1_ddot", "theta_ddot")):
        x2, y2 = q2_ddot(h, P["theta"], w, v["x1_ddot"], v["y1_ddot"], v["theta_ddot"])
        v.setdefault("x2_ddot", x2)
        v.setdefault("y2_ddot", y2)
    return {k: v[k] for k in _Q_DDOT if k in v}


def q2_ddot(h, theta, theta_dot, x1_ddot, y1_ddot, theta_ddot):
    """q̈2 by the second derivative of the coordinate map q2 = q1 + h (cos θ, sin θ):
    q̈1 + h θ̈ (−sin θ, cos θ) − h θ̇² (cos θ, sin θ)."""
    s, c = np.sin(theta), np.cos(theta)
    return (x1_ddot - h * (c * theta_dot**2 + s * theta_ddot),
            y1_ddot - h * (s * theta_dot**2 - c * theta_ddot))


def _lambda_convention(lam, fp) -> str:
    """Which multiplier convention the answer's λ has, compared with the book's (L̄ = T − V + λc,
    c = |q1 − q2|² − h²): a constant ratio (±1, ±2, ±½) or ±2h (c = |q1 − q2| − h)."""
    reference = fp["exercise1"]["reference"]["lam"]
    h = fp["exercise1"]["points"]["h"]
    usable = np.abs(reference) > 1e-6 * (np.sqrt(np.mean(reference**2)) + 1e-12)
    if not usable.any():
        return ""
    ratio = lam[usable] / reference[usable]
    for factor, per_length, text in _conventions():
        target = factor * (h[usable] if per_length else 1.0)
        if np.allclose(ratio, target, rtol=1e-6, atol=0):
            return text.format(book=_book())
    return _("Your λ is a state-dependent multiple of the book's (another constraint function): "
             "fine, the accelerations decide.")


def _book() -> str:
    return _("the book has L̄ = T − V + λc with c = |q1 − q2|² − h², whose force on particle 1 "
             "is 2λ(q1 − q2)")


def _conventions():
    """(factor, per length h, the feedback's template with the {book}'s convention)."""
    return (
        (1.0, False, _("λ has the book's convention ({book}).")),
        (-1.0, False, _("λ has the opposite sign to the book's, L̄ = T − V − λc ({book}): "
                        "accepted.")),
        (2.0, False, _("λ is twice the book's: your constraint is ½(|q1 − q2|² − h²), i.e. the "
                       "rod force λ(q1 − q2) ({book}): accepted.")),
        (-2.0, False, _("λ is −2 times the book's: the constraint ½(|q1 − q2|² − h²) with the "
                        "opposite sign ({book}): accepted.")),
        (0.5, False, _("λ is half the book's: the constraint 2(|q1 − q2|² − h²) ({book}): "
                       "accepted.")),
        (-0.5, False, _("λ is −½ times the book's ({book}): accepted.")),
        (2.0, True, _("λ is 2h times the book's: your constraint is |q1 − q2| − h ({book}): "
                      "accepted.")),
        (-2.0, True, _("λ is −2h times the book's: the constraint |q1 − q2| − h with the "
                       "opposite sign ({book}): accepted.")),
    )


def grade_motion(part: str, answer, fp) -> Result:
    """1a, 1b or 1c: the accelerations the answer determines, against the reference's at every
    point (for 1b, λ's convention named). Raises Wrong or Undecided otherwise."""
    motion = _motion(part, answer, fp)
    reference = fp["exercise1"]["reference"]
    tol = fp["tolerance"]
    comparison = compare(motion.values, reference, tol)
    n = len(reference["x1_ddot"])
    # name the accelerations of the part's own coordinates (all five are compared)
    own = ("x1_ddot", "y1_ddot", "x2_ddot", "y2_ddot") if part == "1b" else \
        ("x1_ddot", "y1_ddot", "theta_ddot")
    labels = labelled(EX1, [k for k in own if k in motion.values])
    max_points = homework.part(part).points
    if all(state == "right" for state, _count in comparison.values()):
        feedback = [_("Correct: your equations give the right {unknowns} at all {total} test "
                      "points.").format(unknowns=labels, total=n)]
        if part == "1b" and motion.lam is not None:
            feedback.append(_lambda_convention(motion.lam, fp))
        elif part == "1b":
            feedback.append(_("(λ is eliminated in your answer.)"))
        return Result(part, "correct", max_points, max_points, " ".join(feedback + motion.notes))
    if any(state == "close" for state, _count in comparison.values()) and \
            not any(state == "wrong" for state, _count in comparison.values()):
        raise Undecided(_close_message(comparison, EX1, n))
    raise Wrong(*_wrong_motion(part, motion, comparison, fp, n))


def _close_message(comparison, exercise, n) -> str:
    close = [k for k, (state, _count) in comparison.items() if state == "close"]
    worst = max(count for state, count in comparison.values() if state == "close")
    return _("Your {unknowns} agree with the reference at most test points or nearly (off at "
             "{count} of {total}): a branch of a square root or an arctangent, or rounded "
             "numbers? A human will look at it.").format(
                 unknowns=labelled(exercise, close), count=worst, total=n)


def _wrong_motion(part, motion, comparison, fp, n):
    """The feedback of a wrong answer of exercise 1: a recognised mistake, named, or which
    accelerations are off, with cheap hints."""
    tol = fp["tolerance"]
    for mistake in fp["parts"][part]["mistakes"]:
        if matches(motion.values, mistake["values"], tol):
            return (_recognised(mistake), (mistake["id"],))
    shown = _Q_DDOT if part == "1b" else _Q_DDOT[:3]
    wrong = [k for k in shown if k in comparison and comparison[k][0] != "right"] or \
        [k for k, (state, _count) in comparison.items() if state != "right"]
    right = [k for k in shown if k in comparison and comparison[k][0] == "right"]
    agree = "." if not right else \
        _(" ({unknowns} agrees).").format(unknowns=labelled(EX1, right)) if len(right) == 1 else \
        _(" ({unknowns} agree).").format(unknowns=labelled(EX1, right))
    differ = _("Your equations solve for the accelerations, but {unknowns} differs from the "
               "reference at {count} of {total} test points{agree}") if len(wrong) == 1 else \
        _("Your equations solve for the accelerations, but {unknowns} differ from the "
          "reference at {count} of {total} test points{agree}")
    text = [differ.format(unknowns=labelled(EX1, wrong), total=n, agree=agree,
                          count=max(comparison[k][1] for k in wrong))]
    text += _missing_inputs(motion.plain.used)
    return " ".join(text), ()


def _recognised(mistake) -> str:
    """The feedback naming a recognised mistake, with its hint (the fingerprints' English,
    translated by the catalog)."""
    return _("✗ Recognised a common mistake: {name}. {hint}").format(
        name=_(mistake["name"]), hint=_(mistake["hint"]))


def _missing_inputs(used) -> list[str]:
    """Cheap hints: parameters every correct answer contains."""
    hints = []
    if "g" not in used:
        hints.append(_("g does not appear: gravity acts on both particles."))
    forces = [k for k in ("f1x", "f1y", "f2x", "f2y") if k not in used]
    if forces:
        text = _("{symbols} does not appear: both applied forces act on the system.") \
            if len(forces) == 1 else \
            _("{symbols} do not appear: both applied forces act on the system.")
        hints.append(text.format(symbols=", ".join(forces)))
    masses = [k for k in ("m1", "m2") if k not in used]
    if masses:
        text = _("{symbols} does not appear.") if len(masses) == 1 else \
            _("{symbols} do not appear.")
        hints.append(text.format(symbols=", ".join(masses)))
    return hints


# =========================================================================== exercise 2
# Which inertia models an answer is judged in and what its agreement on each assembly branch
# means: lib.grading.fourbar_models.


def grade_2a(answer, fp) -> Result:
    """2a: one equation, linear in τ, judged by the τ it gives at the points, in each inertia
    model the answer may mean and on each assembly branch. Raises Wrong or Undecided otherwise."""
    name = "answer_2a"
    if isinstance(answer, (list, tuple)) and len(answer) == 1:
        answer = answer[0]
    exprs = residuals(answer, name, EXPECTED["2a"])
    if len(exprs) != 1:
        raise Wrong(_("{name} has {count} equations; expected {expected} — with θ the only "
                      "generalized coordinate there is one equation of motion.").format(
                          name=name, count=len(exprs), expected=EXPECTED["2a"]))
    plain = in_placeholders(exprs, EX2, name)
    pins = sorted(plain.used & set(PINS))
    if pins:
        raise Wrong(_("{name} contains the pin forces {forces}: they do no work and do not "
                      "enter the Euler–Lagrange equation in θ.").format(
                          name=name, forces=", ".join(pins)))
    if "tau" not in plain.used:
        raise Wrong(_("{name} does not contain τ (fourbar.tau): the equation of motion relates "
                      "the actuation torque to the crank's motion.").format(name=name))
    points = fp["exercise2"]["points"]
    n = len(points["theta"])
    linear = linear_system(compile_answer(plain, EX2), points, ["tau"], n)
    if linear.nonlinear:
        raise Wrong(_("{name} is not linear in τ: the torque enters the equation of motion "
                      "linearly.").format(name=name))
    coefficient, rhs = linear.A[:, 0, 0], linear.b[:, 0]
    _check_coefficient(coefficient, points, name)
    values = {"tau": rhs / coefficient}
    tol = fp["tolerance"]
    branches = points["branch"]
    models = fourbar_models.candidate_models(plain.used)
    fits = {m: fourbar_models.branch_fit(model_fits(values, fp, m)["tau"], branches)
            for m in models}
    for wanted in ("both", fourbar_models.STATED_BRANCH):
        for model in models:
            if fits[model] == wanted:
                head = _("Correct: your equation gives the right τ at all {total} test "
                         "points.").format(total=n) if wanted == "both" else \
                    _("Correct: {sentence}").format(sentence=fourbar_models.branch_sentence(
                        _("your equation is"), model_fits(values, fp, model)["tau"], branches))
                return Result("2a", "correct", 20, 20,
                              " ".join(x for x in (head, fourbar_models.MODEL_NOTES[model]) if x))
    comparisons = {m: compare(values, fp["exercise2"]["reference"][m], tol) for m in models}
    for model in models:
        if comparisons[model]["tau"][0] == "close":
            raise Undecided(_close_message(comparisons[model], EX2, n))
    for model in models:
        if fits[model] == fourbar_models.OTHER_BRANCH:
            raise Wrong(" ".join(x for x in (
                fourbar_models.other_branch_sentence(_("Your equation is"), branches),
                fourbar_models.MODEL_NOTES[model]) if x), ("2a.other_branch",))
    for model in models:
        for mistake in fp["parts"]["2a"]["mistakes"]:
            if matches(values, mistake["values"][model], tol):
                raise Wrong(_recognised(mistake), (mistake["id"],))
    model = models[0]
    raise Wrong(" ".join([_("Your equation is linear in τ, but the τ it gives differs from the "
                            "reference at {count} of {total} test points.").format(
                                count=comparisons[model]["tau"][1], total=n),
                          *_missing_inputs_2(plain.used), *model_note_wrong(models)]))


def model_note_wrong(models) -> list[str]:
    """The note on a wrong answer judged in two inertia models (one without I_i): it matches
    neither."""
    return [_(fourbar_models.NEITHER_MODEL)] if len(models) > 1 else []


def _check_coefficient(coefficient, points, name):
    """τ's coefficient in 2a must not vanish (nor blow up) at any point."""
    n = len(coefficient)
    typical = np.median(np.abs(coefficient))
    vanishing = (np.abs(coefficient) <= 1e-12) | (np.abs(coefficient) < COLLAPSE * typical)
    if vanishing.any():
        at, guess = state_text(points, int(np.nonzero(vanishing)[0][0]))
        raise Wrong(_("τ's coefficient in {name} is zero at {count} of {total} test points (at "
                      "{state}{guess}): the equation does not determine τ there, while the "
                      "equation of motion does at every state.").format(
                          name=name, count=int(vanishing.sum()), total=n, state=at,
                          guess=guess))
    if np.any(np.abs(coefficient) > typical / COLLAPSE):
        at, guess = state_text(points, int(np.argmax(np.abs(coefficient))), "divided")
        raise Wrong(_("At {state} {name} is unbounded{guess}: far larger than at every other "
                      "test state, it is not defined there. Do not divide the equation by a "
                      "factor that can vanish.").format(state=at, name=name, guess=guess))


def _missing_inputs_2(used) -> list[str]:
    hints = []
    if "G" not in used:
        hints.append(_("G does not appear: gravity acts on every link."))
    masses = [k for k in ("m1", "m2", "m3") if k not in used]
    if masses:
        text = _("{symbols} does not appear: every link has mass.") if len(masses) == 1 else \
            _("{symbols} do not appear: every link has mass.")
        hints.append(text.format(symbols=", ".join(masses)))
    return hints
