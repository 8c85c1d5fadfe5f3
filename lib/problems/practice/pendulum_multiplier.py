"""Practice: (a) ⇒ (b) for a simple pendulum — the multiplier along the generalized motion."""
import sympy as sp

from lib.problems.spec import Closed, Mistake, Problem, declare

s = declare(angles="theta", positive="m l g")
theta, m, l, g = s
thd = s.rate(theta)
lam = -m * (l * thd**2 + g * sp.cos(theta)) / (2 * l)

PROBLEM = Problem(
    key="pendulum_multiplier", title="A simple pendulum: the multiplier that makes (b) hold",
    statement=r"""A point mass $m$ on a massless rod of length $l$ swings about a fixed pivot at
the origin. In (a) its coordinate is $\theta$, the angle from the downward vertical:
$m l^2 \ddot\theta + m g l \sin\theta = 0$. In (b) its coordinates are $x, y$ with
$c = x^2 + y^2 - l^2 = 0$ and $\bar L = T - V + \lambda c$: $m\ddot x = 2\lambda x$,
$m\ddot y + m g = 2\lambda y$. Along a motion of (a), with $x = l\sin\theta$,
$y = -l\cos\theta$, (b) holds for exactly one $\lambda^*$. Find it in $\theta$, $\dot\theta$
and the parameters: `{"lam": ...}`.""",
    symbols=s, points=8, ranges={"g": (5, 15)},
    system=Closed(values={"lam": lam}),
    determine=("lam",),
    hint="Project (b) on the rod's direction (sin θ, −cos θ): the bob's radial acceleration is "
         "−l θ̇², gravity's radial part m g cos θ, and the multiplier's 2λ l.",
    mistakes=(
        Mistake("tension_sign", "the multiplier with the tension's sign",
                "With L̄ = T − V + λc the rod's force on the bob is 2λ(x, y), along the rod "
                "outwards: a pulling rod has λ < 0.", negate=("lam",)),
        Mistake("static", "the multiplier of the pendulum at rest",
                "Along a motion the bob also turns: its radial acceleration −l θ̇² adds the "
                "centripetal part −m θ̇²/2 to λ*.",
                changes={"values": {"lam": -m * g * sp.cos(theta) / (2 * l)}}),
    ),
)
