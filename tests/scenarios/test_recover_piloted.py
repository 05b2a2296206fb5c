"""A pilot flying the damaged B747RECOVER through the fault-tolerant laws (book ch. 7 section 6).

The laws are an augmentation: the stick commands a bank rate and a flight-path rate whose targets
they hold when it is centred (rate command, attitude hold), the pedals a sideslip, the lever the
thrust, the allocation behind. FlightGear is stood in for by a law that sends scripted FGNetCtrls
packets on loopback at simulation times, to the pilot input afcs fly attaches."""

import math
import socket

import pytest

from afcs.laws.base import Law
from afcs.scenarios import get_scenario
from afcs.sim.simulation import Simulation
from afcs.stream import PilotInput, encode_ctrls

ENGAGE, ROLL_ON, ROLL_OFF, PEDAL_ON, PEDAL_OFF = 90.0, 100.0, 104.0, 115.0, 120.0


class _FlightGear(Law):
    """Scripted controls: centred from ENGAGE, right stick 0.5 for 4 s, right pedal 0.5 for 5 s."""

    rate_free = True
    rate_hz = 20.0
    measures = ()
    commands = ()

    def __init__(self, port):
        self.port = port
        self.tx = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)

    def step(self, t, m):
        if t >= ENGAGE:
            aileron = 0.5 if ROLL_ON <= t < ROLL_OFF else 0.0
            rudder = 0.5 if PEDAL_ON <= t < PEDAL_OFF else 0.0
            self.tx.sendto(encode_ctrls({"aileron": aileron, "elevator": 0.0, "rudder": rudder,
                                         "throttle": [0.85]}), ("127.0.0.1", self.port))
        return {}


def _fly(failure):
    pilot = PilotInput("B747RECOVER", 0, mapping="B747RECOVER-ftc")
    fg = _FlightGear(pilot.port)

    def take_controls(sim):
        sim.add_law(fg)
        pilot.attach(sim)

    Simulation.observers.append(take_controls)
    try:
        r = get_scenario(f"recover-{failure}").run(control="andi", duration=135.0)
    finally:
        Simulation.observers.remove(take_controls)
        pilot.close()
        fg.tx.close()
    return r.timeseries, pilot


def test_the_pilot_packets_command_the_laws_not_the_surfaces():
    pilot = PilotInput("B747RECOVER", 0, mapping="B747RECOVER-ftc")
    tx = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    tx.sendto(encode_ctrls({"aileron": 0.5, "elevator": -0.4, "rudder": 0.3, "throttle": [0.7]}),
              ("127.0.0.1", pilot.port))
    import time

    time.sleep(0.05)
    out = pilot.step(0.0, {c: 0.0 for c in pilot.measures})
    tx.close()
    pilot.close()
    assert out == pytest.approx({"pilot_engaged": 1.0, "pilot_roll": 0.5, "pilot_pitch": 0.4, "pilot_yaw": 0.3,
                                 "pilot_thrust": 0.7})                  # pull is pitch up


@pytest.mark.parametrize("failure", ["rudder-runaway", "flight1862"])
def test_rate_command_attitude_hold_on_the_damaged_aircraft(failure):
    df, pilot = _fly(failure)
    assert pilot.accepted > 100 and pilot.rejected == 0
    on = df[df["t"] >= ENGAGE + 1.0]
    assert (on["piloted"] == 1.0).all() and (df[df["t"] < ENGAGE - 1.0]["piloted"] == 0.0).all()

    def at(t, col):
        return float(df.iloc[(df["t"] - t).abs().argmin()][col])

    # 0.5 stick for 4 s at 10 deg/s full stick: 20 deg more bank, then held with the stick centred
    target = at(ROLL_ON - 0.5, "phi") + math.radians(20.0)
    assert at(ROLL_OFF + 1.0, "phi_cmd") == pytest.approx(target, abs=math.radians(1.0))
    held = df[(df["t"] > ROLL_OFF + 4.0) & (df["t"] < PEDAL_ON)]
    assert (held["phi"] - target).abs().max() < math.radians(1.5), failure
    # the flight path held through it: height within 30 m
    level = df[(df["t"] > ENGAGE) & (df["t"] < PEDAL_ON)]
    assert level["h"].max() - level["h"].min() < 30.0
    # right pedal 0.5: 2.5 deg of sideslip nose right (negative), and back when released
    before = df[(df["t"] > PEDAL_ON - 3.0) & (df["t"] < PEDAL_ON)]["beta"].mean()
    during = df[(df["t"] > PEDAL_OFF - 2.0) & (df["t"] < PEDAL_OFF)]["beta"].mean()
    assert during - before == pytest.approx(-math.radians(2.5), abs=math.radians(1.0)), failure
