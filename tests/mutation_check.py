"""Plant known mistakes in lib/ and check that the tests catch every one.

A test that cannot fail is a defect. This script copies the repository to a temporary folder,
applies one planted mistake at a time (a sign flip, a dropped factor, a swapped term — the kind
the homework's worked solution makes), runs the tests that guard that module, and reports
whether they failed as they should. The working tree is never modified.

    .venv/bin/python tests/mutation_check.py            # all mutants
    .venv/bin/python tests/mutation_check.py planar     # only those of lib/planar.py

Exit status 1 when any mutant survives. Chapters add their mutants to MUTANTS.
"""

from __future__ import annotations

import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

# module -> (test files, [(description, old text, new text), ...]); old text must occur once.
MUTANTS: dict[str, tuple[list[str], list[tuple[str, str, str]]]] = {
    "lib/planar.py": (
        ["tests/test_planar.py"],
        [
            ("J p rotates by -90°", "return _vector([-py, px], _symbolic(p))",
             "return _vector([py, -px], _symbolic(p))"),
            ("cross product sign", "value = qx * fy - qy * fx", "value = qy * fx - qx * fy"),
            ("twist hat transposed rotation",
             "[[zero, -w, vx], [w, zero, vy], [zero, zero, zero]]",
             "[[zero, w, vx], [-w, zero, vy], [zero, zero, zero]]"),
            ("point velocity uses +ω J p with wrong sign", "[vx - w * py, vy + w * px]",
             "[vx + w * py, vy - w * px]"),
            ("twist from point velocity: v = ṗ + ω J p",
             "[pdx + omega * py, pdy - omega * px, omega]",
             "[pdx - omega * py, pdy + omega * px, omega]"),
            ("ad with +J v (the seed's Ṁ V = −ad_V M V form has it too)",
             "[[zero, -w, vy], [w, zero, -vx], [zero, zero, zero]]",
             "[[zero, -w, -vy], [w, zero, vx], [zero, zero, zero]]"),
            ("spatial inertia without parallel-axis term",
             "[-m * cy, m * cx, I_c + m * (cx**2 + cy**2)]", "[-m * cy, m * cx, I_c]"),
            ("spatial inertia coupling with J transposed",
             "[zero, m, m * cx],\n            [-m * cy, m * cx,",
             "[zero, m, -m * cx],\n            [-m * cy, -m * cx,"),
            ("Ṁ corner without the factor 2 (the four-bar rocker mistake)",
             "2 * m * (cx * cdx + cy * cdy)", "m * (cx * cdx + cy * cdy)"),
            ("Ṁ corner dropped (right only for a link pinned at the origin)",
             "[-m * cdy, m * cdx, 2 * m * (cx * cdx + cy * cdy)]", "[-m * cdy, m * cdx, 0 * m]"),
            ("momentum rate with −ad_V instead of −ad_Vᵀ",
             "ad_T = ad(V).T if symbolic else np.swapaxes(ad(V), 0, 1)", "ad_T = ad(V)"),
            ("momentum rate with +adᵀ", "_matvec(M, V_dot, symbolic) - _matvec(ad_T",
             "_matvec(M, V_dot, symbolic) + _matvec(ad_T"),
            ("wrench moment with the wrong sign", "[fx, fy, px * fy - py * fx]",
             "[fx, fy, py * fx - px * fy]"),
            ("gravity along +y", "return wrench((0 * m, -m * g), c)",
             "return wrench((0 * m, m * g), c)"),
            ("kinetic energy without ½", "value = _dot(V, _matvec(M, V, symbolic), symbolic) / 2",
             "value = _dot(V, _matvec(M, V, symbolic), symbolic)"),
            ("negative masses accepted", 'raise ValueError(f"{name} must be finite and >= 0',
             'return None  # ValueError(f"{name} must be finite and >= 0'),
        ],
    ),
}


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
