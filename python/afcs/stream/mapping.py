"""Which properties fill which FGNetFDM fields, per vehicle.

Every vehicle gets the common block: position, attitude, Euler rates,
speeds and accelerations from JSBSim's standard properties, and its ground
contacts as wheels (weight on wheels and compression). A vehicle adds its
surfaces (FlightGear animates them from positions normalised to -1..1: our
radians divided by the travel the systems file gives), its engines and its
gear. Properties a model does not have are left out (their fields stay 0).
"""

from __future__ import annotations

import math

from ..units import FT

#: field -> [(property, scale)] for every vehicle; scales give the field's unit.
COMMON = {
    "lon_rad": [("position/long-gc-rad", 1.0)],
    "lat_rad": [("position/lat-geod-rad", 1.0)],
    "alt_m": [("position/h-sl-meters", 1.0)],
    "agl_m": [("position/h-agl-ft", FT)],
    "phi_rad": [("attitude/phi-rad", 1.0)],
    "theta_rad": [("attitude/theta-rad", 1.0)],
    "psi_rad": [("attitude/psi-rad", 1.0)],
    "alpha_rad": [("aero/alpha-rad", 1.0)],
    "beta_rad": [("aero/beta-rad", 1.0)],
    "phidot_rad_s": [("velocities/phidot-rad_sec", 1.0)],
    "thetadot_rad_s": [("velocities/thetadot-rad_sec", 1.0)],
    "psidot_rad_s": [("velocities/psidot-rad_sec", 1.0)],
    "vcas_kt": [("velocities/vc-kts", 1.0)],
    "climb_rate_ft_s": [("velocities/h-dot-fps", 1.0)],
    "v_north_ft_s": [("velocities/v-north-fps", 1.0)],
    "v_east_ft_s": [("velocities/v-east-fps", 1.0)],
    "v_down_ft_s": [("velocities/v-down-fps", 1.0)],
    "v_body_u_ft_s": [("velocities/u-fps", 1.0)],
    "v_body_v_ft_s": [("velocities/v-fps", 1.0)],
    "v_body_w_ft_s": [("velocities/w-fps", 1.0)],
    "a_x_pilot_ft_s2": [("accelerations/a-pilot-x-ft_sec2", 1.0)],
    "a_y_pilot_ft_s2": [("accelerations/a-pilot-y-ft_sec2", 1.0)],
    "a_z_pilot_ft_s2": [("accelerations/a-pilot-z-ft_sec2", 1.0)],
    "slip_deg": [("aero/beta-deg", 1.0)],
    "wow": [(f"gear/unit[{i}]/WOW", 1.0) for i in range(3)],
    "gear_compression": [(f"gear/unit[{i}]/compression-ft", FT) for i in range(3)],
}

_DEG20 = math.radians(20.0)


def _b747():
    # travels from systems/B747RECOVER-controls.xml: elevator and outboard aileron
    # 25 deg up / 15 down, rudder 30 deg (its blow-down limit varies), flaps 30 deg
    up, rudder = math.radians(25.0), math.radians(30.0)
    return {
        "elevator": [("fcs/elevator-left-inboard-pos-rad", 1.0 / up)],
        "left_aileron": [("fcs/aileron-left-outboard-pos-rad", 1.0 / up)],
        "right_aileron": [("fcs/aileron-right-outboard-pos-rad", 1.0 / up)],
        "rudder": [("fcs/rudder-upper-pos-rad", 1.0 / rudder)],
        "left_flap": [("fcs/flap-pos-deg", 1.0 / 30.0)],
        "right_flap": [("fcs/flap-pos-deg", 1.0 / 30.0)],
        "spoilers": [("fcs/spoiler-left-outboard-pos-rad", 1.0 / _DEG20)],
        "speedbrake": [("fcs/speedbrake-cmd-norm", 1.0)],
        "gear_pos": [("gear/gear-pos-norm", 1.0)] * 3,
    }


#: vehicle -> its own fields (added to COMMON) and constants.
VEHICLE_FIELDS = {"B747RECOVER": _b747()}
VEHICLE_CONSTANTS = {
    "B747RECOVER": {"num_engines": 4, "eng_state": [2, 2, 2, 2], "num_wheels": 3},
    "CH47": {"num_engines": 2, "eng_state": [2, 2, 0, 0], "num_wheels": 3},
    "QballX4": {"num_engines": 4, "eng_state": [2, 2, 2, 2], "num_wheels": 3},
    "Container": {"num_wheels": 0},
}


def fields_for(sim):
    """The ``(field, [(property, scale), ...])`` pairs of `sim`'s vehicle whose properties exist."""
    name = sim.vehicle.name
    table = dict(COMMON)
    table.update(VEHICLE_FIELDS.get(name, {}))
    out = []
    for field, parts in table.items():
        have = [(p, s) for p, s in parts if sim.fdm.get_property_manager().get_node(p, False) is not None]
        if len(have) == len(parts):
            out.append((field, have))
    return tuple(out)


def constants_for(sim):
    """Fields that do not change during a run (engine and wheel counts, engine state)."""
    return dict(VEHICLE_CONSTANTS.get(sim.vehicle.name, {"num_wheels": 3}))


__all__ = ["COMMON", "VEHICLE_CONSTANTS", "VEHICLE_FIELDS", "constants_for", "fields_for"]
