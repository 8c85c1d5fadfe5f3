"""Independent references for the four-bar tests, shared by tests/fourbar/test_*.py.

The reference here never calls lib.fourbar's derivation: its closure solves the Freudenstein
form A cos ψ + B sin ψ = C with atan2, its velocities and accelerations solve the differentiated
loop equations as 2×2 linear systems (checked against finite differences of positions in
tests/fourbar/test_kinematics.py), and its forces come from Newton's second law and the moment
equation about each link's centre of mass, written out in coordinates and solved as a 9×9 system
by numpy. Random linkages of every Grashof class, random masses and inertias (zero included),
both branches, from a seeded generator (:data:`CASES`); :data:`SAMPLE` holds two fixed ones.
:func:`plain_at` evaluates a symbolic result of lib.fourbar at the closure states that
lib.fourbar.inverse_dynamics computes, for the tests that compare the two.
"""

import math

import numpy as np
import sympy as sp

from lib import fourbar as fb
from lib.symbols import fourbar as S
from lib.symbols import to_plain

RNG = np.random.default_rng(20260521)
REL = 1e-9


def e(x):
    return np.array([np.cos(x), np.sin(x)])


def Je(x):
    return np.array([-np.sin(x), np.cos(x)])


def cross(p, q):
    return p[0] * q[1] - p[1] * q[0]


def ref_closure(lb, theta, branch):
    """ψ from A cos ψ + B sin ψ = C (|B − A|² = h²), then φ from B − A."""
    A1 = 2 * lb.a * lb.b * np.cos(theta) - 2 * lb.g * lb.b
    B1 = 2 * lb.a * lb.b * np.sin(theta)
    C1 = lb.a**2 + lb.b**2 + lb.g**2 - lb.h**2 - 2 * lb.a * lb.g * np.cos(theta)
    spread = np.arccos(np.clip(C1 / np.hypot(A1, B1), -1.0, 1.0))
    psi = np.arctan2(B1, A1) + (-spread if branch == "open" else spread)
    B = np.array([lb.g + lb.b * np.cos(psi), lb.b * np.sin(psi)])
    A = lb.a * e(theta)
    phi = np.arctan2(B[1] - A[1], B[0] - A[0]) - theta
    return np.angle(np.exp(1j * phi)), np.angle(np.exp(1j * psi))


def ref_rates(lb, theta, phi, psi, thd, thdd):
    """φ̇, ψ̇ from h ω2 J e2 − b ψ̇ J e3 = −a θ̇ J e1; φ̈, ψ̈ from the loop's second derivative."""
    t2 = theta + phi
    matrix = np.array([[lb.h * Je(t2)[0], -lb.b * Je(psi)[0]],
                       [lb.h * Je(t2)[1], -lb.b * Je(psi)[1]]])
    w2, psid = np.linalg.solve(matrix, -lb.a * thd * Je(theta))
    quadratic = -lb.a * thd**2 * e(theta) - lb.h * w2**2 * e(t2) + lb.b * psid**2 * e(psi)
    w2d, psidd = np.linalg.solve(matrix, -lb.a * thdd * Je(theta) - quadratic)
    return w2 - thd, psid, w2d - thdd, psidd


def ref_newton(lb, theta, thd, thdd, branch):
    """(F_O, F_A, F_B, F_C, τ) from F = m a_c and I α = Σ (p − c) × f per link."""
    phi, psi = ref_closure(lb, theta, branch)
    phd, psd, phdd, psdd = ref_rates(lb, theta, phi, psi, thd, thdd)
    t2, w2, w2d = theta + phi, thd + phd, thdd + phdd
    O, C, A = np.zeros(2), np.array([lb.g, 0.0]), lb.a * e(theta)
    B = A + lb.h * e(t2)
    A_acc = lb.a * (thdd * Je(theta) - thd**2 * e(theta))
    centres = [A / 2, A + lb.h / 2 * e(t2), C + lb.b / 2 * e(psi)]
    accs = [A_acc / 2, A_acc + lb.h / 2 * (w2d * Je(t2) - w2**2 * e(t2)),
            lb.b / 2 * (psdd * Je(psi) - psd**2 * e(psi))]
    alphas = [thdd, w2d, psdd]
    masses, inertias = (lb.m1, lb.m2, lb.m3), (lb.I1, lb.I2, lb.I3)
    # per link: the pins (column block, point, sign) acting on it
    pins = [[(0, O, 1), (1, A, -1)], [(1, A, 1), (2, B, -1)], [(2, B, 1), (3, C, 1)]]
    matrix, rhs = np.zeros((9, 9)), np.zeros(9)
    for i in range(3):
        rows = slice(3 * i, 3 * i + 3)
        for k, p, sign in pins[i]:
            r = p - centres[i]
            matrix[rows, 2 * k:2 * k + 2] = sign * np.array([[1, 0], [0, 1], [-r[1], r[0]]])
        rhs[rows] = [masses[i] * accs[i][0], masses[i] * accs[i][1] + masses[i] * lb.G,
                     inertias[i] * alphas[i]]
    matrix[2, 8] = 1.0  # τ on link 1
    return np.linalg.solve(matrix, rhs), (phi, psi, phd, psd, phdd, psdd)


def ref_energy(lb, theta, thd, branch):
    phi, psi = ref_closure(lb, theta, branch)
    phd, psd, _, _ = ref_rates(lb, theta, phi, psi, thd, 0.0)
    t2, w2 = theta + phi, thd + phd
    A_vel = lb.a * thd * Je(theta)
    vels = [A_vel / 2, A_vel + lb.h / 2 * w2 * Je(t2), lb.b / 2 * psd * Je(psi)]
    heights = [lb.a / 2 * np.sin(theta), lb.a * np.sin(theta) + lb.h / 2 * np.sin(t2),
               lb.b / 2 * np.sin(psi)]
    masses, inertias, omegas = (lb.m1, lb.m2, lb.m3), (lb.I1, lb.I2, lb.I3), (thd, w2, psd)
    return sum(m * v @ v / 2 + I * w**2 / 2 + m * lb.G * y
               for m, I, w, v, y in zip(masses, inertias, omegas, vels, heights, strict=True))


def random_linkage():
    """A random linkage that assembles somewhere, with masses and inertias (zero sometimes)."""
    while True:
        a, h, b, g = RNG.uniform(0.3, 3.0, 4)
        masses = RNG.uniform(0.1, 5.0, 3)
        inertias = RNG.uniform(0.0, 2.0, 3) * (RNG.random(3) < 0.7)
        try:
            return fb.FourBar(a, h, b, g, *masses, *inertias, G=RNG.uniform(0.0, 15.0))
        except ValueError:
            continue


def sample_states(lb, n, margin=0.1):
    """n crank angles inside the assembly range, away from the dead points (|sin| ≥ margin)."""
    ranges = fb.grashof(lb).theta_range
    out = []
    for _ in range(200 * n):
        lo, hi = ranges[RNG.integers(len(ranges))]
        theta = RNG.uniform(lo, hi)
        phi, psi = ref_closure(lb, theta, "open")
        if abs(math.sin(theta + phi - psi)) >= margin:
            out.append(theta)
        if len(out) == n:
            break
    return np.array(out)


def linkages_with_states(count, per):
    found = []
    while len(found) < count:
        lb = random_linkage()
        thetas = sample_states(lb, per)
        if len(thetas) == per:
            found.append((lb, thetas))
    return found


CASES = linkages_with_states(220, 3)
SAMPLE = [fb.FourBar(1.0, 3.0, 2.5, 3.0, 1.0, 2.0, 1.5, 0.1, 0.3, 0.2),
          fb.FourBar.uniform_rods(2.0, 2.5, 3.0, 1.0, 0.7, 1.1, 2.3)]  # crank-rocker, drag link


def unpack(r):
    return np.array([*r["F_O"], *r["F_A"], *r["F_B"], *r["F_C"], r["tau"]])


def plain_at(expr, lb, theta, thd, thdd, branch="open"):
    r = fb.inverse_dynamics(lb, theta, thd, thdd, branch)
    values = {"theta": theta, "phi": r["phi"], "psi": r["psi"], "theta_dot": thd,
              "phi_dot": r["phi_dot"], "psi_dot": r["psi_dot"], "theta_ddot": thdd,
              "phi_ddot": r["phi_ddot"], "psi_ddot": r["psi_ddot"]}
    plain = to_plain(sp.sympify(expr), (S.theta, S.phi, S.psi))
    subs = {sp.Symbol(k, real=True): v for k, v in values.items()} | lb.substitutions()
    return plain.xreplace(subs), r


def grashof_linkages(n, rng):
    """n linkages (lengths only, unit masses) for the Grashof tests, of every kind: random
    lengths (mostly Grashof proper, some non-Grashof), lengths on a grid of quarters (exact in
    binary: ties between lengths, exact change points s + l = p + q, dead-point cosines of exactly
    ±1, so that a range touches 0 or π), change points built exactly with each link the
    shortest, sums off by 1e-13 and 1e-11 relative (inside and outside the change-point
    tolerance) and dead-point cosines 1e-13 and 1e-11 inside ±1 (either side of the 1e-12 slack)."""
    found = []
    while len(found) < n:
        kind = rng.integers(6)
        if kind == 0:
            lengths = rng.uniform(0.3, 3.0, 4)
        elif kind == 1:
            lengths = rng.integers(1, 17, 4) / 4
        elif kind == 2:  # s + l = p + q exactly, the shortest at a random place
            s, p, q = np.sort(rng.integers(1, 13, 3) / 4)
            lengths = rng.permutation([s, p, q, p + q - s])
        elif kind == 3:  # s + l = (p + q)(1 ± 1e-13 or 1e-11)
            s, p, q = np.sort(rng.uniform(0.3, 3.0, 3))
            off = rng.choice([1e-13, -1e-13, 1e-11, -1e-11])
            lengths = rng.permutation([s, p, q, (p + q) * (1 + off) - s])
        elif kind == 4:  # a dead-point cosine exactly ±1: |a − g| = |h − b| or a + g = h + b
            a, g, h = rng.integers(1, 13, 3) / 4
            b = rng.choice([h + abs(a - g), h - abs(a - g), a + g - h])
            lengths = [a, h, b, g]
        else:  # a dead-point cosine just inside ±1: (a² + g² − d²)/(2ag) = ±(1 − δ)
            a, g, h = rng.uniform(0.3, 3.0, 3)
            c = rng.choice([-1, 1]) * (1 - rng.choice([1e-13, 1e-11]))
            d = math.sqrt(a * a + g * g - 2 * a * g * c)
            b = rng.choice([h + d, h - d, d - h])  # |h − b| = d or h + b = d
            lengths = [a, h, b, g]
        try:
            found.append(fb.FourBar(*(float(x) for x in lengths), 1.0, 1.0, 1.0))
        except ValueError:  # a length ≤ 0, or one link longer than the other three
            continue
    return found
