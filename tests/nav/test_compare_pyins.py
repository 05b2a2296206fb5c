"""afcs.nav.compare: the exact S-turn flight both filters are fed, and (where pyins is installed from its
source, docs/nav.md) our loosely coupled EKF and pyins's on the same data agree on the errors."""

import importlib.util
import math

import numpy as np
import pytest

from afcs.errors import ParameterError
from afcs.nav.compare import compare_with_pyins, exact_flight
from afcs.nav.rotations import quat_from_dcm
from afcs.nav.strapdown import NavState, Strapdown

HAVE_PYINS = importlib.util.find_spec("pyins") is not None


def test_a_perfect_imu_on_the_exact_s_turns_flies_the_truth():
    """The truth's increments are exact: the free mechanisation on them stays within 5 cm of the truth's
    position over 300 s of 45 deg S-turns (2.4 deg/s, 23 deg of bank), and 0.001 deg in attitude."""
    hz = 50.0
    tr = exact_flight(300.0, hz)
    ins = Strapdown(NavState(tr["lat"][0], tr["lon"][0], tr["h"][0], tr["v"][0].copy(), quat_from_dcm(tr["R"][0])))
    for w, f in zip(tr["w_b"], tr["f_b"]):
        ins.step(w / hz, f / hz, 1.0 / hz)
    st = ins.state
    from afcs.nav.frames import radii
    m, n = radii(st.lat)
    err = math.hypot((st.lat - tr["lat"][-1]) * (m + st.h), (st.lon - tr["lon"][-1]) * (n + st.h) * math.cos(st.lat))
    assert err < 0.05, err
    assert abs(st.h - tr["h"][-1]) < 0.05
    e = st.dcm @ tr["R"][-1].T
    assert math.degrees(math.acos(min(1.0, 0.5 * (np.trace(e) - 1.0)))) < 1e-3
    assert np.ptp(np.degrees(np.arctan2(tr["v"][:, 0], tr["v"][:, 1]))) > 80.0          # it did weave


@pytest.mark.skipif(not HAVE_PYINS, reason="pyins is not installed (it installs from its source: docs/nav.md)")
def test_ours_and_pyins_agree_on_the_same_data():
    """Same increments, fixes, start, noise model: position and velocity RMS within 3 % of each other,
    the outage's largest error within 5 %. Speed is measured by `afcs bench --pyins`, not here."""
    r = compare_with_pyins(seconds=120.0, skip=12.0)
    a, b = r.ours, r.pyins
    assert a.pos_rms == pytest.approx(b.pos_rms, rel=0.03)
    assert a.vel_rms == pytest.approx(b.vel_rms, rel=0.03)
    assert a.outage_pos_max == pytest.approx(b.outage_pos_max, rel=0.05)
    assert r.fixes > 100 and r.steps == 12000


@pytest.mark.skipif(HAVE_PYINS, reason="pyins is installed here")
def test_without_pyins_the_comparison_says_how_to_get_it():
    with pytest.raises(ImportError, match="from its source"):
        compare_with_pyins(seconds=10.0)


def test_bad_input_is_refused_before_pyins_is_needed():
    with pytest.raises(ParameterError):
        compare_with_pyins(seconds=0.0)
    with pytest.raises(ParameterError):
        compare_with_pyins(imu_hz=100.0, gnss_hz=3.0)
    with pytest.raises(ParameterError):
        compare_with_pyins(seconds=100.0, outages=((90.0, 120.0),))
    with pytest.raises(ParameterError):
        exact_flight(10.0, 10.0, motion="loops")
