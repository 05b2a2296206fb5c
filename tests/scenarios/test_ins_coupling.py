"""ins-coupling (book ch. 1 section 5.4): tight against loose integration through a window of reduced
satellites. The claim's criteria pass on three satellites and fail where both architectures have what
they need (four satellites: the loose receiver fixes again)."""

import pytest

from afcs.errors import AfcsError
from afcs.scenarios import get_scenario


def _run(**p):
    return get_scenario("ins-coupling").run(seeds=2, window_s=200.0, **p)


def test_three_satellites_pass_and_four_do_not():
    three, four = _run(satellites=3), _run(satellites=4)
    assert all(v.passed for v in three.verdicts)
    assert three.metrics["tight_end_error_max"] < 20.0 < three.metrics["loose_end_error_min"]
    # with four the receiver fixes: loose and tight are alike, and the claim's criteria say so
    assert not any(v.passed for v in four.verdicts)
    assert four.metrics["loose_end_error_median"] < 20.0
    df = three.timeseries
    assert set(df["arch"]) == {"loose", "tight"} and df["seed"].nunique() == 2


def test_bad_input_is_refused():
    with pytest.raises(AfcsError):
        _run(clock="atomic")
    with pytest.raises(AfcsError):
        _run(imu="quantum")
    with pytest.raises(AfcsError):
        _run(satellites=13)
