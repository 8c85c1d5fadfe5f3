"""Exercise 2's readings of an answer: which inertia model, which assembly branch it is right for.

Student-side (in the student edition, imported by :mod:`lib.grading.equations` and
:mod:`lib.grading.forces`): plain numpy and
text, no reference module. The checker compares an answer's values with the fingerprints point
by point and hands the per-point agreement here; this module decides what that agreement means.

Inertia models. The statement gives the links' masses and their centres of mass, so an answer
may treat the links as rigid bodies with their own I1, I2, I3 (``fourbar.I1`` ...), as point
masses (I_i = 0) or as uniform slender rods (I_i = m_i L_i²/12 with L = a, h, b). An answer with
any I_i symbol is judged as ``rigid`` (at the points' own inertias); one without is judged as
``point_mass`` *and* as ``uniform_rod`` and accepted if it matches either, the feedback naming
the one it matched (:func:`candidate_models`, :data:`MODEL_NOTES`).

Assembly branches. At a crank angle θ the linkage closes in two ways (``"open"``:
sin(ψ − θ − φ) > 0, ``"crossed"``: < 0); the fingerprints hold points of both. An answer in θ,
φ, ψ is right on both. An answer with an explicit closure φ(θ), ψ(θ) (atan2 ± arccos) is
right on one branch only, and the statement says which one it must be: :data:`STATED_BRANCH`.
Points (:func:`branch_fit`):

- right at every point of both branches, or of the stated (open) branch: full credit; for the
  open branch only, the feedback says so ("right for the open assembly; the fingerprints test
  both ...");
- right at every point of the other (crossed) branch only: no credit, since it answers for the
  assembly the statement does not ask for — the feedback names the branch and the fix, and
  ``Result.mistakes`` holds ``"2a.other_branch"`` / ``"2b.other_branch"``;
- anything else: judged as before (undecided when nearly right, recognised mistakes, wrong).

>>> import numpy as np
>>> branch_fit(np.array([True, True, False]), ["open", "open", "crossed"])
'open'
>>> branch_fit(np.array([False, False, True]), ["open", "open", "crossed"])
'crossed'
>>> branch_fit(np.array([True, False, False]), ["open", "open", "crossed"]) is None
True
"""

from __future__ import annotations

import numpy as np

from lib.grading.language import N_, Messages, _

__all__ = ["BRANCHES", "INERTIAS", "MODELS", "MODEL_NOTES", "OTHER_BRANCH", "STATED_BRANCH",
           "branch_fit", "branch_sentence", "candidate_models", "other_branch_sentence"]

#: The assembly branches, as the fingerprints name them.
BRANCHES = ("open", "crossed")
#: The branch the statement asks a closed-form answer (explicit φ(θ), ψ(θ)) to be for.
STATED_BRANCH = "open"
OTHER_BRANCH = "crossed"
#: What each branch is, for the feedback.
BRANCH_MEANING = Messages({"open": N_("B to the left of the diagonal from A to C"),
                           "crossed": N_("B to the right of the diagonal from A to C")})
#: The inertia models of the fingerprints' references.
MODELS = ("rigid", "point_mass", "uniform_rod")
INERTIAS = frozenset({"I1", "I2", "I3"})

#: The note on an accepted answer without I_i, by the model it matched.
MODEL_NOTES = Messages({
    "rigid": "",
    "point_mass": N_("(Point-mass links, I1 = I2 = I3 = 0: accepted, the statement gives the "
                     "links' masses only.)"),
    "uniform_rod": N_("(Uniform slender rods, I_i = m_i L_i²/12 with L = a, h, b: accepted, the "
                      "statement gives the links' masses only.)"),
})
#: The note on a wrong answer without I_i (English: translated where it is used, with _).
NEITHER_MODEL = N_("(Without I1, I2, I3 your answer was judged both as point-mass links, "
                   "I_i = 0, and as uniform slender rods, I_i = m_i L_i²/12: it matches "
                   "neither.)")


def candidate_models(used) -> tuple[str, ...]:
    """The models an answer is judged in: ``rigid`` when it has any I_i, else both models
    without them.

    >>> candidate_models({"tau", "I2"}), candidate_models({"tau", "m1"})
    (('rigid',), ('point_mass', 'uniform_rod'))
    """
    return ("rigid",) if set(used) & INERTIAS else ("point_mass", "uniform_rod")


def branch_fit(ok, branches) -> str | None:
    """What per-point agreement ``ok`` (bool, one per point) says about branches: ``"both"``
    when right everywhere, a branch's name when right at every point of that branch (and not
    everywhere), None otherwise."""
    ok = np.asarray(ok, dtype=bool)
    if ok.all():
        return "both"
    branches = np.asarray(branches)
    for branch in (STATED_BRANCH, OTHER_BRANCH):
        mine = branches == branch
        if mine.any() and ok[mine].all() and (~mine).any():
            return branch
    return None


def _count(branches, branch) -> int:
    return int(np.sum(np.asarray(branches) == branch))


def branch_sentence(what: str, ok, branches) -> str:
    """The feedback on an answer right on the stated branch only (full points). ``what`` is the
    sentence's subject with its verb, translated ("τ is"; in Chinese the subject alone)."""
    other = np.asarray(branches) == OTHER_BRANCH
    off = int(np.sum(~np.asarray(ok, dtype=bool) & other))
    # the branches' names are written out: STATED_BRANCH is "open", OTHER_BRANCH "crossed"
    return _("{what} right for the open assembly (at all {stated} of its test points); the "
             "fingerprints test both assemblies, and at {off} of the {other} crossed-assembly "
             "points your answer gives other values, as an explicit closure φ(θ), ψ(θ) for the "
             "open assembly does — the one the statement asks for: full points.").format(
                 what=what, stated=_count(branches, STATED_BRANCH), off=off,
                 other=_count(branches, OTHER_BRANCH))


def other_branch_sentence(what: str, branches) -> str:
    """The feedback on an answer right on the other branch only (no points); ``what`` as for
    :func:`branch_sentence`."""
    return _("✗ {what} right for the crossed assembly ({crossed_meaning}) at all {other} of its "
             "points, but not for the open one ({open_meaning}), which the statement asks a "
             "closed-form answer to be for: your closure φ(θ), ψ(θ) takes the other intersection "
             "of the two circles (flip the sign in front of arccos).").format(
                 what=what, crossed_meaning=BRANCH_MEANING[OTHER_BRANCH],
                 other=_count(branches, OTHER_BRANCH),
                 open_meaning=BRANCH_MEANING[STATED_BRANCH])
