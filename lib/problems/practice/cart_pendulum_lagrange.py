"""Practice: a pendulum hanging from a cart — Euler–Lagrange in (x, θ)."""
import sympy as sp

from lib.problems.spec import Force, Lagrangian, Mistake, Problem, declare

s = declare(coordinates="x", angles="theta", positive="M m l g", real="F")
x, theta, M, m, l, g, F = s
xd, thd = s.rate(x), s.rate(theta)
T = M * xd**2 / 2 + m * ((xd + l * sp.cos(theta) * thd)**2 + (l * sp.sin(theta) * thd)**2) / 2
V = -m * g * l * sp.cos(theta)

PROBLEM = Problem(
    key="cart_pendulum_lagrange", title="A pendulum on a cart: Euler–Lagrange in (x, θ)",
    statement=r"""A cart of mass $M$ slides without friction on a horizontal rail, at position
$x$, pushed by a horizontal force $F$. A point mass $m$ hangs from it on a massless rod of
length $l$; $\theta$ is the rod's angle from the downward vertical, so the bob is at
$(x + l\sin\theta,\ -l\cos\theta)$. Gravity $g$ acts along $-y$. Derive the equations of
motion in $(x, \theta)$ with the Euler–Lagrange equations.""",
    symbols=s, points=10, ranges={"g": (5, 15)},
    system=Lagrangian(T=T, V=V, loads=(Force(at=(x, 0), f=(F, 0)),)),
    determine="accelerations",
    hint="Write the bob's velocity from its position, T and V, then d/dt ∂L/∂q̇ − ∂L/∂q = Q "
         "for q = x and θ, with Q_x = F and Q_θ = 0.",
    mistakes=(
        Mistake("potential_sign", "the potential energy with the wrong sign",
                "The bob's height is −l cos θ, so V = −m g l cos θ: the pendulum's potential "
                "is lowest hanging straight down (θ = 0).", changes={"V": -V}),
        Mistake("bob_velocity", "the bob's velocity without the cart's",
                "The bob moves with the cart: its velocity is (ẋ + l θ̇ cos θ, l θ̇ sin θ), "
                "so T has the cross term m l ẋ θ̇ cos θ.",
                changes={"T": M * xd**2 / 2 + m * (l * thd)**2 / 2}),
    ),
)
