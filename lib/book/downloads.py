"""A notebook downloaded from the book runs on its own: the set-up cell, and the build step that
pins it to the book's commit.

Every notebook of the book imports ``lib``. Its first code cell, the set-up cell
(:func:`cell_source`, tagged ``remove-cell``: the HTML page does not show it), does nothing
where ``lib`` is importable (a clone with its ``.venv``, Binder) or sits up to two folders up
(the student edition, whose notebooks put it on the path themselves). Anywhere
else — the page's notebook from the download button, which the HTML book serves from
``_build/html/_sources/<page>.ipynb`` — it installs the book's package with pip from the
repository at the commit the page was built from (:data:`PACKAGE_SOURCE`), and says so. That
source cannot be written into the committed notebook (a commit cannot name itself), so the
committed cell leaves it unset, ``BOOK_PACKAGE = None``, and the book's build writes it into the
served copies (:func:`on_build_finished`, a Sphinx extension listed in ``_config.yml``): the
repository from the environment variable ``BOOK_REPOSITORY`` (``OWNER/NAME``), else the GitHub
remote ``origin``, and the commit from ``git rev-parse HEAD``. When either is unknown, the cell
says how to install ``lib`` by hand instead of trying a URL that does not exist.

    python -m lib.book.downloads           # puts the set-up cell into every notebook of book/
    python -m lib.book.downloads --check   # exit 1 if a notebook lacks it or has an old one

>>> package_source("OWNER/NAME", "0123abc")
'git+https://github.com/OWNER/NAME@0123abc'
>>> package_of(cell_source(package_source("OWNER/NAME", "0123abc")))
'git+https://github.com/OWNER/NAME@0123abc'
>>> package_of(cell_source()) is None
True
"""

from __future__ import annotations

import argparse
import os
import re
import sys
from pathlib import Path

import nbformat

from lib.book import hosting

__all__ = ["CELL", "MARKER", "PACKAGE_SOURCE", "REPOSITORY_VARIABLE", "TAG", "cell_source",
           "commit", "ensure_setup_cell", "is_setup_cell", "language_of", "main",
           "on_build_finished",
           "package_of", "package_source", "pin_notebook", "pin_sources", "repository",
           "served_package", "setup", "setup_cell", "stale_notebooks"]

ROOT = Path(__file__).resolve().parents[2]
#: What pip installs in a downloaded notebook: the book's repository at the page's commit.
PACKAGE_SOURCE = "git+https://github.com/{repository}@{commit}"
#: The repository, OWNER/NAME on GitHub, as the book's other build steps read it.
REPOSITORY_VARIABLE = hosting.REPOSITORY_VARIABLE
#: The set-up cell's tag: the HTML page removes it (it does nothing there); the chapter rules
#: (tests/test_chapters.py) accept a removed cell.
TAG = "remove-cell"

_UNPINNED = "BOOK_PACKAGE = None"
_NO_LANGUAGE = "BOOK_LANGUAGE = None"
#: How every version of the set-up cell begins, so that a newer one replaces an older one.
MARKER = "# Set-up."
#: The set-up cell, unpinned. Plain Python (not ``!pip``): the student edition's test and the
#: grader run the homework's cells outside IPython too.
CELL = f"""\
{MARKER} This notebook imports the book's package `lib`. Where lib is importable (the book's
# repository with its .venv, Binder) this cell does nothing; elsewhere (a notebook downloaded
# from the book) it installs lib with pip from the book's repository, at the commit this page
# was built from.
import importlib.util
import os
import subprocess
import sys
from pathlib import Path

{_UNPINNED}  # the book's build writes the source here (lib/book/downloads.py)
{_NO_LANGUAGE}  # and the edition's language: a copy of the Chinese edition checks in Chinese
if BOOK_LANGUAGE:
    os.environ.setdefault("BOOK_LANGUAGE", BOOK_LANGUAGE)  # lib.grading.language reads it
# a copy of lib/ up to two folders up (the student edition): the notebook's own imports use it
beside = any((folder / "lib" / "__init__.py").is_file()
             for folder in [Path.cwd(), *Path.cwd().resolve().parents][:3])
if importlib.util.find_spec("lib") is None and not beside:
    if BOOK_PACKAGE:
        print(f"Installing the book's package lib, which this notebook imports, from "
              f"{{BOOK_PACKAGE}} (a minute or two) ...")
        subprocess.run([sys.executable, "-m", "pip", "install", "--quiet", BOOK_PACKAGE],
                       check=True)
        importlib.invalidate_caches()  # so that the next cell finds the new package
    else:
        print("This notebook imports the book's package lib, which is not installed here, and "
              "this copy does not name the commit of the book it comes from. Install lib by "
              "hand from a clone of the book's repository, then run the notebook again:\\n"
              "    git clone <the book's repository> book && pip install ./book")
"""
_PINNED = re.compile(r'^BOOK_PACKAGE = (None|"[^"\\\n]*")(?=  #)', re.MULTILINE)
_LANGUAGE = re.compile(r'^BOOK_LANGUAGE = (None|"[A-Za-z_]+")(?=  #)', re.MULTILINE)
_COMMIT = re.compile(r"[0-9a-f]{40}")


# =========================================================================== the set-up cell
def package_source(repository: str, commit: str) -> str:
    """What the set-up cell gives pip: the repository (``OWNER/NAME``) at ``commit``."""
    return PACKAGE_SOURCE.format(repository=repository, commit=commit)


def cell_source(package: str | None = None, language: str | None = None) -> str:
    """The set-up cell's code, installing ``package`` (a pip source) where ``lib`` is missing;
    unpinned (``None``) it says how to install ``lib`` by hand. With a ``language`` (a
    translated edition's, e.g. ``"zh_CN"``) it sets ``BOOK_LANGUAGE``, the checker's language,
    unless the reader has set it."""
    source = CELL
    if package is not None:
        if re.search(r'["\\\n]', package):
            raise ValueError(f"{package!r} cannot be written into the set-up cell: no quotes, "
                             "backslashes or line breaks")
        source = source.replace(_UNPINNED, f'BOOK_PACKAGE = "{package}"', 1)
    if language is not None:
        if not re.fullmatch(r"[A-Za-z_]+", language):
            raise ValueError(f"{language!r} is no language for the set-up cell: letters and "
                             "'_' only, e.g. zh_CN")
        source = source.replace(_NO_LANGUAGE, f'BOOK_LANGUAGE = "{language}"', 1)
    return source


def language_of(source: str) -> str | None:
    """The language a set-up cell's code sets (``None``: none, the English edition's)."""
    match = _LANGUAGE.search(source)
    return None if match is None or match[1] == "None" else match[1][1:-1]


def package_of(source: str) -> str | None:
    """The package a set-up cell's code pins (``None``: unpinned). A ValueError when the code is
    not this module's set-up cell, pinned or not (an old one, or one changed by hand)."""
    match = _PINNED.search(source)
    package = None if match is None or match[1] == "None" else match[1][1:-1]
    if match is None or cell_source(package, language_of(source)) != source:
        raise ValueError("not the set-up cell of lib.book.downloads (an old one, or one changed "
                         "by hand): run `python -m lib.book.downloads`")
    return package


def setup_cell() -> nbformat.NotebookNode:
    """A new, unpinned set-up cell, tagged so that the HTML page removes it."""
    return nbformat.v4.new_code_cell(CELL, metadata={"tags": [TAG]})


def is_setup_cell(cell) -> bool:
    """Whether a cell is a set-up cell, current or old: a code cell opening with
    :data:`MARKER`."""
    return cell.cell_type == "code" and cell.source.startswith(MARKER)


def _first_code_cell(notebook):
    return next((cell for cell in notebook.cells if cell.cell_type == "code"), None)


def ensure_setup_cell(notebook) -> bool:
    """Make the notebook's first code cell the current set-up cell, unpinned: an old one is
    updated, else one is inserted before the first code cell. Whether anything changed."""
    first = _first_code_cell(notebook)
    if first is None or not is_setup_cell(first):
        at = notebook.cells.index(first) if first is not None else len(notebook.cells)
        notebook.cells.insert(at, setup_cell())
        return True
    tags = list(first.metadata.get("tags", []))
    if first.source == CELL and TAG in tags:
        return False
    first.source = CELL
    first.metadata["tags"] = tags if TAG in tags else [*tags, TAG]
    return True


def stale_notebooks(paths) -> list[str]:
    """What is wrong with each notebook whose first code cell is not the current set-up cell,
    unpinned and tagged (the committed notebooks must have it)."""
    bad = []
    for path in paths:
        first = _first_code_cell(nbformat.read(path, as_version=4))
        if first is None or not is_setup_cell(first):
            bad.append(f"{path}: its first code cell is not the set-up cell")
        elif first.source != CELL:
            bad.append(f"{path}: its set-up cell is not the current one (or it is pinned)")
        elif TAG not in first.metadata.get("tags", []):
            bad.append(f"{path}: its set-up cell is not tagged {TAG}")
    return bad


# =========================================================================== the served copies
def pin_notebook(path: Path, package: str | None, language: str | None = None) -> None:
    """Write ``package`` (and a translated edition's ``language``) into the set-up cell of the
    notebook file ``path`` (a copy the book serves); a notebook without the current set-up cell
    is an error that names the fix."""
    notebook = nbformat.read(path, as_version=4)
    first = _first_code_cell(notebook)
    try:
        if first is None:
            raise ValueError("it has no code cell")
        package_of(first.source)
    except ValueError as error:
        raise ValueError(f"{path}: a downloaded copy could not install lib: its first code "
                         f"cell is no set-up cell ({error}); run `python -m "
                         "lib.book.downloads` and build again") from None
    first.source = cell_source(package, language)
    nbformat.write(notebook, path)


def pin_sources(outdir, package: str | None, language: str | None = None) -> list[Path]:
    """Pin every notebook the HTML book in ``outdir`` serves for download
    (``_sources/**/*.ipynb``, the chapters' folders included); the paths pinned."""
    paths = sorted((Path(outdir) / "_sources").rglob("*.ipynb"))
    for path in paths:
        pin_notebook(path, package, language)
    return paths


def repository(root=ROOT) -> str | None:
    """The book's repository, ``OWNER/NAME``, as the buttons' extension decides it
    (:func:`lib.book.hosting.book_repository`: ``$BOOK_REPOSITORY``, else a GitHub remote
    ``origin`` of the clone at ``root``, else None). A malformed variable is an error."""
    origin = hosting.git(root, "remote", "get-url", "origin")
    found = hosting.book_repository(os.environ, origin, head=None)
    return found.slug if found else None


def commit(root=ROOT) -> str | None:
    """The commit checked out at ``root`` (40 hexadecimal digits), or None outside git."""
    found = hosting.git(root, "rev-parse", "HEAD")
    return found if found and _COMMIT.fullmatch(found) else None


def served_package(root=ROOT) -> str | None:
    """What the served notebooks install: the repository at its commit, or None (unknown)."""
    found_repository, found_commit = repository(root), commit(root)
    if found_repository and found_commit:
        return package_source(found_repository, found_commit)
    return None


# =========================================================================== Sphinx
def on_build_finished(app, exception) -> None:
    """Sphinx's ``build-finished``: pin the set-up cells of the notebooks the HTML book serves
    (Sphinx has copied them to ``_sources/`` by then)."""
    if exception is not None or app.builder.format != "html" or \
            not (Path(app.outdir) / "_sources").is_dir():
        return
    from sphinx.util import logging

    package = served_package(app.srcdir)
    # a translated edition's copies check in its language (lib.book.editions)
    language = app.config.language if app.config.language not in (None, "", "en") else None
    paths = pin_sources(app.outdir, package, language)
    logging.getLogger(__name__).info(
        f"downloads: {len(paths)} notebooks install "
        f"{package or f'nothing (no repository or commit known: set {REPOSITORY_VARIABLE})'}")


def setup(app) -> dict:
    """The Sphinx extension (``_config.yml``, ``sphinx: extra_extensions``)."""
    app.connect("build-finished", on_build_finished)
    return {"parallel_read_safe": True, "parallel_write_safe": True}


# =========================================================================== the command
def _notebooks(root: Path) -> list[Path]:
    return sorted(p for p in (root / "book").rglob("*.ipynb")
                  if ".ipynb_checkpoints" not in p.parts)


def main(argv=None, root: Path = ROOT) -> int:
    parser = argparse.ArgumentParser(prog="python -m lib.book.downloads", description=(
        "Put the set-up cell (it installs lib where it is missing) into every notebook."))
    parser.add_argument("--check", action="store_true",
                        help="change nothing: exit 1 if a notebook lacks the current cell")
    args = parser.parse_args(argv)
    if args.check:
        bad = stale_notebooks(_notebooks(root))
        print("\n".join(bad) + "\nrun `python -m lib.book.downloads`" if bad else
              "every notebook has the set-up cell")
        return 1 if bad else 0
    for path in _notebooks(root):
        notebook = nbformat.read(path, as_version=4)
        if ensure_setup_cell(notebook):
            nbformat.write(notebook, path)
            print(f"set-up cell written into {path.relative_to(root)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
