"""Shared test helpers."""

import os
import shutil
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
ARTIFACTS = ROOT / "tests" / "artifacts"  # screenshots and build logs, kept for inspection
MUTANTS = ROOT / "tests" / "mutants"


BROWSER_FLAGS = ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync"]


def _chromium() -> str | None:
    for name in ("chromium", "chromium-browser", "google-chrome"):
        if path := shutil.which(name):
            return path
    return None


@pytest.fixture(scope="module")  # module: a sync playwright must not outlive its tests
def browser():
    """Headless Chromium (Debian's `chromium`; .ci/run installs it) driven by playwright;
    skipped with the fix when there is none, unless BOOK_REQUIRE_BROWSER is set."""
    executable = _chromium()
    if executable is None:
        if os.environ.get("BOOK_REQUIRE_BROWSER"):
            pytest.fail("BOOK_REQUIRE_BROWSER is set but no chromium is on PATH")
        pytest.skip("no Chromium on PATH: install Debian's `chromium` package "
                    "(`apt-get install chromium`, as .ci/run does) to run the browser tests")
    from playwright.sync_api import sync_playwright

    with sync_playwright() as playwright:
        browser = playwright.chromium.launch(executable_path=executable, args=BROWSER_FLAGS)
        yield browser
        browser.close()


def lib_name_exists(name: str) -> bool:
    """Whether ``lib.a.b.c`` names a module of the real package or a name inside one: the
    longest importable prefix must have the rest as attributes."""
    import importlib

    parts = name.split(".")
    for k in range(len(parts), 0, -1):
        try:
            value = importlib.import_module(".".join(parts[:k]))
        except ModuleNotFoundError:
            continue
        for attribute in parts[k:]:
            if not hasattr(value, attribute):
                return False
            value = getattr(value, attribute)
        return True
    return False


@pytest.fixture(scope="session")
def root() -> Path:
    return ROOT


@pytest.fixture(scope="session")
def artifacts() -> Path:
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    return ARTIFACTS


def pytest_collect_file(file_path, parent):
    """Each file of planted mistakes, tests/mutants/<package>/<module>.py (the path of the module
    it mutates under lib/), is a test of its own: it passes when the tests guarding its module
    catch every mistake (tests/mutation_check.py). One file per module lets pytest-xdist
    (--dist loadfile) spread these slow checks over the workers."""
    if MUTANTS in file_path.parents and file_path.suffix == ".py":
        return MutantsFile.from_parent(parent, path=file_path)
    return None


class MutantsFile(pytest.File):
    def collect(self):
        yield MutantsItem.from_parent(self, name="every_planted_mistake_is_caught")


class MutantsItem(pytest.Item):
    def runtest(self):
        import contextlib
        import io

        from tests import mutation_check

        report = io.StringIO()
        with contextlib.redirect_stdout(report):
            survivors = mutation_check.run([self.path])
        if survivors:
            raise MutantsSurvived(report.getvalue())

    def repr_failure(self, excinfo):
        if isinstance(excinfo.value, MutantsSurvived):
            return f"planted mistakes the tests did not catch:\n{excinfo.value}"
        return super().repr_failure(excinfo)

    def reportinfo(self):
        return self.path, 0, f"planted mistakes in {self.path.relative_to(MUTANTS)}"


class MutantsSurvived(Exception):
    pass
