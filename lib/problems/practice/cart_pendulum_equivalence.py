"""Practice: the two formulations of the pendulum on a cart are equivalent."""
import sympy as sp

from lib.problems.spec import Equivalence, Problem, declare

s = declare(coordinates="x x_p y_p", angles="theta", multipliers="lam", positive="M m l g",
            real="F")
x, x_p, y_p, theta, lam, M, m, l, g, F = s

PROBLEM = Problem(
    key="cart_pendulum_equivalence", title="A pendulum on a cart: the two formulations agree",
    statement=r"""Show that your equations in $(x, \theta)$ (answer `a`, as in
*cart_pendulum_lagrange*) and in $(x, x_p, y_p)$ with $\lambda$ (answer `b`, as in
*cart_pendulum_cartesian*) are equivalent, as combinations of equations: with $E_a$, $E_b$
their residuals and $x_p = x + l\sin\theta$, $y_p = -l\cos\theta$ put into $E_b$, give
`{"a": ..., "b": ..., "b_implies_a": T, "a_implies_b": {"lam": λ*, "C": C}}` with
$T E_b = E_a$ (a 2×3 matrix, 2×4 with the constraint in b) and $E_b(\lambda^*) = C E_a$.""",
    symbols=s, points=15,
    system=Equivalence(a="cart_pendulum_lagrange", b="cart_pendulum_cartesian",
                       map={x_p: x + l * sp.sin(theta), y_p: -l * sp.cos(theta)}),
    determine="equivalence",
)
