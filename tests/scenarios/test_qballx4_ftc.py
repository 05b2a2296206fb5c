"""Fault-tolerant experiments of book ch. 5 section 4: each chapter claim as a number."""

import pytest

from afcs.errors import ParameterError
from afcs.scenarios import get_scenario


@pytest.fixture(scope="module")
def gspid():
    return get_scenario("qballx4-gspid-thrust-loss").run()


def test_gspid_book_case_meets_the_chapter_claim(gspid):
    """Section 4.1: switching 0.5 s after the 18 % loss tracks worse than switching at once."""
    m = gspid.metrics
    assert gspid.passed, [v for v in gspid.verdicts if not v.passed]
    assert m["switch_delay_s"] == pytest.approx(0.5, abs=0.01)
    assert m["delayed.rms_error_m"] > 1.5 * m["immediate.rms_error_m"]
    # the height is what the loss costs: it sinks while the gains wait for the FDD
    assert m["delayed.max_height_loss_m"] > 0.1 > m["immediate.max_height_loss_m"]
    assert set(gspid.cases) == {"fault-free", "delayed", "immediate"}


@pytest.mark.parametrize("fdd", ["ideal", "imu"])
def test_gspid_error_grows_with_the_switching_delay(fdd):
    """Other loss, other delays, both FDDs: the longer the wait, the larger the error."""
    sc = get_scenario("qballx4-gspid-thrust-loss")
    short = sc.run(loss=0.3, delay=0.1, fdd=fdd).metrics
    long = sc.run(loss=0.3, delay=0.8, fdd=fdd).metrics
    assert short["immediate.rms_error_m"] < short["delayed.rms_error_m"] < long["delayed.rms_error_m"]
    assert long["delayed.max_height_loss_m"] > short["delayed.max_height_loss_m"]


def test_gspid_rejects_unknown_settings():
    with pytest.raises(ParameterError, match="ideal or imu"):
        get_scenario("qballx4-gspid-thrust-loss").run(fdd="oracle")
