"""Practice: the slider–crank's generalized inertia M(θ), from T = ½ M(θ) θ̇²."""
import sympy as sp

from lib.problems.spec import Closed, Mistake, Problem, declare

s = declare(angles="theta", positive="a b m1 m2 m3", real="sigma")
theta, a, b, m1, m2, m3, sigma = s
root = sp.sqrt(b**2 - a**2 * sp.sin(theta)**2)
x_prime = -a * sp.sin(theta) * (1 + sigma * a * sp.cos(theta) / root)  # dx/dθ
centre = (x_prime - a * sp.sin(theta))**2 / 4 + a**2 * sp.cos(theta)**2 / 4  # |c′(θ)|²
spin = m2 * b**2 / 12 * a**2 * sp.cos(theta)**2 / root**2  # (m2 b²/12) β′²
crank, moves = m1 * a**2 / 3, m2 * centre + m3 * x_prime**2

PROBLEM = Problem(
    key="slider_crank_inertia", title="A slider–crank: the generalized inertia",
    statement=r"""The slider–crank of the torque problem (uniform crank $m_1$, length $a$;
uniform rod $m_2$, length $b > a$; piston $m_3$ at $x(\theta)$ on branch $\sigma$) has one
degree of freedom, so its kinetic energy is $T = \tfrac12 M(\theta)\,\dot\theta^2$. Find the
generalized inertia $M(\theta)$ as one expression in $\theta$ and the parameters (no
$\dot\theta$): `{"M": ...}`.""",
    symbols=s, points=8, ranges={"a": (0.3, 0.9), "b": (1.2, 2.5), "sigma": [-1, 1]},
    system=Closed(values={"M": crank + moves + spin}),
    determine=("M",),
    hint="Every body's velocity is θ̇ times a function of θ: the crank's ½(m1 a²/3)θ̇², the "
         "rod's ½ m2 |c′|² θ̇² + ½ (m2 b²/12) β′² θ̇² (sin β = −(a/b) sin θ), the piston's "
         "½ m3 x′² θ̇²; M is twice their sum over θ̇².",
    mistakes=(
        Mistake("rod_spin", "the rod's rotational energy left out",
                "The rod turns as well as moves: M has (m2 b²/12) β′(θ)², β the rod's angle.",
                changes={"values": {"M": crank + moves}}),
        Mistake("crank_about_centre", "the crank's inertia about its centre",
                "The crank turns about O, its end: m1 a²/3 (= m1 a²/12 + m1 (a/2)²).",
                changes={"values": {"M": m1 * a**2 / 12 + moves + spin}}),
    ),
)
