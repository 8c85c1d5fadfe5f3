"""The homework as it was set: its exercises, parts and point weights, in one place.

The statement page renders it, and the graded checks take their points from it, so the page
and the grade sheet cannot disagree.

>>> total_points()
100
>>> part("1d").points, part("2b").points
(15, 20)
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["EXERCISES", "PARTS", "Exercise", "Part", "part", "statement_markdown", "total_points"]


@dataclass(frozen=True)
class Part:
    key: str  # "1a" ... "2b": the name the graded checks use
    points: int
    task: str  # the part's statement, in Markdown


@dataclass(frozen=True)
class Exercise:
    number: int
    system: str  # what the figure shows, in Markdown
    figure: str  # the label of its figure on the statement page
    parts: tuple[Part, ...]

    @property
    def points(self) -> int:
        return sum(p.points for p in self.parts)


EXERCISES = (
    Exercise(
        1,
        "Two point masses, $m_1$ at $q_1 = (x_1, y_1)$ and $m_2$ at $q_2$, are joined by a "
        "massless rigid rod of length $h$; $\\theta$ is the rod's angle from the $x$-axis, so "
        "$q_2 = q_1 + h(\\cos\\theta, \\sin\\theta)$. External forces $f_1$ and $f_2$ act on "
        "the masses in the plane, and gravity $g$ acts along $-y$.",
        "fig-exercise1",
        (
            Part("1a", 10, "Derive the equations of motion with the Euler–Lagrange equations "
                 "in **Approach 1**: generalized coordinates $[q_1, \\theta]$."),
            Part("1b", 10, "Derive the equations of motion with the Euler–Lagrange equations "
                 "in **Approach 2**: the Cartesian coordinates $q_1, q_2$ and a Lagrange "
                 "multiplier for the rod constraint."),
            Part("1c", 10, "Derive the equations of motion with the **Newton–Euler** "
                 "equations."),
            Part("1d", 15, "Show that (a) and (b) are equivalent."),
            Part("1e", 15, "Show that (a) — or (b) — and (c) are equivalent."),
        ),
    ),
    Exercise(
        2,
        "A four-bar linkage with ground pivots $O = (0, 0)$ and $C = (g, 0)$: the crank $OA$ "
        "(length $a$, angle $\\theta$ from the $x$-axis) is driven by a torque $\\tau$ at $O$; "
        "the coupler $AB$ (length $h$) makes the angle $\\phi$ with the crank; the rocker $CB$ "
        "(length $b$) makes the angle $\\psi$ with the $x$-axis. The links have masses "
        "$m_1, m_2, m_3$, every centre of mass is at the midpoint of its link, and gravity "
        "$G$ acts along $-y$ ($g$ is taken by the ground link's length).",
        "fig-fourbar",
        (
            Part("2a", 20, "Choose suitable generalized coordinates and derive the equation of "
                 "motion of the system with the Euler–Lagrange equations. At a crank angle the "
                 "linkage closes in two ways; if you write $\\phi$ and $\\psi$ out as "
                 "functions of $\\theta$ (the closure solved with atan2 and arccos), take the "
                 "**open** assembly, $\\sin(\\psi - \\theta - \\phi) > 0$ ($B$ to the left "
                 "of the diagonal from $A$ to $C$); an answer in $\\theta, \\phi, \\psi$ "
                 "holds for both."),
            Part("2b", 20, "Derive the equations of motion of every link with the "
                 "Newton–Euler equations, and compute the actuation torque at joint $O$ and "
                 "the constraint wrenches at $O$, $A$, $B$ and $C$ (with an explicit closure "
                 "$\\phi(\\theta)$, $\\psi(\\theta)$: for the open assembly, as in (a))."),
        ),
    ),
)

PARTS = tuple(p for exercise in EXERCISES for p in exercise.parts)


def part(key: str) -> Part:
    """The part with the given key ("1a" ... "2b")."""
    for p in PARTS:
        if p.key == key:
            return p
    raise KeyError(f"no part {key!r}; the parts are {', '.join(p.key for p in PARTS)}")


def total_points() -> int:
    return sum(p.points for p in PARTS)


def statement_markdown(number: int) -> str:
    """Markdown of exercise ``number``'s statement, its parts lettered (a), (b), ... with their
    points, as on the statement page."""
    exercise = EXERCISES[number - 1]
    lines = [
        f"**Exercise {exercise.number}** ({exercise.points} points). {exercise.system}",
        "",
    ]
    for p in exercise.parts:
        lines.append(f"- **({p.key[1]})** *{p.points} points.* {p.task}")
    return "\n".join(lines).rstrip() + "\n"
