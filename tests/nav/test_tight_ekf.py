"""Tightly coupled integration on pseudoranges (afcs.nav.tight) against loosely coupled integration on the
receiver's own fixes, fed the same measurements: with three satellites tracked for 300 s the tight
filter's error stays bounded while the loose one, which gets no fix, drifts free-inertial."""

import math

import numpy as np
import pytest
from scipy.stats import chi2

from afcs.errors import ParameterError, UnknownNameError
from afcs.nav.ranging import RangingReceiver, RangingSettings
from afcs.nav.tight import TightEKF
from afcs.nav.trials import coupling_trial
from afcs.nav.truth import steady_parallel

SEEDS = range(8)
BLOCK = (100.0, 400.0, 3)
OCXO = RangingSettings(clock="ocxo")


@pytest.fixture(scope="module")
def three_satellites():
    """Each seed flies its own constellation geometry (3000 s apart): the claim is not one geometry's."""
    return [{a: coupling_trial(a, seed, blockage=BLOCK, ranging=OCXO) for a in ("loose", "tight")}
            for seed in SEEDS]


def test_with_three_satellites_the_tight_filter_stays_bounded_and_the_loose_one_drifts(three_satellites):
    """Over 300 s on the three highest satellites: the tight error below 20 m throughout and, at the
    end, below a tenth of the loose one's; the loose error above 50 m at the end (free-inertial on a
    tactical IMU: its accelerometer bias and tilt alone give tens of metres). Bounded, not slower
    drift: from the window's first half to its second the tight error's maximum grows by less than a
    tenth of what the loose one's grows."""
    for runs in three_satellites:
        tight, loose = runs["tight"], runs["loose"]
        window = slice(tight.at(101), tight.at(399) + 1)
        assert set(tight.satellites[window]) == {3}
        i = tight.at(399)
        assert loose.horizontal[i] > 50.0, loose.horizontal[i]
        assert tight.horizontal[window].max() < 20.0, tight.horizontal[window].max()
        assert tight.horizontal[i] < 0.1 * loose.horizontal[i]
        growth = {}
        for arch, run in runs.items():
            first = run.horizontal[run.at(101):run.at(250)].max()
            second = run.horizontal[run.at(250):run.at(399) + 1].max()
            growth[arch] = second - first
        assert growth["tight"] < 0.1 * growth["loose"], growth


def test_the_tight_filter_is_consistent_with_its_clock_states(three_satellites):
    """Mean NEES over the 17 states (the clock's against the receiver's true clock) inside the 99 %
    chi-square interval, aided and at the end of the three-satellite window; the same for the loose
    filter's 15 while it has fixes."""
    n = len(SEEDS)
    for arch, times in (("tight", (90.0, 250.0, 399.0)), ("loose", (90.0,))):
        for t in times:
            dof = three_satellites[0][arch].dof
            lo, hi = chi2.ppf([0.005, 0.995], dof * n) / n
            nees = np.mean([r[arch].nees[r[arch].at(t)] for r in three_satellites])
            assert lo < nees < hi, (arch, t, nees, lo, hi)


def test_without_satellites_the_two_architectures_drift_alike():
    """The control: with no satellite at all over the window both filters are free-inertial from the
    same aided state, so their errors agree within 20 % at its end; the gap above is the measurements'."""
    loose, tight = (coupling_trial(a, 3, blockage=(100.0, 300.0, 0), seconds=300.0, ranging=OCXO)
                    for a in ("loose", "tight"))
    i = tight.at(299)
    assert loose.horizontal[i] > 20.0
    assert abs(tight.horizontal[i] - loose.horizontal[i]) < 0.2 * loose.horizontal[i], (
        tight.horizontal[i], loose.horizontal[i])


def test_the_receivers_own_fix_needs_four_satellites_and_matches_its_covariance():
    """The least-squares fix is None on three satellites; on all in view its position error has a mean
    NEES (its DOP covariance) inside the 99 % interval of 3 degrees of freedom over 200 fixes."""
    lat, lon, h = math.radians(52.3), math.radians(4.8), 900.0
    truth = steady_parallel(lat, lon, h, 100.0)
    rx = RangingReceiver(RangingSettings(gps_time0=7200.0), blockages=((0.0, 1.5, 3),), seed=4)
    tr, _, _ = truth(1.0)
    assert rx.solve(rx.measure(1.0, tr.lat, tr.lon, tr.h, tr.v)) is None
    nees = []
    for k in range(2, 202):
        tr, _, _ = truth(float(k))
        fix, cov = rx.solve(rx.measure(float(k), tr.lat, tr.lon, tr.h, tr.v))
        e = np.array([fix.lat - tr.lat, fix.lon - tr.lon, fix.h - tr.h])
        nees.append(e @ np.linalg.solve(cov[:3, :3], e))
    lo, hi = chi2.ppf([0.005, 0.995], 3 * len(nees)) / len(nees)
    assert lo < np.mean(nees) < hi, np.mean(nees)


def test_a_tcxo_wanders_hundreds_of_metres_where_an_ocxo_stays_within_metres():
    """The two-state clock of Brown and Hwang's Table 9.1, simulated: over 300 s the bias moves by
    sqrt(S_f T + S_g T^3 / 3) beyond its initial drift (within 30 % over 60 seeds): 565 m for a TCXO,
    3 m for an OCXO. This is why a fourth satellite matters less with a good oscillator: the filter can
    predict the clock instead of measuring it."""
    T, moved = 300.0, {}
    for clock in ("tcxo", "ocxo"):
        spread = []
        for seed in range(60):
            rx = RangingReceiver(RangingSettings(clock=clock), seed=seed)
            b0 = rx.clock.copy()
            rx.advance(T)
            spread.append(rx.clock[0] - b0[0] - T * b0[1])
        model = rx.model
        expected = math.sqrt(model.bias_psd * T + model.drift_psd * T ** 3 / 3.0)
        moved[clock] = float(np.std(spread))
        assert abs(moved[clock] / expected - 1.0) < 0.3, (clock, moved[clock], expected)
    assert 200.0 < moved["tcxo"] < 1000.0 and moved["ocxo"] < 10.0, moved


def test_bad_input_is_refused():
    with pytest.raises(UnknownNameError):
        RangingSettings(clock="rubidium")
    with pytest.raises(ParameterError):
        RangingSettings(pseudorange=0.0)
    with pytest.raises(ParameterError):
        RangingSettings(mask_deg=95.0)
    with pytest.raises(ParameterError):
        RangingReceiver(blockages=((50.0, 10.0, 3),))
    with pytest.raises(ParameterError):
        RangingReceiver(blockages=((10.0, 50.0, -1),))
    for bad in ((10.0, 50.0, float("nan")), (10.0, 50.0, 2.5), (float("nan"), 50.0, 3)):
        with pytest.raises(ParameterError):
            RangingReceiver(blockages=(bad,))
    with pytest.raises(ParameterError):
        coupling_trial("ultra")
    with pytest.raises(ParameterError):
        coupling_trial("tight", seconds=float("nan"))
    lat, lon, h = math.radians(52.3), math.radians(4.8), 900.0
    tr, _, _ = steady_parallel(lat, lon, h, 100.0)(0.0)
    with pytest.raises(ParameterError):
        TightEKF(tr, "tactical", clock=(0.0, float("nan")))
    rx = RangingReceiver(seed=1)
    a = rx.measure(1.0, lat, lon, h, tr.v)
    b = rx.measure(2.0, lat, lon, h, tr.v)
    f = TightEKF(tr, "tactical", clock=rx.clock)
    with pytest.raises(ParameterError):
        f.update(a[:2] + b[:2])
    with pytest.raises(ParameterError):
        rx.measure(1.5, lat, lon, h, tr.v)
