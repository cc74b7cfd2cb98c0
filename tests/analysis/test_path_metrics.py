"""Path metrics used by the vector_potential claims, against closed forms."""

import numpy as np
import pytest

from pfnav.analysis.metrics import active_time, heading_variation, sign_changes


def test_heading_variation_of_a_circle_straight_line_and_rest():
    t = np.linspace(0.0, 10.0, 2001)
    circle = np.stack([np.cos(2 * np.pi * t / 10), np.sin(2 * np.pi * t / 10)], axis=1)
    assert heading_variation(t, circle) == pytest.approx(2 * np.pi, rel=1e-3)
    line = np.stack([t**2, 0.5 * t**2], axis=1)  # accelerating along a straight line: no turning
    assert heading_variation(t, line) == pytest.approx(0.0, abs=1e-9)
    assert heading_variation(t, np.zeros((len(t), 2))) == 0.0
    assert heading_variation(t, t[:, None]) is None  # not planar


def test_a_zigzag_turns_twice_its_angle_per_wiggle():
    t = np.linspace(0.0, 4.0, 4001)
    y = 0.05 * np.sin(2 * np.pi * t)  # 4 periods: the heading swings +-atan(0.1 pi) eight times
    swing = np.arctan(0.05 * 2 * np.pi)
    assert heading_variation(t, np.stack([t, y], axis=1)) == pytest.approx(16 * swing, rel=0.01)


def test_sign_changes_and_active_time():
    t = np.linspace(0.0, 10.0, 1001)
    assert sign_changes(t, np.cos(np.pi * t), 1e-3) == 9  # the rate -pi sin(pi t) changes sign at t = 1..9
    assert sign_changes(t, 1e-6 * np.cos(np.pi * t), 1e-3) == 0  # below the deadband
    control = np.where((t >= 2.0) & (t < 5.0), 1.0, 0.0)[:, None]
    assert active_time(t, control) == pytest.approx(3.0, abs=0.011)
