"""The graded checks end to end (lib.grading.checks) and their fingerprints
(lib.grading.fingerprints).

The corpus (tests/grading/corpus/answers.py) holds answers as a student types them — right ones
in many forms, each common mistake, malformed and hostile ones — with the exact verdict, points
and mistake ids each must get. The fingerprints are checked against independent evaluations,
and the file against a fresh build; grade()'s time limit and check()'s output are tested
directly. The parts of the checker have their own tests: test_answers, test_evaluation,
test_equations, test_proofs, test_forces, test_feedback and test_timelimit.
"""

import doctest
import json
import math
import subprocess
import sys
import threading
import time

import numpy as np
import pytest
import sympy as sp

from lib import fourbar
from lib.grading import checks, evaluation, fingerprints
from lib.symbols import ex1, t
from tests.exercise1 import reference as ref1
from tests.grading.corpus.answers import CASES, CORPUS, answer_of

FINGERPRINTS = checks.load_fingerprints()



# =========================================================================== the corpus
@pytest.mark.parametrize("label", list(CASES))
def test_corpus_case_gets_its_exact_verdict_points_and_mistakes(label):
    case = CASES[label]
    result = checks.grade(case.part, answer_of(case))
    assert (result.verdict, result.points, result.mistakes) == \
        (case.verdict, case.points, case.mistakes), result.feedback
    assert result.max_points == {"1a": 10, "1b": 10, "1c": 10, "1d": 15, "1e": 15,
                                 "2a": 20, "2b": 20}[case.part]
    assert case.says in result.feedback


def test_the_corpus_covers_every_part_with_right_wrong_and_mistaken_answers():
    for part in checks.PARTS:
        verdicts = {c.verdict for c in CORPUS if c.part == part}
        assert {"correct", "wrong"} <= verdicts, part
        assert sum(c.verdict == "correct" for c in CORPUS if c.part == part) >= 3, part
    named = {m for c in CORPUS for m in c.mistakes}
    for part in ("1a", "1b", "1c", "2a", "2b"):
        ids = {m["id"] for m in FINGERPRINTS["parts"][part]["mistakes"]}
        required = {"1a": {"1a.swapped_y_terms"}, "1b": {"1b.lambda_sign",
                    "1b.particle2_rod_sign"}, "1c": {"1c.ad_not_transposed"},
                    "2a": {"2a.rocker_potential", "2a.half_inertia", "2a.printed_torque",
                           "2a.velocity_ratio"}, "2b": {"2b.same_sign_pins"}}[part]
        assert required <= ids & named, part


def test_feedback_never_shows_a_reference_expression():
    # a wrong answer's feedback names the mistake; it never prints sympy code of the answer
    for case in CORPUS:
        if case.verdict == "wrong" and case.part in ("1a", "1b", "2a") and case.mistakes:
            text = checks.grade(case.part, answer_of(case)).feedback
            assert "Derivative(" not in text and "sin(" not in text and "**" not in text


# =========================================================================== never raises
class Hostile:
    """An object whose every method fails."""

    def __repr__(self):
        raise RuntimeError("no repr")

    def __eq__(self, other):
        raise RuntimeError("no eq")

    __hash__ = object.__hash__

    def __iter__(self):
        raise RuntimeError("no iter")

    def __len__(self):
        raise RuntimeError("no len")


GARBAGE = [None, "", "x", b"bytes", 0, 1.5, -2, True, float("nan"), [], (), {}, set(),
           [None] * 3, [[], [[]]], {"a": None}, {"a": "x", "b": 1, "b_implies_a": None},
           sp.Symbol("x"), sp.nan, sp.zoo, sp.oo, sp.S.true, sp.Interval(0, 1),
           sp.Matrix([[1, 2], [3, 4]]), sp.zeros(0, 0), sp.ImmutableMatrix([1, 2, 3]),
           sp.Function("f"), sp.Lambda(sp.Symbol("y"), 1), sp.Integral(ex1.x1, t),
           sp.Derivative(ex1.x1, ex1.theta), ex1.x1.diff(t, 2) * sp.Symbol("q"),
           np.array([1.0, 2.0]), np.float64(3.0), object(), Hostile(), [Hostile()] * 3,
           list(range(100)), lambda: 1, sp.Eq(ex1.x1, 1), sp.Ne(ex1.x1, 1)]


def verdicts(printed: str) -> list[str]:
    """check()'s output, one string per verdict (continuation lines are indented)."""
    out = []
    for line in printed.splitlines():
        if line.startswith("  ") and out:
            out[-1] += " " + line.strip()
        else:
            out.append(line)
    return out


@pytest.mark.parametrize("part", [*checks.PARTS, "3z", None, 7])
def test_grade_and_check_never_raise(part, capsys):
    for answer in GARBAGE:
        result = checks.grade(part, answer)
        assert result.verdict in ("wrong", "undecided")
        assert result.points == 0
        assert result.feedback
        checks.check(part, answer)
        out = verdicts(capsys.readouterr().out)
        assert len(out) == 1 and out[0][0] in "✗?", out


def test_check_prints_each_verdict_wrapped_with_mark_points_and_feedback(capsys):
    case = CASES["1a: reference form: three Eq, as derived"]
    checks.check("1a", answer_of(case))
    checks.check("1a", None)
    checks.check("2b", answer_of(CASES["2b: F_A as the force of link 2 on link 1"]))
    printed = capsys.readouterr().out
    assert max(len(line) for line in printed.splitlines()) <= checks.WIDTH
    out = verdicts(printed)
    assert out[0].startswith("✓ 1a — 10/10 points. Correct")
    assert out[1].startswith("✗ 1a — 0/10 points. answer_1a is None")
    assert out[2].startswith("✗ 2b — 17/20 points.")


def test_an_unknown_part_lists_the_parts():
    result = checks.grade("1f", [])
    assert result.verdict == "wrong" and "1a, 1b, 1c, 1d, 1e, 2a, 2b" in result.feedback


def test_an_unreadable_fingerprint_file_is_undecided(tmp_path):
    broken = tmp_path / "fingerprints.json"
    broken.write_text("{not json")
    with pytest.raises(ValueError):
        checks.load_fingerprints(broken)
    result = checks.grade("1a", [], fingerprints={"parts": {}})
    assert result.verdict == "wrong"  # a malformed answer is judged before the data is read
    case = CASES["1a: reference form: three Eq, as derived"]
    result = checks.grade("1a", answer_of(case), fingerprints={"parts": {}})
    assert result.verdict == "undecided" and "internal error" in result.feedback


def test_the_fingerprints_are_read_once_and_shared(tmp_path):
    # one cache per process, per path: every caller in it gets the same dict (a cell that
    # clears it in a student's kernel touches that kernel's copy; the grader judges elsewhere)
    assert checks.load_fingerprints() is checks.load_fingerprints()
    copy = tmp_path / "fingerprints.json"
    copy.write_text(fingerprints.PATH.read_text(encoding="utf-8"), encoding="utf-8")
    assert checks.load_fingerprints(copy) is checks.load_fingerprints(str(copy))
    assert checks.load_fingerprints(copy) is not checks.load_fingerprints()


def test_in_a_graded_kernel_check_only_prints_a_line(monkeypatch, capsys):
    monkeypatch.setenv(checks.QUIET_VARIABLE, "1")
    checks.check("1a", answer_of(CASES["1a: reference form: three Eq, as derived"]))
    assert capsys.readouterr().out == \
        "check('1a'): not run here; the grader checks the answers after the notebook\n"


def test_the_docstring_examples():
    assert doctest.testmod(checks, optionflags=doctest.NORMALIZE_WHITESPACE).failed == 0


# =========================================================================== time limits
def _pathological():
    """Under the size limit, but its unevaluated derivative takes a long time to carry out."""
    product = sp.Mul(*[(ex1.x1 + k * ex1.y1) ** k for k in range(1, 60)])
    return [sp.Derivative(product, (t, 2)) + ex1.x1.diff(t, 2), ex1.y1.diff(t, 2),
            ex1.theta.diff(t, 2)]


def test_a_slow_answer_is_undecided_quickly(monkeypatch):
    monkeypatch.setattr(checks, "TIME_LIMIT", 1.0)
    start = time.monotonic()
    result = checks.grade("1a", _pathological())
    assert time.monotonic() - start < 3.0
    assert result.verdict == "undecided" and "ran out of time" in result.feedback


def test_outside_the_main_thread_grading_still_works():
    results = []
    thread = threading.Thread(target=lambda: results.append(
        checks.grade("1a", answer_of(CASES["1a: reference form: three Eq, as derived"]))))
    thread.start()
    thread.join(60)
    assert results[0].verdict == "correct"


def test_grading_a_whole_submission_is_fast():
    # the grader's budget: 50 submissions in 60 s on two cores, kernels included
    correct = {}
    for case in CORPUS:
        if case.verdict == "correct":
            correct.setdefault(case.part, []).append(case)
    for part, cases in correct.items():
        checks.grade(part, answer_of(cases[0]))  # warm: numpy, lambdify's printers
    fresh = {part: answer_of(cases[-1]) for part, cases in correct.items()}
    start = time.process_time()
    for part, answer in fresh.items():
        assert checks.grade(part, answer).verdict == "correct"
    assert time.process_time() - start < 2.0


# =========================================================================== fingerprints
def test_the_fingerprint_file_holds_no_expressions_and_is_small(root):
    text = (root / "book" / "assignments" / "fingerprints.json").read_text(encoding="utf-8")
    for fragment in ("sin(", "cos(", "tan(", "sqrt(", "exp(", "Derivative", "Symbol",
                     "Function", "Matrix", "Eq(", "**", "Lambda", "srepr"):
        assert fragment not in text, fragment
    assert len(text.encode()) < 300_000


def test_the_fingerprint_file_is_up_to_date(root):
    result = subprocess.run([sys.executable, "-m", "lib.grading.fingerprints", "--check"],
                            cwd=root, capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stdout + result.stderr


def test_the_check_notices_a_changed_number_and_forgives_rounding():
    on_disk = json.loads(fingerprints.PATH.read_text(encoding="utf-8"))
    edited = json.loads(json.dumps(on_disk))
    edited["exercise1"]["reference"]["x1_ddot"][3] *= 1 + 1e-6
    assert fingerprints.differences(edited, on_disk) == \
        ["/exercise1/reference/x1_ddot[3]: " + f"{edited['exercise1']['reference']['x1_ddot'][3]!r}"
         f" != {on_disk['exercise1']['reference']['x1_ddot'][3]!r}"]
    edited["exercise1"]["reference"]["x1_ddot"][3] = on_disk["exercise1"]["reference"][
        "x1_ddot"][3] * (1 + 1e-13)
    del edited["parts"]["2b"]
    assert fingerprints.differences(edited, on_disk) == ["/parts: keys differ"]


def test_exercise1_fingerprints_agree_with_sympy_physics_mechanics():
    P = FINGERPRINTS["exercise1"]["points"]
    R = FINGERPRINTS["exercise1"]["reference"]
    params = {k: P[k] for k in ("m1", "m2", "h", "g")}
    forces = {"f1": (P["f1x"], P["f1y"]), "f2": (P["f2x"], P["f2y"])}
    inputs = ref1.reference_inputs(params, None, forces)
    generalized = ref1.generalized_rhs()(*inputs, P["x1"], P["y1"], P["theta"],
                                        P["x1_dot"], P["y1_dot"], P["theta_dot"])
    for key, value in zip(("x1_ddot", "y1_ddot", "theta_ddot"), generalized, strict=True):
        assert ref1.relative_error(R[key], value) < 1e-9, key
    cartesian = ref1.cartesian_rhs()(*inputs, P["x1"], P["y1"], P["x2"], P["y2"],
                                    P["x1_dot"], P["y1_dot"], P["x2_dot"], P["y2_dot"])
    for key, value in zip(("x1_ddot", "y1_ddot", "x2_ddot", "y2_ddot", "lam"), cartesian,
                          strict=True):
        assert ref1.relative_error(R[key], value) < 1e-9, key


def _e(angle):
    return np.array([np.cos(angle), np.sin(angle)])


def _e_ddot(angle, rate, acceleration):
    """d²/dt² of e(α(t)): α̈ J e(α) − α̇² e(α)."""
    return acceleration * np.array([-np.sin(angle), np.cos(angle)]) - rate**2 * _e(angle)


def _cross(p, f):
    return p[0] * f[1] - p[1] * f[0]


def test_the_points_include_the_special_angles_on_both_branches():
    theta1 = FINGERPRINTS["exercise1"]["points"]["theta"]
    for angle in (0.0, np.pi / 2, -np.pi / 2, np.pi):
        assert np.min(np.abs(theta1 - angle)) < 1e-11, angle
    P = FINGERPRINTS["exercise2"]["points"]
    branches = np.array(P["branch"])
    for angle in (0.0, np.pi / 2, -np.pi / 2, np.pi):
        for branch in ("open", "crossed"):
            assert np.min(np.abs(P["theta"] - angle)[branches == branch]) < 1e-11, (angle, branch)
    # where the closure's coefficients vanish: A2 = 2h(a − g cos θ), A1 = 2b(a cos θ − g)
    for A in (P["a"] - P["g"] * np.cos(P["theta"]), P["a"] * np.cos(P["theta"]) - P["g"]):
        for branch in ("open", "crossed"):
            assert np.min(np.abs(A)[branches == branch]) < 1e-10, branch
    assert 15 <= np.sum(branches == "open") and 15 <= np.sum(branches == "crossed")


def test_exercise2_points_close_the_loop_away_from_dead_points():
    P = FINGERPRINTS["exercise2"]["points"]
    th, ph, ps = P["theta"], P["phi"], P["psi"]
    for derivative in (0, 1, 2):  # the loop, its velocity and its acceleration vanish
        rate = {0: lambda a, r, s: _e(a), 1: lambda a, r, s: r * np.array([-np.sin(a),
                                                                            np.cos(a)]),
                2: _e_ddot}[derivative]
        loop = (P["a"] * rate(th, P["theta_dot"], P["theta_ddot"])
                + P["h"] * rate(th + ph, P["theta_dot"] + P["phi_dot"],
                                P["theta_ddot"] + P["phi_ddot"])
                - P["b"] * rate(ps, P["psi_dot"], P["psi_ddot"]))
        if derivative == 0:
            loop = loop - np.array([P["g"], 0 * P["g"]])
        assert np.max(np.abs(loop)) < 1e-9, derivative
    assert np.min(np.abs(np.sin(th + ph - ps))) > 0.29
    assert np.min(np.abs(P["theta_dot"])) >= 0.5


def _model_inertias(P, model):
    if model == "rigid":
        return {k: P[k] for k in ("I1", "I2", "I3")}
    if model == "point_mass":
        return {k: 0 * P[k] for k in ("I1", "I2", "I3")}
    return {"I1": P["m1"] * P["a"] ** 2 / 12, "I2": P["m2"] * P["h"] ** 2 / 12,
            "I3": P["m3"] * P["b"] ** 2 / 12}


@pytest.mark.parametrize("model", ["rigid", "point_mass", "uniform_rod"])
def test_exercise2_fingerprints_satisfy_each_link_s_newton_euler(model):
    """Independent of lib: m c̈ = Σ F + weight and I ω̇ = Σ (p − c) × F (+ τ) per link, with
    the stored angles, rates and pin forces (F_O on 1, −F_A on 1, F_A on 2, −F_B on 2, F_B and
    F_C on 3), in each inertia model (uniform rods: I_i = m_i L_i²/12)."""
    P = FINGERPRINTS["exercise2"]["points"]
    R = FINGERPRINTS["exercise2"]["reference"][model]
    inertia = _model_inertias(P, model)
    th, ph, ps = P["theta"], P["theta"] + P["phi"], P["psi"]
    w = (P["theta_dot"], P["theta_dot"] + P["phi_dot"], P["psi_dot"])
    al = (P["theta_ddot"], P["theta_ddot"] + P["phi_ddot"], P["psi_ddot"])
    F = {k: np.array([R[f"F_{k}x"], R[f"F_{k}y"]]) for k in "OABC"}
    A, C = P["a"] * _e(th), np.array([P["g"], 0 * P["g"]])
    B = A + P["h"] * _e(ph)
    centres = (A / 2, A + P["h"] / 2 * _e(ph), C + P["b"] / 2 * _e(ps))
    accelerations = (P["a"] / 2 * _e_ddot(th, w[0], al[0]),
                     P["a"] * _e_ddot(th, w[0], al[0]) + P["h"] / 2 * _e_ddot(ph, w[1], al[1]),
                     P["b"] / 2 * _e_ddot(ps, w[2], al[2]))
    loads = ([(np.zeros_like(A), F["O"]), (A, -F["A"])], [(A, F["A"]), (B, -F["B"])],
             [(B, F["B"]), (C, F["C"])])
    for i, (m, I) in enumerate(zip(("m1", "m2", "m3"), ("I1", "I2", "I3"), strict=True)):
        weight = np.array([0 * P["G"], -P[m] * P["G"]])
        force = sum(f for _, f in loads[i]) + weight
        assert np.allclose(P[m] * accelerations[i], force, rtol=1e-9, atol=1e-8), (model, i)
        moment = sum(_cross(p - centres[i], f) for p, f in loads[i]) + (R["tau"] if i == 0
                                                                        else 0)
        assert np.allclose(inertia[I] * al[i], moment, rtol=1e-9, atol=1e-8), (model, i)


def test_exercise2_torque_agrees_with_the_other_two_methods():
    P = FINGERPRINTS["exercise2"]["points"]
    R = FINGERPRINTS["exercise2"]["reference"]["rigid"]
    for i in (0, 11, 23):
        lb = fourbar.FourBar(*(float(P[k][i]) for k in ("a", "h", "b", "g", "m1", "m2", "m3",
                                                          "I1", "I2", "I3", "G")))
        for method in ("euler_lagrange", "constrained_lagrange"):
            r = fourbar.inverse_dynamics(lb, P["theta"][i], P["theta_dot"][i],
                                         P["theta_ddot"][i], P["branch"][i], method=method)
            assert math.isclose(r["tau"], R["tau"][i], rel_tol=1e-9, abs_tol=1e-9)


def test_every_mistake_fingerprint_differs_from_the_reference():
    # decisive: some quantity of each mistake is off at nearly every point, far beyond the
    # tolerance of the comparison
    for part in ("1a", "1b", "1c", "2a", "2b"):
        for mistake in FINGERPRINTS["parts"][part]["mistakes"]:
            values = mistake["values"]
            models = ("rigid", "point_mass", "uniform_rod")
            groups = [values] if part[0] == "1" else [values[m] for m in models]
            for group, model in zip(groups, models, strict=False):
                reference = FINGERPRINTS["exercise1"]["reference"] if part[0] == "1" else \
                    FINGERPRINTS["exercise2"]["reference"][model]
                share = max(1 - evaluation.agreement(v, reference[k], 1e-4)[0].mean()
                            for k, v in group.items())
                assert share >= 0.9, (part, mistake["id"], model, share)
            assert mistake["name"] and len(mistake["hint"]) > 40


def test_mistake_ids_are_stable_and_unique():
    ids = [m["id"] for part in ("1a", "1b", "1c", "2a", "2b")
           for m in FINGERPRINTS["parts"][part]["mistakes"]]
    assert len(ids) == len(set(ids))
    assert all(i.split(".")[0] in checks.PARTS for i in ids)


# =========================================================================== points and verdict
def test_points_and_verdict_always_agree():
    for case in CORPUS:
        if case.part in ("2b", "1d", "1e"):
            result = checks.grade(case.part, answer_of(case))
            if result.verdict == "correct":
                assert result.points == result.max_points, case.name
            elif result.verdict == "wrong":
                assert result.points < result.max_points, case.name
