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


def test_a_change_in_lib_makes_every_notebook_run_again(tmp_path):
    (tmp_path / "lib").mkdir()
    (tmp_path / "lib" / "fourbar.js").write_text("// drawing")
    build = tmp_path / "_build"
    cache = build / ".jupyter_cache"
    cache.mkdir(parents=True)
    assert tasks.forget_stale_outputs(build, tmp_path)  # a cache of unknown origin goes
    assert not cache.exists()
    cache.mkdir()
    assert not tasks.forget_stale_outputs(build, tmp_path)  # lib/ unchanged: the cache stays
    assert cache.exists()
    (build / ".doctrees").mkdir()
    (tmp_path / "lib" / "fourbar.js").write_text("// drawing, changed")
    assert tasks.forget_stale_outputs(build, tmp_path)
    assert not cache.exists() and not (build / ".doctrees").exists()
