"""Practice: a Scotch yoke with a flywheel — its equation of motion in θ."""
import sympy as sp

from lib.problems.spec import Force, Lagrangian, Mistake, Problem, Torque, declare

s = declare(angles="theta", positive="a J m1 m3 g", real="P tau")
theta, a, J, m1, m3, g, P, tau = s
w = s.rate(theta)
T_crank = (J + m1 * a**2 / 3) * w**2 / 2
V = m1 * g * a * sp.sin(theta) / 2

PROBLEM = Problem(
    key="scotch_yoke_motion", title="A Scotch yoke with a flywheel: the equation of motion",
    statement=r"""A uniform crank (mass $m_1$, length $a$) turns about $O$ at the angle
$\theta$ from the $+x$ axis, keyed to a flywheel of moment of inertia $J$ about $O$. A pin at
its end runs in the vertical slot of a yoke (mass $m_3$) that slides along the $x$ axis, so the
yoke is at $x = a\cos\theta$. Gravity $g$ acts along $-y$, a force $P$ pushes the yoke along
$-x$, and a given torque $\tau$ drives the crank. Find the equation of motion in $\theta$: the
equation in $\ddot\theta$ (an `Eq`, or a residual $= 0$), or `sp.Eq(theta.diff(t, 2), ...)`.""",
    symbols=s, points=8, ranges={"g": (5, 15)},
    system=Lagrangian(T=T_crank + m3 * (a * sp.sin(theta) * w)**2 / 2, V=V,
                      loads=(Torque(tau, angle=theta), Force(at=(a * sp.cos(theta), 0),
                                                             f=(-P, 0)))),
    determine="accelerations",
    hint="T = ½ (J + m1 a²/3) θ̇² + ½ m3 ẋ² with ẋ = −a sin θ θ̇, V = m1 g (a/2) sin θ; the "
         "generalized force is τ + (−P)(dx/dθ) = τ + P a sin θ.",
    mistakes=(
        Mistake("yoke_velocity", "the yoke's velocity with cos θ",
                "x = a cos θ, so ẋ = −a sin θ θ̇ (not a cos θ θ̇: that is the pin's vertical "
                "velocity, which the slot lets go).",
                changes={"T": T_crank + m3 * (a * sp.cos(theta) * w)**2 / 2}),
        Mistake("flywheel_forgotten", "the flywheel left out",
                "The flywheel turns with the crank: T has ½ J θ̇².", changes={"J": 0}),
    ),
)
