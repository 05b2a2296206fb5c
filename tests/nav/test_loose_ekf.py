"""The loosely coupled EKF (book ch. 1 eqs 141-150): consistent over a seeded Monte Carlo, bounded with
GNSS, growing as its covariance says through an outage."""

import math

import numpy as np
import pytest
from scipy.stats import chi2

from afcs.nav.ekf import LooseEKF, LooseSettings, nav_errors, perturbed
from afcs.nav.frames import radii
from afcs.nav.gnss import GnssReceiver
from afcs.nav.imu import Imu
from afcs.nav.truth import steady_parallel

LAT, LON, H = math.radians(52.3), math.radians(4.8), 900.0
RUNS, IMU_HZ, SECONDS = 20, 20.0, 240.0
OUTAGE, CHECKS = (150.0, 210.0), (60.0, 120.0, 150.0, 210.0, 240.0)


def _run(seed, outage=(OUTAGE,), checks=CHECKS):
    truth = steady_parallel(LAT, LON, H, 100.0)
    s = LooseSettings()
    rng = np.random.default_rng([seed, 9])
    t0, w_b, f_b = truth(0.0)
    start = perturbed(t0, s, rng)          # the truth with errors drawn from the initial covariance
    imu = Imu("tactical", IMU_HZ, seed=seed)
    gnss = GnssReceiver("m8", 1.0, outages=outage, seed=seed)
    ekf = LooseEKF(start, "tactical", s)
    dt = 1.0 / IMU_HZ
    out, nis = {}, []
    for k in range(int(SECONDS * IMU_HZ)):
        t = (k + 1) * dt
        ekf.predict(*imu.sample(w_b, f_b), dt)
        if (k + 1) % int(IMU_HZ) == 0:
            tr, _, _ = truth(t)
            gnss.measure(t, tr.lat, tr.lon, tr.h, tr.v)
            for fix in gnss.due(t):
                ekf.update(fix, gnss.measurement_noise(tr.lat, tr.h))
                nis.append(ekf.nis)
        for c in checks:
            if abs(t - c) < dt / 2:
                tr, _, _ = truth(t)
                err = nav_errors(ekf.state, tr, ekf.gyro_bias, ekf.accel_bias, imu.gyro_bias, imu.accel_bias)
                out[c] = (err, ekf.P.copy())
    return out, nis


@pytest.fixture(scope="module")
def monte_carlo():
    return [_run(seed) for seed in range(RUNS)]


def test_nees_and_nis_lie_inside_their_chi_square_bounds(monte_carlo):
    """The filter's covariance is the spread of its errors: the mean NEES over the runs, at each check
    time (aided, at the end of a 60 s outage, and after it), inside the 99 % chi-square interval of
    15 x RUNS degrees of freedom; the NIS likewise for 6."""
    lo, hi = chi2.ppf([0.005, 0.995], 15 * RUNS) / RUNS
    for t in CHECKS:
        nees = [e @ np.linalg.solve(P, e) for e, P in (run[0][t] for run in monte_carlo)]
        assert lo < np.mean(nees) < hi, (t, np.mean(nees), lo, hi)
    nis = np.concatenate([run[1] for run in monte_carlo])
    lo6, hi6 = chi2.ppf([0.005, 0.995], 6 * len(nis)) / len(nis)
    assert lo6 < np.mean(nis) < hi6, (np.mean(nis), lo6, hi6)


def _horizontal(run, t):
    m, n = radii(LAT)
    e, P = run[0][t]
    err = math.hypot(e[0] * (m + H), e[1] * (n + H) * math.cos(LAT))
    sig = math.sqrt(P[0, 0] * (m + H) ** 2 + P[1, 1] * ((n + H) * math.cos(LAT)) ** 2)
    return err, sig


def test_with_gnss_the_errors_stay_bounded_at_the_receiver_s_accuracy(monte_carlo):
    """Aided, the horizontal error is below the 2.1 m (1 sigma) fixes' own scatter; the tilt is held
    down to what the accelerometer biases leave (tilt and level bias cannot be told apart in straight
    flight: about 1 mg / g, 0.06 deg), from 0.2 deg at the start."""
    for t in (120.0, 240.0):
        rms = math.sqrt(np.mean([_horizontal(run, t)[0] ** 2 for run in monte_carlo]))
        assert rms < 2.1
    tilts = [math.hypot(*run[0][240.0][0][6:8]) for run in monte_carlo]
    assert np.sqrt(np.mean(np.square(tilts))) < 1.5 * math.sqrt(2) * 1e-3
    assert np.sqrt(np.mean(np.square(tilts))) < math.radians(0.2) / 2


def test_through_an_outage_the_errors_grow_as_the_covariance_predicts(monte_carlo):
    """60 s without fixes from 150 s: the horizontal error grows well beyond the aided level, its spread
    over the runs is what the filter's covariance says, and the fixes bring it back after."""
    before = np.array([_horizontal(r, 150.0) for r in monte_carlo])
    end = np.array([_horizontal(r, 210.0) for r in monte_carlo])
    after = np.array([_horizontal(r, 240.0) for r in monte_carlo])
    assert np.mean(end[:, 1]) > 3.0 * np.mean(before[:, 1])                  # the covariance grows
    rms = math.sqrt(np.mean(np.square(end[:, 0])))
    assert rms > 3.0 * math.sqrt(np.mean(np.square(before[:, 0])))           # and the errors with it
    assert rms == pytest.approx(np.mean(end[:, 1]), rel=0.35)
    assert np.mean(after[:, 1]) < 0.5 * np.mean(end[:, 1])                   # recovered
