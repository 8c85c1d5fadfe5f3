"""Expressions of a problem as numbers at points: coordinates and their derivatives as plain
symbols, the points as columns by name.

:func:`plain` replaces every function of time (a coordinate, a multiplier) and its first and
second derivatives by plain symbols named ``q``, ``q_dot``, ``q_ddot`` (the fingerprints'
keys, as :func:`lib.symbols.plain_name` names them); :func:`evaluate` lambdifies expressions
once and evaluates them on a dict of columns.

>>> from sympy.physics.mechanics import dynamicsymbols
>>> from lib.symbols import t
>>> q = dynamicsymbols("q")
>>> plain(q.diff(t, 2) + q.diff(t) ** 2)
q_ddot + q_dot**2
>>> evaluate([plain(2 * q)], {"q": np.array([1.0, 2.0])})
array([[2., 4.]])
"""

from __future__ import annotations

import functools

import numpy as np
import sympy as sp
from sympy.core.function import AppliedUndef

from lib.symbols import DERIVATIVE_SUFFIX, t

__all__ = ["evaluate", "plain", "plain_key"]


def plain_key(function, order: int = 0) -> str:
    """The key of a function of time's derivative: ``theta_dot``."""
    return function.func.__name__ + DERIVATIVE_SUFFIX[order]


def plain(expr):
    """An expression (or a function of time) with every function of time and its derivatives
    replaced by plain real symbols."""
    expr = sp.sympify(expr)
    replacements = {}
    for d in expr.atoms(sp.Derivative):
        order = len(d.variables)
        if order > 2 or not isinstance(d.expr, AppliedUndef):
            raise ValueError(f"cannot make {d} plain (only up to second time derivatives)")
        replacements[d] = sp.Symbol(plain_key(d.expr, order), real=True)
    expr = expr.xreplace(replacements)
    for f in expr.atoms(AppliedUndef):
        if f.args != (t,):
            raise ValueError(f"{f} is not a function of time")
        replacements[f] = sp.Symbol(plain_key(f), real=True)
    return expr.xreplace(replacements)


@functools.lru_cache(maxsize=512)
def _compiled(exprs: tuple):
    names = sorted({s.name for e in exprs for s in e.free_symbols})
    by_name = {}
    for e in exprs:
        for s in e.free_symbols:
            by_name.setdefault(s.name, []).append(s)
    # one argument per name: symbols of one name with other assumptions are the same variable
    unify = {s: sp.Symbol(s.name, real=True) for group in by_name.values() for s in group}
    exprs = [e.xreplace(unify) for e in exprs]
    return names, sp.lambdify([sp.Symbol(n, real=True) for n in names], exprs, modules="numpy")


def evaluate(exprs, P) -> np.ndarray:
    """The values of expressions at every point: an (expressions, points) array."""
    exprs = tuple(sp.sympify(e) for e in exprs)
    names, function = _compiled(exprs)
    n = len(next(iter(P.values())))
    missing = [name for name in names if name not in P]
    if missing:
        raise KeyError(f"the points have no value of {', '.join(missing)}")
    with np.errstate(all="ignore"):
        values = function(*(np.asarray(P[name], dtype=float) for name in names))
    return np.array([np.broadcast_to(np.asarray(v, dtype=float), (n,)) for v in values])
