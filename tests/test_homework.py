"""The statement's point weights: exercise 1 is 60 points (10, 10, 10, 15, 15), exercise 2 is
40 (20, 20), as the homework sets them."""

import pytest

from lib import homework


def test_points_follow_the_homework():
    assert [(p.key, p.points) for p in homework.PARTS] == [
        ("1a", 10), ("1b", 10), ("1c", 10), ("1d", 15), ("1e", 15), ("2a", 20), ("2b", 20),
    ]
    assert [e.points for e in homework.EXERCISES] == [60, 40]
    assert homework.total_points() == 100


def test_statement_lists_every_part_with_its_points():
    text = homework.statement_markdown(1)
    assert "(60 points)" in text
    for letter, points in zip("abcde", (10, 10, 10, 15, 15), strict=True):
        assert f"**({letter})** *{points} points.*" in text


def test_unknown_part_names_the_known_ones():
    with pytest.raises(KeyError, match="1a, 1b, 1c, 1d, 1e, 2a, 2b"):
        homework.part("3a")
