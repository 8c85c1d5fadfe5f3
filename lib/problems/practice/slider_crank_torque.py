"""Practice: the slider–crank's input torque, by Euler–Lagrange in θ."""
import sympy as sp

from lib.problems.spec import Force, Lagrangian, Mistake, Problem, Torque, declare

s = declare(angles="theta", positive="a b m1 m2 m3 g", real="sigma P", unknowns="tau")
theta, a, b, m1, m2, m3, g, sigma, P, tau = s
A = sp.Matrix([a * sp.cos(theta), a * sp.sin(theta)])
x = a * sp.cos(theta) + sigma * sp.sqrt(b**2 - a**2 * sp.sin(theta)**2)
beta = sp.atan2(-A[1], x - A[0])  # the rod's angle from the +x axis
centre = (A + sp.Matrix([x, 0])) / 2
T_links = m1 * a**2 / 3 * s.rate(theta)**2 + m2 * s.rate(centre).dot(s.rate(centre))
T_spin, T_piston = m2 * b**2 / 12 * s.rate(beta)**2, m3 * s.rate(x)**2
V = g * (m1 * A[1] / 2 + m2 * centre[1])

PROBLEM = Problem(
    key="slider_crank_torque", title="A slider–crank: the input torque",
    statement=r"""The slider–crank of the closure problem ($x = a\cos\theta + \sigma
\sqrt{b^2 - a^2\sin^2\theta}$) has a uniform crank (mass $m_1$), a uniform connecting rod
($m_2$) and a piston ($m_3$); gravity $g$ acts along $-y$, a force $P$ pushes the piston along
$-x$, and a torque $\tau$ drives the crank at $O$. Given the motion $\theta, \dot\theta,
\ddot\theta$, find $\tau$ with the Euler–Lagrange equation in $\theta$ (on both branches):
`{"tau": ...}`, or the equation itself.""",
    symbols=s, points=12,
    ranges={"a": (0.3, 0.9), "b": (1.2, 2.5), "sigma": [-1, 1], "g": (5, 15)},
    system=Lagrangian(T=(T_links + T_spin + T_piston) / 2, V=V,
                      loads=(Torque(tau, angle=theta), Force(at=(x, 0), f=(-P, 0)))),
    determine=("tau",),
    hint="T has the crank's ½ (m1 a²/3) θ̇², the rod's ½ m2 |ċ|² + ½ (m2 b²/12) β̇² and the "
         "piston's ½ m3 ẋ²; τ and P enter through their virtual work, τ δθ − P δx.",
    mistakes=(
        Mistake("rod_spin", "the rod's rotational energy left out",
                "The connecting rod turns as well as moves: T has ½ (m2 b²/12) β̇², with β its "
                "angle.", changes={"T": (T_links + T_piston) / 2}),
        Mistake("piston_force_sign", "the piston force's work with the wrong sign",
                "P pushes the piston along −x: its virtual work is −P δx = −P x′(θ) δθ.",
                changes={"loads": (Torque(tau, angle=theta), Force(at=(x, 0), f=(P, 0)))}),
    ),
)
