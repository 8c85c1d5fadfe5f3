"""Practice: the slider–crank's crank acceleration θ̈ for a given torque and piston force."""
import sympy as sp

from lib.problems.spec import Force, Lagrangian, Mistake, Problem, Torque, declare

s = declare(angles="theta", positive="a b m1 m2 m3 g", real="sigma P tau")
theta, a, b, m1, m2, m3, g, sigma, P, tau = s
A = sp.Matrix([a * sp.cos(theta), a * sp.sin(theta)])
x = a * sp.cos(theta) + sigma * sp.sqrt(b**2 - a**2 * sp.sin(theta)**2)
beta = sp.atan2(-A[1], x - A[0])  # the rod's angle from the +x axis
centre = (A + sp.Matrix([x, 0])) / 2
T_links = m1 * a**2 / 3 * s.rate(theta)**2 + m2 * s.rate(centre).dot(s.rate(centre))
T_spin, T_piston = m2 * b**2 / 12 * s.rate(beta)**2, m3 * s.rate(x)**2
V = g * (m1 * A[1] / 2 + m2 * centre[1])

PROBLEM = Problem(
    key="slider_crank_acceleration", title="A slider–crank: the crank's acceleration",
    statement=r"""The slider–crank of the torque problem (uniform crank $m_1$, rod $m_2$,
piston $m_3$; gravity $g$ along $-y$; $P$ pushes the piston along $-x$) is now driven by a
*given* torque $\tau$. Write its Lagrangian in $\theta$ alone and find its equation of motion:
the equation in $\ddot\theta$ (an `Eq`, or a residual $= 0$), or `sp.Eq(theta.diff(t, 2), ...)`, on
both branches $\sigma = \pm 1$.""",
    symbols=s, points=10,
    ranges={"a": (0.3, 0.9), "b": (1.2, 2.5), "sigma": [-1, 1], "g": (5, 15)},
    system=Lagrangian(T=(T_links + T_spin + T_piston) / 2, V=V,
                      loads=(Torque(tau, angle=theta), Force(at=(x, 0), f=(-P, 0)))),
    determine="accelerations",
    hint="With x(θ), the rod's centre and angle β(θ), T = ½ M(θ) θ̇²; the equation is "
         "M θ̈ + ½ M′ θ̇² + V′ = τ − P x′(θ): solve it for θ̈.",
    mistakes=(
        Mistake("rod_spin", "the rod's rotational energy left out",
                "The connecting rod turns as well as moves: T has ½ (m2 b²/12) β̇².",
                changes={"T": (T_links + T_piston) / 2}),
        Mistake("piston_force_sign", "the piston force's work with the wrong sign",
                "P pushes the piston along −x: its generalized force is −P x′(θ).",
                changes={"loads": (Torque(tau, angle=theta), Force(at=(x, 0), f=(P, 0)))}),
    ),
)
