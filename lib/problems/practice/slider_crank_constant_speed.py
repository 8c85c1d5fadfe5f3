"""Practice: the torque that turns a slider–crank with a heavy piston at constant speed."""
import sympy as sp

from lib.problems.spec import Closed, Mistake, Problem, declare

s = declare(angles="theta", positive="a b m3 omega", real="sigma P", unknowns="tau")
theta, a, b, m3, omega, sigma, P, tau = s
root = sp.sqrt(b**2 - a**2 * sp.sin(theta)**2)
x_prime = -a * sp.sin(theta) * (1 + sigma * a * sp.cos(theta) / root)  # dx/dθ
x_second = -a * sp.cos(theta) - sigma * a**2 * (sp.cos(2 * theta) / root + a**2 *
                                                sp.sin(2 * theta)**2 / (4 * root**3))
inertial = m3 * omega**2 * x_prime * x_second  # ½ M′(θ) ω² with M = m3 x′²

PROBLEM = Problem(
    key="slider_crank_constant_speed", title="A slider–crank at constant speed: the torque",
    statement=r"""A slider–crank with a light crank $a$ and a light rod $b > a$ drives a
piston of mass $m_3$ at $x(\theta) = a\cos\theta + \sigma\sqrt{b^2 - a^2\sin^2\theta}$
(branch $\sigma$), against a force $P$ along $-x$; there is no gravity. Its kinetic energy is
$T = \tfrac12 m_3 x'(\theta)^2\dot\theta^2$. Find the torque $\tau(\theta)$ that turns the
crank at the constant speed $\dot\theta = \omega$, in $\theta$, $\omega$, $a$, $b$, $m_3$,
$\sigma$ and $P$: `{"tau": ...}` or an equation in $\tau$.""",
    symbols=s, points=8, ranges={"a": (0.3, 0.9), "b": (1.2, 2.5), "sigma": [-1, 1]},
    system=Closed(values={"tau": inertial + P * x_prime}),
    determine=("tau",),
    hint="With M(θ) = m3 x′², θ̈ = 0 leaves τ = ½ M′ ω² + P x′ = m3 ω² x′ x″ + P x′: the "
         "piston's inertia force m3 ẍ = m3 x″ ω² and P, both times the lever x′(θ).",
    mistakes=(
        Mistake("inertial_factor", "the inertial torque M′ω² without the ½",
                "d/dt(M θ̇) − ∂T/∂θ = M θ̈ + M′ θ̇² − ½ M′ θ̇² = M θ̈ + ½ M′ θ̇².",
                changes={"values": {"tau": 2 * inertial + P * x_prime}}),
        Mistake("inertia_forgotten", "the inertial torque left out",
                "A constant crank speed is no equilibrium: the piston still accelerates, "
                "ẍ = x″ ω², and τ has m3 ω² x′ x″.", changes={"values": {"tau": P * x_prime}}),
    ),
)
