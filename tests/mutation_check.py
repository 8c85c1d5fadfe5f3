"""Plant known mistakes in lib/ and check that the tests catch every one.

A test that cannot fail is a defect. This script copies the repository to a temporary folder,
applies one planted mistake at a time (a sign flip, a dropped factor, a swapped term — the kind
the homework's worked solution makes), runs the tests that guard that module, and reports
whether they failed as they should. The working tree is never modified.

    .venv/bin/python tests/mutation_check.py            # all mutants
    .venv/bin/python tests/mutation_check.py planar     # only those of lib/planar.py

Exit status 1 when any mutant survives. Each chapter adds its own file under tests/mutants/.
"""

from __future__ import annotations

import importlib.util
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

def load_mutants() -> dict[str, tuple[list[str], list[tuple[str, str, str]]]]:
    """module -> (test files, [(description, old text, new text), ...]).

    Every file tests/mutants/<name>.py defines MODULE (the path of the module it mutates),
    TESTS (the test files that guard it) and MUTANTS; old text must occur exactly once.
    """
    found = {}
    for path in sorted((Path(__file__).parent / "mutants").glob("*.py")):
        spec = importlib.util.spec_from_file_location(f"mutants_{path.stem}", path)
        module = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(module)
        found[module.MODULE] = (module.TESTS, module.MUTANTS)
    return found


MUTANTS = load_mutants()


def run(selected: list[str]) -> int:
    survivors = 0
    with tempfile.TemporaryDirectory() as tmp:
        copy = Path(tmp) / "repo"
        shutil.copytree(ROOT, copy, ignore=shutil.ignore_patterns(".venv", "_build", ".git"))
        for module, (tests, mutants) in MUTANTS.items():
            if selected and not any(name in module for name in selected):
                continue
            path = copy / module
            original = path.read_text()
            for description, old, new in mutants:
                if original.count(old) != 1:
                    print(f"?? {module}: mutant text not found exactly once: {description}")
                    survivors += 1
                    continue
                path.write_text(original.replace(old, new))
                result = subprocess.run(
                    [sys.executable, "-m", "pytest", "-x", "-q", "-p", "no:nbval",
                     "-o", "addopts=", *tests],
                    cwd=copy, capture_output=True, text=True, env=_env(copy),
                )
                caught = result.returncode != 0
                survivors += not caught
                print(f"{'caught  ' if caught else 'SURVIVED'} {module}: {description}")
            path.write_text(original)
    print(f"{survivors} mutant(s) survived")
    return 1 if survivors else 0


def _env(copy: Path) -> dict:
    import os

    env = dict(os.environ)
    # the copy's lib/ must win over the editable install of the real one
    env["PYTHONPATH"] = str(copy) + os.pathsep + env.get("PYTHONPATH", "")
    return env


if __name__ == "__main__":
    sys.exit(run(sys.argv[1:]))
