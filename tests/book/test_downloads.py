"""The set-up cell of lib.book.downloads and the build step that pins it: every notebook opens
with it; it does nothing where lib is importable, installs the pinned source where it is not,
and says how to install by hand where nothing is pinned; the build pins every served copy (the
assignment's folder too) to the repository and commit it finds. tests/test_wheel.py runs a
downloaded notebook in a fresh environment."""

from __future__ import annotations

import importlib
import importlib.util
import os
import subprocess
import sys
import tempfile
from types import SimpleNamespace

import nbformat
import pytest
import yaml

from lib.book import downloads
from tests.conftest import ROOT

URL = downloads.package_source("jdoe/planar-book", "a" * 40)


def _notebook(*cells):
    notebook = nbformat.v4.new_notebook()
    notebook.cells = list(cells)
    return notebook


def _chapter(setup=True):
    """A notebook as the book's are: a markdown cell, the set-up cell, the chapter's code."""
    cells = [nbformat.v4.new_markdown_cell("# A chapter"),
             nbformat.v4.new_code_cell("from lib.book import show\nx = 1",
                                       metadata={"tags": ["hide-input"]})]
    if setup:
        cells.insert(1, downloads.setup_cell())
    return _notebook(*cells)


def _git(folder, *arguments):
    return subprocess.run(["git", "-c", "user.name=t", "-c", "user.email=t@example.org",
                           *arguments], cwd=folder, capture_output=True, text=True,
                          check=True).stdout.strip()


@pytest.fixture
def clone(tmp_path, monkeypatch):
    """A git repository with one commit and no remote; BOOK_REPOSITORY unset."""
    monkeypatch.delenv(downloads.REPOSITORY_VARIABLE, raising=False)
    folder = tmp_path / "clone"
    folder.mkdir()
    _git(folder, "init", "-q")
    (folder / "README.md").write_text("a book\n")
    _git(folder, "add", "README.md")
    _git(folder, "commit", "-q", "-m", "first")
    return folder


# =========================================================================== the notebooks
def test_every_notebook_opens_with_the_unpinned_tagged_setup_cell():
    paths = sorted(p for p in (ROOT / "book").rglob("*.ipynb")
                   if ".ipynb_checkpoints" not in p.parts)
    assert ROOT / "book" / "assignments" / "homework.ipynb" in paths
    assert downloads.stale_notebooks(paths) == []
    assert downloads.main(["--check"], root=ROOT) == 0


def test_a_missing_a_pinned_and_an_untagged_setup_cell_are_each_found(tmp_path):
    pinned, untagged = _chapter(), _chapter()
    pinned.cells[1].source = downloads.cell_source(URL)
    untagged.cells[1].metadata["tags"] = []
    for name, notebook in {"missing": _chapter(setup=False), "pinned": pinned,
                           "untagged": untagged, "good": _chapter()}.items():
        nbformat.write(notebook, tmp_path / f"{name}.ipynb")
    found = downloads.stale_notebooks(sorted(tmp_path.glob("*.ipynb")))
    assert [line.split(".ipynb:")[0].rsplit("/", 1)[1] for line in found] == \
        ["missing", "pinned", "untagged"]


def test_the_cell_goes_before_the_first_code_cell_once_and_an_old_one_is_replaced():
    notebook = _chapter(setup=False)
    assert downloads.ensure_setup_cell(notebook)
    assert [c.cell_type for c in notebook.cells] == ["markdown", "code", "code"]
    assert notebook.cells[1].source == downloads.CELL
    assert notebook.cells[1].metadata["tags"] == [downloads.TAG]
    assert not downloads.ensure_setup_cell(notebook)  # already there: nothing changes
    old = notebook.cells[1]  # an older set-up cell, its first line worded otherwise too
    old.source = downloads.MARKER + " An older set-up cell.\nBOOK_PACKAGE = None\n"
    assert downloads.ensure_setup_cell(notebook)
    assert len(notebook.cells) == 3 and notebook.cells[1].source == downloads.CELL


def test_the_command_writes_the_cell_into_a_notebook_without_it(tmp_path, capsys):
    (tmp_path / "book").mkdir()
    nbformat.write(_chapter(setup=False), tmp_path / "book" / "chapter.ipynb")
    assert downloads.main(["--check"], root=tmp_path) == 1
    assert "python -m lib.book.downloads" in capsys.readouterr().out
    assert downloads.main([], root=tmp_path) == 0
    assert downloads.main(["--check"], root=tmp_path) == 0


def test_the_chapter_rules_accept_the_setup_cell():
    from tests.test_chapters import unfolded_code

    assert unfolded_code(_chapter()) == []


# =========================================================================== the cell itself
def _run_cell(source, monkeypatch, capsys, importable: bool, where=None):
    """Execute the cell's code as a kernel would, with lib importable or not, in the folder
    ``where`` (default: an empty one, away from the repository's lib/); pip is not run but
    recorded (what it was asked, and whether the import caches were refreshed after)."""
    monkeypatch.chdir(where or tempfile.mkdtemp())
    events = []
    real = importlib.util.find_spec
    monkeypatch.setattr(importlib.util, "find_spec", lambda name, *rest: (
        real(name, *rest) if importable or name != "lib" else None))
    monkeypatch.setattr(subprocess, "run", lambda command, **options: events.append(
        ("run", command, options.get("check"))))
    monkeypatch.setattr(importlib, "invalidate_caches", lambda: events.append(("invalidate",)))
    exec(compile(source, "<set-up cell>", "exec"), {"__name__": "__main__"})
    return events, capsys.readouterr().out


def test_where_lib_is_importable_the_cell_does_nothing(monkeypatch, capsys):
    for package in (None, URL):
        events, out = _run_cell(downloads.cell_source(package), monkeypatch, capsys, True)
        assert events == [] and out == ""


def test_beside_a_copy_of_lib_as_in_the_student_edition_the_cell_says_nothing(
        monkeypatch, capsys, tmp_path):
    (tmp_path / "lib").mkdir()
    (tmp_path / "lib" / "__init__.py").write_text("")
    notebooks = tmp_path / "book" / "assignments"  # the edition's homework: lib/ two folders up
    notebooks.mkdir(parents=True)
    for package in (None, URL):
        events, out = _run_cell(downloads.cell_source(package), monkeypatch, capsys, False,
                                notebooks)
        assert events == [] and out == ""
    deeper = notebooks / "a" / "b"  # three folders up: not the edition's layout
    deeper.mkdir(parents=True)
    events, out = _run_cell(downloads.cell_source(), monkeypatch, capsys, False, deeper)
    assert events == [] and "Install lib by hand" in out


def test_pinned_it_installs_that_source_with_this_kernels_pip_and_says_so(monkeypatch, capsys):
    events, out = _run_cell(downloads.cell_source(URL), monkeypatch, capsys, False)
    assert events == [("run", [sys.executable, "-m", "pip", "install", "--quiet", URL], True),
                      ("invalidate",)]
    assert f"Installing the book's package lib, which this notebook imports, from {URL}" in out


def test_unpinned_it_says_how_to_install_by_hand_and_tries_no_url(monkeypatch, capsys):
    events, out = _run_cell(downloads.cell_source(), monkeypatch, capsys, False)
    assert events == []
    assert "not installed here" in out and "pip install ./book" in out
    assert "github.com" not in out


def test_the_source_is_the_repository_at_the_commit():
    assert URL == f"git+https://github.com/jdoe/planar-book@{'a' * 40}"


def test_a_pinned_cell_reads_back_and_a_changed_one_is_refused():
    assert downloads.package_of(downloads.cell_source(URL)) == URL
    assert downloads.package_of(downloads.CELL) is None
    changed = downloads.cell_source(URL).replace("--quiet", "--user")
    with pytest.raises(ValueError, match=r"python -m lib\.book\.downloads"):
        downloads.package_of(changed)
    with pytest.raises(ValueError, match="quotes"):
        downloads.cell_source('x"; import os')


# =========================================================================== the served copies
def _served(folder):
    """A build's _sources/: a chapter, and the assignment one folder down."""
    for path in (folder / "_sources" / "book" / "chapter.ipynb",
                 folder / "_sources" / "book" / "assignments" / "homework.ipynb"):
        path.parent.mkdir(parents=True, exist_ok=True)
        nbformat.write(_chapter(), path)
    return sorted((folder / "_sources").rglob("*.ipynb"))


def _setup_of(path):
    return nbformat.read(path, as_version=4).cells[1]


def test_every_served_notebook_is_pinned_and_nothing_else_changes(tmp_path):
    paths = _served(tmp_path)
    assert downloads.pin_sources(tmp_path, URL) == paths
    for path in paths:
        notebook = nbformat.read(path, as_version=4)
        assert notebook.cells[1].source == downloads.cell_source(URL)
        assert notebook.cells[1].metadata["tags"] == [downloads.TAG]
        assert [c.source for c in notebook.cells[::2]] == [c.source for c in
                                                           _chapter().cells[::2]]


def test_a_copy_pinned_by_an_earlier_build_is_pinned_again(tmp_path):
    paths = _served(tmp_path)
    downloads.pin_sources(tmp_path, URL)
    newer = downloads.package_source("jdoe/planar-book", "b" * 40)
    downloads.pin_sources(tmp_path, newer)
    assert downloads.package_of(_setup_of(paths[0]).source) == newer
    downloads.pin_sources(tmp_path, None)
    assert _setup_of(paths[1]).source == downloads.CELL


def test_a_served_notebook_without_the_setup_cell_fails_the_build_with_the_fix(tmp_path):
    _served(tmp_path)
    nbformat.write(_chapter(setup=False), tmp_path / "_sources" / "book" / "bare.ipynb")
    with pytest.raises(ValueError, match=r"bare\.ipynb: .*python -m lib\.book\.downloads"):
        downloads.pin_sources(tmp_path, URL)


# =========================================================================== repository, commit
def test_the_repository_is_the_variable_when_set(clone, monkeypatch):
    monkeypatch.setenv(downloads.REPOSITORY_VARIABLE, "jdoe/planar-book")
    _git(clone, "remote", "add", "origin", "https://github.com/other/repo.git")
    assert downloads.repository(clone) == "jdoe/planar-book"


@pytest.mark.parametrize("value", ["jdoe", "jdoe/planar/book", "https://github.com/jdoe/x",
                                   "jdoe/book name"])
def test_a_malformed_variable_is_an_error_that_names_it(clone, monkeypatch, value):
    monkeypatch.setenv(downloads.REPOSITORY_VARIABLE, value)
    with pytest.raises(ValueError, match=downloads.REPOSITORY_VARIABLE):
        downloads.repository(clone)


@pytest.mark.parametrize(("remote", "expected"), [
    ("https://github.com/jdoe/planar-book.git", "jdoe/planar-book"),
    ("https://github.com/jdoe/planar-book", "jdoe/planar-book"),
    ("git@github.com:jdoe/planar.book.git", "jdoe/planar.book"),
    ("ssh://git@github.com/jdoe/planar-book.git", "jdoe/planar-book"),
    ("https://gitlab.com/jdoe/planar-book.git", None),
    ("/srv/git/planar-book.git", None),
])
def test_else_the_repository_is_origin_on_github(clone, remote, expected):
    _git(clone, "remote", "add", "origin", remote)
    assert downloads.repository(clone) == expected


def test_no_remote_no_repository_and_no_git_no_commit(clone, tmp_path):
    assert downloads.repository(clone) is None
    assert downloads.commit(clone) == _git(clone, "rev-parse", "HEAD")
    outside = tmp_path / "not-a-clone"
    outside.mkdir()
    assert downloads.commit(outside) is None
    assert downloads.served_package(clone) is None  # a commit but no repository


# =========================================================================== the Sphinx hook
def _app(outdir, srcdir, format="html", language="en"):
    return SimpleNamespace(outdir=str(outdir), srcdir=str(srcdir),
                           builder=SimpleNamespace(format=format),
                           config=SimpleNamespace(language=language))


def test_the_build_pins_the_served_copies_to_the_clones_commit(clone, tmp_path):
    _git(clone, "remote", "add", "origin", "git@github.com:jdoe/planar-book.git")
    paths = _served(tmp_path / "html")
    downloads.on_build_finished(_app(tmp_path / "html", clone), None)
    expected = downloads.package_source("jdoe/planar-book", _git(clone, "rev-parse", "HEAD"))
    assert [downloads.package_of(_setup_of(p).source) for p in paths] == [expected] * 2


def test_the_chinese_editions_copies_check_in_chinese(clone, tmp_path, monkeypatch, capsys):
    _git(clone, "remote", "add", "origin", "git@github.com:jdoe/planar-book.git")
    paths = _served(tmp_path / "html-zh_CN")
    downloads.on_build_finished(_app(tmp_path / "html-zh_CN", clone, language="zh_CN"), None)
    expected = downloads.package_source("jdoe/planar-book", _git(clone, "rev-parse", "HEAD"))
    for path in paths:
        source = _setup_of(path).source
        assert downloads.package_of(source) == expected
        assert downloads.language_of(source) == "zh_CN"
    # run, the cell sets the checker's language (lib importable here: nothing installed)
    monkeypatch.setenv("BOOK_LANGUAGE", "unset")  # so that monkeypatch restores it afterwards
    monkeypatch.delenv("BOOK_LANGUAGE")
    _run_cell(source, monkeypatch, capsys, True)
    assert os.environ["BOOK_LANGUAGE"] == "zh_CN"
    # a reader's own choice is kept
    monkeypatch.setenv("BOOK_LANGUAGE", "en")
    _run_cell(source, monkeypatch, capsys, True)
    assert os.environ["BOOK_LANGUAGE"] == "en"


def test_an_english_copy_sets_no_language(monkeypatch, capsys):
    assert downloads.language_of(downloads.cell_source("git+https://x/y@1")) is None
    monkeypatch.setenv("BOOK_LANGUAGE", "unset")
    monkeypatch.delenv("BOOK_LANGUAGE")
    _run_cell(downloads.CELL, monkeypatch, capsys, True)
    assert "BOOK_LANGUAGE" not in os.environ
    with pytest.raises(ValueError, match="no language for the set-up cell"):
        downloads.cell_source(None, 'zh"; import os')


def test_a_failed_build_or_another_builder_pins_nothing(clone, tmp_path):
    _git(clone, "remote", "add", "origin", "git@github.com:jdoe/planar-book.git")
    paths = _served(tmp_path / "html")
    downloads.on_build_finished(_app(tmp_path / "html", clone), RuntimeError("failed"))
    downloads.on_build_finished(_app(tmp_path / "html", clone, "latex"), None)
    assert [_setup_of(p).source for p in paths] == [downloads.CELL] * 2


def test_the_book_loads_the_extension():
    config = yaml.safe_load((ROOT / "_config.yml").read_text())
    assert "lib.book.downloads" in config["sphinx"]["extra_extensions"]
    connected = []
    downloads.setup(SimpleNamespace(connect=lambda event, f: connected.append((event, f))))
    assert connected == [("build-finished", downloads.on_build_finished)]
