"""``afcs/QballX4-Hover-v0``: hold a hover point through a rotor failure (book ch. 5)."""

from __future__ import annotations

import math

from dataclasses import dataclass

from ..sim.conditions import Condition
from ..sim.failures import declared_value
from .core import AfcsEnv, Channel, FailureMode

#: PWM limit of a Qball-X4 rotor, as the model declares it (systems/QballX4-motors.xml: T_max / K).
PWM_MAX = declared_value("QballX4-motors.xml", "propulsion/qballx4/pwm-max")

_ROTORS = tuple((f"failures/rotor[{i}]/effectiveness",) for i in range(1, 5))
_PROPS = tuple((f"failures/rotor[{i}]/prop-damage",) for i in range(1, 5))


@dataclass
class AwayFromPoint(Condition):
    """Stop when the vehicle is farther than `radius` (m) from `point` (north, east, down, m)."""

    point: tuple = (0.0, 0.0, -1.0)
    radius: float = 5.0
    name = "away"
    signals: tuple = ("x", "y", "z")

    def check(self, t, values):
        d = math.dist((values["x"], values["y"], values["z"]), self.point)
        if d > self.radius:
            return f"away: {d:.2f} m from the hover point (limit {self.radius:g} m) at t = {t:.3f} s"
        return None


class QballX4HoverEnv(AfcsEnv):
    """The Qball-X4 at a 1 m hover: keep it at the start point while a rotor fails.

    Observations: position relative to the hover point's start (north,
    east, down, m; the hover point is 1 m above the floor), velocity
    (m/s), roll, pitch, heading (rad), body rates (rad/s). Actions: the four
    rotor PWMs, or in residual mode PWM offsets on top of the baseline
    cascaded PID (afcs.laws.CascadedPID at 200 Hz). JSBSim at 400 Hz,
    the agent at 50 Hz, 10 s episodes.

    Failures (systems/QballX4-failures.xml): ``rotor-loss``, one rotor's
    effectiveness in [0.5, 1]; ``prop-damage``, one propeller's damage in
    [0, 0.5]; ``thrust-loss``, all rotors' effectiveness in [0.7, 1]; drawn
    at 1-5 s.

    Reward per step: minus the squared distance from the hover point times
    the step (m^2 s: the episode's return is minus the integral of the
    squared error, whose mean is the scenarios' RMS position error
    squared); the episode ends on the ground, past the attitude limit, or
    5 m from the point, and ending early costs 25 m^2 (the largest squared
    error of a flight still going) for each second left.
    """

    observations = (
        # the episode ends 5 m from the hover point (AwayFromPoint): the bounds hold every flight still going
        Channel("x", -6.0, 6.0, "m", "north of the start point"),
        Channel("y", -6.0, 6.0, "m", "east of the start point"),
        Channel("z", -7.0, 0.0, "m", "down, from the floor (-1 at the hover point)"),
        Channel("vn", -20.0, 20.0, "m/s", "north velocity"),
        Channel("ve", -20.0, 20.0, "m/s", "east velocity"),
        Channel("vd", -20.0, 20.0, "m/s", "down velocity"),
        Channel("phi", -math.radians(80), math.radians(80), "rad", "roll (the attitude limit ends the episode)"),
        Channel("theta", -math.radians(80), math.radians(80), "rad", "pitch"),
        Channel("psi", 0.0, 2.0 * math.pi, "rad", "heading"),
        Channel("p", -30.0, 30.0, "rad/s", "roll rate"),
        Channel("q", -30.0, 30.0, "rad/s", "pitch rate"),
        Channel("r", -30.0, 30.0, "rad/s", "yaw rate"),
    )
    actions = tuple(Channel(f"pwm{i}", 0.0, PWM_MAX, "1", f"PWM command of rotor {i}") for i in range(1, 5))
    #: Residual mode: PWM offset bounds, about a third of the hover PWM (m g / 4 K = 0.029).
    residual_bounds = (0.01,) * 4
    failures = (
        FailureMode("rotor-loss", _ROTORS, (0.5, 1.0), "one rotor's effectiveness"),
        FailureMode("prop-damage", _PROPS, (0.0, 0.5), "one propeller's damage (thrust and torque)"),
        FailureMode("thrust-loss", (("failures/rotors/effectiveness",),), (0.7, 1.0), "all rotors' effectiveness"),
    )
    vehicle = "QballX4"
    failure_time = (1.0, 5.0)
    control_hz = 50.0
    episode_s = 10.0
    #: Hover point (north, east, down), m, relative to the start.
    target = (0.0, 0.0, -1.0)
    radius = 5.0
    worst_rate = radius ** 2

    def _build(self):
        from ..laws import CascadedPID, Waypoints
        from ..scenarios.qballx4 import hover_simulation

        sim, geo = hover_simulation(h=-self.target[2])
        sim.add_condition(AwayFromPoint(self.target, self.radius))
        self.geometry = geo
        return sim, [CascadedPID(geo, Waypoints([0.0], [self.target]))]

    def _reward(self, values, action):
        e2 = ((values["x"] - self.target[0]) ** 2 + (values["y"] - self.target[1]) ** 2
              + (values["z"] - self.target[2]) ** 2)
        return {"position": -e2 / self.control_hz}
