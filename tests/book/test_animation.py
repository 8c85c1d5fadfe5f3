"""The static animation: every frame embedded, the page budget kept, no stray figure, no
network link."""

import re

import matplotlib.pyplot as plt
import pytest

from lib import fourbar
from lib.book import animation

CRANK_ROCKER = fourbar.FourBar(1.0, 3.0, 2.5, 3.0, 1.0, 2.0, 1.5)


def test_one_revolution_with_every_frame_embedded_and_no_figure_left():
    html = animation.fourbar_revolution(CRANK_ROCKER, frames=24)
    assert len(re.findall(r"frames\[\d+\] = ", html)) == 24
    assert len(html) < animation.PAGE_BUDGET_BYTES
    assert "https://" not in html and "font-awesome" not in html
    assert plt.get_fignums() == []


def test_too_many_frames_for_the_budget_is_an_error_not_a_silent_drop(monkeypatch):
    monkeypatch.setattr(animation, "PAGE_BUDGET_BYTES", 200_000)
    with pytest.raises(ValueError, match="does not fit the page budget"):
        animation.fourbar_revolution(CRANK_ROCKER, frames=30)
    assert plt.get_fignums() == []


def test_bad_arguments_and_linkages_that_cannot_turn_are_refused():
    with pytest.raises(ValueError, match="omega must be finite and > 0"):
        animation.fourbar_revolution(CRANK_ROCKER, omega=0.0)
    with pytest.raises(ValueError, match="frames must be an integer"):
        animation.fourbar_revolution(CRANK_ROCKER, frames=1)
    rocker = fourbar.FourBar(2.5, 1.2, 2.0, 1.0, 1.0, 1.0, 1.0)  # cannot turn a revolution
    with pytest.raises(ValueError):
        animation.fourbar_revolution(rocker, frames=8)
