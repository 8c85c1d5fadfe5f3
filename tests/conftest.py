"""Shared test helpers."""

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
ARTIFACTS = ROOT / "tests" / "artifacts"  # screenshots and build logs, kept for inspection
MUTANTS = ROOT / "tests" / "mutants"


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
