"""lib.fourbar.linkage: the FourBar's validation (Grashof's classes and assembly ranges are
tested in tests/fourbar/test_rotatability.py)."""

import doctest

import pytest

from lib import fourbar as fb
from lib.fourbar import linkage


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


def test_docstring_examples():
    result = doctest.testmod(linkage, optionflags=doctest.NORMALIZE_WHITESPACE)
    assert result.failed == 0 and result.attempted > 0
