"""Practice: the slider–crank's closure, x(θ) on both branches."""
import sympy as sp

from lib.problems.spec import Closed, Mistake, Problem, declare

s = declare(angles="theta", positive="a b", real="sigma")
theta, a, b, sigma = s
root = sp.sqrt(b**2 - a**2 * sp.sin(theta)**2)

PROBLEM = Problem(
    key="slider_crank_closure", title="A slider–crank: the piston's position",
    statement=r"""A crank $OA$ of length $a$ turns about $O = (0, 0)$ at the angle $\theta$ from
the $+x$ axis; a connecting rod $AB$ of length $b > a$ joins it to a piston $B = (x, 0)$ that
slides on the $x$ axis. Find $x(\theta)$ on both branches: $\sigma = +1$ for the piston to the
right of $A$, $\sigma = -1$ to the left, as one expression in $\theta$, $a$, $b$ and
$\sigma$: `{"x": ...}`.""",
    symbols=s, points=6, ranges={"a": (0.3, 0.9), "b": (1.2, 2.5), "sigma": [-1, 1]},
    system=Closed(values={"x": a * sp.cos(theta) + sigma * root}),
    determine=("x",),
    hint="|B − A| = b with B = (x, 0) and A = a (cos θ, sin θ): (x − a cos θ)² + a² sin² θ = "
         "b², a quadratic in x whose two roots are the branches.",
    mistakes=(
        Mistake("branches_swapped", "the branches swapped",
                "σ = +1 is the piston to the right of A: x − a cos θ = +√(b² − a² sin² θ).",
                changes={"sigma": -sigma}),
        Mistake("cos_under_root", "cos θ under the square root",
                "The rod's vertical drop is A's height, a sin θ: the root is "
                "√(b² − a² sin² θ).",
                changes={"values": {"x": a * sp.cos(theta) +
                                    sigma * sp.sqrt(b**2 - a**2 * sp.cos(theta)**2)}}),
    ),
)
