"""Planar screw algebra: the twists, wrenches and spatial inertias of rigid bodies in the plane.

Conventions (the homework's, used in every chapter):

- ``J = [[0, -1], [1, 0]]`` rotates a plane vector by +90°: ``J p = (-p_y, p_x)``.
- The planar cross product of a point q and a force f is the scalar
  ``q × f = q_x f_y − q_y f_x = fᵀ J q``: the moment of f about the origin.
- A **twist** is ``V = (v, ω)`` — linear part first — in the *spatial* frame: ω is the angular
  velocity and v the velocity of the body point that is passing through the origin, so any
  body point p moves with ``ṗ = ω J p + v``. Its hat is the 3×3 matrix
  ``[[ω J, v], [0, 0]]`` that acts on homogeneous points ``(p, 1)``.
- A **wrench** is ``F = (f, m)`` — force first — with m the moment about the origin.
  Wrench and twist pair into power: ``Fᵀ V = f·v + m ω``.
- The **spatial inertia** of a body of mass m, centre of mass c and centroidal moment of inertia
  I_c is ``M = [[m I₂, m J c], [(m J c)ᵀ, I_c + m cᵀc]]``, so that ``T = ½ Vᵀ M V`` and the
  spatial momentum is ``M V``. Newton–Euler: ``d/dt (M V) = F`` with ``F`` the total wrench.
- A **frame** (rigid transform) is a rotation angle α and a translation p: a point with
  coordinates y in the frame has the coordinates ``x = R(α) y + p`` in the fixed one. The
  **adjoint map** ``Ad = [[R, −J p], [0, 1]]`` (:func:`adjoint`) takes a twist written in the
  frame to the same motion's twist in the fixed frame; :func:`wrench_adjoint` does the same for
  wrenches. Modern Robotics (Lynch & Park, §3.3) orders twists ``(ω, v)``; in that order the
  same map is ``[[1, 0], [−J p, R]]``, the plane's part of its ``[[R, 0], [[p] R, R]]``.

Every function accepts sympy values (then it returns sympy matrices and expressions) or numbers
and numpy arrays (then it returns numpy arrays). Numeric vectors may carry a batch: a vector is
anything whose first axis holds the components, e.g. shape (2,) or (2, N); matrices are
(3, 3) or (3, 3, N).

>>> import sympy as sp
>>> m, cx, cy = sp.symbols("m c_x c_y")
>>> spatial_inertia(m, (cx, cy))
Matrix([
[     m,     0,              -c_y*m],
[     0,     m,               c_x*m],
[-c_y*m, c_x*m, m*(c_x**2 + c_y**2)]])
"""

from __future__ import annotations

import numpy as np
import sympy as sp

__all__ = [
    "J",
    "ad",
    "adjoint",
    "body_twist",
    "cross",
    "kinetic_energy",
    "momentum_rate",
    "perp",
    "point_mass_inertia",
    "point_velocity",
    "power",
    "rotation",
    "spatial_inertia",
    "spatial_inertia_dot",
    "twist_from_point_velocity",
    "twist_hat",
    "weight_wrench",
    "wrench",
    "wrench_adjoint",
]

#: The rotation by +90°, J = [[0, −1], [1, 0]] (immutable sympy matrix; ``np.array(J, float)``
#: gives the numeric one).
J = sp.ImmutableMatrix([[0, -1], [1, 0]])


# --------------------------------------------------------------------------- helpers
def _symbolic(*values) -> bool:
    """True when any value (or any component of one) is a sympy object."""
    for value in values:
        if isinstance(value, (sp.Basic, sp.MatrixBase)):
            return True
        if isinstance(value, (list, tuple)) and _symbolic(*value):
            return True
        if isinstance(value, np.ndarray) and value.dtype == object and _symbolic(*value.flat):
            return True
    return False


def _components(value, n: int, name: str) -> list:
    """The n components of a vector argument, with a clear error for a wrong length."""
    if isinstance(value, sp.MatrixBase):
        if value.shape not in ((n, 1), (1, n)):
            raise ValueError(f"{name} must have {n} components, got a {value.shape} matrix")
        return list(value)
    if isinstance(value, (int, float, complex, sp.Basic)) or np.ndim(value) == 0:
        raise ValueError(f"{name} must have {n} components, got the scalar {value!r}")
    if len(value) != n:
        raise ValueError(f"{name} must have {n} components, got {len(value)}")
    return list(value)


def _vector(components, symbolic: bool):
    if symbolic:
        return sp.Matrix(components)
    # "+ 0.0" turns the -0.0 of a negated zero into 0.0, which prints (and compares) cleanly
    return np.array(np.broadcast_arrays(*[np.asarray(c, dtype=float) + 0.0 for c in components]))


def _matrix(rows, symbolic: bool):
    if symbolic:
        return sp.Matrix(rows)
    flat = np.broadcast_arrays(*[np.asarray(c, dtype=float) + 0.0 for row in rows for c in row])
    return np.array(flat).reshape((len(rows), len(rows[0]), *flat[0].shape))


def _as_matrix(M, name: str, shape=(3, 3)):
    if isinstance(M, sp.MatrixBase):
        if M.shape != shape:
            raise ValueError(f"{name} must be {shape[0]}×{shape[1]}, got {M.shape}")
        return M
    M = np.asarray(M)
    if M.shape[:2] != shape:
        raise ValueError(f"{name} must be {shape[0]}×{shape[1]}, got shape {M.shape}")
    return M


def _matvec(M, x, symbolic: bool):
    if symbolic:
        return sp.Matrix(M) * sp.Matrix(x)
    return np.einsum("ij...,j...->i...", np.asarray(M, dtype=float), np.asarray(x, dtype=float))


def _dot(x, y, symbolic: bool):
    if symbolic:
        return sp.expand((sp.Matrix(x).T * sp.Matrix(y))[0, 0])
    return np.einsum("i...,i...->...", np.asarray(x, dtype=float), np.asarray(y, dtype=float))


# --------------------------------------------------------------------------- vectors
def perp(p):
    """J p, the plane vector p rotated by +90°: ``J (p_x, p_y) = (−p_y, p_x)``.

    >>> perp((1.0, 0.0))
    array([0., 1.])
    """
    px, py = _components(p, 2, "p")
    return _vector([-py, px], _symbolic(p))


def cross(q, f):
    """The planar cross product ``q × f = fᵀ J q = q_x f_y − q_y f_x`` (a scalar).

    With q a point and f a force applied there, it is the moment of f about the origin.

    >>> float(cross((2.0, 0.0), (0.0, 3.0)))   # 3 N up at 2 m along x: 6 N·m counter-clockwise
    6.0
    """
    qx, qy = _components(q, 2, "q")
    fx, fy = _components(f, 2, "f")
    value = qx * fy - qy * fx
    return sp.expand(value) if _symbolic(q, f) else np.asarray(value, dtype=float)


# --------------------------------------------------------------------------- twists
def twist_hat(V):
    """The 3×3 matrix of the twist ``V = (v, ω)``: ``[[ω J, v], [0, 0]]`` (an element of se(2)).

    Acting on a homogeneous point (p, 1) it gives (ṗ, 0) with ṗ = ω J p + v.

    >>> twist_hat((1.0, 2.0, 3.0))
    array([[ 0., -3.,  1.],
           [ 3.,  0.,  2.],
           [ 0.,  0.,  0.]])
    """
    vx, vy, w = _components(V, 3, "V")
    zero = 0 * w
    return _matrix([[zero, -w, vx], [w, zero, vy], [zero, zero, zero]], _symbolic(V))


def point_velocity(V, p):
    """Velocity ``ṗ = ω J p + v`` of the body point at p, for a body moving with twist (v, ω).

    >>> point_velocity((0.0, 0.0, 2.0), (1.0, 0.0))    # spinning at 2 rad/s about the origin
    array([0., 2.])
    """
    vx, vy, w = _components(V, 3, "V")
    px, py = _components(p, 2, "p")
    return _vector([vx - w * py, vy + w * px], _symbolic(V, p))


def twist_from_point_velocity(p, p_dot, omega):
    """The spatial twist (v, ω) of a body whose point p moves with velocity ṗ while the body
    turns at ω: ``v = ṗ − ω J p`` (the inverse of :func:`point_velocity`).

    >>> twist_from_point_velocity((1.0, 0.0), (0.0, 2.0), 2.0)
    array([0., 0., 2.])
    """
    px, py = _components(p, 2, "p")
    pdx, pdy = _components(p_dot, 2, "p_dot")
    return _vector([pdx + omega * py, pdy - omega * px, omega], _symbolic(p, p_dot, omega))


def ad(V):
    """The adjoint matrix ``ad_V = [[ω J, −J v], [0, 0]]`` of the twist V = (v, ω).

    ``ad_V W`` is the Lie bracket of twists: ``hat(ad_V W) = hat(V) hat(W) − hat(W) hat(V)``.
    Its transpose acts on wrenches and momenta (the coadjoint action), which is what
    :func:`momentum_rate` needs.

    >>> ad((1.0, 0.0, 0.0))
    array([[ 0.,  0.,  0.],
           [ 0.,  0., -1.],
           [ 0.,  0.,  0.]])
    """
    vx, vy, w = _components(V, 3, "V")
    zero = 0 * w
    return _matrix([[zero, -w, vy], [w, zero, -vx], [zero, zero, zero]], _symbolic(V))


# --------------------------------------------------------------------------- frames
def rotation(alpha):
    """The rotation matrix ``R(α) = [[cos α, −sin α], [sin α, cos α]]`` (counter-clockwise).

    >>> rotation(0.0)
    array([[1., 0.],
           [0., 1.]])
    """
    if _symbolic(alpha):
        return sp.Matrix([[sp.cos(alpha), -sp.sin(alpha)], [sp.sin(alpha), sp.cos(alpha)]])
    c, s = np.cos(alpha), np.sin(alpha)
    return _matrix([[c, -s], [s, c]], False)


def adjoint(alpha, p):
    """The adjoint map ``Ad = [[R(α), −J p], [0, 1]]`` of the frame (α, p), on twists (v, ω):
    ``V_fixed = Ad V_frame``.

    V_frame is the body's twist in the frame's coordinates (v the velocity, in frame
    coordinates, of the body point at the frame's origin); Ad V_frame is the same motion's twist
    in the fixed frame: ``v_fixed = R v_frame − ω J p``, ``ω`` unchanged (angles add in the
    plane). With the body's own frame it turns the **body twist** (:func:`body_twist`) into the
    spatial twist. Modern Robotics (3.83–3.84) writes twists (ω, v) and
    ``[Ad_T] = [[R, 0], [[p] R, R]]``; in the plane ``[p] R ω = −ω J p``, and reordered to
    (v, ω) that is this matrix.

    >>> adjoint(0.0, (1.0, 0.0)) @ [0.0, 0.0, 1.0]   # spinning about (1, 0): the origin moves down
    array([ 0., -1.,  1.])
    """
    px, py = _components(p, 2, "p")
    symbolic = _symbolic(alpha, p)
    R = rotation(alpha)
    zero, one = (sp.S.Zero, sp.S.One) if symbolic else (0.0 * px, 1.0 + 0.0 * px)
    return _matrix([[R[0, 0], R[0, 1], py], [R[1, 0], R[1, 1], -px], [zero, zero, one]],
                   symbolic)


def wrench_adjoint(alpha, p):
    """The dual of :func:`adjoint`, on wrenches (f, m): ``F_fixed = Ad⁻ᵀ F_frame`` with
    ``Ad⁻ᵀ = [[R, 0], [(Rᵀ J p)ᵀ, 1]]``, that is ``f_fixed = R f``, ``m_fixed = m + p × (R f)``.

    F_frame is a wrench in the frame's coordinates (moment about the frame's origin); the result
    is the same wrench in the fixed frame (moment about the fixed origin). It keeps the power:
    ``(Ad⁻ᵀ F)ᵀ (Ad V) = Fᵀ V``. Modern Robotics (3.95–3.98) writes wrenches (m, f) and maps the
    other way, ``F_b = [Ad_{T_sb}]ᵀ F_s``; this matrix is the inverse of that transpose.

    >>> wrench_adjoint(0.0, (2.0, 0.0)) @ [0.0, -1.0, 0.0]   # 1 N down at 2 m: −2 N·m
    array([ 0., -1., -2.])
    """
    px, py = _components(p, 2, "p")
    symbolic = _symbolic(alpha, p)
    R = rotation(alpha)
    zero, one = (sp.S.Zero, sp.S.One) if symbolic else (0.0 * px, 1.0 + 0.0 * px)
    # m_fixed = m + p_x (R f)_y − p_y (R f)_x
    row = [px * R[1, j] - py * R[0, j] for j in range(2)]
    return _matrix([[R[0, 0], R[0, 1], zero], [R[1, 0], R[1, 1], zero], [*row, one]], symbolic)


def body_twist(alpha, p_dot, omega):
    """The **body twist** ``(Rᵀ ṗ, ω)`` of a body whose own frame (α, p) moves with ṗ while it
    turns at ω = α̇: the velocity of the frame's origin written in the frame's axes, and ω.

    Its spatial twist is ``adjoint(α, p) @ body_twist(α, ṗ, ω)``: Modern Robotics' V_s = [Ad] V_b.

    >>> body_twist(np.pi / 2, (0.0, 1.0), 0.0).round(12) + 0.0  # along +y, the frame turned 90°
    array([1., 0., 0.])
    """
    pdx, pdy = _components(p_dot, 2, "p_dot")
    symbolic = _symbolic(alpha, p_dot, omega)
    R = rotation(alpha)
    vx = R[0, 0] * pdx + R[1, 0] * pdy
    vy = R[0, 1] * pdx + R[1, 1] * pdy
    return _vector([vx, vy, omega], symbolic)


# --------------------------------------------------------------------------- inertia
def point_mass_inertia(m, p):
    """Spatial inertia of a point mass m at p: ``[[m I₂, m J p], [(m J p)ᵀ, m pᵀp]]``.

    It is :func:`spatial_inertia` with zero centroidal inertia; a set of particles fixed to one
    body has the sum of their matrices as its spatial inertia.
    """
    return spatial_inertia(m, p, 0)


def spatial_inertia(m, c, I_c=0):
    """Spatial inertia (about the origin) of a rigid body with mass m, centre of mass c and
    moment of inertia I_c about c:

    ``M = [[m I₂, m J c], [(m J c)ᵀ, I_c + m cᵀc]]``

    so that the kinetic energy is ``½ Vᵀ M V`` for the body's spatial twist V = (v, ω).
    The corner ``I_c + m |c|²`` is the parallel-axis theorem. A uniform slender rod of length L
    has ``I_c = m L²/12``; ``I_c = 0`` is a point mass.

    >>> spatial_inertia(2.0, (1.0, 0.0), 0.5)
    array([[2. , 0. , 0. ],
           [0. , 2. , 2. ],
           [0. , 2. , 2.5]])
    """
    cx, cy = _components(c, 2, "c")
    symbolic = _symbolic(m, c, I_c)
    if not symbolic:
        _check_nonnegative(m, "m")
        _check_nonnegative(I_c, "I_c")
    zero = 0 * m
    return _matrix(
        [
            [m, zero, -m * cy],
            [zero, m, m * cx],
            [-m * cy, m * cx, I_c + m * (cx**2 + cy**2)],
        ],
        symbolic,
    )


def spatial_inertia_dot(m, c, c_dot):
    """Time derivative of :func:`spatial_inertia` as the centre of mass moves with velocity ċ
    (m and I_c are constant):

    ``Ṁ = [[0, m J ċ], [(m J ċ)ᵀ, 2 m cᵀċ]]``.

    For a rigid body with twist V this equals ``−ad_Vᵀ M − M ad_V`` (tests check it), so that
    ``Ṁ V = −ad_Vᵀ M V``. Note the corner: ``2 m cᵀċ`` vanishes only when |c| is constant (a
    link pinned at the origin), not for a link pinned elsewhere.
    """
    cx, cy = _components(c, 2, "c")
    cdx, cdy = _components(c_dot, 2, "c_dot")
    zero = 0 * m
    return _matrix(
        [
            [zero, zero, -m * cdy],
            [zero, zero, m * cdx],
            [-m * cdy, m * cdx, 2 * m * (cx * cdx + cy * cdy)],
        ],
        _symbolic(m, c, c_dot),
    )


def kinetic_energy(M, V):
    """Kinetic energy ``T = ½ Vᵀ M V`` of a body with spatial inertia M and twist V."""
    symbolic = _symbolic(M, V)
    V = _vector(_components(V, 3, "V"), symbolic)
    M = _as_matrix(M, "M")
    value = _dot(V, _matvec(M, V, symbolic), symbolic) / 2
    return sp.expand(value) if symbolic else value


def momentum_rate(M, V, V_dot):
    """Rate of change of the spatial momentum, the left side of the Newton–Euler equations:

    ``d/dt (M V) = M V̇ + Ṁ V = M V̇ − ad_Vᵀ (M V)``.

    The second form needs no Ṁ: for a rigid body ``Ṁ V = −ad_Vᵀ M V``. Setting it equal to the
    total wrench F gives Newton–Euler, ``M V̇ − ad_Vᵀ M V = F``.
    """
    symbolic = _symbolic(M, V, V_dot)
    M = _as_matrix(M, "M")
    V = _vector(_components(V, 3, "V"), symbolic)
    V_dot = _vector(_components(V_dot, 3, "V_dot"), symbolic)
    momentum = _matvec(M, V, symbolic)
    ad_T = ad(V).T if symbolic else np.swapaxes(ad(V), 0, 1)
    result = _matvec(M, V_dot, symbolic) - _matvec(ad_T, momentum, symbolic)
    return sp.expand(result) if symbolic else result


# --------------------------------------------------------------------------- wrenches
def wrench(f, p):
    """The wrench ``(f, p × f)`` about the origin of a force f whose line of action passes
    through the point p.

    >>> wrench((0.0, -9.81), (2.0, 0.0))    # a 1 kg weight 2 m out along x
    array([  0.  ,  -9.81, -19.62])
    """
    fx, fy = _components(f, 2, "f")
    px, py = _components(p, 2, "p")
    return _vector([fx, fy, px * fy - py * fx], _symbolic(f, p))


def weight_wrench(m, c, g):
    """Wrench about the origin of the weight of a mass m at c, gravity g along −y:
    ``wrench((0, −m g), c) = (0, −m g, −m g c_x)``."""
    return wrench((0 * m, -m * g), c)


def power(F, V):
    """Power ``Fᵀ V = f·v + m ω`` of the wrench F = (f, m) on a body moving with twist V.

    It equals Σ f_i · ṗ_i over the forces f_i that make up F, each at its point p_i.
    """
    symbolic = _symbolic(F, V)
    F = _vector(_components(F, 3, "F"), symbolic)
    V = _vector(_components(V, 3, "V"), symbolic)
    return _dot(F, V, symbolic)


def _check_nonnegative(value, name: str) -> None:
    array = np.asarray(value, dtype=float)
    if not np.all(np.isfinite(array)) or np.any(array < 0):
        raise ValueError(f"{name} must be finite and >= 0, got {value!r}")
