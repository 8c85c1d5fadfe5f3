"""Plant known mistakes in lib/ and check that the tests catch every one.

A test that cannot fail is a defect. This script copies the repository to a temporary folder,
applies one planted mistake at a time (a sign flip, a dropped factor, a swapped term — the kind
the homework's worked solution makes), runs the tests that guard that module, and reports
whether they failed as they should. The working tree is never modified.

    .venv/bin/python tests/mutation_check.py            # all mutants
    .venv/bin/python tests/mutation_check.py planar     # only those of lib/planar.py

Exit status 1 when any mutant survives. tests/mutants/ mirrors lib/: the mistakes planted in
lib/fourbar/kinematics.py are in tests/mutants/fourbar/kinematics.py (tests/test_layout.py
checks that every file names its own module).
"""

from __future__ import annotations

import importlib.util
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

MUTANTS_DIR = Path(__file__).parent / "mutants"


def load_mutants_file(path: Path):
    """The module object of one tests/mutants/<name>.py (MODULE, TESTS, MUTANTS).

    MODULE is the path of the module it mutates, TESTS the test files that guard it, MUTANTS a
    list of (description, old text, new text[, tests]); the old text must occur exactly once.
    The optional fourth item is a pytest ``-k`` expression: the tests of TESTS that must catch
    this mistake (the ones that guard it; the others need not run for it).
    """
    name = "mutants_" + "_".join(path.relative_to(MUTANTS_DIR).with_suffix("").parts)
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def mutant_files(selected=()) -> list[Path]:
    """The files of planted mistakes, all or those whose name or module contains a selected
    word."""
    paths = sorted(p for p in MUTANTS_DIR.rglob("*.py") if p.name != "__init__.py")
    if not selected:
        return paths
    return [p for p in paths
            if any(word in str(p.relative_to(MUTANTS_DIR)) or word in load_mutants_file(p).MODULE
                   for word in selected)]


def run(paths: list[Path]) -> int:
    """Apply each planted mistake of the given files in turn, in a copy of the repository, and
    run the tests that guard its module. Returns the number of mistakes the tests missed."""
    survivors = 0
    with tempfile.TemporaryDirectory() as tmp:
        copy = Path(tmp) / "repo"
        shutil.copytree(ROOT, copy, ignore=shutil.ignore_patterns(".venv", "_build", ".git"))
        for mutants_file in paths:
            spec = load_mutants_file(mutants_file)
            module, tests = spec.MODULE, spec.TESTS
            missing = [name for name in [module, *tests] if not (copy / name).is_file()]
            if missing:  # a mutant that cannot be planted or tested is not "caught"
                print(f"?? {mutants_file.name}: no such file: {', '.join(missing)}")
                survivors += len(spec.MUTANTS)
                continue
            path = copy / module
            # the guards must pass without any mutant, or no failure would say anything
            if not all(_passes_unmutated(copy, test) for test in tests):
                print(f"?? {mutants_file.name}: {' '.join(tests)} fail without any mutant")
                survivors += len(spec.MUTANTS)
                continue
            original = path.read_text()
            for description, old, new, *guards in spec.MUTANTS:
                if original.count(old) != 1:
                    print(f"?? {module}: mutant text not found exactly once: {description}")
                    survivors += 1
                    continue
                path.write_text(original.replace(old, new))
                # the tests passed on the unmutated copy, so any failure now is the mutant's
                selected = _pytest(copy, tests, *guards)
                caught = selected.returncode not in (0, 5)  # 5: -k selected no test
                if selected.returncode == 5:
                    print(f"?? {module}: {guards[0]!r} selects no test: {description}")
                survivors += not caught
                print(f"{'caught  ' if caught else 'SURVIVED'} {module}: {description}")
            path.write_text(original)
    print(f"{survivors} mutant(s) survived")
    return survivors


#: test file → whether it passes on the unmutated repository, as found once per process: every
#: copy is made from the same unchanged tree, and several modules share a guard (the corpus
#: of tests/grading/test_checks.py guards eight of them, and takes half a minute).
_UNMUTATED: dict[str, bool] = {}


def _passes_unmutated(copy: Path, test: str) -> bool:
    if test not in _UNMUTATED:
        _UNMUTATED[test] = _pytest(copy, [test]).returncode == 0
    return _UNMUTATED[test]


def _pytest(copy: Path, tests, select: str | None = None) -> subprocess.CompletedProcess:
    chosen = ["-k", select] if select else []
    return subprocess.run(
        [sys.executable, "-m", "pytest", "-x", "-q", "-p", "no:nbval", "-o", "addopts=", *tests,
         *chosen],
        cwd=copy, capture_output=True, text=True, env=_env(copy),
    )


def _env(copy: Path) -> dict:
    import os

    env = dict(os.environ)
    # the copy's lib/ must win over the editable install of the real one
    env["PYTHONPATH"] = str(copy) + os.pathsep + env.get("PYTHONPATH", "")
    return env


if __name__ == "__main__":
    sys.exit(1 if run(mutant_files(sys.argv[1:])) else 0)
