"""FlightGear's native FDM packet (FGNetFDM), versions 24 and 25, on :mod:`struct`.

The layout is FlightGear's ``src/Network/net_fdm.hxx``: network byte order,
no padding beyond the 4 bytes after the version. Version 24 is 408 bytes
(what JSBSim's FLIGHTGEAR output sends); version 25 (FlightGear 2020.3 and
later) adds per-tank data after ``fuel_quantity``, 552 bytes. FlightGear
drops packets whose version differs from its own.

Fields, in order (units in the name; arrays of 4 engines, 4 tanks, 3 wheels)::

    version, padding                                   uint32, uint32
    lon_rad, lat_rad (geodetic), alt_m (above sea)      double x3
    agl_m, phi_rad, theta_rad, psi_rad, alpha_rad, beta_rad,
    phidot_rad_s, thetadot_rad_s, psidot_rad_s,         (Euler angle rates)
    vcas_kt, climb_rate_ft_s, v_north_ft_s, v_east_ft_s, v_down_ft_s,
    v_body_u_ft_s, v_body_v_ft_s, v_body_w_ft_s,
    a_x_pilot_ft_s2, a_y_pilot_ft_s2, a_z_pilot_ft_s2,
    stall_warning, slip_deg                             float x22
    num_engines, eng_state[4]                           uint32
    rpm, fuel_flow_gph, fuel_px_psi, egt_degf, cht_degf, mp_osi, tit, oil_temp_degf,
    oil_px_psi                                          float[4] each
    num_tanks, fuel_quantity[4]                         uint32, float
    (v25) tank_selected[4], capacity_m3[4], unusable_m3[4], density_kgpm3[4],
    level_m3[4]                                         uint32, double x4
    num_wheels, wow[3]                                  uint32
    gear_pos[3], gear_steer[3], gear_compression[3]     float
    cur_time (unix s), warp (s)                         uint32, int32
    visibility_m, elevator, elevator_trim_tab, left_flap, right_flap,
    left_aileron, right_aileron, rudder, nose_wheel, speedbrake, spoilers   float x11
"""

from __future__ import annotations

import struct

ENGINES, TANKS, WHEELS = 4, 4, 3

_HEAD = [("version", "I", 1), ("padding", "I", 1), ("lon_rad", "d", 1), ("lat_rad", "d", 1),
         ("alt_m", "d", 1)]
_FLOATS = ["agl_m", "phi_rad", "theta_rad", "psi_rad", "alpha_rad", "beta_rad", "phidot_rad_s",
           "thetadot_rad_s", "psidot_rad_s", "vcas_kt", "climb_rate_ft_s", "v_north_ft_s", "v_east_ft_s",
           "v_down_ft_s", "v_body_u_ft_s", "v_body_v_ft_s", "v_body_w_ft_s", "a_x_pilot_ft_s2",
           "a_y_pilot_ft_s2", "a_z_pilot_ft_s2", "stall_warning", "slip_deg"]
_ENGINE = ["rpm", "fuel_flow_gph", "fuel_px_psi", "egt_degf", "cht_degf", "mp_osi", "tit", "oil_temp_degf",
           "oil_px_psi"]
_TANKS_V25 = [("tank_selected", "I", TANKS), ("capacity_m3", "d", TANKS), ("unusable_m3", "d", TANKS),
              ("density_kgpm3", "d", TANKS), ("level_m3", "d", TANKS)]
_TAIL = ["visibility_m", "elevator", "elevator_trim_tab", "left_flap", "right_flap", "left_aileron",
         "right_aileron", "rudder", "nose_wheel", "speedbrake", "spoilers"]


def _layout(version):
    f = list(_HEAD) + [(n, "f", 1) for n in _FLOATS]
    f += [("num_engines", "I", 1), ("eng_state", "I", ENGINES)] + [(n, "f", ENGINES) for n in _ENGINE]
    f += [("num_tanks", "I", 1), ("fuel_quantity", "f", TANKS)]
    if version == 25:
        f += _TANKS_V25
    f += [("num_wheels", "I", 1), ("wow", "I", WHEELS), ("gear_pos", "f", WHEELS), ("gear_steer", "f", WHEELS),
          ("gear_compression", "f", WHEELS), ("cur_time", "I", 1), ("warp", "i", 1)]
    f += [(n, "f", 1) for n in _TAIL]
    return tuple(f)


class FDMCodec:
    """Encoder and decoder of one FGNetFDM version.

    Parameters
    ----------
    version : {24, 25}

    Examples
    --------
    >>> c = FDMCodec(24)
    >>> c.size
    408
    >>> packet = c.encode({"lat_rad": 0.8, "phi_rad": 0.1, "rpm": [1000.0, 0, 0, 0]})
    >>> d = c.decode(packet)
    >>> d["version"], d["lat_rad"], round(d["phi_rad"], 6), d["rpm"][0]
    (24, 0.8, 0.1, 1000.0)
    """

    VERSIONS = (24, 25)

    def __init__(self, version=24):
        if version not in self.VERSIONS:
            raise ValueError(f"FGNetFDM version {version!r}: 24 or 25")
        self.version = version
        self.fields = _layout(version)
        self._struct = struct.Struct("!" + "".join(f"{n}{t}" if n > 1 else t for _, t, n in self.fields))
        self.size = self._struct.size
        self._defaults = []
        self._offsets = {}
        k = 0
        for name, typ, n in self.fields:
            zero = 0 if typ in "Ii" else 0.0
            self._defaults.append((name, n, zero, typ in "Ii"))
            self._offsets[name] = (k, n, typ in "Ii")
            k += n
        self.template = self._flat({})

    def slot(self, name, index=0):
        """Position of a field (element `index` of an array) in the flat value list, and if it is an integer."""
        k, n, integer = self._offsets[name]
        if not 0 <= index < n:
            raise IndexError(f"{name} has {n} elements")
        return k + index, integer

    def pack(self, flat):
        """A packet from a complete flat value list (the fast path: start from :attr:`template`)."""
        return self._struct.pack(*flat)

    def encode(self, values):
        """A packet from a dict of field values (missing fields are zero; arrays as sequences)."""
        return self._struct.pack(*self._flat(values))

    def _flat(self, values):
        flat = []
        for name, n, zero, integer in self._defaults:
            v = values.get(name)
            if name == "version":
                v = self.version
            if n == 1:
                v = zero if v is None else v
                flat.append(int(round(v)) if integer else v)
            else:
                v = [] if v is None else list(v)[:n]
                if integer:
                    v = [int(round(x)) for x in v]
                flat.extend(v + [zero] * (n - len(v)))
        return flat

    def decode(self, packet):
        """The fields of a packet (ValueError if its size or version is not this codec's)."""
        if len(packet) != self.size:
            raise ValueError(f"FGNetFDM v{self.version} packets are {self.size} bytes, got {len(packet)}")
        flat = self._struct.unpack(packet)
        if flat[0] != self.version:
            raise ValueError(f"packet version {flat[0]}, expected {self.version}")
        out, k = {}, 0
        for name, _, n in self.fields:
            out[name] = flat[k] if n == 1 else list(flat[k:k + n])
            k += n
        return out


__all__ = ["ENGINES", "FDMCodec", "TANKS", "WHEELS"]
