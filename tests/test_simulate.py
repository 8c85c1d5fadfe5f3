"""lib.simulate.rk4: fourth-order convergence on an oscillator with a known solution."""

import numpy as np
import pytest

from lib.simulate import rk4


def oscillator(t, y):
    return np.array([y[1], -4.0 * y[0]])  # x'' = -4 x: x = cos 2t


def test_lands_on_the_end_time_with_a_short_last_step():
    times, ys = rk4(oscillator, [1.0, 0.0], t_end=1.05, dt=0.1)
    assert times[-1] == pytest.approx(1.05, abs=1e-15)
    assert np.allclose(np.diff(times)[:-1], 0.1)
    assert ys.shape == (len(times), 2)


def test_global_error_shrinks_like_dt_to_the_fourth():
    errors = []
    for dt in (0.02, 0.01):
        _, ys = rk4(oscillator, [1.0, 0.0], t_end=2.0, dt=dt)
        errors.append(abs(ys[-1, 0] - np.cos(4.0)))
    order = np.log2(errors[0] / errors[1])
    assert 3.8 < order < 4.2


@pytest.mark.parametrize(("kw", "message"), [
    ({"t_end": 1.0, "dt": 0.0}, "dt must be finite and > 0"),
    ({"t_end": -1.0, "dt": 0.1}, "t_end must be finite and > t0"),
])
def test_bad_steps_are_refused(kw, message):
    with pytest.raises(ValueError, match=message):
        rk4(oscillator, [1.0, 0.0], **kw)


def test_time_dependent_right_side_converges_at_fourth_order():
    errors = []
    for dt in (0.04, 0.02):
        _, ys = rk4(lambda t, y: np.cos(t) * y, [1.0], t_end=3.0, dt=dt)
        errors.append(abs(ys[-1, 0] - np.exp(np.sin(3.0))))
    assert 3.8 < np.log2(errors[0] / errors[1]) < 4.2
