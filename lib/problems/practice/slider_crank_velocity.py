"""Practice: the slider–crank's velocity ratio x′(θ) = dx/dθ on both branches."""
import sympy as sp

from lib.problems.spec import Closed, Mistake, Problem, declare

s = declare(angles="theta", positive="a b", real="sigma")
theta, a, b, sigma = s
root = sp.sqrt(b**2 - a**2 * sp.sin(theta)**2)
crank, rod = -a * sp.sin(theta), -sigma * a**2 * sp.sin(theta) * sp.cos(theta) / root

PROBLEM = Problem(
    key="slider_crank_velocity", title="A slider–crank: the piston's velocity ratio",
    statement=r"""For the slider–crank of the closure problem (crank $a$ at the angle
$\theta$, rod $b > a$, piston at $x = a\cos\theta + \sigma\sqrt{b^2 - a^2\sin^2\theta}$ on
branch $\sigma = \pm 1$), find the velocity ratio $x'(\theta) = \mathrm dx/\mathrm d\theta$ —
the piston's speed is $\dot x = x'(\theta)\,\dot\theta$ — as one expression in $\theta$, $a$,
$b$ and $\sigma$: `{"x_prime": ...}`.""",
    symbols=s, points=6, ranges={"a": (0.3, 0.9), "b": (1.2, 2.5), "sigma": [-1, 1]},
    system=Closed(values={"x_prime": crank + rod}),
    determine=("x_prime",),
    hint="Differentiate x(θ) term by term: d(a cos θ)/dθ = −a sin θ, and the chain rule on "
         "the root, d√u/dθ = u′/(2√u) with u = b² − a² sin² θ.",
    mistakes=(
        Mistake("crank_term_dropped", "the crank's own term left out",
                "x = a cos θ + σ√(…): the first term moves too, d(a cos θ)/dθ = −a sin θ.",
                changes={"values": {"x_prime": rod}}),
        Mistake("root_sign", "the root's derivative with the wrong sign",
                "u = b² − a² sin² θ has u′ = −2a² sin θ cos θ: the rod's term is "
                "−σ a² sin θ cos θ / √u.", changes={"values": {"x_prime": crank - rod}}),
    ),
)
