"""The book's physics in JavaScript, printed from lib's sympy results — never typed by hand.

The static HTML book has no kernel, so its explorers compute in the browser. What they compute
is printed here, by sympy's JavaScript code printer after common-subexpression elimination,
from the very sympy objects that lib's numeric functions lambdify: the four-bar's
:func:`lib.fourbar.numeric.formulas` and each exercise 1 formulation's
``numeric_accelerations()``. The page, lib and the tests therefore cannot disagree; the tests
evaluate this code in headless Chromium against lib (tests/book/test_javascript.py).

:func:`fourbar_module` and :func:`exercise1_module` return ES module source text. Each
formula becomes one function taking its argument groups as arrays, in the order of the sympy
formula, and returning an array in the order of its outputs; a few composed functions
(:data:`FOURBAR_COMPOSED`) chain them the way :func:`lib.fourbar.inverse_dynamics` does.

>>> source = fourbar_module()
>>> "export function closure(" in source and "export function inverseDynamics(" in source
True
>>> "Math.atan2(" in source
True
"""

from __future__ import annotations

import functools
import hashlib
import os
import re
from pathlib import Path

import sympy as sp
from sympy.printing.jscode import JavascriptCodePrinter

__all__ = ["FOURBAR_COMPOSED", "LOADER", "exercise1_module", "formula_function",
           "fourbar_module"]

#: A JavaScript function ``([name, source]) => Promise`` that imports an ES module from its
#: source text (a blob: URL, nothing fetched) and sets it as ``window[name]``: how the tests
#: and the bench load these modules into a page (playwright's ``page.evaluate(LOADER, ...)``).
LOADER = """([name, source]) => import(URL.createObjectURL(
  new Blob([source], {type: "text/javascript"}))).then(module => { window[name] = module; })"""

_PRINTER = JavascriptCodePrinter({"strict": False})


def _identifier(symbol: sp.Symbol) -> str:
    """A JavaScript identifier for a sympy symbol: ``phi'`` → ``v_phi_p``; the ``v_`` prefix
    every name gets keeps names such as ``lambda_1`` apart from keywords and from the cse
    temporaries ``c0, c1, ...``."""
    name = re.sub(r"\W", "_", str(symbol).replace("'", "_p"))
    return f"v_{name}"


def formula_function(name: str, arguments, expressions, outputs=None) -> str:
    """One exported JavaScript function ``name(group0, group1, ...)``: each argument group an
    array of numbers in the order of the sympy symbols in ``arguments`` (a sequence of groups),
    the result an array of ``expressions`` in order, computed through common subexpressions.

    >>> x, y = sp.symbols("x y", real=True)
    >>> print(formula_function("f", [(x, y)], [sp.sin(x) * y, sp.sin(x) * y + 1]))
    export function f(g0) {
      const v_x = g0[0], v_y = g0[1];
      const c0 = v_y*Math.sin(v_x);
      return [c0, c0 + 1];
    }
    """
    symbols = [symbol for group in arguments for symbol in group]
    names = {symbol: sp.Symbol(_identifier(symbol), real=True) for symbol in symbols}
    exprs = [sp.sympify(e).xreplace(names) for e in expressions]
    free = set().union(*(e.free_symbols for e in exprs)) - set(names.values())
    if free:
        raise ValueError(f"{name}: the expressions depend on {sorted(map(str, free))}, which "
                         "are not among the arguments")
    common, reduced = sp.cse(exprs, symbols=sp.numbered_symbols("c"), order="none")
    lines = [f"export function {name}({', '.join(f'g{i}' for i in range(len(arguments)))}) {{"]
    if outputs is not None:
        lines[0] = f"// → [{', '.join(outputs)}]\n" + lines[0]
    for i, group in enumerate(arguments):
        if group:
            bound = ", ".join(f"{names[s]} = g{i}[{k}]" for k, s in enumerate(group))
            lines.append(f"  const {bound};")
    for symbol, value in common:
        lines.append(f"  const {symbol} = {_PRINTER.doprint(value)};")
    lines.append(f"  return [{', '.join(_PRINTER.doprint(e) for e in reduced)}];")
    lines.append("}")
    return "\n".join(lines)


#: The composed four-bar functions: the formulas chained as lib.fourbar.numeric chains them.
#: They are plumbing — which formula's outputs are the next one's inputs — and no formula.
FOURBAR_COMPOSED = """
// The composed functions chain the formulas above as lib.fourbar.numeric does. p holds the
// parameters (a, h, b, g, m1, m2, m3, I1, I2, I3, G); sigma is +1 (open) or -1 (crossed).
export const OUTPUTS = ["tau", "phi", "psi", "phi_dot", "psi_dot", "phi_ddot", "psi_ddot",
  "F_Ox", "F_Oy", "F_Ax", "F_Ay", "F_Bx", "F_By", "F_Cx", "F_Cy"];

export function crankState(p, theta, sigma) {
  const crank = [Math.cos(theta), Math.sin(theta)];
  const [d, lo, hi] = assembly(crank, p);
  if (d < lo - ASSEMBLY_TOLERANCE * hi || d > hi + ASSEMBLY_TOLERANCE * hi) {
    return {closes: false, d, lo, hi};
  }
  const [phi, psi, ...rest] = closure(crank, [sigma], p);
  const unit = [crank[0], crank[1], ...rest];
  const [sin] = dead_point(unit);
  return {closes: true, deadPoint: Math.abs(sin) < DEAD_POINT_TOLERANCE, phi, psi, unit};
}

export function inverseDynamics(p, theta, thetaDot, thetaDdot, sigma) {
  const state = crankState(p, theta, sigma);
  if (!state.closes || state.deadPoint) return null;
  const unit = state.unit;
  const [dphi, dpsi] = ratios(unit, p);
  const [ddphi, ddpsi] = ratios_second(unit, [dphi, dpsi], p);
  const [phiDot, psiDot, phiDdot, psiDdot] = rates([dphi, dpsi, ddphi, ddpsi],
                                                   [thetaDot, thetaDdot]);
  const beta = newton_euler_rhs(unit, [thetaDot, phiDot, psiDot, thetaDdot, phiDdot, psiDdot], p);
  const x = newton_euler_solution(geometry(unit, p), beta, p);
  return [x[8], state.phi, state.psi, phiDot, psiDot, phiDdot, psiDdot, ...x.slice(0, 8)];
}

// Grashof's class and the crank angles where the linkage assembles, as lib.fourbar.grashof:
// label (GRASHOF_LABELS), ranges [[lo, hi], ...] in radians, fullRevolution, grashof
// (s + l <= p + q) and shortest (LINKS).
export function grashof(p) {
  const lengths = p.slice(0, 4);
  const [sPlusL, pPlusQ, shortest] = grashof_sums(lengths);
  const [cosLo] = dead_point_cosine(lengths, [1]);  // where |AC| = h + b
  const [cosHi] = dead_point_cosine(lengths, [-1]);  // where |AC| = |h - b|
  const [code, isGrashof] = grashof_class([sPlusL, pPlusQ, shortest]);
  const [n, lo1, hi1, lo2, hi2] = crank_range([cosLo, cosHi]);
  const ranges = n === 1 ? [[lo1, hi1]] : [[lo1, hi1], [lo2, hi2]];
  return {label: GRASHOF_LABELS[code], ranges, grashof: isGrashof === 1,
          fullRevolution: n === 1 && lo1 === -Math.PI && hi1 === Math.PI,
          shortest: LINKS[shortest]};
}
"""


_CHECKOUT = Path(__file__).resolve().parents[2]


def _stored(name: str, build) -> str:
    """``build()``, the text of a generated module, kept on disk under _build/generated/ in a
    checkout of the book, by a key of sympy's version and every lib/ Python source: deriving
    and printing takes seconds, and every test process, notebook kernel and planted mistake
    of a hand-written script would pay them again for the same text. Any change to lib's
    Python (or to sympy) is a new key. Outside a checkout (an installed package), or where the
    folder cannot be written, it is simply built."""
    if not (_CHECKOUT / "pyproject.toml").is_file():
        return build()
    digest = hashlib.sha256(sp.__version__.encode())
    for path in sorted((_CHECKOUT / "lib").rglob("*.py")):
        digest.update(str(path.relative_to(_CHECKOUT)).encode() + b"\0" + path.read_bytes())
    stored = _CHECKOUT / "_build" / "generated" / f"{name}-{digest.hexdigest()[:20]}.js"
    if stored.is_file():
        return stored.read_text(encoding="utf-8")
    text = build()
    try:
        stored.parent.mkdir(parents=True, exist_ok=True)
        partial = stored.with_suffix(f".{os.getpid()}.tmp")  # no reader sees half a file
        partial.write_text(text, encoding="utf-8")
        partial.replace(stored)
    except OSError:
        pass
    return text


@functools.cache
def fourbar_module() -> str:
    """The four-bar's numeric formulas as an ES module: one function per
    :func:`lib.fourbar.numeric.formulas` entry, the assembly and dead-point tolerances, Grashof's
    labels and the link names (``GRASHOF_LABELS``, ``LINKS``: the strings the codes of
    :mod:`lib.fourbar.rotatability` index), and the composed ``crankState``,
    ``inverseDynamics`` (τ, φ, ψ, their rates and the pin forces, in the order of ``OUTPUTS``;
    null where the linkage does not close or is at a dead point) and ``grashof`` (label, θ ranges,
    full revolution or not, Grashof or not, shortest link: :func:`lib.fourbar.grashof`)."""
    return _stored("fourbar", _fourbar_source)


def _fourbar_source() -> str:
    import json

    from lib.fourbar import numeric
    from lib.fourbar.linkage import ASSEMBLY_TOLERANCE, DEAD_POINT_TOLERANCE
    from lib.fourbar.rotatability import GRASHOF_LABELS, LINKS

    parts = ["// Generated by lib/book/javascript.py from lib.fourbar's sympy results: do not "
             "edit.",
             f"export const ASSEMBLY_TOLERANCE = {ASSEMBLY_TOLERANCE!r};",
             f"export const DEAD_POINT_TOLERANCE = {DEAD_POINT_TOLERANCE!r};",
             f"export const GRASHOF_LABELS = {json.dumps(GRASHOF_LABELS, ensure_ascii=False)};",
             f"export const LINKS = {json.dumps(LINKS)};"]
    for name, f in numeric.formulas().items():
        parts.append(formula_function(name, f.arguments, f.expressions, f.outputs))
    parts.append(FOURBAR_COMPOSED)
    return "\n\n".join(parts) + "\n"


@functools.cache
def exercise1_module() -> str:
    """Exercise 1's accelerations as an ES module: ``approach1``, ``approach2`` and
    ``newton_euler``, each ``f(params, state, forces)`` with the arrays (m1, m2, h, g),
    (x1, y1, θ, ẋ1, ẏ1, θ̇) and (f1x, f1y, f2x, f2y), returning each formulation's
    ``numeric_accelerations()`` in order (ẍ1, ÿ1, θ̈ first); and ``approach2_cartesian(params,
    state, forces, gains)`` with the Cartesian state (x1, y1, x2, y2 and rates) and Baumgarte's
    gains (α, β), returning [ẍ1, ÿ1, ẍ2, ÿ2, λ] (:func:`lib.exercise1.approach2.
    numeric_cartesian_accelerations`); ``cartesian_state(params, state)``, the coordinate map
    to the Cartesian state, and ``rod_stretch(params, cartesianState)`` = |q1 − q2| − h."""
    return _stored("exercise1", _exercise1_source)


def _exercise1_source() -> str:
    from lib.exercise1 import approach1, approach2, newton_euler, system
    from lib.symbols import ex1, t, to_plain

    groups = (system.PLAIN_ARGUMENTS[:4], system.PLAIN_ARGUMENTS[4:10],
              system.PLAIN_ARGUMENTS[10:])
    parts = ["// Generated by lib/book/javascript.py from lib.exercise1's sympy results: do "
             "not edit."]
    for name, module in (("approach1", approach1), ("approach2", approach2),
                         ("newton_euler", newton_euler)):
        parts.append(formula_function(name, groups, module.numeric_accelerations()))
    # where the rod puts particle 2, and its velocity: the coordinate map of Approach 1
    coordinates = (ex1.x1, ex1.y1, ex1.theta)
    cartesian = [*ex1.q1, *approach1.coordinate_map(), *ex1.q1.diff(t),
                 *approach1.velocity_map()]
    parts.append(formula_function(
        "cartesian_state", groups[:2], [to_plain(e, coordinates) for e in cartesian],
        list(system.CARTESIAN_STATE_KEYS)))
    # how far the rod has stretched, |q1 − q2| − h, from Approach 2's constraint c
    c = to_plain(approach2.constraint(), (ex1.x1, ex1.y1, ex1.x2, ex1.y2))
    parts.append(formula_function(
        "rod_stretch", approach2.CARTESIAN_ARGUMENTS[:2],
        [sp.sqrt(c + ex1.h**2) - ex1.h], ["stretch"]))
    # Approach 2 as it stands, in its own Cartesian coordinates, with Baumgarte's gains
    parts.append(formula_function("approach2_cartesian", approach2.CARTESIAN_ARGUMENTS,
                                  approach2.numeric_cartesian_accelerations(),
                                  ["x1_ddot", "y1_ddot", "x2_ddot", "y2_ddot", "lam"]))
    return "\n\n".join(parts) + "\n"
