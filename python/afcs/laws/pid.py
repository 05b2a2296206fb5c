"""PID building block with clamped integral (anti-windup)."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass
class PIDGains:
    """Gains of one PID channel.

    Parameters
    ----------
    kp : float
        Proportional gain (output unit per error unit).
    ki : float
        Integral gain (output unit per error unit per s).
    kd : float
        Derivative gain on the measured rate (output unit per rate unit).
    i_limit : float
        Bound on the integral's contribution to the output (same unit as it).
    """

    kp: float
    ki: float = 0.0
    kd: float = 0.0
    i_limit: float = float("inf")

    @property
    def integral_bound(self):
        """Bound on the integral state (error unit x s) that keeps its contribution within `i_limit`; 0
        without an integral gain."""
        return self.i_limit / self.ki if self.ki else 0.0


class PID:
    """One PID channel: ``u = kp e + ki int(e) + kd (rate_ref - rate)``.

    The derivative acts on a measured rate, not a differentiated error, so a
    reference step gives no derivative kick and no noise amplification. The
    integral is clamped so that its contribution stays within ``i_limit``.

    Parameters
    ----------
    gains : PIDGains
    dt : float
        Step between calls, s.

    Examples
    --------
    >>> pid = PID(PIDGains(kp=2.0, ki=1.0, i_limit=0.5), dt=0.1)
    >>> round(pid(1.0, 0.0), 6)   # 2 * 1 + 1 * 0.1
    2.1
    >>> for _ in range(100): _ = pid(1.0, 0.0)
    >>> round(pid(1.0, 0.0), 6)   # integral clamped at 0.5
    2.5
    """

    __slots__ = ("kp", "ki", "kd", "dt", "i_max", "integral")

    def __init__(self, gains, dt):
        self.kp, self.ki, self.kd = gains.kp, gains.ki, gains.kd
        self.dt = dt
        self.i_max = gains.integral_bound
        self.integral = 0.0

    def set_gains(self, gains):
        """Take new gains, keeping the integral state (its output share rescales with ki)."""
        self.kp, self.ki, self.kd = gains.kp, gains.ki, gains.kd
        self.i_max = gains.integral_bound
        m = self.i_max
        self.integral = m if self.integral > m else (-m if self.integral < -m else self.integral)

    def reset(self, integral=0.0):
        """Set the integral state (error x s)."""
        self.integral = integral

    def __call__(self, error, rate_error):
        """Return the output for `error` and `rate_error` (reference rate minus rate)."""
        i = self.integral + error * self.dt
        m = self.i_max
        self.integral = m if i > m else (-m if i < -m else i)
        return self.kp * error + self.ki * self.integral + self.kd * rate_error
