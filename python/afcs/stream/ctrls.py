"""FlightGear's native controls packet (FGNetCtrls), version 27, on :mod:`struct`.

What FlightGear sends with ``--native-ctrls=socket,out,30,HOST,PORT,udp``:
the pilot's stick, pedals, throttles, flaps... (``src/Network/net_ctrls.hxx``),
744 bytes in network byte order. Fields, in order::

    version, padding                                        uint32, 4 bytes
    aileron, elevator, rudder (-1..1), aileron_trim, elevator_trim,
    rudder_trim, flaps (0..1), spoilers, speedbrake           double x9
    flaps_power, flap_motor_ok, num_engines                  uint32 x3
    master_bat[4], master_alt[4], magnetos[4], starter_power[4]   uint32
    padding                                                  4 bytes
    throttle[4], mixture[4], condition[4] (0..1)             double
    fuel_pump_power[4]                                       uint32
    prop_advance[4]                                          double
    feed_tank_to[4], reverse[4], engine_ok[4], mag_left_ok[4], mag_right_ok[4],
    spark_plugs_ok[4], oil_press_status[4], fuel_pump_ok[4]  uint32
    num_tanks, fuel_selector[8], xfer_pump[5], cross_feed    uint32
    padding                                                  4 bytes
    brake_left, brake_right, copilot_brake_left, copilot_brake_right,
    brake_parking                                            double x5
    gear_handle, master_avionics                             uint32 x2
    comm_1, comm_2, nav_1, nav_2, wind_speed_kt, wind_dir_deg, turbulence_norm,
    temp_c, press_inhg, hground_m, magvar_deg                double x11
    icing, speedup, freeze                                   uint32 x3
    reserved[25]                                             uint32
"""

from __future__ import annotations

import struct

VERSION = 27

_FIELDS = (
    [("version", "I", 1), (None, "4x", 0)]
    + [(n, "d", 1) for n in ("aileron", "elevator", "rudder", "aileron_trim", "elevator_trim", "rudder_trim",
                              "flaps", "spoilers", "speedbrake")]
    + [(n, "I", 1) for n in ("flaps_power", "flap_motor_ok", "num_engines")]
    + [(n, "I", 4) for n in ("master_bat", "master_alt", "magnetos", "starter_power")]
    + [(None, "4x", 0)]
    + [(n, "d", 4) for n in ("throttle", "mixture", "condition")]
    + [("fuel_pump_power", "I", 4), ("prop_advance", "d", 4)]
    + [(n, "I", 4) for n in ("feed_tank_to", "reverse", "engine_ok", "mag_left_ok", "mag_right_ok",
                              "spark_plugs_ok", "oil_press_status", "fuel_pump_ok")]
    + [("num_tanks", "I", 1), ("fuel_selector", "I", 8), ("xfer_pump", "I", 5), ("cross_feed", "I", 1),
       (None, "4x", 0)]
    + [(n, "d", 1) for n in ("brake_left", "brake_right", "copilot_brake_left", "copilot_brake_right",
                              "brake_parking")]
    + [("gear_handle", "I", 1), ("master_avionics", "I", 1)]
    + [(n, "d", 1) for n in ("comm_1", "comm_2", "nav_1", "nav_2", "wind_speed_kt", "wind_dir_deg",
                              "turbulence_norm", "temp_c", "press_inhg", "hground_m", "magvar_deg")]
    + [(n, "I", 1) for n in ("icing", "speedup", "freeze")]
    + [("reserved", "I", 25)]
)

_STRUCT = struct.Struct("!" + "".join(t if n == 0 else (f"{n}{t}" if n > 1 else t) for _, t, n in _FIELDS))
#: Bytes in a v27 packet.
SIZE = _STRUCT.size


def encode_ctrls(values):
    """A v27 packet from a dict of fields (missing ones zero; arrays as sequences).

    Examples
    --------
    >>> p = encode_ctrls({"elevator": -0.25, "throttle": [0.8, 0.8]})
    >>> len(p), decode_ctrls(p)["elevator"], decode_ctrls(p)["throttle"][:2]
    (744, -0.25, [0.8, 0.8])
    """
    flat = []
    for name, typ, n in _FIELDS:
        if name is None:
            continue
        zero = 0 if typ == "I" else 0.0
        v = VERSION if name == "version" else values.get(name)
        if n == 1:
            flat.append(zero if v is None else v)
        else:
            v = [] if v is None else list(v)[:n]
            flat.extend(v + [zero] * (n - len(v)))
    return _STRUCT.pack(*flat)


def decode_ctrls(packet):
    """The fields of a v27 packet; ValueError for another size or version."""
    if len(packet) != SIZE:
        raise ValueError(f"FGNetCtrls v{VERSION} packets are {SIZE} bytes, got {len(packet)}")
    flat = _STRUCT.unpack(packet)
    if flat[0] != VERSION:
        raise ValueError(f"FGNetCtrls version {flat[0]}, expected {VERSION}")
    out, k = {}, 0
    for name, _, n in _FIELDS:
        if name is None:
            continue
        out[name] = flat[k] if n == 1 else list(flat[k:k + n])
        k += n
    return out


__all__ = ["SIZE", "VERSION", "decode_ctrls", "encode_ctrls"]
