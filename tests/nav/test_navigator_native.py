"""The navigation chain inside the closed loop's compiled segments (afcs.sim.native): the Navigator beside
the B747RECOVER's autopilot, and the autopilot flying on it (OnNavigation wrapping its kernel), fly the
interpreted loop's flight bit for bit: every record, the filter's state and covariance, the draws' place.

The flights cross the IMU's and the receiver's blocks of draws (topped up before each segment, where the
interpreter draws a block when one runs out), fixes, an outage, and turns between the two loops.
"""

from __future__ import annotations

import numpy as np
import pytest

from afcs.nav import kernels
from afcs.nav.onboard import Navigator, NavSettings, OnNavigation
from afcs.scenarios.ins import profile_simulation
from afcs.sim import native

pytestmark = pytest.mark.skipif(native.unavailable() is not None,
                                reason=f"compiled segments unavailable here: {native.unavailable()}")

#: 1024 IMU rows a block: 25.6 s at 40 Hz; 256 fixes a block: 25.6 s at 10 Hz
SETTINGS = dict(gnss_hz=10.0, outages=((40.0, 55.0),), seed=3)


def _fly(compiled, seconds, flown=False, imu_hz=40.0, pause=None, record_hz=10.0, **kw):
    settings = NavSettings(imu_hz=imu_hz, **{**SETTINGS, **kw})
    sim = profile_simulation(settings, seconds, flown=flown)
    sim.native_loop = compiled
    law = next(law for law, *_ in sim._laws if isinstance(law, (Navigator, OnNavigation)))
    nav = law.nav if flown else law
    run = sim.start(record_hz=record_hz)
    n = int(round(seconds / sim.dt))
    if pause is None:
        run.advance(n)
    else:
        # the interpreter takes the instants of `pause` (s): the navigator gives no compiled step there
        a, b = (int(round(x / sim.dt)) for x in pause)
        run.advance(a)
        law.native_step = lambda steps=1: None
        run.advance(b - a)
        del law.native_step
        run.advance(n - b)
    res = run.finish()
    return res, run, nav


def _same(**kw):
    (a, ra, na), (b, rb, nb) = _fly(True, **kw), _fly(False, **kw)
    assert ra.loop_reason is None and rb.loop_reason == "Simulation.native_loop is off"
    A, B = a.timeseries.to_numpy(), b.timeseries.to_numpy()
    assert A.shape == B.shape and list(a.timeseries.columns) == list(b.timeseries.columns)
    assert np.array_equal(A, B, equal_nan=True), np.nanmax(np.abs(A - B))
    assert np.array_equal(np.signbit(A), np.signbit(B))
    # what the navigator leaves for Python: its state, covariance, statistics and step count
    assert np.array_equal(na.ekf.state.x, nb.ekf.state.x) and np.array_equal(na.ekf.P, nb.ekf.P)
    assert na._k == nb._k                   # (taken up from the segments' state by the read above)
    assert np.array_equal(na.stats.sums, nb.stats.sums) and na.stats.n == nb.stats.n > 0
    assert np.array_equal(na.imu.gyro_bias, nb.imu.gyro_bias)
    return a, na


def test_beside_the_autopilot_through_blocks_of_draws_fixes_and_an_outage():
    res, nav = _same(seconds=90.0)
    ts = res.timeseries
    # it navigated: fixes came at 10 Hz but for the outage, in which the filter's bound grew
    fixed = ts.loc[ts.nav_fix > 0, "t"]
    assert fixed.between(40.5, 54.95).sum() == 0 and fixed.lt(40.0).sum() > 300 and fixed.gt(55.0).sum() > 300
    sig = ts.set_index("t").nav_sig_n
    assert sig[54.9] > 1.8 * sig[40.0] and sig[60.0] < sig[54.9]
    # more than three of the IMU's blocks and of the receiver's were drawn
    assert nav._ints[kernels.PK_K] > 3 * nav._imu.BLOCK and res.t_end == 90.0


@pytest.mark.parametrize("flown", [False, True])
def test_many_samples_a_call_with_1_hz_fixes(flown, monkeypatch):
    """With the default 1 Hz fixes a call takes 256 samples (25.6 s: a block of the IMU's draws and
    more), and over 300 s the receiver's block is crossed too; at 10 Hz fixes (the tests above) a call
    that long would need more fixes than a block holds, and the run takes a sample a call instead."""
    from afcs.sim.simulation import _Segments

    spans, spec = [], _Segments.spec

    def spy(self, span):
        got = spec(self, span)
        spans.append((span, got is not None))
        return got

    monkeypatch.setattr(_Segments, "spec", spy)
    _same(seconds=300.0, flown=flown, gnss_hz=1.0, outages=((100.0, 130.0),))
    long = [ok for span, ok in spans if span > 12]
    assert len(long) > 10 and all(long)
    spans.clear()
    _fly(True, 60.0, flown=flown)                 # 10 Hz fixes: the calls of 256 samples refused
    full = 256 * 12
    assert any(span == full for span, _ in spans) and not any(ok for span, ok in spans if span == full)
    assert any(ok for span, ok in spans if span == 12)


def test_flown_on_it_with_the_law_at_a_third_of_the_imus_rate():
    """OnNavigation at 120 Hz around the autopilot's kernel at 40 Hz: the law's step every third navigator
    step, its outputs held between, in the segment as in the interpreter."""
    res, _ = _same(seconds=60.0, flown=True, imu_hz=120.0)
    assert res.timeseries.nav_err_att.max() > 0.0


@pytest.mark.parametrize("flown, imu_hz", [(False, 40.0), (True, 120.0)])
def test_a_pause_of_the_compiled_step_hands_the_state_over_both_ways(flown, imu_hz, monkeypatch):
    """The interpreter takes 20-31.3 s (an instant between samples) and the segments the rest: the
    navigator's and the wrapper's state go from the segments to Python and back unchanged. The calls
    before and after the pause were compiled, those inside were not, and the flight with the pause is
    the flight without it."""
    from afcs.sim.simulation import _Segments

    given, spec = [], _Segments.spec

    def spy(self, span):
        got = spec(self, span)
        given.append(got is not None)
        return got

    monkeypatch.setattr(_Segments, "spec", spy)
    paused, _ = _same(seconds=60.0, flown=flown, imu_hz=imu_hz, pause=(20.0, 31.3))
    # the spy sees the compiled run's calls (the interpreted twin has none): compiled before, refused
    # through the pause (its 904 instants each asked at its two depths; outside it a long call at
    # 10 Hz fixes may be refused once before a short one is taken), compiled after
    import itertools

    runs = [(ok, len(list(g))) for ok, g in itertools.groupby(given)]
    longest = max(range(len(runs)), key=lambda i: (not runs[i][0], runs[i][1]))
    assert not runs[longest][0] and runs[longest][1] >= 2 * 452
    assert all(n == 1 for i, (ok, n) in enumerate(runs) if not ok and i != longest)
    assert any(ok for ok, _ in runs[:longest]) and any(ok for ok, _ in runs[longest + 1:])
    whole, _, _ = _fly(True, 60.0, flown=flown, imu_hz=imu_hz)
    assert paused.timeseries.equals(whole.timeseries)


def test_long_segments_draw_ahead_as_deep_as_they_go():
    """A sample every 6 s: a segment takes 240 navigator steps and 61 fixes, its draws topped up before."""
    res, _ = _same(seconds=90.0, record_hz=1.0 / 6.0)
    assert len(res.timeseries) == 16


def test_a_delayed_receiver_runs_interpreted_instants_and_flies_the_same(monkeypatch):
    """A receiver with a latency gives no compiled step (its fixes wait in Python): every instant is the
    interpreter's, in a run whose loop could otherwise be compiled."""
    from afcs.sim.simulation import _Segments

    given, spec = [], _Segments.spec
    monkeypatch.setattr(_Segments, "spec", lambda self, span: given.append(spec(self, span)) or given[-1])
    (a, ra, _), (b, _, _) = _fly(True, 60.0, latency=0.2), _fly(False, 60.0, latency=0.2)
    assert ra.loop_reason is None
    assert len(given) > 100 and all(g is None for g in given)
    assert a.timeseries.equals(b.timeseries)
