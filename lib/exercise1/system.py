"""What the three formulations of exercise 1 share: the system, its energies, and the numeric
interface with its input checks.

The system (Fig. 1): particle m1 at q1 = (x1, y1), particle m2 at q2, a massless rigid rod of length
h between them, applied forces f1 at particle 1 and f2 at particle 2, gravity g along −y. Approach 1
(:mod:`lib.exercise1.approach1`), Approach 2 (:mod:`lib.exercise1.approach2`) and Newton–Euler
(:mod:`lib.exercise1.newton_euler`) each derive the equations of motion from this and nothing else.

The numeric interface, the same for the three::

    params = {"m1": .., "m2": .., "h": .., "g": ..}
    state  = {"x1": .., "y1": .., "theta": .., "x1_dot": .., "y1_dot": .., "theta_dot": ..}
    forces = {"f1": (f1x, f1y), "f2": (f2x, f2y)}   # applied forces; gravity is not included

Values may be floats or numpy arrays of one common shape (they broadcast); results have that
shape.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
import sympy as sp

from lib.symbols import ex1, plain_name, t

__all__ = [
    "CARTESIAN_STATE_KEYS",
    "FORCE_KEYS",
    "PARAM_KEYS",
    "STATE_KEYS",
    "cartesian_state",
    "evaluate",
    "kinetic_energy",
    "lambdify_plain",
    "numeric_inputs",
    "potential_energy",
    "substitute",
]

PARAM_KEYS = ("m1", "m2", "h", "g")
STATE_KEYS = ("x1", "y1", "theta", "x1_dot", "y1_dot", "theta_dot")
#: A state in Approach 2's Cartesian coordinates (used to integrate it as it stands).
CARTESIAN_STATE_KEYS = ("x1", "y1", "x2", "y2", "x1_dot", "y1_dot", "x2_dot", "y2_dot")
FORCE_KEYS = ("f1", "f2")


# --------------------------------------------------------------------------- physics
def kinetic_energy(q1_dot=None, q2_dot=None):
    """T = ½ m1 q̇1ᵀq̇1 + ½ m2 q̇2ᵀq̇2 (the rod is massless).

    By default in Cartesian velocities; pass Approach 1's q̇2(q̇1, θ, θ̇) to get T there.
    """
    q1_dot = ex1.q1.diff(t) if q1_dot is None else sp.Matrix(q1_dot)
    q2_dot = ex1.q2.diff(t) if q2_dot is None else sp.Matrix(q2_dot)
    return (ex1.m1 * q1_dot.dot(q1_dot) + ex1.m2 * q2_dot.dot(q2_dot)) / 2


def potential_energy(q1=None, q2=None):
    """V = m1 g y1 + m2 g y2: gravity along −y, zero at y = 0."""
    q1 = ex1.q1 if q1 is None else sp.Matrix(q1)
    q2 = ex1.q2 if q2 is None else sp.Matrix(q2)
    return ex1.m1 * ex1.g * q1[1] + ex1.m2 * ex1.g * q2[1]


# --------------------------------------------------------------------------- numbers
_PARAM_SYMBOLS = (ex1.m1, ex1.m2, ex1.h, ex1.g)
_FORCE_SYMBOLS = (ex1.f1x, ex1.f1y, ex1.f2x, ex1.f2y)
_STATE_SYMBOLS = tuple(
    sp.Symbol(plain_name(q, order), real=True)
    for order in (0, 1)
    for q in (ex1.x1, ex1.y1, ex1.theta)
)


#: The plain symbols every compiled function of exercise 1 takes, in order: m1, m2, h, g, the
#: state x1, y1, θ and its rates, then the forces f1x, f1y, f2x, f2y.
PLAIN_ARGUMENTS = (*_PARAM_SYMBOLS, *_STATE_SYMBOLS, *_FORCE_SYMBOLS)


def lambdify_plain(expressions):
    """Compile sympy expressions in the plain variables of exercise 1 into one numpy function
    ``f(m1, m2, h, g, x1, y1, theta, x1_dot, y1_dot, theta_dot, f1x, f1y, f2x, f2y)``.

    The expressions must already be in plain symbols (:func:`lib.symbols.to_plain`) and depend
    on the state of Approach 1's coordinates only; anything else left over is an error rather
    than a silent NaN.
    """
    arguments = PLAIN_ARGUMENTS
    free = set().union(*(sp.sympify(e).free_symbols for e in expressions))
    unknown = free - set(arguments)
    if unknown:
        raise ValueError(f"expressions depend on {sorted(map(str, unknown))}, not inputs")
    return sp.lambdify(arguments, list(expressions), modules="numpy", cse=True)


def numeric_inputs(
    params: Mapping, state: Mapping, forces: Mapping, state_keys=STATE_KEYS
) -> tuple[np.ndarray, ...]:
    """Check the three input mappings and return the 14 arguments of a :func:`lambdify_plain`
    function (params, then the state in ``state_keys`` order, then f1x, f1y, f2x, f2y),
    broadcast to one shape.

    Raises ValueError naming the parameter and the allowed range: masses and rod length must be
    finite and > 0, g finite, state and forces finite; a missing or misspelt key lists the
    expected keys. ``state_keys`` is :data:`CARTESIAN_STATE_KEYS` for a state in Approach 2's
    coordinates.
    """
    p = _values(params, PARAM_KEYS, "params")
    s = _values(state, state_keys, "state")
    f = _values(forces, FORCE_KEYS, "forces")
    for name in ("m1", "m2", "h"):
        _require(p[name], f"params[{name!r}]", "finite and > 0", lambda v: np.isfinite(v) & (v > 0))
    _require(p["g"], "params['g']", "finite", np.isfinite)
    for name in state_keys:
        _require(s[name], f"state[{name!r}]", "finite", np.isfinite)
    components = []
    for name in FORCE_KEYS:
        pair = f[name]
        if pair.shape[:1] != (2,):
            raise ValueError(f"forces[{name!r}] must be an (x, y) pair, got {forces[name]!r}")
        _require(pair, f"forces[{name!r}]", "finite", np.isfinite)
        components.extend([pair[0], pair[1]])
    values = [p[k] for k in PARAM_KEYS] + [s[k] for k in state_keys] + components
    try:
        return tuple(np.broadcast_arrays(*values))
    except ValueError:
        shapes = {k: np.shape(v) for k, v in zip((*PARAM_KEYS, *state_keys), values, strict=False)}
        raise ValueError(f"inputs do not broadcast to one shape: {shapes}") from None


def evaluate(function, arguments, names) -> dict[str, np.ndarray | float]:
    """Call a compiled function and name its results, each with the inputs' common shape
    (a float when every input was a scalar)."""
    shape = np.shape(arguments[0])
    results = function(*arguments)
    out = {}
    for name, value in zip(names, results, strict=True):
        value = np.broadcast_to(np.asarray(value, dtype=float), shape)
        out[name] = float(value) if shape == () else np.array(value)
    return out


def cartesian_state(params, state) -> dict:
    """Approach 2's Cartesian state (q1, q2, q̇1, q̇2) of a state in (x1, y1, θ) and rates, by
    the coordinate map q2 = q1 + h (cos θ, sin θ) and its time derivative (numbers or arrays).
    """
    h, theta, w = params["h"], state["theta"], state["theta_dot"]
    return {
        "x1": state["x1"], "y1": state["y1"],
        "x2": state["x1"] + h * np.cos(theta), "y2": state["y1"] + h * np.sin(theta),
        "x1_dot": state["x1_dot"], "y1_dot": state["y1_dot"],
        "x2_dot": state["x1_dot"] - h * np.sin(theta) * w,
        "y2_dot": state["y1_dot"] + h * np.cos(theta) * w,
    }


def substitute(expr, params, state, forces, accelerations=None):
    """Value of a sympy expression (or matrix) of exercise 1 at one numeric state: the
    parameters, the coordinates x1, y1, θ and their rates, the applied forces and — when the
    expression contains them — the accelerations (a dict like ``accelerations()`` returns; it
    may also hold x2_ddot, y2_ddot and lam). Used to show numeric checks on the pages.
    """
    subs = {}
    for q in (ex1.x1, ex1.y1, ex1.theta):
        name = plain_name(q)
        if accelerations is not None and f"{name}_ddot" in accelerations:
            subs[q.diff(t, 2)] = accelerations[f"{name}_ddot"]
        subs[q.diff(t)] = state[f"{name}_dot"]
        subs[q] = state[name]
    h = params["h"]
    c = cartesian_state(params, state)
    for q, key in ((ex1.x2, "x2"), (ex1.y2, "y2")):
        value, rate, key = c[key], c[f"{key}_dot"], f"{key}_ddot"
        if accelerations is not None and key in accelerations:
            subs[q.diff(t, 2)] = accelerations[key]
        subs[q.diff(t)] = rate
        subs[q] = value
    if accelerations is not None and "lam" in accelerations:
        subs[ex1.lam] = accelerations["lam"]
    subs.update({ex1.m1: params["m1"], ex1.m2: params["m2"], ex1.h: h, ex1.g: params["g"]})
    subs.update(dict(zip(_FORCE_SYMBOLS, (*forces["f1"], *forces["f2"]), strict=True)))
    value = sp.sympify(expr).subs(list(subs.items()))
    if isinstance(value, sp.MatrixBase):
        return np.array(value.evalf(), dtype=float)
    return float(value)


def _values(mapping, keys, what) -> dict[str, np.ndarray]:
    if not isinstance(mapping, Mapping):
        kind = type(mapping).__name__
        raise ValueError(f"{what} must be a dict with keys {list(keys)}, got a {kind}")
    missing = [k for k in keys if k not in mapping]
    unexpected = [k for k in mapping if k not in keys]
    if missing or unexpected:
        raise ValueError(
            f"{what} must have exactly the keys {list(keys)}"
            + (f"; missing {missing}" if missing else "")
            + (f"; unexpected {unexpected}" if unexpected else "")
        )
    out = {}
    for key in keys:
        value = mapping[key]
        try:
            if what == "forces" and isinstance(value, (tuple, list)) and len(value) == 2:
                # an (x, y) pair whose components may be a scalar and an array
                value = np.array(np.broadcast_arrays(*(np.asarray(c, float) for c in value)))
            out[key] = np.asarray(value, dtype=float)
        except (TypeError, ValueError):
            raise ValueError(f"{what}[{key!r}] must be a number or an array of numbers, "
                             f"got {value!r}") from None
    return out


def _require(value: np.ndarray, name: str, allowed: str, test) -> None:
    ok = test(value)
    if np.all(ok):
        return
    if value.ndim == 0:
        raise ValueError(f"{name} must be {allowed}, got {float(value)}")
    where = np.argwhere(~ok)[:5].tolist()
    raise ValueError(f"{name} must be {allowed}, got {value[~ok][:5].tolist()} at {where}")
