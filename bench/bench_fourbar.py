"""lib.fourbar: the cold symbolic derivation and the vectorized inverse dynamics.

Rows:

- the symbolic derivation (every named equation of lib.fourbar) in a fresh Python process, so
  that no cache is warm; baseline: the same process's ``import lib.fourbar`` (sympy included);
- lambdifying the numeric functions once after it (the rest of the first call's cost),
  with :func:`lib.fourbar.numeric.lambdify_all`;
- ``inverse_dynamics`` over 1e5 crank angles as one vectorized call, Newton–Euler (default) and
  Euler–Lagrange τ; baseline: a plain Python loop calling it once per sample, timed over
  fewer samples in the same run and scaled to 1e5.
"""

from __future__ import annotations

import json
import statistics
import subprocess
import sys
from pathlib import Path

import numpy as np
from run import Row, timed

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

N = 100_000
LOOP_SAMPLES = 1_000

_COLD = """
import json, time
start = time.perf_counter()
from lib import fourbar as fb
from lib.fourbar import numeric
imported = time.perf_counter()
fb.velocity_ratios(); fb.acceleration_ratios(); fb.kinetic_energy(); fb.potential_energy()
fb.generalized_inertia(); fb.euler_lagrange_torque(); fb.constrained_lagrange_equations()
fb.newton_euler_equations()
derived = time.perf_counter()
numeric.lambdify_all()
lambdified = time.perf_counter()
print(json.dumps({"import": imported - start, "derive": derived - imported,
                  "lambdify": lambdified - derived}))
"""


def _cold() -> dict:
    result = subprocess.run([sys.executable, "-c", _COLD], cwd=ROOT, check=True,
                            capture_output=True, text=True)
    return json.loads(result.stdout.strip().splitlines()[-1])


def measure(repeat: int) -> list[Row]:
    from lib import fourbar as fb

    rows = []
    runs = [_cold() for _ in range(repeat)]
    median = {k: statistics.median(r[k] for r in runs) for k in runs[0]}
    rows.append(Row("fourbar: symbolic derivation, cold (fresh process)", median["derive"],
                    repeat, "import lib.fourbar (sympy included)", median["import"],
                    "target ≤ 5 s"))
    rows.append(Row("fourbar: lambdify the numeric functions (once)", median["lambdify"],
                    repeat, "cold symbolic derivation", median["derive"]))

    lb = fb.FourBar.uniform_rods(1.0, 3.0, 2.5, 3.0, 1.0, 2.0, 1.5)  # a crank-rocker
    rng = np.random.default_rng(1)
    theta = np.linspace(-np.pi, np.pi, N, endpoint=False)
    theta_dot, theta_ddot = rng.uniform(-5, 5, N), rng.uniform(-10, 10, N)
    fb.inverse_dynamics(lb, theta[:10], theta_dot[:10], theta_ddot[:10])  # lambdify outside

    def loop():
        for k in range(LOOP_SAMPLES):
            fb.inverse_dynamics(lb, theta[k], theta_dot[k], theta_ddot[k])

    loop_s = timed(loop, repeat)[0] * N / LOOP_SAMPLES
    for method in ("newton_euler", "euler_lagrange"):
        seconds, _ = timed(lambda m=method: fb.inverse_dynamics(lb, theta, theta_dot,
                                                                 theta_ddot, method=m), repeat)
        rows.append(Row(f"fourbar: inverse_dynamics, 1e5 crank angles, vectorized ({method})",
                        seconds, repeat, f"per-sample loop (×{N // LOOP_SAMPLES} of "
                        f"{LOOP_SAMPLES})", loop_s,
                        f"target ≤ 25 ms; {loop_s / seconds:.0f}× the loop's speed"))
    return rows
