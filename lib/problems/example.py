'''The instructor's walkthrough, as the "Grading a class" page shows it: a new problem's file,
the command that builds its fingerprints, the student's check cell and the grading command.
The page and the test (tests/problems/test_example.py) both take the text from here, so
they cannot disagree.

>>> PROBLEM_FILE.count("\\n") < 40
True
'''

__all__ = ["BUILD", "CHECK_CELL", "FILE_NAME", "GRADE", "KEY", "PROBLEM_FILE"]

KEY = "bead_on_turning_rod"
FILE_NAME = f"{KEY}.py"

PROBLEM_FILE = '''\
"""Practice: a bead on a spring, on a rod turning in a vertical plane."""
import sympy as sp

from lib.problems.spec import Lagrangian, Mistake, Problem, Torque, declare

s = declare(coordinates="r", angles="theta", positive="m k r0 I g", real="tau")
r, theta, m, k, r0, I, g, tau = s
T = I * s.rate(theta)**2 / 2 + m * (s.rate(r)**2 + r**2 * s.rate(theta)**2) / 2
V = k * (r - r0)**2 / 2 + m * g * r * sp.sin(theta)

PROBLEM = Problem(
    key="bead_on_turning_rod", title="A bead on a spring on a turning rod",
    statement=r"""A rod (moment of inertia $I$ about its pivot $O$) turns in a vertical plane
at the angle $\\theta$ from the $+x$ axis, driven by a torque $\\tau$. A bead of mass $m$
slides on it without friction at the distance $r$ from $O$, held by a spring of stiffness
$k$ and natural length $r_0$. Gravity $g$ acts along $-y$. Derive the equations of motion
in $(r, \\theta)$ with the Euler–Lagrange equations.""",
    symbols=s, points=10, ranges={"g": (5, 15)},
    system=Lagrangian(T=T, V=V, loads=(Torque(tau, angle=theta),)),
    determine="accelerations",
    hint="The bead's velocity has a radial part ṙ and a turning part r θ̇.",
    mistakes=(
        Mistake("turning_speed", "the bead's speed without the rod's turning",
                "The bead turns with the rod: its speed² is ṙ² + r² θ̇², which gives the "
                "centripetal term m r θ̇² in the r equation.",
                changes={"T": I * s.rate(theta)**2 / 2 + m * s.rate(r)**2 / 2}),
    ),
)
'''

BUILD = "python -m lib.problems.fingerprints --folder my_problems"

CHECK_CELL = '''\
import sympy as sp
from lib.grading.checks import check
from lib.grading.practice import symbols, t

r, theta, m, k, r0, I, g, tau = symbols("bead_on_turning_rod")
T = I * theta.diff(t)**2 / 2 + m * (r.diff(t)**2 + r**2 * theta.diff(t)**2) / 2
V = k * (r - r0)**2 / 2 + m * g * r * sp.sin(theta)
L = T - V
answer_bead_on_turning_rod = [
    sp.Eq(L.diff(q.diff(t)).diff(t) - L.diff(q), Q) for q, Q in ((r, 0), (theta, tau))]
check("bead_on_turning_rod", answer_bead_on_turning_rod)
'''

GRADE = ("python -m lib.grade submissions/ --out grades.csv "
         "--parts bead_on_turning_rod,cart_pendulum_lagrange")
