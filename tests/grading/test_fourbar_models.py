"""lib/grading/fourbar_models.py: what an exercise 2 answer's agreement with the fingerprints
means — which inertia model it is judged in, which assembly branch it is right for, and what
the feedback says about it."""

import numpy as np
import pytest

from lib.grading import fourbar_models as fm

BRANCHES = ["open", "open", "open", "crossed", "crossed"]


@pytest.mark.parametrize("used, models", [
    ({"tau", "m1", "a"}, ("point_mass", "uniform_rod")),
    ({"tau", "I1"}, ("rigid",)),
    ({"I3"}, ("rigid",)),
    (set(), ("point_mass", "uniform_rod")),
])
def test_an_answer_with_any_inertia_is_judged_rigid_and_one_without_in_both_models(used, models):
    assert fm.candidate_models(used) == models
    assert set(models) <= set(fm.MODELS)


@pytest.mark.parametrize("ok, fit", [
    ([1, 1, 1, 1, 1], "both"),
    ([1, 1, 1, 0, 0], "open"),          # the stated branch: full credit
    ([1, 1, 1, 1, 0], "open"),
    ([0, 0, 0, 1, 1], "crossed"),       # the other branch only
    ([1, 1, 0, 1, 1], "crossed"),       # right on every crossed point only
    ([1, 0, 1, 1, 0], None),            # wrong at a point of each branch
    ([0, 0, 0, 0, 0], None),
])
def test_branch_fit_reads_the_agreement_per_branch(ok, fit):
    assert fm.branch_fit(np.array(ok, dtype=bool), BRANCHES) == fit


def test_one_branch_is_not_a_fit_when_the_points_hold_only_that_branch():
    assert fm.branch_fit(np.array([True, False]), ["open", "open"]) is None
    assert fm.branch_fit(np.array([True, True]), ["crossed", "crossed"]) == "both"


def test_the_stated_branch_is_the_open_one_and_the_sentences_count_the_points():
    assert (fm.STATED_BRANCH, fm.OTHER_BRANCH) == ("open", "crossed")
    right = fm.branch_sentence("τ is", np.array([1, 1, 1, 0, 1], dtype=bool), BRANCHES)
    assert "all 3 of its test points" in right and "at 1 of the 2 crossed" in right
    assert right.endswith("full points.")
    wrong = fm.other_branch_sentence("τ is", BRANCHES)
    assert wrong.startswith("✗") and "all 2 of its points" in wrong and "arccos" in wrong
