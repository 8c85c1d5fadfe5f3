"""The verdict and the words of the feedback (lib.grading.feedback): the line a check cell
prints, descriptions of whatever a student assigned, and the state where an answer fails."""

import numpy as np
import pytest
import sympy as sp

from lib.grading.feedback import Result, Wrong, describe, state_text, text_of


class Hostile:
    """An object whose str and repr fail."""

    def __str__(self):
        raise RuntimeError("no str")

    __repr__ = __str__


def test_result_line_formats():
    assert Result("1d", "wrong", 7.5, 15, "Half.").line() == "✗ 1d — 7.5/15 points. Half."
    assert Result("1a", "correct", 10, 10, "Right.").line() == "✓ 1a — 10/10 points. Right."
    line = Result("1a", "undecided", 0, 10, "Slow.").line()
    assert line.startswith("? 1a — undecided (flagged for a human)")
    assert line.endswith("0/10 points so far. Slow.")


def test_wrong_carries_its_message_and_mistake_ids():
    wrong = Wrong("Off.", ["1b.lambda_sign"])
    assert (str(wrong), wrong.message, wrong.mistakes) == ("Off.", "Off.", ("1b.lambda_sign",))
    assert Wrong("Off.").mistakes == ()


def test_descriptions_name_the_kind_and_briefly_the_value():
    assert describe(sp.zeros(2, 3)) == "a 2×3 Matrix"
    assert describe((1, 2, 3)) == "a tuple of 3"
    assert describe({"b": 1, "a": 2}) == "a dict with keys ['a', 'b']"
    assert describe("F = m a") == "str 'F = m a'"
    assert describe(1.5) == "float 1.5"
    assert describe(object()) == "a object"
    assert describe({Hostile(): 1}) == "a dict with keys ['<Hostile>']"


def test_text_of_never_fails():
    assert text_of(3) == "3"
    assert text_of(Hostile()) == "<Hostile>"


def test_the_state_names_special_angles_and_guesses_the_factor():
    points = {"theta": np.array([0.3, np.pi / 2, np.pi, -np.pi / 2, 0.0])}
    assert state_text(points, 0) == ("θ = 0.3", "")
    assert state_text(points, 1) == ("θ = π/2", " (multiplied by cos θ?)")
    assert state_text(points, 2, "divided") == ("θ = π", " (divided by sin θ?)")
    assert state_text(points, 3) == ("θ = −π/2", " (multiplied by cos θ?)")
    assert state_text(points, 4) == ("θ = 0", " (multiplied by sin θ?)")


# --- wrapping the printed line -------------------------------------------------------------
ENGLISH = ("✗ 1a — 0/10 points. answer_1a is None — nothing was assigned yet; expected a list of "
           "three equations (sp.Eq, or expressions meaning \"= 0\"), a 3×1 Matrix, or one Eq "
           "between matrices, with ex1.x1.diff(t, 2)-style accelerations-and-more.")
CHINESE = ("✗ 1a — 0/10 分。answer_1a 是 None——尚未赋值；应为由三个方程组成的列表（sp.Eq，"
           "或表示“= 0”的表达式）、一个 3×1 Matrix，或一个矩阵之间的 Eq。识别出一个常见错误："
           "重力方向反了。每个质点的重量 m_i g 沿 −y 方向作用，势能为 V = m1 g y1 + m2 g y2。")


@pytest.mark.parametrize("width", [20, 40, 60, 92])
def test_english_feedback_wraps_as_textwrap_does(width):
    import textwrap

    from lib.grading.feedback import fill

    assert fill(ENGLISH, width) == textwrap.fill(
        ENGLISH, width=width, subsequent_indent="  ", break_long_words=False,
        break_on_hyphens=False)


@pytest.mark.parametrize("width", [24, 40, 60, 92])
def test_chinese_feedback_wraps_between_characters_within_the_width(width):
    import unicodedata

    from lib.grading.feedback import fill

    def _columns(line):  # a monospaced cell draws a Chinese character two columns wide
        return sum(2 if unicodedata.east_asian_width(c) in "WF" else 1 for c in line)

    lines = fill(CHINESE, width).split("\n")
    assert len(lines) > 1
    assert all(_columns(line) <= width + 2 for line in lines), lines  # + a sticky mark
    assert all(line.startswith("  ") for line in lines[1:])
    assert not any(line.strip()[0] in "，。、；：）”" for line in lines[1:]), lines
    assert "".join("".join(lines).split()) == "".join(CHINESE.split())  # nothing lost
    for word in ("answer_1a", "sp.Eq", "3×1", "m1", "y1"):  # Latin words whole
        assert any(word in line for line in lines), word
