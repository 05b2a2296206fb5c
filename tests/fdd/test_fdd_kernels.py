"""The compiled reconstruction and monitor arithmetic (afcs.fdd.kernels) against the interpreted
formulas they replaced: bit for bit the same results."""

import math

import numpy as np

from afcs.fdd import kernels
from afcs.fdd.effectors import EffectorMonitor, MonitorSettings


# -- the interpreted formulas, as they were in afcs.fdd.reconstruction and afcs.fdd.effectors -------

def _rotations(phi, theta, psi):
    cf, sf, ct, st, cp, sp = math.cos(phi), math.sin(phi), math.cos(theta), math.sin(theta), \
        math.cos(psi), math.sin(psi)
    cnb = (ct * cp, sf * st * cp - cf * sp, cf * st * cp + sf * sp,
           ct * sp, sf * st * sp + cf * cp, cf * st * sp - sf * cp,
           -st, sf * ct, cf * ct)
    d_phi = (0.0, cf * st * cp + sf * sp, -sf * st * cp + cf * sp,
             0.0, cf * st * sp - sf * cp, -sf * st * sp - cf * cp,
             0.0, cf * ct, -sf * ct)
    d_theta = (-st * cp, sf * ct * cp, cf * ct * cp,
               -st * sp, sf * ct * sp, cf * ct * sp,
               -ct, -sf * st, -cf * st)
    d_psi = (-ct * sp, -sf * st * sp - cf * cp, -cf * st * sp + sf * cp,
             ct * cp, sf * st * cp - cf * sp, cf * st * cp + sf * sp,
             0.0, 0.0, 0.0)
    return cnb, (d_phi, d_theta, d_psi)


def _mv(m, v):
    return (m[0] * v[0] + m[1] * v[1] + m[2] * v[2], m[3] * v[0] + m[4] * v[1] + m[5] * v[2],
            m[6] * v[0] + m[7] * v[1] + m[8] * v[2])


def _mtv(m, v):
    return (m[0] * v[0] + m[3] * v[1] + m[6] * v[2], m[1] * v[0] + m[4] * v[1] + m[7] * v[2],
            m[2] * v[0] + m[5] * v[1] + m[8] * v[2])


def _derivative(x, imu, g):
    u, v, w, phi, theta = x[0], x[1], x[2], x[3], x[4]
    fx, fy, fz = imu[0] - x[6], imu[1] - x[7], imu[2] - x[8]
    p, q, r = imu[3] - x[9], imu[4] - x[10], imu[5] - x[11]
    cf, sf, ct, st = math.cos(phi), math.sin(phi), math.cos(theta), math.sin(theta)
    tt = st / ct
    qs_rc = q * sf + r * cf
    qc_rs = q * cf - r * sf
    xdot = np.array([fx - g * st - (q * w - r * v), fy + g * ct * sf - (r * u - p * w),
                     fz + g * ct * cf - (p * v - q * u), p + qs_rc * tt, qc_rs, qs_rc / ct,
                     0, 0, 0, 0, 0, 0, 0, 0, 0], dtype=float)
    a = np.zeros((15, 15))
    a[0:6, 0:12] = np.array([
        [0.0, r, -q, 0.0, -g * ct, 0, -1, 0, 0, 0.0, w, -v],
        [-r, 0.0, p, g * ct * cf, -g * st * sf, 0, 0, -1, 0, -w, 0.0, u],
        [q, -p, 0.0, -g * ct * sf, -g * st * cf, 0, 0, 0, -1, v, -u, 0.0],
        [0, 0, 0, qc_rs * tt, qs_rc / (ct * ct), 0, 0, 0, 0, -1.0, -sf * tt, -cf * tt],
        [0, 0, 0, -qs_rc, 0.0, 0, 0, 0, 0, 0.0, -cf, sf],
        [0, 0, 0, qc_rs / ct, qs_rc * st / (ct * ct), 0, 0, 0, 0, 0.0, -sf / ct, -cf / ct]])
    return xdot, a


def _air(x, cnb):
    wb = _mtv(cnb, (x[12], x[13], x[14]))
    return x[0] - wb[0], x[1] - wb[1], x[2] - wb[2]


def _measurement(x):
    cnb, dc = _rotations(x[3], x[4], x[5])
    vel, wind = (x[0], x[1], x[2]), (x[12], x[13], x[14])
    ua, va, wa = _air(x, cnb)
    uw2 = ua * ua + wa * wa
    vt2 = uw2 + va * va
    vt = math.sqrt(vt2)
    k = 1.0 / (vt2 * math.sqrt(uw2))
    da = ((ua / vt, va / vt, wa / vt), (-wa / uw2, 0.0, ua / uw2), (-ua * va * k, uw2 * k, -wa * va * k))
    dw = [_mtv(d, wind) for d in dc]
    dv = [_mv(d, vel) for d in dc]
    gv = _mv(cnb, vel)
    h = np.array([vt, math.atan2(wa, ua), math.asin(va / vt), x[3], x[4], x[5], gv[0], gv[1], gv[2]])
    H = np.zeros((9, 15))
    rows = []
    for r in da:
        att = [-(r[0] * c[0] + r[1] * c[1] + r[2] * c[2]) for c in dw]
        wnd = [-(r[0] * cnb[3 * j] + r[1] * cnb[3 * j + 1] + r[2] * cnb[3 * j + 2]) for j in range(3)]
        rows.append(list(r) + att + wnd)
    H[0:3, 0:6] = np.array([r[:6] for r in rows])
    H[0:3, 12:15] = np.array([r[6:] for r in rows])
    H[3, 3] = H[4, 4] = H[5, 5] = 1.0
    H[6:9, 0:3] = np.array(cnb).reshape(3, 3)
    H[6:9, 3:6] = np.array(dv).T
    return h, H


def _monitor_update(mon, command, position, power):
    """EffectorMonitor.update as NumPy expressions."""
    mon.t += mon.dt
    lim = mon.rate * mon.dt * power
    step = np.minimum(np.maximum(mon._a * (command - mon.expected), -lim), lim)
    mon.expected = mon.expected + step
    mon._k = k = (mon._k + 1) % mon._depth
    mon._hist[k] = mon.expected
    seen = mon._hist[(k - mon._lag_steps) % mon._depth, np.arange(mon.n)]
    off = (np.abs(position - seen) > mon.threshold) & (power > 0)
    mon.timer = np.where(off, mon.timer + mon.dt, 0.0)
    new = (mon.timer >= mon._confirm_eps) & ~mon.failed
    if new.any():
        mon.failed_at[new] = mon.t
        mon.failed |= new
    out = mon.failed | (power <= 0)
    if out.any():
        mon.expected = np.where(out, position, mon.expected)
        mon._hist[:, out] = position[out]
    return mon.failed


def _states(rng, n):
    for _ in range(n):
        x = rng.normal(size=15) * 0.3
        x[0] += rng.uniform(40.0, 250.0)
        x[3:6] = rng.uniform(-1.2, 1.2, size=3) * np.array([1.0, 1.0, 2.5])
        x[12:15] = rng.normal(size=3) * 10.0
        yield x


def _bits(a):
    return np.asarray(a, dtype=float).tobytes()


def test_kinematics_and_measurement_are_the_interpreted_formulas_bit_for_bit():
    rng = np.random.default_rng(7)
    xdot, a, h, H, c = np.empty(15), np.zeros((15, 15)), np.empty(9), np.zeros((9, 15)), np.empty(9)
    for x in _states(rng, 2000):
        imu = rng.normal(size=6) * np.array([2.0, 2.0, 2.0, 0.3, 0.3, 0.3]) + np.array([0, 0, -9.8, 0, 0, 0])
        ref_xdot, ref_a = _derivative(x, list(imu), 9.80665)
        kernels.kinematics(x, imu, 9.80665, xdot, a, True)
        assert _bits(xdot) == _bits(ref_xdot) and _bits(a) == _bits(ref_a)
        ref_h, ref_H = _measurement(x)
        kernels.measurement(x, h, H)
        assert _bits(h) == _bits(ref_h) and _bits(H) == _bits(ref_H)
        ua, va, wa = _air(x, _rotations(x[3], x[4], x[5])[0])
        vt = math.sqrt(ua * ua + va * va + wa * wa)
        assert _bits(kernels.air_data(x, c)) == _bits((vt, math.atan2(wa, ua), math.asin(va / vt)))


def test_the_compiled_monitor_steps_as_the_interpreted_one():
    rng = np.random.default_rng(3)
    sets = [MonitorSettings(delay=0.02)] * 5 + [MonitorSettings(threshold=0.007, confirm=0.5, delay=0.05)]
    args = (np.array([15.0, 15.0, 20.0, 20.0, 30.0, 2.0]), np.array([0.7, 0.7, 1.0, 1.0, 1.2, 0.01]), 0.025, sets)
    fast, ref = EffectorMonitor(*args), EffectorMonitor(*args)
    start = rng.normal(size=6) * 0.05
    fast.reset(start)
    ref.reset(start)
    cmd = start.copy()
    for k in range(3000):
        cmd = np.clip(cmd + rng.normal(size=6) * 0.01, -0.4, 0.4)
        pos = fast.expected + rng.normal(size=6) * 0.002
        if k > 800:
            pos[1] = 0.1                                        # stuck
        if k > 1500:
            pos[5] += 0.0005 * (k - 1500)                       # runaway
        power = np.ones(6)
        if k > 2000:
            power[3] = 0.0 if k > 2500 else 0.5
        f_fast = fast.update(cmd, pos, power).copy()
        f_ref = _monitor_update(ref, cmd, pos, power).copy()
        assert (f_fast == f_ref).all()
        assert _bits(fast.expected) == _bits(ref.expected) and _bits(fast.timer) == _bits(ref.timer)
        assert _bits(fast._hist) == _bits(ref._hist) and fast._k == ref._k
    assert fast.failed[1] and fast.failed[5] and not fast.failed[0]
    assert _bits(fast.failed_at) == _bits(ref.failed_at)
