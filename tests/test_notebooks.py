"""Hygiene of the book's sources: notebooks committed clean, and the table of contents in step
with the files on disk. (The notebooks themselves are executed by nbval: pytest collects every
.ipynb under book/ because of --nbval-lax in pyproject.toml.)"""

from pathlib import Path

import nbformat
import pytest
import yaml

from tests.conftest import ROOT

BOOK = ROOT / "book"
PAGE_SUFFIXES = {".ipynb", ".md"}


def notebooks():
    return sorted(p for p in BOOK.rglob("*.ipynb") if ".ipynb_checkpoints" not in p.parts)


def pages_on_disk():
    return {
        p.relative_to(ROOT).with_suffix("").as_posix()
        for p in BOOK.rglob("*")
        if p.suffix in PAGE_SUFFIXES and ".ipynb_checkpoints" not in p.parts
    }


def toc_entries(node):
    """Every `file:` and `root:` of a jb-book _toc.yml, depth first."""
    if isinstance(node, dict):
        for key in ("root", "file"):
            if key in node:
                yield node[key]
        for value in node.values():
            yield from toc_entries(value)
    elif isinstance(node, list):
        for item in node:
            yield from toc_entries(item)


def test_there_are_notebooks():
    assert notebooks(), "no notebooks found under book/"


@pytest.mark.parametrize("path", notebooks(), ids=lambda p: p.relative_to(ROOT).as_posix())
def test_notebook_is_committed_without_outputs(path):
    nb = nbformat.read(path, as_version=4)
    dirty = [
        i for i, cell in enumerate(nb.cells)
        if cell.cell_type == "code" and (cell.outputs or cell.execution_count is not None)
    ]
    assert not dirty, (
        f"{path.name}: cells {dirty} have outputs or execution counts; "
        "run `python3 -m lib.tasks strip` before committing"
    )


@pytest.mark.parametrize("path", notebooks(), ids=lambda p: p.relative_to(ROOT).as_posix())
def test_notebook_is_valid_and_runs_in_python3(path):
    nb = nbformat.read(path, as_version=4)
    nbformat.validate(nb)
    assert nb.metadata["kernelspec"]["name"] == "python3"


def test_toc_lists_exactly_the_pages_on_disk():
    toc = yaml.safe_load((ROOT / "_toc.yml").read_text())
    assert toc["format"] == "jb-book"
    assert toc["root"] == "book/intro"
    entries = [Path(e).with_suffix("").as_posix() for e in toc_entries(toc)]
    duplicates = {e for e in entries if entries.count(e) > 1}
    assert not duplicates, f"listed twice in _toc.yml: {sorted(duplicates)}"
    on_disk = pages_on_disk()
    missing_files = sorted(set(entries) - on_disk)
    unlisted = sorted(on_disk - set(entries))
    assert not missing_files, f"_toc.yml lists pages that do not exist: {missing_files}"
    assert not unlisted, f"pages under book/ missing from _toc.yml: {unlisted}"


def test_config_executes_every_notebook_and_fails_on_errors():
    config = yaml.safe_load((ROOT / "_config.yml").read_text())
    assert config["only_build_toc_files"] is True
    assert config["execute"]["execute_notebooks"] in {"force", "cache"}
    assert config["execute"]["raise_on_error"] is True
    sphinx = config["sphinx"]["config"]
    latex_first = [o for o in sphinx["nb_mime_priority_overrides"] if o[1] == "text/latex"]
    assert any(o[0] == "html" and o[2] < 50 for o in latex_first), "text/latex must beat PNG"
