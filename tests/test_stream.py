"""FlightGear streaming: FGNetFDM packets decoded by an independent decoder (flightgear-python)."""

import math
import shutil
import socket
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest
from flightgear_python.fdm_v24 import fdm_struct as fg24
from flightgear_python.fdm_v25 import fdm_struct as fg25

from afcs.laws.base import Law
from afcs.scenarios.qballx4 import hover_simulation
from afcs.stream import FDMCodec, FlightGearStream, StreamError, parse_address, streaming


class _Receiver:
    """A UDP receiver draining its socket in a thread, so that no packet is lost to a full buffer
    while a simulation streams faster than real time."""

    def __init__(self):
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        # room for a whole run's packets: the simulation holds the GIL while it streams
        for opt in (getattr(socket, "SO_RCVBUFFORCE", None), socket.SO_RCVBUF):
            if opt is not None:
                try:
                    self.sock.setsockopt(socket.SOL_SOCKET, opt, 16 * 1024 * 1024)
                    break
                except OSError:
                    continue
        self.sock.bind(("127.0.0.1", 0))
        self.sock.settimeout(0.05)
        self.port = self.sock.getsockname()[1]
        self.packets, self._stop = [], threading.Event()
        self._thread = threading.Thread(target=self._loop, daemon=True)
        self._thread.start()

    def _loop(self):
        while not self._stop.is_set():
            try:
                self.packets.append(self.sock.recv(4096))
            except socket.timeout:
                continue
            except OSError:
                return

    def collect(self, quiet=0.2):
        """Every packet received, once none has come for `quiet` s."""
        n = -1
        while n != len(self.packets):
            n = len(self.packets)
            time.sleep(quiet)
        return list(self.packets)

    def close(self):
        self._stop.set()
        self._thread.join()
        self.sock.close()


@pytest.fixture
def rx():
    r = _Receiver()
    yield r
    r.close()


@pytest.mark.parametrize("version,size,ref", [(24, 408, fg24), (25, 552, fg25)])
def test_codec_layout_matches_an_independent_decoder(version, size, ref):
    c = FDMCodec(version)
    values = {"lon_rad": -1.284, "lat_rad": 0.794, "alt_m": 123.5, "phi_rad": 0.1, "theta_rad": -0.2,
              "psi_rad": 3.0, "vcas_kt": 140.0, "v_north_ft_s": 5.0, "a_z_pilot_ft_s2": -32.2,
              "num_engines": 4, "rpm": [1000.0, 1100.0, 1200.0, 1300.0], "num_wheels": 3, "wow": [1, 0, 1],
              "gear_compression": [0.1, 0.0, 0.2], "elevator": -0.5, "spoilers": 0.25, "warp": -3}
    packet = c.encode(values)
    assert len(packet) == c.size == size
    d = ref.parse(packet)
    assert d.version == version
    assert d.lon_rad == values["lon_rad"] and d.lat_rad == values["lat_rad"] and d.alt_m == 123.5
    assert d.phi_rad == pytest.approx(0.1) and d.psi_rad == pytest.approx(3.0)
    assert list(d.rpm) == [1000.0, 1100.0, 1200.0, 1300.0] and list(d.wow) == [1, 0, 1]
    assert d.elevator == -0.5 and d.spoilers == 0.25 and d.warp_s == -3
    assert c.decode(packet)["gear_compression"] == pytest.approx([0.1, 0.0, 0.2])


def test_codec_refuses_other_sizes_and_versions():
    with pytest.raises(ValueError, match="24 or 25"):
        FDMCodec(23)
    with pytest.raises(ValueError, match="408 bytes"):
        FDMCodec(24).decode(b"\0" * 100)
    with pytest.raises(ValueError, match="version 25"):
        FDMCodec(24).decode(FDMCodec(25).encode({})[:408])


class _Truth(Law):
    """Records the simulation's geodetic position and attitude at the stream's send times."""

    measures = ("position/long-gc-rad", "position/lat-geod-rad", "position/h-sl-meters",
                "attitude/phi-rad", "attitude/theta-rad", "attitude/psi-rad")

    def __init__(self, rate_hz):
        self.rate_hz = rate_hz
        self.rows = []

    def step(self, t, m):
        self.rows.append((t, [m[k] for k in self.measures]))
        return {}


@pytest.mark.parametrize("version", [24, 25])
def test_loopback_packets_carry_the_simulation_state(version, rx):
    port = rx.port
    sim, geo = hover_simulation(1.0)
    truth = _Truth(50.0)
    sim.add_law(truth)
    stream = FlightGearStream("127.0.0.1", port, version=version, rate_hz=50.0).attach(sim)
    sim.set("pwm1", 1.002 * geo.hover_pwm)         # a slow tumble, so attitude changes
    assert sim.run(3.0).completed
    packets = rx.collect()
    ref = fg24 if version == 24 else fg25
    assert len(packets) == stream.sent == len(truth.rows)
    assert len(packets) == pytest.approx(3.0 * 50.0, rel=0.05)
    for raw, (_, true) in zip(packets, truth.rows):
        d = ref.parse(raw)
        assert len(raw) == (408 if version == 24 else 552) and d.version == version
        assert (d.lon_rad, d.lat_rad) == pytest.approx(true[:2], abs=1e-12)
        assert d.alt_m == pytest.approx(true[2], abs=1e-9)
        assert (d.phi_rad, d.theta_rad, d.psi_rad) == pytest.approx(true[3:], abs=1e-6)
    assert abs(ref.parse(packets[-1]).theta_rad) > 0.01


def test_rate_is_met_at_sim_rates_it_does_not_divide(rx):
    sim, _ = hover_simulation(1.0, dt=1.0 / 300.0)
    stream = FlightGearStream("127.0.0.1", rx.port, rate_hz=60.0).attach(sim)
    sim.run(5.0)
    assert len(rx.collect()) == stream.sent
    assert stream.sent / 5.0 == pytest.approx(60.0, rel=0.05)


def test_nobody_listening_costs_nothing_and_raises_nothing():
    dead = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    dead.bind(("127.0.0.1", 0))
    port = dead.getsockname()[1]
    dead.close()                                 # a dead receiver: ICMP port unreachable on loopback
    sim, _ = hover_simulation(1.0)
    stream = FlightGearStream("127.0.0.1", port, rate_hz=60.0).attach(sim)
    res = sim.run(3.0)
    assert res.completed
    assert stream.sent + stream.errors == pytest.approx(180, abs=2)


def test_unresolvable_host_is_one_clear_error():
    with pytest.raises(StreamError, match="does not resolve"):
        FlightGearStream("no-such-host.invalid", 5550)
    with pytest.raises(StreamError, match="numeric port"):
        parse_address("localhost:fg")
    with pytest.raises(StreamError, match="24 or 25"):
        FlightGearStream("127.0.0.1", 5550, version=26)


def test_realtime_paces_to_the_wall_clock(rx):
    sim, _ = hover_simulation(1.0)
    FlightGearStream("127.0.0.1", rx.port, rate_hz=30.0, realtime=True).attach(sim)
    t = time.perf_counter()
    sim.run(0.5)
    assert time.perf_counter() - t >= 0.45


def test_scenarios_stream_through_the_context(rx):
    from afcs.scenarios import get_scenario

    with streaming("127.0.0.1", rx.port, rate_hz=20.0) as made:
        get_scenario("qballx4-square").run(leg_time=1.0)
    assert len(made) == 1 and made[0].sent > 0
    assert len(rx.collect()) == made[0].sent
    from afcs.sim import Simulation
    assert Simulation.observers == []


def test_cli_streams_a_run(tmp_path, rx):
    out = subprocess.run([sys.executable, "-m", "afcs.cli", "run", "qballx4-square", "-p", "leg_time=1",
                          "--no-progress", "--out", str(tmp_path), "--fg", f"127.0.0.1:{rx.port}", "--fg-rate", "10"],
                         capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    packets = rx.collect()
    assert packets and all(fg24.parse(p).version == 24 for p in packets)
    assert f"streamed {len(packets)} FGNetFDM v24 packets" in out.stderr
    bad = subprocess.run([sys.executable, "-m", "afcs.cli", "run", "qballx4-square", "--fg", "no-such-host.invalid:5550"],
                         capture_output=True, text=True)
    assert bad.returncode == 2 and "does not resolve" in bad.stderr and bad.stderr.count("\n") <= 2


def test_the_shipped_output_directive_streams_a_plain_jsbsim_run(repo, tmp_path, rx):
    """jsbsim --logdirectivefile=data_output/flightgear.xml sends v24 packets FlightGear can read."""
    directive = (repo / "data_output" / "flightgear.xml").read_text()
    port = rx.port
    # the shipped file, with only its port moved to the receiver's
    moved = tmp_path / "flightgear.xml"
    moved.write_text(directive.replace('port="5550"', f'port="{port}"'))
    assert 'port="5550"' in directive and 'type="FLIGHTGEAR"' in directive
    jsbsim = shutil.which("jsbsim") or str(Path(sys.executable).with_name("jsbsim"))
    run = subprocess.run([jsbsim, f"--root={repo}", "--script=scripts/QballX4_hover_fault.xml",
                          f"--logdirectivefile={moved}", "--end=2"], cwd=repo, capture_output=True, text=True,
                         timeout=120)
    assert run.returncode == 0, run.stderr[-500:]
    packets = rx.collect()
    assert len(packets) >= 100                   # 60 a simulated second
    d = fg24.parse(packets[-1])
    assert d.version == 24 and len(packets[-1]) == 408
    assert d.lat_rad == pytest.approx(math.radians(45.4972), abs=1e-3)


def _sender(ip="127.0.0.1"):
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    s.bind((ip, 0))
    return s


def test_ctrls_codec_matches_an_independent_decoder():
    from flightgear_python.ctrls_v27 import ctrls_struct

    from afcs.stream import decode_ctrls, encode_ctrls

    p = encode_ctrls({"aileron": 0.3, "elevator": -0.4, "rudder": 0.1, "flaps": 0.5,
                      "throttle": [0.9, 0.8, 0.7, 0.6], "gear_handle": 1, "speedup": 1})
    d = ctrls_struct.parse(p)
    assert len(p) == ctrls_struct.sizeof() == 744
    assert (d.aileron, d.elevator, d.rudder, d.flaps) == (0.3, -0.4, 0.1, 0.5)
    assert list(d.throttle) == [0.9, 0.8, 0.7, 0.6]
    assert decode_ctrls(p)["throttle"] == [0.9, 0.8, 0.7, 0.6]


def test_pilot_packets_move_the_controls_as_mapped():
    """CH-47: stick forward (elevator +0.5) is 6.5 cm forward, collective from the first throttle."""
    from afcs.stream import PilotInput, encode_ctrls

    sim = __import__("afcs.sim", fromlist=["Simulation"]).Simulation("CH47")
    sim.set_initial(h=300.0, u=25.0)
    pilot = PilotInput("CH47", 0, fg_host="127.0.0.1").attach(sim)
    tx = _sender()
    bad = [b"\x00" * 10, encode_ctrls({})[:-4], b"\x00\x00\x00\x1a" + encode_ctrls({})[4:]]   # short, cut, v26
    for p in bad:
        tx.sendto(p, ("127.0.0.1", pilot.port))
    tx.sendto(encode_ctrls({"elevator": 0.5, "aileron": -0.25, "rudder": 1.0, "throttle": [0.6]}),
              ("127.0.0.1", pilot.port))
    time.sleep(0.05)
    sim.run(0.1)
    assert sim.get("longitudinal") == pytest.approx(-0.065)
    assert sim.get("lateral") == pytest.approx(-0.0325)
    assert sim.get("pedal") == pytest.approx(0.08)
    assert sim.get("collective") == pytest.approx(0.6 * 0.218)
    assert (pilot.accepted, pilot.rejected, pilot.foreign) == (1, 3, 0)
    pilot.close()


def test_pilot_ignores_packets_from_other_hosts():
    from afcs.stream import PilotInput, encode_ctrls

    sim, geo = hover_simulation(1.0)
    pilot = PilotInput("QballX4", 0, fg_host="127.0.0.1").attach(sim)
    tx = _sender("127.0.0.2")                    # another host (loopback alias)
    tx.sendto(encode_ctrls({"throttle": [1.0]}), ("127.0.0.1", pilot.port))
    time.sleep(0.05)
    res = sim.run(0.2)
    assert pilot.foreign == 1 and pilot.accepted == 0
    assert sim.get("ap/qballx4/altitude-setpoint-m") == 0.0      # untouched
    assert res.completed
    pilot.close()


def test_pilot_refuses_a_vehicle_it_cannot_map():
    from afcs.stream import PilotInput

    with pytest.raises(StreamError, match="no pilot mapping"):
        PilotInput("Container", 0)


def test_fly_needs_a_reachable_flightgear():
    bad = subprocess.run([sys.executable, "-m", "afcs.cli", "fly", "qballx4-square", "--fg", "no-such-host.invalid:5550",
                          "--ctrls", "0"], capture_output=True, text=True)
    assert bad.returncode == 2 and "does not resolve" in bad.stderr


def test_a_coupled_run_streams_both_bodies_on_two_ports():
    """The Chinook on PORT, its container on PORT + 1, each packet where its body is."""
    from afcs.model.slings import suspension
    from afcs.sim import Simulation
    from afcs.sim.coupled import CoupledSimulation

    a, b = _Receiver(), _Receiver()
    try:
        if b.port != a.port + 1:                 # need two neighbouring ports
            b.close()
            b = _Receiver.__new__(_Receiver)
            b.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
            b.sock.bind(("127.0.0.1", a.port + 1))
            b.sock.settimeout(0.05)
            b.port, b.packets, b._stop = a.port + 1, [], threading.Event()
            b._thread = threading.Thread(target=b._loop, daemon=True)
            b._thread.start()
        heli = Simulation("CH47", dt=1.0 / 400.0)
        heli.set("propulsion/ch47/solidity", 0.0)
        heli.set_initial(lat=0.9, lon=0.08, h=40000.0)
        box = Simulation("Container", dt=1.0 / 400.0)
        box.set_initial(lat=0.9, lon=0.08, h=40000.0 - 5.0)
        pair = CoupledSimulation(heli, box, suspension(2))
        with streaming("127.0.0.1", a.port, rate_hz=20.0) as made:
            pair.run(1.0)
        assert len(made) == 2 and all(s.sent == 21 for s in made)
        top, bottom = fg24.parse(a.collect()[-1]), fg24.parse(b.collect()[-1])
        assert top.alt_m - bottom.alt_m == pytest.approx(5.0, abs=0.05)
        assert len(a.packets) == len(b.packets) == 21
    finally:
        a.close()
        b.close()


def test_the_pilot_flies_the_helicopter_of_a_coupled_run():
    """PilotInput as a law of a coupled run: it writes the CH-47's stick like any of its laws."""
    from afcs.model.slings import suspension
    from afcs.sim import Simulation
    from afcs.sim.coupled import CoupledSimulation
    from afcs.stream import PilotInput, encode_ctrls

    heli = Simulation("CH47", dt=1.0 / 400.0)
    heli.set_initial(lat=0.9, lon=0.08, h=2000.0)
    box = Simulation("Container", dt=1.0 / 400.0)
    box.set_initial(lat=0.9, lon=0.08, h=2000.0 - 5.0)
    pair = CoupledSimulation(heli, box, suspension(2))
    pilot = PilotInput("CH47", 0)
    pair.add_law(pilot)
    tx = _sender()
    tx.sendto(encode_ctrls({"elevator": -1.0, "throttle": [0.5]}), ("127.0.0.1", pilot.port))
    time.sleep(0.05)
    pair.run(0.05)
    assert heli.get("longitudinal") == pytest.approx(0.13) and heli.get("collective") == pytest.approx(0.109)
    pilot.close()


def test_values_beyond_their_fields_skip_the_packet_not_the_run(rx):
    """A diverged state (beyond float32, or NaN) is not sent, and counted; the
    run goes on and keeps its result (it used to die with OverflowError)."""
    sim, _ = hover_simulation(1.0)
    stream = FlightGearStream("127.0.0.1", rx.port, rate_hz=50.0).attach(sim)
    read, clock = stream._read, {"t": 0.0}

    class _Clock(Law):
        rate_hz = 400.0

        def step(self, t, m):
            clock["t"] = t
            return {}

    sim._laws.insert(0, (_Clock(), 1, [], [], None))
    # between 1 and 2 s the state is absurd: huge first, then NaN
    stream._read = lambda: ([v * 1e40 for v in read()] if 1.0 <= clock["t"] < 1.5 else
                            [math.nan] * len(read()) if 1.5 <= clock["t"] < 2.0 else read())
    res = sim.run(3.0)
    assert res.completed and res.timeseries["t"].iloc[-1] == pytest.approx(3.0)
    assert stream.unpackable == pytest.approx(50, abs=2)
    assert len(rx.collect()) == stream.sent == pytest.approx(100, abs=2)


def test_pilot_values_beyond_the_controls_range_are_clipped_and_counted():
    """Stick and throttle at 1e6 (finite, absurd) are the stick and throttle at their stops."""
    from afcs.stream import PilotInput, encode_ctrls

    sim, _ = hover_simulation(1.0)
    pilot = PilotInput("QballX4", 0, fg_host="127.0.0.1").attach(sim)
    tx = _sender()
    tx.sendto(encode_ctrls({"aileron": 1e6, "elevator": -1e6, "throttle": [1e6]}), ("127.0.0.1", pilot.port))
    time.sleep(0.05)
    res = sim.run(0.5)
    assert sim.get("ap/qballx4/phi-setpoint-rad") == pytest.approx(0.3)
    assert sim.get("ap/qballx4/theta-setpoint-rad") == pytest.approx(0.3)
    assert sim.get("ap/qballx4/altitude-setpoint-m") == pytest.approx(5.0)
    assert (pilot.accepted, pilot.clipped, pilot.rejected) == (1, 1, 0)
    assert res.completed and abs(res.timeseries["phi"]).max() < math.radians(30.0)
    # a packet within range is not counted as clipped
    tx.sendto(encode_ctrls({"aileron": 0.1, "throttle": [0.2]}), ("127.0.0.1", pilot.port))
    time.sleep(0.05)
    sim.run(0.1)
    assert (pilot.accepted, pilot.clipped) == (2, 1)
    assert sim.get("ap/qballx4/altitude-setpoint-m") == pytest.approx(1.0)
    pilot.close()


_PILOT_CASES = {   # vehicle: (trim condition, JSBSim rate in Hz, the packet fields that hold the trim)
    "B747RECOVER": (dict(airspeed=130.0, altitude=1000.0), 120.0),
    "Aerosonde": (dict(airspeed=25.0, altitude=500.0), 120.0),
    "FA18AAW": (dict(airspeed=190.0, altitude=3000.0), 1000.0),
    "CH47": (dict(airspeed=20.0, altitude=300.0), 400.0),
    "QballX4": (None, 400.0),
}


@pytest.fixture(scope="module")
def pilot_trims():
    from afcs.model import load, trim
    from afcs.model.trim import Condition

    return {v: trim(load(v), Condition(**c)) for v, (c, _) in _PILOT_CASES.items() if c}


def _fly_packet(vehicle, trims, packet, duration):
    """Body rates (p, q, r, rad/s) after `duration` s of one FlightGear packet on the pilot map."""
    from afcs.sim import Simulation
    from afcs.stream import PilotInput, encode_ctrls

    cond, rate = _PILOT_CASES[vehicle]
    if vehicle == "QballX4":
        sim, _ = hover_simulation(1.0)
    else:
        sim = Simulation(vehicle, dt=1.0 / rate)
        sim.set_trim(trims[vehicle])
    pilot = PilotInput(vehicle, 0, fg_host="127.0.0.1").attach(sim)
    tx = _sender()
    # levers where the trim has them, so that only the axis under test moves
    throttle = [0.5] * 4
    if vehicle == "QballX4":
        throttle = [1.0 / 5.0]                        # 1 m altitude set point
    elif vehicle == "CH47":
        throttle = [trims[vehicle].inputs["fcs/ch47/collective-cm"] / 0.218]
    else:
        for prop in ("fcs/throttle-cmd-norm", "fcs/throttle-cmd-norm[1]"):
            if prop in trims[vehicle].inputs:
                throttle = [trims[vehicle].inputs[prop]] * 4
    tx.sendto(encode_ctrls({"throttle": throttle, **packet}), ("127.0.0.1", pilot.port))
    time.sleep(0.05)
    res = sim.run(duration)
    pilot.close()
    tx.close()
    assert pilot.accepted == 1
    last = res.timeseries.iloc[-1]
    return last["p"], last["q"], last["r"]


@pytest.mark.parametrize("vehicle", sorted(_PILOT_CASES))
def test_each_pilot_map_pitches_rolls_and_yaws_the_way_the_stick_and_pedals_go(vehicle, pilot_trims):
    """FlightGear's conventions on every mapped vehicle: stick pushed (elevator +), the nose pitches
    down; stick right, it rolls right; right pedal, it yaws right. Two packets either side of centre,
    compared, so that the trim's own inputs do not matter. The rates are read early on the aeroplanes
    (0.15 s), where the surfaces' own moments act: the Aerosonde's rudder rolls it so hard (B&M's
    C_l,delta_r) that the roll turns it the other way within 0.6 s."""
    from afcs.stream.pilot import PILOT_MAPS

    fields = {f for _, f, *_ in PILOT_MAPS[vehicle]}
    duration = 0.6 if vehicle in ("CH47", "QballX4") else 0.15
    for field, axis, sign in (("elevator", 1, -1), ("aileron", 0, +1), ("rudder", 2, +1)):
        if field not in fields:
            continue
        plus = _fly_packet(vehicle, pilot_trims, {field: 0.3}, duration)[axis]
        minus = _fly_packet(vehicle, pilot_trims, {field: -0.3}, duration)[axis]
        assert sign * (plus - minus) > 1e-3, (field, plus, minus)     # rad/s, deterministic runs


def test_the_fa18aaw_stick_and_pedals_reach_the_surface_stops_the_model_has(pilot_trims):
    """The map's travel is read from the model: full pull is the stabilator's nose-up stop, full
    right stick the aileron's, full right pedal the rudder's (nose right: negative in JSBSim), and a
    stop changed in the model is the stop the pilot reaches."""
    from afcs.sim import Simulation
    from afcs.stream import PilotInput, encode_ctrls

    sim = Simulation("FA18AAW", dt=1.0 / 1000.0)
    sim.set_trim(pilot_trims["FA18AAW"])
    sim.set("fcs/fa18/rudder-max-rad", 0.3)
    pilot = PilotInput("FA18AAW", 0, fg_host="127.0.0.1").attach(sim)
    tx = _sender()
    tx.sendto(encode_ctrls({"elevator": -1.0, "aileron": 1.0, "rudder": 1.0, "throttle": [0.5]}),
              ("127.0.0.1", pilot.port))
    time.sleep(0.05)
    sim.run(0.01)
    pilot.close()
    tx.close()
    assert pilot.accepted == 1
    assert sim.get("fcs/stabilator-cmd-rad") == pytest.approx(sim.get("fcs/fa18/stabilator-min-rad"))
    assert sim.get("fcs/stabilator-cmd-rad") == pytest.approx(-math.radians(24.0))
    assert sim.get("fcs/aileron-cmd-rad") == pytest.approx(sim.get("fcs/fa18/aileron-max-rad"))
    assert sim.get("fcs/rudder-cmd-rad") == pytest.approx(-0.3)
