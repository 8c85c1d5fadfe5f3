"""The practice problems: the cold build of every problem's fingerprints (target ≤ 60 s, the
homework's part files included), and check() on an answer to each problem (target ≤ 0.5 s
median), and the wrong answer's feedback in Chinese against English.

Baselines, measured in the same run: for the build, a fresh Python that imports the builder
(sympy and sympy.physics.mechanics; the problems are derived lazily, in build()); for the
checks, grading the homework's part 1a with the same machinery (an answer of the corpus).
"""

from __future__ import annotations

import sys
from pathlib import Path

from run import Row, fresh_process_seconds, timed

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
from lib.grading import checks, practice  # noqa: E402
from lib.symbols import ex1, t  # noqa: E402
from tests.problems.practice import derivations as d  # noqa: E402
from tests.problems.practice.test_cart_pendulum_equivalence import ANSWER as PROOF  # noqa: E402


def _answers() -> dict:
    F_O, F_A = d.double_pendulum()
    closure = d.slider_x(practice.symbols("slider_crank_closure"))
    return {"cart_pendulum_lagrange": d.cart_lagrange(),
            "cart_pendulum_cartesian": d.cart_cartesian(),
            "cart_pendulum_tension": {"N": d.cart_tension()},
            "cart_pendulum_equivalence": PROOF,
            "double_pendulum_pins": {"F_O": F_O, "F_A": F_A},
            "slider_crank_closure": {"x": closure},
            "slider_crank_torque": d.slider_torque_equation(),
            "slider_crank_pins": d.slider_pins_equations()}


def measure(repeat: int) -> list[Row]:
    rows = []
    start = "import time; s = time.perf_counter(); from lib.problems import fingerprints"
    baseline = fresh_process_seconds(f"{start}; print(time.perf_counter() - s)", repeat)
    cold = fresh_process_seconds(f"{start}; fingerprints.build(); "
                                 "print(time.perf_counter() - s)", repeat)
    rows.append(Row("practice fingerprints, cold build (all problems)", cold, repeat,
                    "import the builder", baseline))
    homework_cold = fresh_process_seconds(
        "import time; s = time.perf_counter(); from lib.grading import fingerprints; "
        "fingerprints.build(); print(time.perf_counter() - s)", repeat)
    rows.append(Row("homework fingerprints, cold build (the seven part files)", homework_cold,
                    repeat, "import the builder", baseline))
    chapters = fresh_process_seconds(
        "import time, numpy as np; s = time.perf_counter(); "
        "from lib.grading.fingerprints import exercise1 as e1, exercise2 as e2; "
        "rng = np.random.default_rng(20240607); P1 = e1.exercise1_points(rng, 32); "
        "P2 = e2.exercise2_points(rng, 30); e1.exercise1_reference(P1); "
        "[e2.exercise2_reference(P2, m) for m in e2.MODELS]; print(time.perf_counter() - s)",
        repeat)
    rows.append(Row("the homework's references from the chapters' lib (the old path)",
                    chapters, repeat, "import the builder", baseline))
    homework = [ex1.x1.diff(t, 2) + ex1.g, ex1.y1.diff(t, 2), ex1.theta.diff(t, 2)]
    checks.grade("1a", homework)
    base, _ = timed(lambda: checks.grade("1a", homework), max(repeat, 5))
    for key, answer in _answers().items():
        first, _ = timed(lambda key=key, answer=answer: checks.grade(key, answer), 1)
        rows.append(Row(f"check({key!r}), first call (lambdifies the answer)", first, 1,
                        "grade 1a (homework)", base))
        result = checks.grade(key, answer)
        assert result.verdict == "correct", (key, result.feedback)
        seconds, _ = timed(lambda key=key, answer=answer: checks.grade(key, answer),
                           max(repeat, 5))
        rows.append(Row(f"check({key!r}) on a right answer", seconds, max(repeat, 5),
                        "grade 1a (homework)", base))
    rows += _feedback_language(repeat)
    return rows


def _feedback_language(repeat: int) -> list[Row]:
    """The Chinese edition's feedback (lib.grading.language): a wrong answer, graded with its
    feedback in Chinese, against the same in English."""
    from lib.grading import language

    wrong = [ex1.x1.diff(t, 2) - ex1.g, ex1.y1.diff(t, 2), ex1.theta.diff(t, 2)]
    timings = {}
    try:
        for chosen in ("en", "zh_CN"):
            language.set_language(chosen)
            checks.grade("1a", wrong)  # the catalog is read once, on the first Chinese message
            timings[chosen], _ = timed(lambda: checks.grade("1a", wrong), max(repeat, 5))
    finally:
        language.set_language(None)
    return [Row("check('1a') on a wrong answer, feedback in Chinese", timings["zh_CN"],
                max(repeat, 5), "the same in English", timings["en"])]
