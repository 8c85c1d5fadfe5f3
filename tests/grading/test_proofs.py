"""The proofs of 1d and 1e (lib.grading.proofs): identities between the student's own equations,
checked at random points of every variable, confirmed exactly, and credited only when the
equations they combine are right. The corpus (test_checks) grades whole proofs; these tests
look at the steps."""

import time

import numpy as np
import pytest
import sympy as sp

from lib.grading import checks, proofs
from lib.grading.answers import EX1
from lib.grading.feedback import Wrong
from lib.grading.timelimit import TimeLimit, time_limit
from tests.grading.corpus.answers import answer_of

FINGERPRINTS = checks.load_fingerprints()



def test_the_identity_confirmation_is_exact():
    th = EX1.symbol["theta"]
    assert proofs._vanishes(sp.sin(th) ** 2 + sp.cos(th) ** 2 - 1)
    assert proofs._vanishes(sp.sin(2 * th) - 2 * sp.sin(th) * sp.cos(th))
    assert proofs._vanishes(sp.tan(th) * sp.cos(th) - sp.sin(th))
    assert not proofs._vanishes(sp.sin(th) ** 2 - 1)
    assert not proofs._vanishes(sp.sin(th) - th)  # θ itself: not a trigonometric polynomial


def test_the_identity_points_put_particle_2_on_the_coordinate_map():
    P = proofs._identity_points(7, 30)
    assert P is proofs._identity_points(7, 30)  # cached: the same points for every answer
    h, th = P["h"], P["theta"]
    assert np.allclose(P["x2"], P["x1"] + h * np.cos(th))
    assert np.allclose(P["y2"], P["y1"] + h * np.sin(th))
    assert np.allclose(P["y2_dot"], P["y1_dot"] + h * np.cos(th) * P["theta_dot"])
    assert len(set(P["x1_ddot"])) == 30  # accelerations free of the state


def test_an_identity_holds_relative_to_the_size_of_its_terms():
    terms = np.ones((2, 3, 4)) * 1e6
    rhs = terms.sum(axis=1)
    assert proofs._identity(terms, rhs * (1 + 1e-12), 1e-9) == (True, "")
    rhs[1, 2] += 1.0
    assert proofs._identity(terms, rhs, 1e-9) == (False, "row 2 fails at 1 of 4 test points")


def test_a_slow_confirmation_proves_nothing_but_the_whole_check_s_time_limit_still_holds():
    start = time.monotonic()
    assert proofs._confirm(lambda: time.sleep(5) or True) is False  # its own time ran out
    assert time.monotonic() - start < proofs.CONFIRM_TIME + 1.0
    assert proofs._confirm(lambda: 1 / 0) is False
    assert proofs._confirm(lambda: True) is True
    with pytest.raises(TimeLimit):
        with time_limit(0.1):  # the check's own limit, shorter than the confirmation's
            proofs._confirm(lambda: time.sleep(5) or True)


def test_a_correct_proof_is_confirmed_symbolically_in_both_directions():
    result = proofs.grade_1d(answer_of("1d: both directions, T and (λ*, C)"), FINGERPRINTS)
    assert (result.verdict, result.points, result.max_points) == ("correct", 15.0, 15)
    assert result.feedback.count("holds (confirmed symbolically), 7.5 points") == 2
    result = proofs.grade_1e(answer_of("1e: both directions, M and W"), FINGERPRINTS)
    assert (result.verdict, result.points) == ("correct", 15.0)


def test_a_direction_is_credited_only_when_the_equations_it_combines_are_right():
    result = proofs.grade_1d(
        answer_of("1d: identities hold, but (a) and (b) both without gravity"), FINGERPRINTS)
    assert result.points == 0 and "the identity holds" in result.feedback
    assert "Fix 1a first" in result.feedback


def test_a_proof_that_is_not_a_dict_or_misses_a_key_is_refused_or_not_credited():
    with pytest.raises(Wrong, match="expected a dict with the keys 'a', 'b', 'b_implies_a'"):
        proofs.grade_1d([1, 2], FINGERPRINTS)
    result = proofs.grade_1e({"a": None}, FINGERPRINTS)
    assert (result.verdict, result.points) == ("wrong", 0.0)
    assert "cannot be checked — answer_1e['a'] is None" in result.feedback
