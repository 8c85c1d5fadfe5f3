"""lib/tasks.py: the commands of the README. Their real runs are the rest of the suite (the
test command runs it all; tests/test_book.py builds the book); here, what needs no run."""

from lib import tasks


def test_lab_starts_as_root_too(monkeypatch):
    monkeypatch.setattr(tasks.os, "geteuid", lambda: 0)
    command = tasks.lab_command(["--no-browser"])
    assert command[1:3] == ["lab", "--notebook-dir"] and "--allow-root" in command
    assert command.count("--allow-root") == 1 == tasks.lab_command(["--allow-root"]).count(
        "--allow-root")
    monkeypatch.setattr(tasks.os, "geteuid", lambda: 1000)
    assert "--allow-root" not in tasks.lab_command([])


def test_the_test_command_is_what_the_readme_gives():
    readme = (tasks.ROOT / "README.md").read_text()
    assert "python3 -m lib.tasks test" in readme
    assert "python3 -m lib.tasks test" in (tasks.ROOT / ".ci" / "run").read_text()
