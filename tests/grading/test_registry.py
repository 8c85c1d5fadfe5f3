"""One registry: homework parts and practice problems alike."""

from lib.grading import checks, registry


def test_parts_and_problems_are_listed_with_their_points():
    entries = registry.entries()
    assert list(entries)[:7] == list(registry.HOMEWORK)
    assert entries["1a"].points == 10 and entries["slider_crank_pins"].points == 16
    assert registry.answer_name("1a") == "answer_1a"


def test_the_check_says_what_keys_there_are():
    result = checks.grade("no_such_part", 1)
    assert result.verdict == "wrong" and "practice problems cart_pendulum_cartesian" in \
        result.feedback


def test_without_the_practice_file_the_homework_remains(monkeypatch, tmp_path):
    from lib.grading import practice

    monkeypatch.setattr(practice, "PATH", tmp_path / "none.json")
    assert tuple(registry.entries()) == registry.HOMEWORK
