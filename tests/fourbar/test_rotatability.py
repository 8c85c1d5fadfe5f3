"""lib.fourbar.rotatability: Grashof's classes and the crank's assembly ranges, evaluated from the
sympy formulas, are exactly those of the classification written out plainly below (sorting,
comparisons, math.acos) — at 6000 linkages of every kind, bit for bit — and the range ends are
where |AC| = h ± b (the assembly condition of lib.fourbar.closure)."""

import doctest
import math
from collections import Counter

import numpy as np
import pytest

from lib import fourbar as fb
from lib.fourbar import numeric, rotatability
from tests.fourbar.reference import CASES, grashof_linkages

N = 6000


def plain_grashof(a, h, b, g):
    """(label, θ intervals, Grashof?, shortest link, s + l, p + q), as a textbook says it."""
    lengths = {"crank": a, "coupler": h, "rocker": b, "ground": g}
    ordered = sorted(lengths.values())
    s_plus_l, p_plus_q = ordered[0] + ordered[3], ordered[1] + ordered[2]
    shortest = min(lengths, key=lengths.get)  # the first of equal lengths
    change_point = abs(s_plus_l - p_plus_q) <= 1e-12 * (s_plus_l + p_plus_q)
    if change_point:
        label = "change-point"
    elif s_plus_l > p_plus_q:
        label = "non-Grashof (triple rocker)"
    else:
        label = {"crank": "crank-rocker", "ground": "double-crank", "coupler": "double-rocker",
                 "rocker": "rocker-crank"}[shortest]
    # it closes where |h − b| ≤ |AC| ≤ h + b, |AC|² = a² + g² − 2ag cos θ: c_lo ≤ cos θ ≤ c_hi
    c_lo = (a**2 + g**2 - (h + b) ** 2) / (2 * a * g)
    c_hi = (a**2 + g**2 - (h - b) ** 2) / (2 * a * g)
    reaches_pi, reaches_zero = c_lo <= -1 + 1e-12, c_hi >= 1 - 1e-12
    theta_1 = math.acos(min(max(c_hi, -1.0), 1.0))
    theta_2 = math.acos(min(max(c_lo, -1.0), 1.0))
    if reaches_pi and reaches_zero:
        ranges = ((-math.pi, math.pi),)
    elif reaches_pi:
        ranges = ((theta_1, 2 * math.pi - theta_1),)
    elif reaches_zero:
        ranges = ((-theta_2, theta_2),)
    else:
        ranges = ((-theta_2, -theta_1), (theta_1, theta_2))
    return label, ranges, change_point or s_plus_l < p_plus_q, shortest, s_plus_l, p_plus_q


def _kinds(lb, plain):
    """What a case exercises, for the coverage check."""
    label, ranges, _, shortest, s_plus_l, p_plus_q = plain
    kinds = {label, f"shortest {shortest}", f"{len(ranges)} interval(s)"}
    if s_plus_l == p_plus_q:
        kinds.add("exact change point")
    elif label == "change-point":
        kinds.add("change point by the tolerance")
    if ranges == ((-math.pi, math.pi),):
        kinds.add("full revolution")
    elif len(ranges) == 1:
        kinds.add("through π" if ranges[0][1] > math.pi else "through 0")
    a, h, b, g = lb.values[:4]
    for d in (h + b, h - b):
        c = (a**2 + g**2 - d**2) / (2 * a * g)
        if c in (-1.0, 1.0):
            kinds.add("cosine exactly ±1")
        elif 1 - 1e-12 <= abs(c) < 1:
            kinds.add("cosine within the slack of ±1")
    return kinds


def test_the_formulas_are_the_plain_classification_bit_for_bit_at_6000_linkages():
    seen, differ = Counter(), []
    for lb in grashof_linkages(N, np.random.default_rng(20261218)):
        r = fb.grashof(lb)
        plain = plain_grashof(*lb.values[:4])
        got = (r.label, r.theta_range, r.grashof, r.shortest, r.s_plus_l, r.p_plus_q)
        if got != plain:
            differ.append((lb.values[:4], got, plain))
        seen.update(_kinds(lb, plain))
    assert not differ, differ[:3]
    expected = {*rotatability.GRASHOF_LABELS, *(f"shortest {link}" for link in rotatability.LINKS),
                "1 interval(s)", "2 interval(s)", "exact change point",
                "change point by the tolerance", "full revolution", "through π", "through 0",
                "cosine exactly ±1", "cosine within the slack of ±1"}
    assert {k: seen[k] for k in expected if seen[k] < 20} == {}, seen


def test_grashof_labels_of_known_linkages():
    cases = [((1.0, 3.0, 2.5, 3.0), "crank-rocker", True),
             ((2.0, 2.5, 3.0, 1.0), "double-crank", True),
             ((2.5, 1.0, 3.0, 2.8), "double-rocker", False),
             ((2.0, 3.0, 1.0, 2.5), "rocker-crank", False),
             ((1.0, 2.0, 2.0, 1.0), "change-point", True),
             ((2.0, 2.0, 2.0, 3.5), "non-Grashof (triple rocker)", False)]
    for lengths, label, full in cases:
        result = fb.grashof(fb.FourBar(*lengths, 1, 1, 1))
        assert result.label == label, (lengths, result)
        assert result.full_revolution == full, (lengths, result)


def test_assembly_range_ends_are_where_AC_is_h_plus_or_minus_b():
    for lb, _ in CASES[:60]:
        result = fb.grashof(lb)
        if result.full_revolution:
            continue
        for lo, hi in result.theta_range:
            for end in (lo, hi):
                d = math.hypot(lb.g - lb.a * math.cos(end), lb.a * math.sin(end))
                assert min(abs(d - (lb.h + lb.b)), abs(d - abs(lb.h - lb.b))) < 1e-9
                fb.closure(lb, end)  # assembles at its own ends
            outside = (lo - 1e-3, hi + 1e-3)
            if not result.contains(outside[0]):
                with pytest.raises(ValueError, match="cannot close"):
                    fb.closure(lb, outside[0])
            if not result.contains(outside[1]):
                with pytest.raises(ValueError, match="cannot close"):
                    fb.closure(lb, outside[1])


def test_the_codes_name_the_labels_and_links_once():
    labels, links = rotatability.GRASHOF_LABELS, rotatability.LINKS
    assert len(set(labels)) == 6 and links == ("crank", "coupler", "rocker", "ground")
    assert labels[rotatability.CHANGE_POINT] == "change-point"
    assert labels[rotatability.NON_GRASHOF].startswith("non-Grashof")
    shortest_gives = {"crank": "crank-rocker", "coupler": "double-rocker",
                      "rocker": "rocker-crank", "ground": "double-crank"}
    assert [labels[k] for k in range(4)] == [shortest_gives[link] for link in links]


def test_the_formulas_are_registered_and_lambdified_once():
    names = ("grashof_sums", "dead_point_cosine", "limit_position_cosine", "grashof_class",
             "crank_range")
    assert set(names) <= set(numeric.formulas())
    for name in names:
        assert numeric.evaluator(name) is numeric.evaluator(name)
        assert numeric.formula(name).modules == "math"
    assert fb.grashof is rotatability.grashof and fb.GrashofResult is rotatability.GrashofResult
    with pytest.raises(TypeError, match="expected a FourBar"):
        fb.grashof((1.0, 3.0, 2.5, 3.0))


def test_docstring_examples():
    result = doctest.testmod(rotatability, optionflags=doctest.NORMALIZE_WHITESPACE)
    assert result.failed == 0 and result.attempted > 0


RUNNING = fb.FourBar(1.0, 3.0, 2.5, 3.0, 1.0, 2.0, 1.5)


def _crank_rockers():
    return [RUNNING] + [lb for lb, _ in CASES if fb.grashof(lb).label == "crank-rocker"]


def test_limit_positions_have_crank_and_coupler_in_line_and_the_rocker_at_rest():
    linkages = _crank_rockers()
    assert len(linkages) > 10
    for lb in linkages:
        for branch in fb.BRANCHES:
            found = fb.limit_positions(lb, branch)
            assert set(found) == {"extended", "folded"}
            for kind, p in found.items():
                crank = lb.a * np.array([math.cos(p.theta), math.sin(p.theta)])
                coupler = lb.h * np.array([math.cos(p.theta + p.phi), math.sin(p.theta + p.phi)])
                assert abs(crank[0] * coupler[1] - crank[1] * coupler[0]) < 1e-10  # in line
                reach = np.hypot(*(crank + coupler))
                expected = lb.h + lb.a if kind == "extended" else abs(lb.h - lb.a)
                assert reach == pytest.approx(expected, abs=1e-10)
                assert (crank @ coupler > 0) == (kind == "extended")
                # the rocker stands still there: ψ̇ = ψ' θ̇ from lib's velocity ratios
                r = fb.inverse_dynamics(lb, p.theta, 1.0, 0.0, branch)
                assert abs(r["psi_dot"]) < 1e-10
                assert r["psi"] == pytest.approx(p.psi, abs=1e-12)


def test_limit_positions_are_the_rockers_extreme_angles():
    fine = np.linspace(-np.pi, np.pi, 400_001)
    for lb in _crank_rockers()[:8]:
        for branch in fb.BRANCHES:
            _, psi = fb.closure(lb, fine, branch)
            psi = np.unwrap(psi)
            found = fb.limit_positions(lb, branch)
            ends = sorted(np.angle(np.exp(1j * np.array([psi.min(), psi.max()]))))
            ours = sorted(p.psi for p in found.values())
            np.testing.assert_allclose(ours, ends, atol=1e-8)


def test_the_running_examples_limit_positions():
    found = fb.limit_positions(RUNNING)
    assert found["extended"].theta == pytest.approx(math.acos(0.78125), abs=1e-12)
    assert found["folded"].theta == pytest.approx(-math.acos(-0.5625), abs=1e-12)
    with pytest.raises(ValueError, match="unknown branch 'upside'"):
        fb.limit_positions(RUNNING, "upside")


def test_dead_points_have_coupler_and_rocker_in_line():
    with_dead_points = 0
    for lb in [lb for lb, _ in CASES] + [fb.FourBar(2.0, 2.0, 2.0, 3.5, 1, 1, 1)]:
        points = fb.dead_points(lb)
        label = fb.grashof(lb).label
        if label in ("crank-rocker", "double-crank"):
            assert points == (), (label, points)
            continue
        for theta in points:
            d = math.hypot(lb.g - lb.a * math.cos(theta), lb.a * math.sin(theta))
            assert min(abs(d - (lb.h + lb.b)), abs(d - abs(lb.h - lb.b))) < 1e-9  # |AC|
            phi, psi = fb.closure(lb, theta)
            assert abs(math.sin(theta + phi - psi)) < 1e-6
            with pytest.raises(ValueError, match="dead point"):
                fb.inverse_dynamics(lb, theta, 1.0, 0.0)
            with_dead_points += 1
        assert all(fb.grashof(lb).contains(points)) if points else True
    assert with_dead_points > 20
