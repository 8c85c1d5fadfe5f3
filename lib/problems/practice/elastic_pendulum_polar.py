"""Practice: an elastic pendulum (a bob on a spring) — Euler–Lagrange in polar (r, θ)."""
import sympy as sp

from lib.problems.spec import Lagrangian, Mistake, Problem, declare

s = declare(coordinates="r", angles="theta", positive="m k r0 g")
r, theta, m, k, r0, g = s
rd, thd = s.rate(r), s.rate(theta)
T = m * (rd**2 + r**2 * thd**2) / 2
V = k * (r - r0)**2 / 2 - m * g * r * sp.cos(theta)

PROBLEM = Problem(
    key="elastic_pendulum_polar", title="An elastic pendulum: Euler–Lagrange in (r, θ)",
    statement=r"""A point mass $m$ hangs from a fixed pivot $O$ on a massless spring of stiffness
$k$ and natural length $r_0$, and swings in a vertical plane. In the polar coordinates $r$ (the
spring's length) and $\theta$ (its angle from the downward vertical) the bob is at
$(r\sin\theta,\ -r\cos\theta)$; gravity $g$ acts along $-y$. Derive the two equations of motion
with the Euler–Lagrange equations: the answer is a list of two equations (or residuals) in
$r, \theta$, their rates and accelerations.""",
    symbols=s, points=10, ranges={"g": (5, 15)},
    system=Lagrangian(T=T, V=V),
    determine="accelerations",
    hint="The bob's speed squared is ṙ² + r²θ̇²; V is the spring's k(r − r0)²/2 plus the "
         "bob's m g (−r cos θ). Then d/dt ∂L/∂q̇ − ∂L/∂q = 0 for q = r and θ.",
    mistakes=(
        Mistake("natural_length", "the spring's energy without its natural length",
                "The spring stores k(r − r0)²/2: it is relaxed at r = r0, not at r = 0.",
                changes={"V": k * r**2 / 2 - m * g * r * sp.cos(theta)}),
        Mistake("fixed_radius", "the transverse speed with the natural length",
                "The bob's transverse speed is r θ̇ with the spring's current length r: T has "
                "m r² θ̇²/2, which gives the centrifugal term m r θ̇² and the Coriolis term "
                "2 m r ṙ θ̇.", changes={"T": m * (rd**2 + r0**2 * thd**2) / 2}),
    ),
)
