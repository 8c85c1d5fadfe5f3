"""lib.fourbar.linkage: the FourBar's validation and Grashof's classes and assembly ranges,
against the assembly condition |h − b| ≤ |AC| ≤ h + b written out (tests/fourbar/reference.py).
"""

import doctest
import math

import pytest

from lib import fourbar as fb
from lib.fourbar import linkage
from tests.fourbar.reference import CASES


def test_bad_parameters_name_the_parameter_and_value():
    good = dict(a=1.0, h=3.0, b=2.5, g=3.0, m1=1.0, m2=2.0, m3=1.5)
    for name in ("a", "h", "b", "g", "m1", "m2", "m3"):
        for value in (0.0, -1.0, float("nan"), float("inf")):
            with pytest.raises(ValueError, match=rf"^{name} .*must be a finite number > 0, got"):
                fb.FourBar(**{**good, name: value})
    for name in ("I1", "I2", "I3"):
        for value in (-0.1, float("nan"), float("inf")):
            with pytest.raises(ValueError, match=rf"^{name} must be a finite number >= 0"):
                fb.FourBar(**{**good, name: value})
        fb.FourBar(**{**good, name: 0.0})
    with pytest.raises(ValueError, match=r"G .*finite"):
        fb.FourBar(**good, G=float("nan"))
    with pytest.raises(ValueError, match=r"a .*got 'x'"):
        fb.FourBar(**{**good, "a": "x"})
    with pytest.raises(ValueError, match="cannot be assembled at any crank angle"):
        fb.FourBar(1.0, 1.0, 1.0, 5.0, 1, 1, 1)


def test_frozen_and_uniform_rods():
    lb = fb.FourBar.uniform_rods(1.2, 3.0, 2.4, 3.0, 1.0, 2.0, 1.5)
    assert (lb.I1, lb.I2, lb.I3) == pytest.approx((1.2**2 / 12, 2 * 9 / 12, 1.5 * 2.4**2 / 12))
    with pytest.raises(AttributeError):
        lb.a = 2.0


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


def test_docstring_examples():
    result = doctest.testmod(linkage, optionflags=doctest.NORMALIZE_WHITESPACE)
    assert result.failed == 0 and result.attempted > 0
