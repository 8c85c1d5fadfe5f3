"""Exercise 1: cold derivation of each formulation, and its accelerations over 1e5 states.

Baselines, measured in the same run: for the cold derivation, a fresh Python that only imports
sympy and lib.symbols; for the vectorized accelerations, numpy's batched solve of 1e5 random
3×3 systems (what any numeric M q̈ = F evaluation must at least do).
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
from run import Row, fresh_process_seconds, timed

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
from lib.exercise1 import approach1, approach2, newton_euler  # noqa: E402
from tests.exercise1.reference import random_inputs  # noqa: E402

FORMULATIONS = ("approach1", "approach2", "newton_euler")
MODULES = dict(zip(FORMULATIONS, (approach1, approach2, newton_euler), strict=True))
N = 100_000


def measure(repeat: int) -> list[Row]:
    rows = []
    baseline = fresh_process_seconds(
        "import time; s = time.perf_counter(); import sympy, lib.symbols; "
        "print(time.perf_counter() - s)", repeat)
    inputs = random_inputs(np.random.default_rng(0), N)
    one = random_inputs(np.random.default_rng(1), 1)
    one = tuple({k: (v[..., 0] if k not in ("f1", "f2") else v[:, 0]) for k, v in d.items()}
                for d in one)
    for name in FORMULATIONS:
        cold = fresh_process_seconds(
            "import time; s = time.perf_counter(); "
            f"from lib.exercise1 import {name}; "
            "from tests.exercise1.reference import random_inputs; import numpy as np; "
            f"{name}.accelerations(*random_inputs(np.random.default_rng(1), 1)); "
            "print(time.perf_counter() - s)", repeat)
        rows.append(Row(f"{name}: cold derivation + first call", cold, repeat,
                        "import sympy + lib.symbols", baseline))
    A = np.random.default_rng(2).normal(size=(N, 3, 3)) + 3 * np.eye(3)
    b = np.random.default_rng(3).normal(size=(N, 3, 1))
    solve_s, _ = timed(lambda: np.linalg.solve(A, b), max(repeat, 5))
    for name in FORMULATIONS:
        module = MODULES[name]
        module.accelerations(*one)  # derive and compile outside the timing
        vector_s, _ = timed(lambda module=module: module.accelerations(*inputs), max(repeat, 5))
        rows.append(Row(f"{name}: accelerations, 1e5 states vectorized", vector_s,
                        max(repeat, 5), "np.linalg.solve, 1e5 3×3", solve_s))
    return rows
