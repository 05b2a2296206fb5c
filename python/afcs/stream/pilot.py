"""A pilot in the loop: FlightGear's FGNetCtrls packets moved onto a vehicle's pilot inputs.

:class:`PilotInput` is a law that listens on a UDP port (127.0.0.1 unless the
user names another address) and takes packets only from the configured
FlightGear host. Each step it reads what has arrived, keeps the newest valid
packet and writes the mapped inputs; malformed packets, other versions and
other senders are counted and ignored. Added after a scenario's own laws, it
overrides them on the channels it maps (the laws run in order, the last
write stands), so a person flies the scenario, failures included.

FlightGear sends with ``--native-ctrls=socket,out,30,HOST,PORT,udp``.
"""

from __future__ import annotations

import math
import socket

from ..laws.base import Law
from .ctrls import decode_ctrls
from .flightgear import StreamError

#: vehicle -> [(signal or property it writes, ctrls field, array index or None, scale, offset)].
#: A scale may name a property of the model (``"-fcs/fa18/rudder-max-rad"``: minus its value),
#: read as the vehicle flies, so that the map keeps to the travel the model has.
#: FlightGear's conventions: aileron +1 right, elevator +1 pushed forward (nose down),
#: rudder +1 right pedal (nose right), throttles and flaps 0..1. JSBSim's rudder command is
#: positive trailing edge left (nose left), hence the negative scales on the rudders.
#: tests/test_stream.py flies each map: push, right stick and right pedal pitch the nose down,
#: roll right and yaw right.
PILOT_MAPS = {
    "B747RECOVER": [("elevator_cmd", "elevator", None, 1.0, 0.0), ("aileron_cmd", "aileron", None, 1.0, 0.0),
                    ("rudder_cmd", "rudder", None, -1.0, 0.0),
                    *[(f"throttle{n}", "throttle", n - 1, 1.0, 0.0) for n in range(1, 5)],
                    ("flap_cmd", "flaps", None, math.radians(30.0), 0.0)],
    # a pilot through the fault-tolerant laws (afcs.laws.ndi): stick and pedals command them, they fly
    "B747RECOVER-ftc": [("pilot_engaged", None, None, 0.0, 1.0), ("pilot_roll", "aileron", None, 1.0, 0.0),
                        ("pilot_pitch", "elevator", None, -1.0, 0.0), ("pilot_yaw", "rudder", None, 1.0, 0.0),
                        ("pilot_thrust", "throttle", 0, 1.0, 0.0)],
    # stick travel of systems/CH47-controls.xml: longitudinal and lateral +-13 cm (aft positive),
    # pedals +-8 cm, collective 0-21.8 cm on the first throttle lever
    "CH47": [("longitudinal", "elevator", None, -0.13, 0.0), ("lateral", "aileron", None, 0.13, 0.0),
             ("pedal", "rudder", None, 0.08, 0.0), ("collective", "throttle", 0, 0.218, 0.0)],
    # through the on-board stabiliser: stick to attitude set points (+-0.3 rad, nose-up positive),
    # the throttle lever to a height of 0-5 m
    "QballX4": [("ap/qballx4/engage", None, None, 0.0, 1.0),
                ("ap/qballx4/phi-setpoint-rad", "aileron", None, 0.3, 0.0),
                ("ap/qballx4/theta-setpoint-rad", "elevator", None, -0.3, 0.0),
                ("ap/qballx4/altitude-setpoint-m", "throttle", 0, 5.0, 0.0)],
    # normalised surfaces of systems/Aerosonde-controls.xml (elevator +1 trailing edge down)
    "Aerosonde": [("fcs/elevator-cmd-norm", "elevator", None, 1.0, 0.0),
                  ("fcs/aileron-cmd-norm", "aileron", None, 1.0, 0.0),
                  ("fcs/rudder-cmd-norm", "rudder", None, -1.0, 0.0),
                  ("fcs/throttle-cmd-norm", "throttle", 0, 1.0, 0.0)],
    # surfaces in rad, to the travel of systems/FA18AAW-controls.xml: full pull is the stabilator's
    # nose-up stop (its smaller nose-down stop clips a full push), aileron and rudder to theirs
    "FA18AAW": [("fcs/stabilator-cmd-rad", "elevator", None, "-fcs/fa18/stabilator-min-rad", 0.0),
                ("fcs/aileron-cmd-rad", "aileron", None, "fcs/fa18/aileron-max-rad", 0.0),
                ("fcs/rudder-cmd-rad", "rudder", None, "-fcs/fa18/rudder-max-rad", 0.0),
                ("fcs/throttle-cmd-norm", "throttle", 0, 1.0, 0.0)],
}


#: FGNetCtrls' documented ranges of the fields the maps read (net_ctrls.hxx): a packet
#: outside them is clipped to them and counted in :attr:`PilotInput.clipped`.
FIELD_RANGES = {"aileron": (-1.0, 1.0), "elevator": (-1.0, 1.0), "rudder": (-1.0, 1.0),
                "throttle": (0.0, 1.0), "flaps": (0.0, 1.0)}


class PilotInput(Law):
    """Controls from FlightGear onto a vehicle.

    Parameters
    ----------
    vehicle : str
        Which :data:`PILOT_MAPS` entry to use.
    port : int
        UDP port to listen on.
    fg_host : str
        The FlightGear host whose packets are accepted (resolved now).
    listen : str
        Address to bind; 127.0.0.1 by default.
    mapping : str, optional
        The :data:`PILOT_MAPS` entry, when not the vehicle's own (e.g.
        ``"B747RECOVER-ftc"``: the pilot commands the fault-tolerant laws).
    rate_hz : float
        How often the socket is read and the inputs written, Hz. The law
        is ``rate_free``: on a vehicle whose JSBSim rate it does not divide
        (the B747RECOVER's 120 Hz for the default 50 Hz), it runs at the
        nearest rate that does (60 Hz there), and `rate_hz` says which.

    Attributes
    ----------
    received, accepted, rejected, foreign : int
        Datagrams read; valid v27 packets used; malformed or wrong-version
        ones (or with a mapped field not finite); ones from another host.
    clipped : int
        Accepted packets with a mapped field outside its documented range
        (:data:`FIELD_RANGES`), used clipped to it: a stick at 1e6 is a
        stick at its stop, not a command that flips the vehicle.
    """

    #: No dynamics tied to the rate: the simulation may run it at the nearest whole divisor of its rate.
    rate_free = True

    def __init__(self, vehicle, port, fg_host="127.0.0.1", listen="127.0.0.1", rate_hz=50.0, mapping=None):
        mapping = mapping or vehicle
        if mapping not in PILOT_MAPS:
            raise StreamError(f"no pilot mapping for {mapping!r}; known: {', '.join(sorted(PILOT_MAPS))}")
        self.map = PILOT_MAPS[mapping]
        self.commands = tuple(sig for sig, *_ in self.map)
        # the scales that name a property: (sign, property) read with the measurements
        self._scales = [_scale(sc) for _, _, _, sc, _ in self.map]
        # the commands are read back, to leave them alone until a packet comes
        self.measures = self.commands + tuple(sorted({p for _, p in self._scales if p} - set(self.commands)))
        try:
            self.fg_ip = socket.getaddrinfo(fg_host, None, socket.AF_INET, socket.SOCK_DGRAM)[0][4][0]
        except (socket.gaierror, UnicodeError) as exc:
            raise StreamError(f"FlightGear host {fg_host!r} does not resolve: {exc}") from None
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        try:
            self.sock.bind((listen, int(port)))
        except OSError as exc:
            self.sock.close()
            raise StreamError(f"cannot listen for controls on {listen}:{port}: {exc}") from None
        self.sock.setblocking(False)
        self.port = self.sock.getsockname()[1]
        self.rate_hz = float(rate_hz)
        self.received = self.accepted = self.rejected = self.foreign = self.clipped = 0
        self.latest = None
        self.started = False        # stepped at least once
        self.interrupted = False    # set by a Ctrl-C handler: the next step ends the session
        self._ranges = [FIELD_RANGES[f] for _, f, _, _, _ in self.map if f is not None]

    def close(self):
        self.sock.close()

    def _poll(self):
        while True:
            try:
                data, (ip, _) = self.sock.recvfrom(2048)
            except (BlockingIOError, InterruptedError):
                return
            except OSError:
                return
            self.received += 1
            if ip != self.fg_ip:
                self.foreign += 1
                continue
            try:
                pkt = decode_ctrls(data)
            except ValueError:
                self.rejected += 1
                continue
            values = [pkt[f] if i is None else pkt[f][i] for _, f, i, _, _ in self.map if f is not None]
            if not all(math.isfinite(v) for v in values):
                self.rejected += 1
                continue
            held = [min(max(v, lo), hi) for v, (lo, hi) in zip(values, self._ranges)]
            if held != values:
                self.clipped += 1
            self.accepted += 1
            self.latest = held

    def step(self, t, m):
        self.started = True
        if self.interrupted:
            # raised here, in Python between two steps, not inside a C++ call that could swallow it
            raise KeyboardInterrupt("the pilot ended the session")
        self._poll()
        if self.latest is None:
            # before the first packet: the inputs stay as the scenario set them
            return {sig: m[sig] for sig in self.commands}
        out = {}
        values = iter(self.latest)
        for (sig, field, _, _, off), scale in zip(self.map, self.scales(m)):
            out[sig] = off if field is None else off + scale * next(values)
        return out

    def scales(self, m):
        """Each map entry's scale, those that name a property read from the measurements `m`."""
        return [scale * m[prop] if prop else scale for scale, prop in self._scales]

    def attach(self, sim):
        """Add to `sim`, after its own laws (it overrides them on its channels)."""
        sim.add_law(self)
        return self


def _scale(scale):
    """``(factor, None)`` for a number, ``(+-1, property)`` for a property's name (``-`` for minus it).

    Examples
    --------
    >>> _scale(0.13), _scale("-fcs/fa18/rudder-max-rad")
    ((0.13, None), (-1.0, 'fcs/fa18/rudder-max-rad'))
    """
    if isinstance(scale, str):
        return (-1.0, scale[1:]) if scale.startswith("-") else (1.0, scale)
    return float(scale), None


__all__ = ["FIELD_RANGES", "PILOT_MAPS", "PilotInput"]
