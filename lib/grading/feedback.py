"""The verdict on an answer, and the words of its feedback.

:class:`Result` is what :func:`lib.grading.checks.grade` returns. The modules that judge an
answer raise :class:`Wrong` (with the reason, and the ids of any recognised mistakes) or
:class:`Undecided` (flagged for a human), which ``grade`` turns into a Result. The helpers put
what the student wrote (:func:`describe`) and the state where an answer fails
(:func:`state_text`) into words, and never fail on an object of the student's
(:func:`text_of`).

>>> Result("1d", "wrong", 7.5, 15, "Half.").line()
'✗ 1d — 7.5/15 points. Half.'
>>> describe([1, 2]), describe(None)
('a list of 2', 'None')
>>> state_text({"theta": [1.5707963267949]}, 0)
('θ = π/2', ' (multiplied by cos θ?)')
>>> print(fill("✗ 1a — 0/10 分。答案 answer_1a 不含加速度。", width=24))
✗ 1a — 0/10 分。答案
  answer_1a 不含加速度。
"""

from __future__ import annotations

import re
import textwrap
import unicodedata
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np
import sympy as sp

from lib.grading.language import _

__all__ = ["Result", "Undecided", "Wrong", "describe", "fill", "state_text", "text_of"]


@dataclass(frozen=True)
class Result:
    """The verdict on one answer: ``correct``, ``wrong`` or ``undecided`` (flagged for a human),
    the points, and feedback that names any recognised mistake (``mistakes``: their ids)."""

    part: str
    verdict: str  # "correct" | "wrong" | "undecided"
    points: float
    max_points: int
    feedback: str
    mistakes: tuple[str, ...] = ()

    def line(self) -> str:
        """The one-line summary a check cell prints."""
        values = {"part": self.part, "points": _number(self.points),
                  "max_points": self.max_points, "feedback": self.feedback}
        if self.verdict == "undecided":
            return _("? {part} — undecided (flagged for a human), {points}/{max_points} points "
                     "so far. {feedback}").format(**values)
        if self.verdict == "correct":
            return _("✓ {part} — {points}/{max_points} points. {feedback}").format(**values)
        return _("✗ {part} — {points}/{max_points} points. {feedback}").format(**values)


def _number(x) -> str:
    return f"{x:g}"


class Wrong(Exception):
    """The answer is wrong (or malformed): the message says why."""

    def __init__(self, message, mistakes=()):
        super().__init__(message)
        self.message, self.mistakes = message, tuple(mistakes)


class Undecided(Exception):
    """The check cannot decide: flagged for a human."""


def text_of(value) -> str:
    """str(value), or a placeholder when even that fails (an object of the student's)."""
    try:
        return str(value)
    except Exception:  # any failure of a foreign __str__
        return f"<{type(value).__name__}>"


def describe(value) -> str:
    """A short description of an object for the feedback: its type and, briefly, itself."""
    kind = type(value).__name__
    if isinstance(value, sp.MatrixBase):
        return _("a {rows}×{cols} Matrix").format(rows=value.rows, cols=value.cols)
    if isinstance(value, (list, tuple)):
        return _("a {kind} of {count}").format(kind=kind, count=len(value))
    if isinstance(value, Mapping):
        return _("a dict with keys {keys}").format(keys=sorted(map(text_of, value))[:8])
    if value is None:
        return "None"
    text = text_of(repr(str(value))) if isinstance(value, str) else \
        text_of(value) if isinstance(value, (int, float, bool)) else ""
    return f"{kind} {text[:40]}".strip() if text else _("a {kind}").format(kind=kind)


_SPECIAL = ((0.0, "0"), (np.pi / 2, "π/2"), (-np.pi / 2, "−π/2"), (np.pi, "π"), (-np.pi, "π"))


def _angle_text(value: float) -> str:
    for angle, text in _SPECIAL:
        if abs(value - angle) < 1e-9:
            return text
    return f"{value:.4g}"


_LETTERS = {"theta": "θ", "phi": "φ", "psi": "ψ", "beta": "β", "alpha": "α"}


def _angle_name(key: str) -> str:
    """θ1 for "theta1", φ for "phi"."""
    for word, letter in _LETTERS.items():
        if key.startswith(word):
            return letter + key[len(word):]
    return key


def state_text(points, p: int, how: str = "multiplied",
               angles=("theta",)) -> tuple[str, str]:
    """The state at point p for the feedback, and a guess at the factor that vanishes there:
    ("θ = π/2", " (multiplied by cos θ?)"). With several angles, the one at a special value
    (or the first) names the state."""
    angles = [a for a in angles if a in points] or ["theta"]
    special = [a for a in angles if min(abs(np.cos(float(points[a][p]))),
                                        abs(np.sin(float(points[a][p])))) < 1e-9]
    key = (special or angles)[0]
    theta, name = float(points[key][p]), _angle_name(key)
    guesses = {("multiplied", "cos"): _(" (multiplied by cos {angle}?)"),
               ("multiplied", "sin"): _(" (multiplied by sin {angle}?)"),
               ("divided", "cos"): _(" (divided by cos {angle}?)"),
               ("divided", "sin"): _(" (divided by sin {angle}?)")}
    factor = "cos" if abs(np.cos(theta)) < 1e-9 else "sin" if abs(np.sin(theta)) < 1e-9 else None
    guess = guesses[how, factor].format(angle=name) if factor else ""
    return f"{name} = {_angle_text(theta)}", guess


# --- wrapping the printed line ------------------------------------------------------------
# Chinese has no spaces to break at, and each of its characters takes two columns of a
# monospaced cell: textwrap would leave a Chinese sentence as one line of any length. A line
# of Chinese breaks between any two characters, except before closing punctuation (，。) or
# after opening punctuation (（“), and never inside a Latin word (a name to type, a number).
_CJK = re.compile(r"[\u2e80-\u9fff\u3000-\u303f\uff00-\uffef]")
_TOKEN = re.compile(r"\s+|[\u2e80-\u9fff\u3000-\u303f\uff00-\uffef]|[^\s\u2e80-\u9fff"
                    r"\u3000-\u303f\uff00-\uffef]+")
_NO_LINE_START = set("，。、；：？！）》」』】”’")
_NO_LINE_END = set("（《「『【“‘")


def _columns(text: str) -> int:
    return sum(2 if unicodedata.east_asian_width(c) in "WF" else 1 for c in text)


def fill(text: str, width: int, indent: str = "  ") -> str:
    """``text`` wrapped to ``width`` columns, continuation lines indented; English exactly as
    :func:`textwrap.fill` wraps it (words whole, no hyphen breaks), Chinese between characters."""
    if not _CJK.search(text):
        return textwrap.fill(text, width=width, subsequent_indent=indent,
                             break_long_words=False, break_on_hyphens=False)
    lines, line = [], ""
    for token in _TOKEN.findall(" ".join(text.split())):
        limit = width - (len(indent) if lines else 0)
        if token.isspace():
            if line:
                line += " "
            continue
        fits = _columns(line + token) <= limit
        sticky = token in _NO_LINE_START or (line and line[-1] in _NO_LINE_END)
        if fits or not line.strip() or sticky:
            line += token
        else:
            lines.append(line.rstrip())
            line = token
    lines.append(line.rstrip())
    return "\n".join(lines[:1] + [indent + rest for rest in lines[1:]])
