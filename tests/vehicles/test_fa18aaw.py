"""The flexible fighter of ch. 4 section 6: trim in JSBSim, Table 4's modes, the aeroelastic path in
JSBSim against the compiled linear model, and the gust-ortfir experiment."""

import math

import numpy as np
import pytest
from scipy import signal

from afcs.design.sysid import frf_h1
from afcs.model import linearize
from afcs.scenarios.gust_ortfir import FS, TABLE4, GustORTFIRScenario, _Excitation, design_trim, fly


@pytest.fixture(scope="module")
def trimmed():
    return design_trim()


def test_trim_holds_in_jsbsim_with_the_elastic_filters_at_rest(trimmed):
    ts = fly(trimmed, 10.0).timeseries
    assert abs(ts["alpha"].iloc[-1] - trimmed.value("alpha")) < 1e-6
    # the hold's trim corrections (alpha within 1e-6 rad) deflect the modes by qbar S a dalpha / (m w^2):
    # a few 1e-6 m; a filter started off its rest would ring at 1e-2 m
    assert np.max(np.abs(ts[[f"eta{i}" for i in range(1, 6)]].to_numpy())) < 1e-5
    assert abs(ts["nz_fold_right"].iloc[-1] - ts["nz_cg"].iloc[-1]) < 1e-6   # no elastic load factor


def test_linear_model_has_table_4_modes(trimmed):
    sys = linearize(trimmed, inputs=["fcs/tef-cmd-rad"], outputs=["sensors/gla-error-g"])
    ev = np.linalg.eigvals(sys.A)
    for f, z in TABLE4:
        s = -z * 2 * math.pi * f + 1j * 2 * math.pi * f * math.sqrt(1 - z ** 2)
        nearest = ev[np.argmin(np.abs(ev - s))]
        # the rigid-body coupling through the incremental loads moves them by less than 0.1 %
        assert abs(abs(nearest) / (2 * math.pi) / f - 1) < 1e-3
        assert abs(-nearest.real / abs(nearest) / z - 1) < 1e-2


def test_flap_to_error_frf_in_jsbsim_equals_the_compiled_model(trimmed):
    rng = np.random.default_rng(4)
    n = int(40 * FS) + 1
    b, a = signal.butter(6, 40.0, fs=FS)
    x = signal.lfilter(b, a, rng.standard_normal(n))
    u_id = math.radians(0.3) * x / np.std(x)
    ts = fly(trimmed, 40.0, laws=[_Excitation(u_id, FS)], tef_rate=math.radians(500)).timeseries
    keep = ts["t"].to_numpy() >= 2.0
    f, g = frf_h1(ts["tef"].to_numpy()[keep], ts["gla_error"].to_numpy()[keep], FS, nperseg=2048)
    sys = linearize(trimmed, inputs=["fcs/tef-cmd-rad"], outputs=["sensors/gla-error-g"])
    # between the resonances (at a peak, Welch's 0.1 Hz bins smear a 4 %-damped mode)
    for fi in (3.0, 8.0, 12.0, 16.0, 20.0):
        k = np.argmin(np.abs(f - fi))
        model = abs(complex(np.squeeze(sys(2j * math.pi * f[k]))))
        # sampling (a zero-order hold at 200 Hz) and JSBSim's one-step-late rigid accelerations aside
        assert abs(abs(g[k]).item() / model - 1) < 0.05, (fi, abs(g[k]), model)


@pytest.mark.parametrize("seed, basis", [(0, "aircraft"), pytest.param(3, "aircraft", marks=pytest.mark.long),
                                         pytest.param(0, "table4", marks=pytest.mark.long)])
def test_gust_ortfir_reduces_wing_fold_vibration_at_least_as_much_as_the_fir(seed, basis):
    # the book's gust, sigma_wg = 100 ft/s; 60 s runs (the default is 120 s). basis=table4 is section 6.3's
    # own filters: Table 4's ten poles with L = 2, a 20th-order ORTFIR against a 20-tap FIR
    res = GustORTFIRScenario().run(duration=60.0, id_duration=40.0, seed=seed, basis=basis)
    m = res.metrics
    # the secondary path's elastic modes are Table 4's five, each once (measured: within 0.4 %, seeds 0
    # and 3; the normal-equation PolyMAX found two or three, depending on the LAPACK build)
    found = sorted(m["secondary_path_frequencies_hz"])
    assert len(found) == len(TABLE4)
    for f, (table, _) in zip(found, TABLE4):
        assert abs(f / table - 1) < 0.01
    # the same order for both filters
    assert m["fir_order"] == m["ortfir_order"] >= 20
    if basis == "table4":
        assert m["ortfir_order"] == 20 and m["ortfir_blocks"] == 2
    # measured: seed 0, ORTFIR 4.8x against FIR 2.4x; seed 3, 7.0x against 2.3x; Table 4's basis
    # (seed 0), 4.7x against 2.4x
    assert m["ortfir_wing_fold_reduction"] >= 4.0
    assert m["fir_wing_fold_reduction"] > 1.5
    assert m["ortfir_over_fir"] >= 1.0
    assert res.passed
    # a symmetric aircraft in a vertical gust: both sides alike
    assert abs(m["ortfir_nz_fold_left_reduction"] / m["ortfir_nz_fold_right_reduction"] - 1) < 0.01
    if seed == 0 and basis == "aircraft":
        # the spectra figure shades the band the claim is about and gives the reductions in its title
        fig = GustORTFIRScenario().figures(res)["spectra"]
        spans = [(p.get_x(), p.get_x() + p.get_width()) for p in fig.axes[0].patches if hasattr(p, "get_width")]
        assert any(abs(lo - 2.0) < 1e-9 and abs(hi - 20.0) < 1e-9 for lo, hi in spans), spans
        assert f"{m['ortfir_wing_fold_reduction']:.2f} (ORTFIR)" in fig._suptitle.get_text()


def test_wing_fold_accelerometers_see_the_roll_acceleration(trimmed):
    from afcs.sim import Simulation

    sim = Simulation("FA18AAW", dt=1.0 / 1000.0)
    sim.set_trim(trimmed)
    sim.initialize()
    sim.set("aileron", trimmed.inputs["fcs/aileron-cmd-rad"] + math.radians(5.0))
    for _ in range(300):
        sim.fdm.run()
    right, left = sim.get("nz_fold_right"), sim.get("nz_fold_left")
    pdot = sim.get("accelerations/pdot-rad_sec2")
    y = sim.get("aeroelastic/fold-y-ft")
    # right wing down (p > 0 accelerating) loads the right fold downwards: Nz_R - Nz_L = -2 pdot y / g
    assert pdot > 0.1
    assert (right - left) == pytest.approx(-2 * pdot * y / 32.174, rel=0.02)


def test_gust_ortfir_rejects_bad_parameters_before_flying():
    from afcs.errors import AfcsError

    with pytest.raises(AfcsError, match="basis"):
        GustORTFIRScenario().run(basis="fir")
    with pytest.raises(AfcsError, match="five numbers"):
        GustORTFIRScenario().run(tef_participation="0.1,0.2")
