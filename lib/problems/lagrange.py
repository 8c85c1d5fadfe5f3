"""The reference derivation of a T/V system: sympy.physics.mechanics' ``LagrangesMethod``.

The loads become the forcelist — a :class:`~lib.problems.spec.Force` a point whose velocity is
the time derivative of its position, a :class:`~lib.problems.spec.Torque` a frame turning at
the rate of its angle — and the constraints ``hol_coneqs``. LagrangesMethod writes
``d/dt ∂L/∂q̇ − ∂L/∂q − Q + λ_LM ∂c/∂q = 0``; the problems' convention is the book's,
L̄ = T − V + λ c, so λ = −λ_LM (:func:`equations`). From the equations:

- :func:`motion` — the accelerations and multipliers at points (the constraints added at
  acceleration level, c̈ = 0), solved numerically point by point;
- :func:`inverse` — given the motion, the unknown inputs (and multipliers);
- :func:`constraint_rows` — c̈ = 0 as numbers per point, a ∇c · q̈ = b: the checker adds them
  when an answer in Cartesian coordinates leaves them out, as the homework's 1b does.

>>> from lib.problems.spec import declare, Lagrangian, Force
>>> s = declare(coordinates="x", positive="m k", real="F")
>>> x, m, k, F = s
>>> system = Lagrangian(T=m * s.rate(x)**2 / 2, V=k * x**2 / 2, loads=(Force((x, 0), (F, 0)),))
>>> equations(system, s)
[-F + k*x(t) + m*Derivative(x(t), (t, 2))]
"""

from __future__ import annotations

import functools

import numpy as np
import sympy as sp
from sympy.physics import mechanics as me

from lib.problems.numbers import evaluate, plain
from lib.problems.spec import Force, Torque
from lib.symbols import t

__all__ = ["accelerations_of", "constraint_rows", "equations", "inverse", "motion"]


def _coordinates(symbols):
    return symbols.of("angles", "coordinates")


def equations(system, symbols) -> list:
    """The Euler–Lagrange equations (residuals) in the book's multiplier convention."""
    return list(_equations(system, symbols))


def _key(system, symbols):
    return (sp.srepr(system.T), sp.srepr(system.V), tuple(map(repr, system.loads)),
            tuple(map(sp.srepr, system.constraints)), tuple(map(sp.srepr, system.multipliers)),
            symbols)


def _equations(system, symbols):
    return _cached_equations(_Hashable(system, symbols))


class _Hashable:
    """A system and its symbols, hashed by their text (systems hold dicts)."""

    def __init__(self, system, symbols):
        self.system, self.symbols = system, symbols
        self.key = _key(system, symbols)

    def __hash__(self):
        return hash(self.key)

    def __eq__(self, other):
        return self.key == other.key


@functools.lru_cache(maxsize=64)
def _cached_equations(h: _Hashable):
    system, symbols = h.system, h.symbols
    q = list(_coordinates(symbols))
    N = me.ReferenceFrame("N")
    forcelist = []
    for i, load in enumerate(system.loads):
        if isinstance(load, Force):
            point = me.Point(f"P{i}")
            position = load.at[0] * N.x + load.at[1] * N.y
            point.set_vel(N, position.dt(N))
            forcelist.append((point, load.f[0] * N.x + load.f[1] * N.y))
        elif isinstance(load, Torque):
            frame = N.orientnew(f"B{i}", "Axis", (load.angle, N.z))
            forcelist.append((frame, load.value * N.z))
        else:
            raise TypeError(f"a Lagrangian's loads are Force or Torque, got {type(load).__name__}")
    lm = me.LagrangesMethod(system.T - system.V, q, forcelist=forcelist or None,
                            hol_coneqs=list(system.constraints) or None, frame=N)
    eom = lm.form_lagranges_equations()
    if system.constraints:
        eom = eom.xreplace({lam: -mine for lam, mine in zip(lm.lam_vec, system.multipliers,
                                                            strict=True)})
    return tuple(eom)


def _linear(exprs, unknowns):
    """A and b of expressions linear in the unknowns: A u = b."""
    exprs = sp.Matrix(exprs)
    A = exprs.jacobian(unknowns)
    b = -exprs.xreplace({u: 0 for u in unknowns})
    return A, b


def _solve_at(A, b, P, unknowns):
    """Solve A u = b at every point (least squares; a consistent system is solved exactly)."""
    values = evaluate([*A, *b], P)
    n = values.shape[1]
    rows, k = A.shape
    matrix = np.moveaxis(values[:rows * k].reshape(rows, k, n), -1, 0)
    rhs = values[rows * k:].T
    solution = np.array([np.linalg.lstsq(matrix[p], rhs[p], rcond=None)[0] for p in range(n)])
    residual = np.einsum("nij,nj->ni", matrix, solution) - rhs
    if np.any(np.abs(residual) > 1e-8 * (1 + np.abs(rhs))):
        raise ArithmeticError("the reference equations are inconsistent at a point")
    return {plain(u).name: solution[:, j] for j, u in enumerate(unknowns)}


def accelerations_of(symbols) -> list:
    return [q.diff(t, 2) for q in _coordinates(symbols)]


def motion(system, symbols, P, kinematics=None) -> dict:
    """The accelerations (``x_ddot``, ...) and multipliers at the points; ``kinematics`` are
    the constraints whose c̈ = 0 completes the equations (default: the system's own — a
    mistake's variant keeps the statement's, as the checker adds them to an answer)."""
    unknowns = [*accelerations_of(symbols), *system.multipliers]
    kinematics = system.constraints if kinematics is None else kinematics
    eqs = [*_equations(system, symbols), *(c.diff(t, 2) for c in kinematics)]
    A, b = _linear([plain(e) for e in eqs],
                   [plain(u) for u in unknowns])
    return _solve_at(A, b, P, [plain(u) for u in unknowns])


def inverse(system, symbols, P, unknowns) -> dict:
    """Given the motion (values, rates and accelerations at the points), the unknown inputs
    and the multipliers."""
    unknowns = [*unknowns, *system.multipliers]
    A, b = _linear([plain(e) for e in _equations(system, symbols)], [plain(u) for u in unknowns])
    return _solve_at(A, b, P, [plain(u) for u in unknowns])


def constraint_rows(system, symbols, P) -> list:
    """Per constraint: {"A": {q_ddot key: values}, "b": values} of ∇c · q̈ = −(d/dt ∇c) · q̇."""
    rows = []
    q_ddot = accelerations_of(symbols)
    for c in system.constraints:
        c_ddot = plain(c.diff(t, 2))
        A, b = _linear([c_ddot], [plain(a) for a in q_ddot])
        values = evaluate([*A, *b], P)
        rows.append({"A": {plain(a).name: values[j] for j, a in enumerate(q_ddot)
                           if A[j] != 0},
                     "b": values[-1]})
    return rows
