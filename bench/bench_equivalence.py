"""Exercise 1 (d), (e): cold time of each proof chapter's symbolic steps, and the simulations.

Baselines, measured in the same run: for the proofs, a fresh Python that imports the three
formulations (their own derivations happen lazily, inside the proofs); for the simulations,
the same RK4 on a two-line oscillator with the same number of steps (the integrator's cost).
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
from run import Row, fresh_process_seconds, timed

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
from lib.exercise1 import simulation as sim  # noqa: E402
from lib.simulate import rk4  # noqa: E402

CHAPTERS = {
    "proofs of (a) ⇔ (b)": ("b_implies_a", "tangent_projection", "a_implies_b"),
    "proofs of (a) ⇔ (c)": ("c_implies_a", "a_implies_c"),
}
PARAMS = {"m1": 1.0, "m2": 0.5, "h": 0.8, "g": 9.81}
STATE = {"x1": 0.0, "y1": 0.0, "theta": 0.3, "x1_dot": 0.5, "y1_dot": 2.0, "theta_dot": 6.0}
FORCES = {"f1": (0.5, 3.0), "f2": (-1.0, 4.0)}


def measure(repeat: int) -> list[Row]:
    rows = []
    imports = "from lib.exercise1 import approach1, approach2, newton_euler, equivalence as e"
    baseline = fresh_process_seconds(f"import time; s = time.perf_counter(); {imports}; "
                      "print(time.perf_counter() - s)", repeat)
    for name, proofs in CHAPTERS.items():
        functions = ", ".join(f"e.{p}" for p in proofs)
        code = (f"import time; s = time.perf_counter(); {imports}; "
                f"[step.residual for proof in ({functions},) for step in proof()]; "
                "print(time.perf_counter() - s)")
        rows.append(Row(f"{name}: every step, cold", fresh_process_seconds(code, repeat), repeat,
                        "import the three formulations", baseline))
    steps = 1000
    oscillator, _ = timed(lambda: rk4(lambda t, y: np.array([y[1], -y[0]]), [1.0, 0.0],
                                      t_end=10.0, dt=0.01), repeat)
    sim.simulate_all(PARAMS, STATE, FORCES, t_end=0.05, dt=0.01)  # compile outside the timing
    sim.simulate_cartesian(PARAMS, STATE, FORCES, t_end=0.05, dt=0.01)
    for name in sim.FORMULATIONS:
        seconds, _ = timed(lambda name=name: sim.simulate(name, PARAMS, STATE, FORCES,
                                                          t_end=10.0, dt=0.01), repeat)
        rows.append(Row(f"simulate {name}, {steps} RK4 steps", seconds, repeat,
                        "RK4 on an oscillator", oscillator))
    for label, gains in (("Cartesian", (0.0, 0.0)), ("Cartesian + Baumgarte", (5.0, 5.0))):
        seconds, _ = timed(lambda gains=gains: sim.simulate_cartesian(
            PARAMS, STATE, FORCES, t_end=10.0, dt=0.01, alpha=gains[0], beta=gains[1]), repeat)
        rows.append(Row(f"simulate Approach 2 {label}, {steps} RK4 steps", seconds, repeat,
                        "RK4 on an oscillator", oscillator))
    return rows
