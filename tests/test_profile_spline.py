"""The core's profile spline (ride_core::profile_spline, the road of docs/model.md section 7)
against scipy's CubicSpline with clamped ends, a second implementation; and a run that does
not import scipy.interpolate (the first-run cost of issue 21)."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest
from scipy.interpolate import CubicSpline

from tractor_ride import _core


def _profile(n, seed):
    rng = np.random.default_rng(seed)
    x = np.cumsum(rng.uniform(0.02, 0.3, n))
    return x, rng.normal(0.0, 0.01, n)


@pytest.mark.parametrize("n", [2, 3, 4, 17, 2000])
def test_the_spline_is_scipys_clamped_spline(n):
    x, z = _profile(n, n)
    ref = CubicSpline(x, z, bc_type="clamped")
    s = np.linspace(x[0], x[-1], 5001)
    scale = np.max(np.abs(z))
    np.testing.assert_allclose(_core.profile_spline(x, z, s), ref(s), rtol=0, atol=1e-12 * scale)
    # the antiderivative from x[0]
    anti = ref.antiderivative()
    want = anti(s) - anti(x[0])
    got = _core.profile_spline(x, z, s, True)
    np.testing.assert_allclose(got, want, rtol=0, atol=1e-12 * scale * (x[-1] - x[0]))
    # through the points, zero slope at both ends
    np.testing.assert_allclose(_core.profile_spline(x, z, x), z, rtol=0, atol=1e-13 * scale)
    h = 1e-6 * np.min(np.diff(x))
    ends = _core.profile_spline(x, z, np.array([x[0], x[0] + h, x[-1] - h, x[-1]]))
    assert abs(ends[1] - ends[0]) / h < 1e-5 * scale / np.min(np.diff(x))
    assert abs(ends[3] - ends[2]) / h < 1e-5 * scale / np.min(np.diff(x))


def test_beyond_the_ends_the_profile_is_flat():
    x, z = _profile(50, 1)
    out = _core.profile_spline(x, z, np.array([x[0] - 5.0, x[-1] + 5.0]))
    np.testing.assert_array_equal(out, [z[0], z[-1]])
    total = _core.profile_spline(x, z, np.array([x[-1]]), True)[0]
    # the integral is clamped to [x[0], x[-1]] (the caller adds the flat road's part,
    # road/wheels.py _road_function)
    ints = _core.profile_spline(x, z, np.array([x[0] - 5.0, x[-1] + 5.0]), True)
    np.testing.assert_array_equal(ints, [0.0, total])


@pytest.mark.parametrize("x,z", [([0.0], [0.0]), ([0.0, 1.0], [0.0]), ([0.0, 0.0, 1.0], [0.0, 1.0, 2.0]),
                                 ([1.0, 0.5], [0.0, 1.0])])
def test_bad_points_are_refused(x, z):
    with pytest.raises(ValueError, match="strictly increasing"):
        _core.profile_spline(np.array(x), np.array(z), np.array([0.5]))


def test_a_run_does_not_import_scipy_interpolate():
    """The first run of a process once paid about 1 s for scipy.interpolate (its CubicSpline);
    the road spline is in the core now, so a planar and a spatial run import none of it."""
    code = ("import sys, tractor_ride as tr\n"
            "tr.simulate(None, 'synthetic-100m', 2.0, duration=3.0)\n"
            "tr.simulate(None, tr.road.iso8608_two_track('C', length=30.0), 2.0, model='spatial', duration=3.0)\n"
            "print(sorted(m for m in sys.modules if m.startswith('scipy.interpolate')))\n")
    out = subprocess.run([sys.executable, "-W", "ignore", "-c", code], capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "[]", out.stdout
