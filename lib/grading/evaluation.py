"""An answer's numbers at the fingerprint points: evaluated, solved point by point as a linear
system in its unknowns, and compared with the reference.

:class:`Compiled` (:func:`compile_answer`, cached) evaluates expressions in an exercise's
placeholders on columns of points. :func:`linear_system` reads off A and b of the residuals in
the unknowns (accelerations, λ, τ, the pin forces) and names those that enter non-linearly;
:func:`solve` solves at each point, noting the equations that vanish or blow up at a point
(:data:`COLLAPSE`) and the unknowns they leave undetermined, which :func:`check_rank` puts into
words. :func:`compare` and :func:`matches` hold values against the reference and against a
mistake's fingerprint (:func:`agreement`: relative to the size of the reference).

>>> from lib.grading.answers import EX1, Plain
>>> u = EX1.symbol["x1_ddot"]
>>> linear = linear_system(Compiled(Plain([2 * u - 4], {"x1_ddot"}), EX1), {}, ["x1_ddot"], 3)
>>> solve(linear.A, linear.b).u.ravel()
array([2., 2., 2.])
>>> compare({"x": np.array([1.0, 2.0])}, {"x": np.array([1.0, 2.1])},
...         {"relative": 1e-6, "agreement": 0.9, "loose": 1e-3})
{'x': ('wrong', 1)}
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np
import sympy as sp

from lib.grading.answers import Exercise, Plain, labelled
from lib.grading.feedback import Wrong, state_text, text_of
from lib.grading.language import _

__all__ = ["COLLAPSE", "Compiled", "agreement", "check_rank", "compare", "compile_answer",
           "linear_system", "matches", "model_fits", "solve"]


class Compiled:
    """Expressions in an exercise's placeholders, lambdified once: call with a dict of columns
    (key → array of n values); returns an (m, n) array. Unused keys may be missing."""

    def __init__(self, plain: Plain, exercise: Exercise):
        self.keys = sorted(plain.used)
        self.m = len(plain.exprs)
        symbols = [exercise.symbol[k] for k in self.keys]
        if any(e.has(sp.zoo, sp.nan, sp.oo, -sp.oo) for e in plain.exprs):
            raise Wrong(_("Your answer contains zoo (complex infinity), nan or oo: sympy met a "
                          "division by zero or an undefined value while building it."))
        try:
            self.function = sp.lambdify(symbols, plain.exprs, modules="numpy")
        except (KeyError, TypeError, ValueError, NotImplementedError, SyntaxError) as error:
            raise Wrong(_("Your answer cannot be evaluated numerically (it contains {kind}: "
                          "{error}).").format(kind=type(error).__name__,
                                              error=text_of(error)[:60])) from None

    def __call__(self, columns: Mapping, n: int) -> np.ndarray:
        with np.errstate(all="ignore"):
            try:
                results = self.function(*(columns[k] for k in self.keys))
            except (ArithmeticError, TypeError, ValueError, NameError, AttributeError) as error:
                raise Wrong(_("Your answer cannot be evaluated numerically ({kind}: "
                              "{error}).").format(kind=type(error).__name__,
                                                  error=text_of(error)[:80])) from None
            out = np.empty((self.m, n), dtype=complex)
            for i, r in enumerate(results):
                try:
                    out[i] = np.broadcast_to(np.asarray(r, dtype=complex), (n,))
                except (TypeError, ValueError):
                    raise Wrong(_("Entry {entry} of your answer does not evaluate to a number "
                                  "(it gives {kind}).").format(entry=i + 1,
                                                               kind=type(r).__name__)) from None
        if not np.all(np.isfinite(out)):
            bad = ~np.isfinite(out)
            rows = sorted({int(i) + 1 for i in np.nonzero(bad)[0]})
            raise Wrong(_("Your answer evaluates to nan or infinity (entry {entry}, at "
                          "{count} of {total} test points): a division by zero or a zoo "
                          "(complex infinity) in it?").format(
                              entry=rows[0], count=int(bad.any(axis=0).sum()), total=n))
        if np.any(np.abs(out.imag) > 1e-9 * (1 + np.abs(out.real))):
            raise Wrong(_("Your answer has complex values at the test points (sp.I, or a "
                          "square root or logarithm of a negative number?)."))
        return out.real


def compile_answer(plain: Plain, exercise: Exercise) -> Compiled:
    """:class:`Compiled` of an answer's expressions, lambdified once per answer (a small cache:
    a proof evaluates its own answers 1a–1c again)."""
    key = (exercise.title, tuple(plain.exprs))
    cached = _COMPILED.get(key)
    if cached is None:
        cached = Compiled(plain, exercise)
        if len(_COMPILED) > 64:
            _COMPILED.clear()
        _COMPILED[key] = cached
    return cached


_COMPILED: dict = {}


def _tiled(points: Mapping, k: int) -> dict:
    """Every column of the points repeated k times (probe-major), as one long column."""
    return {key: np.tile(np.asarray(v, dtype=float), k) for key, v in points.items()
            if not isinstance(v, list)}


@dataclass
class _Linear:
    """A system A u = b per point: A (n, m, k), b (n, m); which unknowns enter non-linearly."""

    A: np.ndarray
    b: np.ndarray
    nonlinear: list


def linear_system(compiled: Compiled, points: Mapping, unknowns, n: int) -> _Linear:
    """Evaluate the residuals with the unknowns at 0, e_j, 2 e_j and e_i + e_j (one call,
    vectorised over probes and points); linear residuals give A and b exactly."""
    k = len(unknowns)
    probes = [np.zeros(k)]
    probes += [np.eye(k)[j] for j in range(k)]
    probes += [2 * np.eye(k)[j] for j in range(k)]
    pairs = [(i, j) for i in range(k) for j in range(i + 1, k)]
    probes += [np.eye(k)[i] + np.eye(k)[j] for i, j in pairs]
    U = np.array(probes)
    columns = _tiled(points, len(U))
    for j, key in enumerate(unknowns):
        columns[key] = np.repeat(U[:, j], n)
    F = compiled(columns, len(U) * n).reshape(compiled.m, len(U), n)
    f0, fe, f2 = F[:, 0], F[:, 1:k + 1], F[:, k + 1:2 * k + 1]
    scale = np.max(np.abs(F), axis=1) + 1e-300
    bad = set()
    for j in range(k):
        if np.any(np.abs(f2[:, j] - 2 * fe[:, j] + f0) > 1e-7 * scale):
            bad.add(unknowns[j])
    for p, (i, j) in enumerate(pairs):
        cross = F[:, 2 * k + 1 + p] - fe[:, i] - fe[:, j] + f0
        if np.any(np.abs(cross) > 1e-7 * scale):
            bad.update((unknowns[i], unknowns[j]))
    A = np.moveaxis(fe - f0[:, None, :], -1, 0)  # (n, m, k)
    return _Linear(A, -f0.T, sorted(bad, key=unknowns.index))


@dataclass
class _Solution:
    u: np.ndarray  # (n, k)
    determined: np.ndarray  # (k,) bool: fixed by the equations at every point
    consistent: np.ndarray  # (n,) bool
    rank: int  # the smallest rank over the points
    zero_rows: list  # equations that contain no unknown (and do not vanish)
    determined_at: np.ndarray = None  # (n, k) bool: fixed by the equations at each point
    unbounded: np.ndarray = None  # (n, m) bool: an equation far larger there than elsewhere


#: An equation whose size at a point is below this share of its typical size (its median over
#: the points) vanishes there: it was multiplied by a factor that is zero at that state (cos θ
#: at θ = π/2). Above the inverse share it is unbounded there (divided by such a factor).
#: Random points never come near either bound; special angles (stored to 12 digits) pass it.
COLLAPSE = 1e-8


def _row_anomalies(A: np.ndarray, b: np.ndarray):
    """(vanishing, unbounded): (n, m) masks of the equations that vanish at a point (their
    coefficients and right side together, relative to their median size over the points) or
    blow up there. The per-point scaling of :func:`solve` would hide both."""
    size = np.maximum(np.max(np.abs(A), axis=2), np.abs(b))  # (n, m)
    typical = np.median(size, axis=0)  # (m,)
    live = typical > 0
    vanishing = live & (size < COLLAPSE * typical)
    unbounded = live & (size > typical / COLLAPSE)
    return vanishing, unbounded


def solve(A: np.ndarray, b: np.ndarray) -> _Solution:
    """Least squares per point, on rows and columns scaled to unit size (an equation's scaling
    does not matter — unless it vanishes at a point where it does elsewhere, which makes the
    equation 0 = 0 there: :func:`_row_anomalies`); then which unknowns are determined and
    whether the system is consistent."""
    n, _rows, k = A.shape
    vanishing, unbounded = _row_anomalies(A, b)
    A, b = A * ~vanishing[:, :, None], b * ~vanishing
    A, b, zero_rows = _without_constant_rows(A, b)
    row = np.maximum(np.max(np.abs(A), axis=2), np.abs(b))  # (n, m)
    row = np.where(row > 0, row, 1.0)
    An, bn = A / row[:, :, None], b / row
    col = np.sqrt(np.mean(np.sum(An**2, axis=1), axis=0))  # (k,)
    col = np.where(col > 0, col, 1.0)
    An = An / col
    u = np.zeros((n, k))
    determined_at = np.ones((n, k), dtype=bool)
    consistent = np.ones(n, dtype=bool)
    rank = k
    for p in range(n):
        U, s, Vt = np.linalg.svd(An[p])
        r = int(np.sum(s > 1e-9 * max(s[0] if len(s) else 0.0, 1e-300)))
        rank = min(rank, r)
        x = Vt[:r].T @ ((U[:, :r].T @ bn[p]) / s[:r])
        u[p] = x / col
        null = Vt[r:]
        if len(null):
            determined_at[p] = np.all(np.abs(null) < 1e-6, axis=0)
        residual = An[p] @ x - bn[p]
        size = np.abs(An[p]) @ np.abs(x) + np.abs(bn[p])
        consistent[p] = np.all(np.abs(residual) <= 1e-8 * size + 1e-12)
    return _Solution(u, determined_at.all(axis=0), consistent, rank, zero_rows, determined_at,
                     unbounded)


def _without_constant_rows(A, b):
    """Rows without any unknown: dropped when they vanish (a constraint at position level holds
    at the points), listed when they do not (an equation that fails). "Vanish" is relative to
    the size of the other rows, as a constant row has no scale of its own."""
    size = np.max(np.abs(A), axis=2)  # (n, m)
    constant = size <= 1e-12 * (np.max(size, axis=1, keepdims=True) + 1e-300)
    scale = np.max(np.maximum(size, np.abs(b)) * ~constant, axis=1, keepdims=True) + 1.0
    failing = constant & (np.abs(b) > 1e-9 * scale)
    rows = [int(i) + 1 for i in np.nonzero(failing.any(axis=0))[0]]
    keep = ~constant
    return A * keep[:, :, None], b * keep, rows


def agreement(value, reference, rtol):
    """Per point: |value − reference| ≤ rtol (|reference| + its rms over the points)."""
    reference = np.asarray(reference, dtype=float)
    scale = np.sqrt(np.mean(reference**2)) + 1e-12
    error = np.abs(value - reference) / (np.abs(reference) + scale)
    return error <= rtol, error


def compare(values: Mapping, reference: Mapping, tol: Mapping) -> dict:
    """For each quantity: 'right' (every point), 'close' (undecided: right at most points, or
    everywhere to a loose tolerance) or 'wrong', with the count of points that fail."""
    out = {}
    for key, value in values.items():
        ok, error = agreement(value, reference[key], tol["relative"])
        if ok.all():
            out[key] = ("right", 0)
        elif ok.mean() >= tol["agreement"] or error.max() <= tol["loose"]:
            out[key] = ("close", int((~ok).sum()))
        else:
            out[key] = ("wrong", int((~ok).sum()))
    return out


def matches(values: Mapping, mistake_values: Mapping, tol: Mapping) -> bool:
    """Whether the student's values agree with a mistake's fingerprint on the quantities they
    share — all of the student's, or all of the mistake's (a mistake derived in Approach 1's
    coordinates has the three accelerations that determine the other two)."""
    common = set(values) & set(mistake_values)
    if not common or common not in (set(values), set(mistake_values)):
        return False
    return all(agreement(values[k], mistake_values[k], tol["mistake"])[0].all()
               for k in common)


def check_rank(solution, unknowns, points, exercise, name, what):
    """Raise Wrong when the equations do not determine every unknown at every point: where
    they lose rank at some states only (the reference never does at the points), name the
    state and the likely cause; an equation unbounded at a state is not defined there."""
    if solution.unbounded is not None and solution.unbounded.any():
        p, row = (int(i) for i in np.argwhere(solution.unbounded)[0])
        at, guess = state_text(points, p, "divided", exercise.angles)
        raise Wrong(_("At {state} equation {row} of {name} is unbounded{guess}: far larger "
                      "than at every other test state, it is not defined there, where the "
                      "reference's equations are. Do not divide an equation by a factor that "
                      "can vanish.").format(state=at, row=row + 1, name=name, guess=guess))
    undetermined = [k for k, ok in zip(unknowns, solution.determined, strict=True) if not ok]
    if not undetermined:
        return
    lost = ~solution.determined_at.all(axis=1)
    if lost.all():
        raise Wrong(_("{name} does not determine {unknowns}: its equations are not "
                      "independent enough (rank {rank} for {count} unknowns).").format(
                          name=name, unknowns=labelled(exercise, undetermined),
                          rank=solution.rank, count=len(unknowns)))
    p = int(np.nonzero(lost)[0][0])
    keys = [k for k, ok in zip(unknowns, solution.determined_at[p], strict=True) if not ok]
    at, guess = state_text(points, p, angles=exercise.angles)
    raise Wrong(_("At {state} your equations do not determine {unknowns}{guess}: {name} loses "
                  "rank there ({count} of {total} test states), while the reference's "
                  "equations determine {what} at every state — equations multiplied by a "
                  "factor that vanishes at some state are not equivalent there.").format(
                      state=at, unknowns=labelled(exercise, keys), guess=guess, name=name,
                      count=int(lost.sum()), total=len(lost), what=what))


def model_fits(values: Mapping, fp, model) -> dict:
    """Per quantity (τ, F_Ox, ...): its per-point agreement with the model's reference."""
    reference = fp["exercise2"]["reference"][model]
    rtol = fp["tolerance"]["relative"]
    return {k: agreement(v, reference[k], rtol)[0] for k, v in values.items()}
