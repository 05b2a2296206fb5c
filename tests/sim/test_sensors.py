"""Sensors between the truth and a law: noise, bias, drift, delay, quantisation, seeds, and refusal."""

import math

import numpy as np
import pytest

from afcs.errors import ParameterError
from afcs.laws import Law
from afcs.sim import Simulation
from afcs.sim.sensors import SensorGroup, SensorSpec, SensorSuite


def _record(spec, truth, rate_hz=50.0, seed=3, n=None):
    suite = SensorSuite([SensorGroup("g", {"x": spec})], seed=seed)
    suite.bind(("x",), rate_hz)
    truth = np.asarray(truth, dtype=float)
    suite.reset([truth[0]])
    return np.array([suite.measure([v])[0] for v in truth]), suite


def test_noise_has_its_standard_deviation_and_no_mean():
    y, _ = _record(SensorSpec(noise=0.2), np.zeros(20000))
    assert y.std() == pytest.approx(0.2, rel=0.03)
    assert abs(y.mean()) < 4 * 0.2 / math.sqrt(len(y))


def test_turn_on_bias_is_drawn_once_per_run_from_the_seed():
    biases = [_record(SensorSpec(bias=0.1, bias_std=0.5), np.zeros(10), seed=s)[0] for s in range(400)]
    per_run = np.array([b[0] for b in biases])
    assert all(np.all(b == b[0]) for b in biases)               # constant within a run
    assert per_run.mean() == pytest.approx(0.1, abs=4 * 0.5 / 20)
    assert per_run.std() == pytest.approx(0.5, rel=0.12)


def test_same_seed_same_measurements_bit_for_bit_other_seed_not():
    truth = np.sin(np.linspace(0, 10, 500))
    spec = SensorSpec(noise=0.05, bias_std=0.1, markov=0.2, markov_time=5.0, delay=0.04)
    a, _ = _record(spec, truth, seed=7)
    b, _ = _record(spec, truth, seed=7)
    c, _ = _record(spec, truth, seed=8)
    assert np.array_equal(a, b)
    assert not np.array_equal(a, c)


def test_the_noise_is_the_seeds_draws_step_by_step_across_the_blocks():
    """Drawn a block of steps at a time, the noise is the sequence one draw a step gives: the turn-on
    bias's draw, then one a step (a reference generator, over three blocks)."""
    n = 3 * SensorSuite.BLOCK + 7
    truth = np.linspace(-1.0, 1.0, n)
    y, _ = _record(SensorSpec(noise=0.2), truth, seed=11)
    rng = np.random.default_rng(11)
    rng.standard_normal(1)                              # the turn-on bias's (of a zero spread)
    want = truth + 0.2 * np.array([rng.standard_normal(1)[0] for _ in range(n)])
    assert np.array_equal(y, want)


def test_delay_is_whole_samples_of_the_law_period():
    truth = np.arange(100, dtype=float)
    y, _ = _record(SensorSpec(delay=0.061), truth, rate_hz=50.0)    # 3.05 samples -> 3
    assert np.array_equal(y[10:], truth[7:-3])


def test_gauss_markov_drift_has_its_variance_and_correlation_time():
    dt, tau, sigma = 0.1, 5.0, 0.3
    y, _ = _record(SensorSpec(markov=sigma, markov_time=tau), np.zeros(200000), rate_hz=1 / dt)
    assert y.std() == pytest.approx(sigma, rel=0.05)
    lag = int(tau / dt)
    rho = np.corrcoef(y[:-lag], y[lag:])[0, 1]
    assert rho == pytest.approx(math.exp(-1.0), abs=0.05)


def test_quantisation_and_heading_wrap():
    y, _ = _record(SensorSpec(resolution=0.25), np.array([0.1, 0.13, 0.37, -0.2]))
    assert y.tolist() == [0.0, 0.25, 0.25, -0.25]
    y, _ = _record(SensorSpec(bias=0.2, wrap="2pi"), np.array([2 * math.pi - 0.1]))
    assert y[0] == pytest.approx(0.1)


def test_bad_specs_are_refused():
    for kw in ({"noise": -1.0}, {"delay": math.nan}, {"markov_time": 0.0}, {"wrap": "deg"}):
        with pytest.raises(ParameterError):
            SensorSpec(**kw)
    with pytest.raises(ParameterError, match="both"):
        SensorSuite([SensorGroup("a", {"p": SensorSpec()}), SensorGroup("b", {"p": SensorSpec()})])


class _RollLaw(Law):
    rate_hz = 100.0
    measures = ("p", "phi")
    commands = ("pwm1",)

    def step(self, t, m):
        self.seen = m
        return {"pwm1": 0.0}


def test_a_law_with_no_sensor_it_needs_is_refused_when_added():
    sim = Simulation("QballX4")
    suite = SensorSuite([SensorGroup("gyros", {"p": SensorSpec()})])
    with pytest.raises(ParameterError, match="needs phi, which no sensor measures"):
        sim.add_law(_RollLaw(), sensors=suite)


def test_a_law_on_sensors_sees_the_sensed_values(hover):
    sim, _ = hover(1.0)
    law = _RollLaw()
    suite = SensorSuite([SensorGroup("imu", {"p": SensorSpec(bias=0.01), "phi": SensorSpec(bias=-0.02)})])
    sim.add_law(law, sensors=suite)
    sim.run(0.1)
    assert law.seen["p"] == pytest.approx(sim.get("p") + 0.01, abs=1e-9)
    assert law.seen["phi"] == pytest.approx(sim.get("phi") - 0.02, abs=1e-9)


def test_a_passthrough_group_is_the_truth_and_leaves_the_other_sensors_draws_as_they_were():
    from afcs.sim.sensors import SensorGroup, SensorSpec, SensorSuite

    gyro = SensorGroup("gyros", {"p": SensorSpec(noise=0.01, bias_std=0.02), "q": SensorSpec(noise=0.01)})
    pilot = SensorGroup("pilot", {"stick": SensorSpec()}, passthrough=True)
    plain, mixed = SensorSuite([gyro], seed=3), SensorSuite([gyro, pilot], seed=3)
    plain.bind(("p", "q"), 50.0)
    mixed.bind(("p", "stick", "q"), 50.0)
    plain.reset([0.1, 0.2])
    mixed.reset([0.1, 0.5, 0.2])
    for _ in range(20):
        a = plain.measure([0.1, 0.2])
        b = mixed.measure([0.1, 0.5, 0.2])
        assert b[1] == 0.5 and [b[0], b[2]] == a
