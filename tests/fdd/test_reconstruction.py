"""Flight-path reconstruction: exact Jacobians, and biases and wind found on a manoeuvring flight."""

import math

import numpy as np
import pytest

from afcs.errors import ParameterError
from afcs.fdd.reconstruction import (INPUTS, MEASUREMENTS, FlightPathReconstruction, ReconstructionSettings,
                                     _derivative, _measurement)


def _fd(f, x, eps=1e-6):
    return np.column_stack([(f(x + e) - f(x - e)) / (2 * eps) for e in np.eye(len(x)) * eps])


def test_jacobians_equal_finite_differences():
    rng = np.random.default_rng(2)
    for _ in range(5):
        x = rng.normal(size=15) * 0.2
        x[0] += 100.0
        x[12:15] = rng.normal(size=3) * 8.0
        imu = list(rng.normal(size=6) * 0.3 + [0, 0, -9.8, 0, 0, 0])
        xdot, A = _derivative(x, imu, 9.81)
        assert np.abs(A - _fd(lambda z: _derivative(z, imu, 9.81)[0], x)).max() < 1e-6
        h, H = _measurement(x)
        assert np.abs(H - _fd(lambda z: _measurement(z)[0], x)).max() < 1e-6


def _flight(n, dt, bias_f, bias_w, wind, rng, shear=None):
    """Truth of a coordinated weaving flight at 110 m/s: IMU (biased, noisy) and measurements.

    `shear`: ``(t, wind)``, a step of the wind (m/s, NED) at t (s).
    """
    g = 9.81
    x = np.zeros(15)
    x[0], x[5] = 110.0, 0.3
    x[12:15] = wind
    out = []
    for k in range(n):
        t = k * dt
        if shear is not None and abs(t - shear[0]) < dt / 2:
            x[12:15] = shear[1]
        p = 0.05 * math.sin(0.4 * t)
        q = 0.01 * math.sin(0.23 * t + 1.0)
        r = 0.02 * math.sin(0.31 * t)
        # the specific force that keeps the body velocity on this path (zero accelerations but the rates')
        u, v, w, phi, theta = x[0], x[1], x[2], x[3], x[4]
        f = -np.array([-g * math.sin(theta), g * math.cos(theta) * math.sin(phi), g * math.cos(theta) * math.cos(phi)])
        f += np.cross([p, q, r], [u, v, w])
        imu = list(f + bias_f) + list(np.array([p, q, r]) + bias_w)
        xt = x.copy()
        xt[6:12] = 0.0
        h, _ = _measurement(xt)
        out.append((dict(zip(INPUTS, np.array(imu) + rng.normal(size=6) * np.array([0.005] * 3 + [1e-4] * 3))),
                    dict(zip(MEASUREMENTS, h + rng.normal(size=9) * np.array([0.1, 1e-3, 1e-3, 1e-4, 1e-4, 1e-4,
                                                                                  0.05, 0.05, 0.05]))), x.copy()))
        xd, _ = _derivative(np.concatenate([x[:6], np.zeros(6), x[12:]]), [*f, p, q, r], g)
        x = x + dt * xd
    return out


def test_biases_and_wind_are_found_on_a_manoeuvring_flight():
    dt = 0.05
    rng = np.random.default_rng(5)
    bias_f, bias_w = np.array([0.04, -0.03, 0.05]), np.array([2e-3, -1.5e-3, 1e-3])
    wind = np.array([6.0, -4.0, 0.5])
    data = _flight(4000, dt, bias_f, bias_w, wind, rng)
    # the biases here are constant: a slow bias walk in the filter
    fpr = FlightPathReconstruction(dt, ReconstructionSettings(accel_noise=0.005, gyro_noise=1e-4, accel_bias_walk=1e-4,
                                                              gyro_bias_walk=1e-6))
    m0 = {**data[0][0], **data[0][1], "lat": 0.9}
    m0["psi"] = data[0][1]["psi"]
    fpr.reset(m0)
    for imu, meas, _ in data[1:]:
        est = fpr.update({**imu, **meas})
    assert np.abs(est.x[6:9] - bias_f).max() < 0.01           # m/s^2
    assert np.abs(est.x[9:12] - bias_w).max() < 2e-4           # rad/s
    assert np.abs(est.wind - wind).max() < 0.5                 # m/s
    # the corrected IMU is the truth's
    imu, meas, x = data[-1]
    assert np.abs(est.rates - (np.array([imu["p"], imu["q"], imu["r"]]) - bias_w)).max() < 3e-4


def _errors(settings, data, dt):
    fpr = FlightPathReconstruction(dt, settings)
    m0 = {**data[0][0], **data[0][1], "lat": 0.9}
    fpr.reset(m0)
    att, wind, nis = [], [], []
    for imu, meas, x in data[1:]:
        est = fpr.update({**imu, **meas})
        att.append(np.abs(est.x[3:5] - x[3:5]).max())
        wind.append(np.abs(est.wind - x[12:15]).max())
        nis.append(est.nis)
    return np.array(att), np.array(wind), np.array(nis)


def test_a_windshear_front_is_taken_as_wind_at_once():
    dt = 0.05
    data = _flight(1200, dt, np.zeros(3), np.zeros(3), np.array([3.0, 0.0, 0.0]), np.random.default_rng(8),
                   shear=(30.0, np.array([3.0, 8.0, 0.0])))
    s = dict(accel_noise=0.005, gyro_noise=1e-4, accel_bias_walk=1e-4, gyro_bias_walk=1e-6)
    att, wind, nis = _errors(ReconstructionSettings(**s), data, dt)
    att0, wind0, nis0 = _errors(ReconstructionSettings(wind_gate=math.inf, **s), data, dt)
    before = slice(400, 598)                              # 20-29.9 s
    # steady flight: the innovation is chi-square with 9 degrees of freedom, far below the gate
    assert 4.0 < np.median(nis[before]) < 15.0 and nis[before].max() < 100.0
    assert nis[599] > 100.0                                # the front
    # with the wind's uncertainty reopened the 8 m/s step is in the wind estimate at the next
    # update; the random walk alone takes several, its innovation far out all the while
    assert wind[600:].max() < 0.5
    assert wind0[600] > 2.0 and (nis0[600:610] > 27.9).sum() >= 3
    # and the attitude does not pay for it
    assert att[600:700].max() < att0[600:700].max() + math.radians(0.01)


def test_bad_step_is_refused():
    with pytest.raises(Exception, match="positive"):
        FlightPathReconstruction(0.0)


def test_a_nan_measurement_gives_a_nan_state_not_a_refusal():
    """A NaN measurement propagates (the innovation covariance is still positive): no refusal of it."""
    m = dict(fx_cg=0.0, fy_cg=0.0, fz_cg=-9.81, p=0.0, q=0.0, r=0.0, vt=95.0, alpha=0.0, beta=0.0, phi=0.0,
             theta=0.0, psi=1.0, vn=60.0, ve=80.0, vd=0.0, lat=0.9)
    fpr = FlightPathReconstruction(0.05)
    fpr.reset(m)
    est = fpr.update({**m, "vt": math.nan})
    assert math.isnan(est.nis) and np.isnan(est.x).any()


def test_an_innovation_covariance_that_is_not_positive_is_refused():
    m = dict(fx_cg=0.0, fy_cg=0.0, fz_cg=-9.81, p=0.0, q=0.0, r=0.0, vt=95.0, alpha=0.0, beta=0.0, phi=0.0,
             theta=0.0, psi=1.0, vn=60.0, ve=80.0, vd=0.0, lat=0.9)
    fpr = FlightPathReconstruction(0.05)
    fpr.reset(m)
    fpr.P = -10.0 * np.eye(15)                  # a broken covariance: H P H' + R indefinite
    with pytest.raises(ParameterError, match="not positive"):
        fpr.update(m)
