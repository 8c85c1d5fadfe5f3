"""Every key an answer can be checked and graded under — the homework's parts and the practice
problems — with its points and its kind: the one list the check, the judge, the runner and the
grader share, so that a homework part and a practice problem are treated the same way.

A homework part's kind is ``"homework"`` (its specialised judge, :mod:`lib.grading.checks`);
a problem's is its fingerprints' kind (``motion``, ``quantities``, ``equivalence``;
:mod:`lib.grading.problem_kinds`). Its answer variable is ``answer_<key>`` either way.

>>> entry("1d").points, entry("1d").kind
(15, 'homework')
>>> entry("slider_crank_pins").kind, entry("no such key") is None
('quantities', True)
>>> answer_name("cart_pendulum_lagrange")
'answer_cart_pendulum_lagrange'
"""

from __future__ import annotations

from dataclasses import dataclass

from lib import homework
from lib.grading import practice

__all__ = ["HOMEWORK", "Entry", "answer_name", "entries", "entry", "keys"]

#: The homework's parts, in its order: what an assignment is unless it lists other keys.
HOMEWORK = tuple(p.key for p in homework.PARTS)


@dataclass(frozen=True)
class Entry:
    key: str
    points: float
    kind: str  # "homework", or a practice problem's kind
    title: str


def entries(data=None) -> dict:
    """{key: Entry} of the homework's parts and of the problems of the practice fingerprints
    (``data``, or the default file; none when it cannot be read)."""
    out = {p.key: Entry(p.key, p.points, "homework", f"part {p.key}") for p in homework.PARTS}
    try:
        data = practice.load() if data is None else data
    except (OSError, ValueError):
        return out
    for key, problem in data["problems"].items():
        out.setdefault(key, Entry(key, problem["max_points"], problem["kind"], problem["title"]))
    return out


def entry(key, data=None):
    """The Entry of a key, or None."""
    return entries(data).get(key) if isinstance(key, str) else None


def keys(data=None) -> tuple:
    return tuple(entries(data))


def answer_name(key: str) -> str:
    return f"answer_{key}"
