"""The JSBSim scripts run with the plain CLI at their own rate and do what they say.

The ``jsbsim`` program of the jsbsim wheel (1.3.3) steps at 120 Hz unless given
``--simulation-rate``, whatever the script's ``<run dt=...>``: every command that
runs a script says its rate, and the tests run those commands.
"""

import csv
import re
import subprocess
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
SCRIPTS = sorted(p.stem for p in (REPO / "scripts").glob("*.xml"))


def _rate(name):
    """The script's own rate, Hz (1 / its <run dt>)."""
    dt = float(ET.parse(REPO / "scripts" / f"{name}.xml").getroot().find("run").get("dt"))
    return round(1.0 / dt, 6)


def _command(name, jsbsim_cli, tmp_path):
    return [jsbsim_cli, "--root=.", f"--script=scripts/{name}.xml", f"--simulation-rate={_rate(name):g}",
            f"--outputpath={tmp_path}"]


def test_hover_fault_script_runs_with_plain_jsbsim(tmp_path, repo, jsbsim_cli):
    # the plain command of the README, with the output sent to a scratch folder
    p = subprocess.run(_command("QballX4_hover_fault", jsbsim_cli, tmp_path), cwd=repo, capture_output=True,
                       text=True, timeout=300)
    assert p.returncode == 0, p.stdout[-2000:] + p.stderr[-2000:]
    rows = list(csv.DictReader(open(tmp_path / "QballX4_hover_fault.csv")))
    col = {k.rsplit("/fdm/jsbsim/", 1)[-1]: k for k in rows[0]}
    t = [float(r["Time"]) for r in rows]
    h = [float(r["h-agl-ft"]) * 0.3048 for r in rows]
    eff = [float(r[col["failures/rotor[4]/effectiveness"]]) for r in rows]
    phi = [float(r[col["attitude/phi-rad"]]) for r in rows]
    assert t[-1] == pytest.approx(20.0, abs=0.05)
    assert h[-1] > 0.8  # airborne at the end
    before = [hh for tt, hh in zip(t, h) if 8.0 < tt < 10.0]
    assert min(before) > 0.97 and max(before) < 1.03  # hovering at 1 m before the fault
    assert eff[0] == 1.0 and eff[-1] == 0.75
    assert max(abs(x) for x in phi) < 0.3  # the stabiliser holds attitude through the fault
    thrust4 = float(rows[-1][col["propulsion/rotor[4]/thrust-N"]])
    thrust1 = float(rows[-1][col["propulsion/rotor[1]/thrust-N"]])
    assert thrust4 == pytest.approx(thrust1, rel=0.15)  # rotor 4 is driven harder to make up


_stdout = {}


def _run_script(name, tmp_path, repo, jsbsim_cli):
    p = subprocess.run(_command(name, jsbsim_cli, tmp_path), cwd=repo, capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stdout[-2000:] + p.stderr[-2000:]
    _stdout[name] = p.stdout.replace("\0", "")
    rows = list(csv.DictReader(open(tmp_path / f"{name}.csv")))
    col = {k.rsplit("/fdm/jsbsim/", 1)[-1]: k for k in rows[0]}
    return {k: [float(r[c]) for r in rows] for k, c in col.items()}


def test_flight1862_script_separates_the_engines(tmp_path, repo, jsbsim_cli):
    d = _run_script("B747RECOVER_flight1862", tmp_path, repo, jsbsim_cli)
    # what it prints after the separation is the aircraft without the engines (it printed 725,000 lb
    # and 0 in, the values of the step before)
    notice = _stdout["B747RECOVER_flight1862"].split("after the separation (Event")[-1]
    weight = float(re.search(r"weight \(lb\) = ([0-9.e+-]+)", notice).group(1))
    cg_y = float(re.search(r"CG y \(in\) = ([0-9.e+-]+)", notice).group(1))
    assert weight == pytest.approx(700000.0) and cg_y < -15.0
    t, h, w = d["Time"], d["position/h-sl-ft"], d["inertia/weight-lbs"]
    before = [k for k, tt in enumerate(t) if tt < 9.9]
    after = [k for k, tt in enumerate(t) if tt > 10.5]
    # the start is the compiled model's trim: level within a foot for 10 s
    assert max(abs(h[k] - h[0]) for k in before) < 1.0
    assert w[before[-1]] - w[after[0]] == pytest.approx(25000.0, abs=1e-6)   # two pods and pylons
    assert d["propulsion/engine[3]/thrust-lbs"][after[0]] == 0.0
    assert d["inertia/cg-y-in"][after[0]] < -15.0                             # CG moves to the left wing
    # the damage rolls the aircraft right; the recovery controls bring it back under 10 deg
    assert max(d["attitude/phi-rad"]) > 0.2
    assert abs(d["attitude/phi-rad"][-1]) < 0.17


def test_navigation_faults_script_biases_the_gyro_and_limits_the_receiver(tmp_path, repo, jsbsim_cli):
    """The channels of systems/navigation-sensors.xml from a plain script: the roll gyro reads the inertial
    rate until 5 s and the rate plus 0.02 rad/s after; the receiver may track every satellite, none in
    the outage (8-10 s), three after it."""
    d = _run_script("QballX4_navigation_faults", tmp_path, repo, jsbsim_cli)
    t = d["Time"]
    bias = [g - w for g, w in zip(d["sensors/imu/gyro-x-rad_sec"], d["velocities/pi-rad_sec"])]
    limit = d["sensors/gnss/tracking-limit"]
    for k, tt in enumerate(t):
        if tt < 4.98:
            assert bias[k] == pytest.approx(0.0, abs=1e-12) and limit[k] == 32.0
        elif 5.02 < tt < 7.98:
            assert bias[k] == pytest.approx(0.02, abs=1e-12) and limit[k] == 32.0
        elif 8.02 < tt < 9.98:
            assert limit[k] == 0.0
        elif tt > 10.02:
            assert limit[k] == 3.0
    for axis, rate in (("y", "qi"), ("z", "ri")):
        assert max(abs(g - w) for g, w in zip(d[f"sensors/imu/gyro-{axis}-rad_sec"], d[f"velocities/{rate}-rad_sec"])) < 1e-12
    assert min(d["h-agl-ft"][-50:]) * 0.3048 > 0.8                             # still hovering


def test_rudder_runaway_script_rolls_the_aircraft_over(tmp_path, repo, jsbsim_cli):
    d = _run_script("B747RECOVER_rudder_runaway", tmp_path, repo, jsbsim_cli)
    t, rud, lim = d["Time"], d["fcs/rudder-upper-pos-rad"], d["hydraulics/rudder-upper/blowdown-rad"]
    k12 = t.index(12.0)
    assert rud[k12] == pytest.approx(lim[k12], rel=1e-3)       # at its limit (which moves with qbar) 2 s after
    assert max(abs(x) for x in d["fcs/rudder-lower-pos-rad"]) < 1e-3
    assert min(d["attitude/phi-rad"]) < -1.0                    # hands off: a roll upset beyond 57 deg


def test_fa18_flap_pulse_script_rings_the_first_wing_bending(tmp_path, repo, jsbsim_cli):
    import numpy as np

    d = _run_script("FA18AAW_flap_pulse", tmp_path, repo, jsbsim_cli)
    t, h = np.array(d["Time"]), np.array(d["position/h-sl-ft"])
    eta = np.array(d["aeroelastic/mode1/eta-ft"])
    # the start is the compiled model's trim: level, the elastic modes at rest (the init file carries no
    # pitch rate, so the first steps move alpha by 1e-6 rad: eta ~ 1e-5 ft, against 0.03 ft after the pulse)
    assert np.ptp(h[t < 5.0]) < 0.1
    assert np.max(np.abs(eta[t < 5.0])) < 1e-4
    # 18 deg/s for 0.1 s: the slope is the rate limit; the peak is 0.1 s of it, to the one step
    # (1 ms) by which the script's clock, a sum of steps, may trigger an event early or late
    tef = np.array(d["fcs/tef-sym-pos-rad"])
    ramp = (t > 5.004) & (t < 5.096)
    slope = np.polyfit(t[ramp], tef[ramp], 1)[0]
    assert slope == pytest.approx(np.radians(18.0), rel=1e-6)
    assert tef.max() == pytest.approx(np.radians(18.0) * 0.1, abs=np.radians(18.0) / _rate("FA18AAW_flap_pulse"))
    # after the pulse mode 1 rings at Table 4's 5.9246 Hz, decaying with its 4.53 % damping: a damped
    # sine on a slow trend (the pulse also moves alpha, short period 0.3 Hz) fitted to eta_1
    from scipy.optimize import curve_fit

    k = (t > 5.5) & (t < 9.5)
    tt, x = t[k] - 5.5, eta[k]

    def ring(tt, amp, sigma, omega, phase, c0, c1, c2):
        return amp * np.exp(-sigma * tt) * np.sin(omega * tt + phase) + c0 + c1 * tt + c2 * tt * tt

    p, _ = curve_fit(ring, tt, x, p0=[2 * np.std(x), 1.7, 37.2, 0.0, 0.0, 0.0, 0.0])
    sigma, omega = p[1], p[2]
    # measured at the script's 1 kHz: 5.924 Hz, 4.48 % (at the 120 Hz the jsbsim program defaults to: 5.877 Hz, 4.38 %)
    assert omega / (2 * np.pi) == pytest.approx(5.9246, rel=0.002)
    assert sigma / np.hypot(sigma, omega) == pytest.approx(0.045311, rel=0.02)


def test_every_failure_a_script_or_an_initialisation_file_sets_is_in_its_declared_range(repo):
    """A plain JSBSim run takes a script's <set> as written: the check that Simulation makes at run
    time is made here on the shipped files (failure channels named, values finite and in range)."""
    import math
    import xml.etree.ElementTree as ET

    from afcs.sim.failures import failure_channels
    from afcs.vehicles import get_vehicle

    checked = 0
    for script in sorted((repo / "scripts").glob("*.xml")):
        root = ET.parse(script).getroot()
        aircraft = root.find("use").get("aircraft")
        channels = failure_channels(get_vehicle(aircraft), repo)
        sets = [(s.get("name"), s.get("value"), script.name) for s in root.iter("set")]
        for init in (repo / "aircraft" / aircraft).glob("*.xml"):
            if ET.parse(init).getroot().tag == "initialize":
                sets += [(p.text.strip(), p.get("value"), init.name) for p in ET.parse(init).getroot().iter("property")
                         if p.text]
        for name, value, where in sets:
            if not (name or "").startswith("failures/"):
                continue
            assert name in channels, f"{where}: {name} is not a failure channel of {aircraft}"
            v = float(value)
            ch = channels[name]
            assert math.isfinite(v) and ch.min <= v <= ch.max, f"{where}: {name} = {v} outside [{ch.min}, {ch.max}]"
            checked += 1
    assert checked >= 7                     # the Flight 1862, rudder runaway and hover fault scripts' failures


@pytest.mark.parametrize("name", SCRIPTS)
def test_every_script_command_written_anywhere_gives_the_script_its_own_rate(name):
    """README, docs and the script's own description: each command that runs it says --simulation-rate."""
    texts = {p: p.read_text() for p in [REPO / "README.md", *(REPO / "docs").rglob("*.md"),
                                        REPO / "scripts" / f"{name}.xml"]}
    found = 0
    for path, text in texts.items():
        for line in text.splitlines():
            if f"--script=scripts/{name}.xml" not in line:
                continue
            found += 1
            m = re.search(r"--simulation-rate=([0-9.]+)", line)
            assert m and float(m.group(1)) == pytest.approx(_rate(name)), (path.name, line.strip())
    assert found >= 2, f"{name}: its command is in its description and in the docs"


def test_the_script_rate_is_the_rate_it_runs_at(tmp_path, repo, jsbsim_cli):
    """The flap pulse at its 1 kHz: the 200 Hz output is every fifth step (at 120 Hz it was every step)."""
    d = _run_script("FA18AAW_flap_pulse", tmp_path, repo, jsbsim_cli)
    steps = {round(b - a, 9) for a, b in zip(d["Time"][:50], d["Time"][1:50])}
    assert steps == {0.005}
