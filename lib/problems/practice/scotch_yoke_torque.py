"""Practice: the torque that turns a Scotch yoke at constant speed."""
import sympy as sp

from lib.problems.spec import Closed, Mistake, Problem, declare

s = declare(angles="theta", positive="a J m1 m3 g omega", real="P", unknowns="tau")
theta, a, J, m1, m3, g, omega, P, tau = s
inertial = m3 * a**2 * sp.sin(theta) * sp.cos(theta) * omega**2  # ½ M′(θ) ω²
gravity, piston = m1 * g * a * sp.cos(theta) / 2, -P * a * sp.sin(theta)

PROBLEM = Problem(
    key="scotch_yoke_torque", title="A Scotch yoke at constant speed: the torque",
    statement=r"""The Scotch yoke of the forward-dynamics chapter's problem (flywheel $J$,
uniform crank $m_1$, yoke $m_3$ at $x = a\cos\theta$, gravity $g$, $P$ on the yoke along $-x$)
is driven at the constant speed $\dot\theta = \omega$. From its equation of motion
$M(\theta)\ddot\theta + \tfrac12 M'(\theta)\dot\theta^2 + V'(\theta) = \tau + Q_P$, find the
torque $\tau(\theta)$ that keeps the speed constant, in $\theta$, $\omega$ and the parameters:
`{"tau": ...}` or an equation in $\tau$.""",
    symbols=s, points=8, ranges={"g": (5, 15)},
    system=Closed(values={"tau": inertial + gravity + piston}),
    determine=("tau",),
    hint="At constant speed θ̈ = 0: τ = ½ M′ ω² + V′ − Q_P with M = J + m1 a²/3 + m3 a² sin² θ, "
         "V = m1 g (a/2) sin θ and Q_P = −P dx/dθ = P a sin θ.",
    mistakes=(
        Mistake("inertial_factor", "the inertial torque M′ω² without the ½",
                "d/dt(M θ̇) − ∂T/∂θ = M θ̈ + M′ θ̇² − ½ M′ θ̇² = M θ̈ + ½ M′ θ̇².",
                changes={"values": {"tau": 2 * inertial + gravity + piston}}),
        Mistake("piston_force_sign", "the yoke force's work with the wrong sign",
                "P pushes along −x and x = a cos θ: Q_P = −P dx/dθ = +P a sin θ, so τ has "
                "−P a sin θ.", changes={"values": {"tau": inertial + gravity - piston}}),
    ),
)
