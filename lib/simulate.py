"""Time integration for the book's simulations: a fixed-step classical Runge–Kutta method.

Fixed steps keep the three formulations of exercise 1 on exactly the same time grid, so their
trajectories can be compared sample by sample, and make the error behaviour easy to explain
(global error O(dt⁴)). For stiff or event-driven problems use scipy's ``solve_ivp`` instead.

>>> import numpy as np
>>> times, ys = rk4(lambda t, y: -y, np.array([1.0]), t_end=1.0, dt=0.01)
>>> bool(abs(ys[-1, 0] - np.exp(-1.0)) < 1e-9)
True
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

__all__ = ["rk4"]


def rk4(
    rhs: Callable[[float, np.ndarray], np.ndarray],
    y0,
    *,
    t_end: float,
    dt: float,
    t0: float = 0.0,
) -> tuple[np.ndarray, np.ndarray]:
    """Integrate ẏ = rhs(t, y) from y(t0) = y0 to t_end with the classical 4th-order
    Runge–Kutta method and a fixed step dt (the last step is shortened to land on t_end).

    Returns ``(times, ys)`` with ``ys[k]`` the state at ``times[k]``; y may have any shape.
    """
    if not (np.isfinite(dt) and dt > 0):
        raise ValueError(f"dt must be finite and > 0, got {dt}")
    if not (np.isfinite(t_end) and t_end > t0):
        raise ValueError(f"t_end must be finite and > t0 = {t0}, got {t_end}")
    steps = int(np.ceil((t_end - t0) / dt - 1e-12))
    times = np.minimum(t0 + dt * np.arange(steps + 1), t_end)
    y = np.array(y0, dtype=float)
    ys = np.empty((steps + 1, *y.shape))
    ys[0] = y
    for k in range(steps):
        t, h = times[k], times[k + 1] - times[k]
        k1 = rhs(t, y)
        k2 = rhs(t + h / 2, y + h / 2 * k1)
        k3 = rhs(t + h / 2, y + h / 2 * k2)
        k4 = rhs(t + h, y + h * k3)
        y = y + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        ys[k + 1] = y
    return times, ys
