"""The B747RECOVER's fault-tolerant laws, wired: effectors, a-priori model, engines, sensors.

Everything the laws of :mod:`afcs.laws.ndi` need to know of the aircraft
comes from the compiled model of the same XML JSBSim flies (surface travel,
rates and lag, the a-priori aerodynamic derivatives at the trim, the
engines' thrust at full lever, mass and inertia), never typed again here;
the sensors they fly on are :func:`b747_sensors`.
"""

from __future__ import annotations

import math

import numpy as np

from ..errors import ParameterError
from ..fdd.aero_id import AircraftGeometry, model_derivatives
from ..laws.ndi import PILOT_SIGNALS, AdaptiveNDI, Effector, EngineModel, FTCSettings, IncrementalNDI
from ..sim.sensors import SensorGroup, SensorSpec, SensorSuite
from ..units import FT, G0
from ..vehicles.registry import B747_SURFACES

#: The fault-tolerant law sets of the RECOVER scenarios.
FTC_LAWS = {"andi": AdaptiveNDI, "indi": IncrementalNDI}


def _kind(surface):
    if surface == "stabilizer":
        return "stabilizer"
    return "surface"


def _travel(surface):
    """Names of the travel properties of `surface` (systems/B747RECOVER-controls.xml)."""
    if surface == "stabilizer":
        return "stabilizer"
    if surface.startswith("aileron"):
        return "aileron-inboard" if "inboard" in surface else "aileron-outboard"
    return surface.split("-")[0]


def b747_effectors(model):
    """Every B747RECOVER effector the fault-tolerant laws allocate over, from the compiled model.

    Spoilers cost drag, so they come in only when the ailerons are not
    enough; the stabiliser has no preferred position (it takes the steady
    pitch moment over from the elevators at its trim rate).
    """
    var = model.variables

    def val(name):
        return float(var[name].default)

    lag = val("fcs/b747/actuator-lag-per-s")
    out = []
    for surf in B747_SURFACES:
        name = surf.replace("-", "_")
        travel = _travel(surf)
        kind = surf.split("-")[0] if surf != "stabilizer" else "stabilizer"
        rate = val(f"fcs/b747/{kind}-rate-rad_sec")
        limit = f"{name}_limit" if surf.startswith("rudder") else None
        enable = "outboard_aileron_enable" if surf.startswith("aileron") and "outboard" in surf else None
        effort = {"spoiler": 20.0, "stabilizer": 0.01}.get(kind, 1.0)
        out.append(Effector(name, name, f"ftc.{name}", val(f"fcs/b747/{travel}-min-rad"),
                            val(f"fcs/b747/{travel}-max-rad"), rate, lag=lag, power=f"{name}.power",
                            limit=limit, enable=enable, kind=_kind(surf),
                            preferred=None if surf == "stabilizer" else 0.0, effort=effort))
    for n in range(1, 5):
        # allocation design: an engine's thrust may change by 10 % of its maximum within
        # one allocation's window (the spool-up is slow; the thrust loop waits for it)
        out.append(Effector(f"engine{n}", f"engine{n}.thrust", f"throttle{n}", 0.0, 1.0, 0.2,
                            kind="engine", preferred=None, effort=0.1))
    return tuple(out)


def _engine_model(model, trim):
    """Thrust of one engine at full lever (N) at any height and true airspeed, from the compiled model."""
    f = model.output_function(["propulsion/engine[1]/thrust-lbs"])
    x0 = np.array(trim.x, dtype=float)
    ih, iu, iv, iw = (model.states.index(n) for n in ("h", "u", "v", "w"))
    ispool = model.states.index("propulsion/engine[1]/spool-norm")
    p = model.p0()          # the intact engine

    def max_thrust(h, vt):
        x = x0.copy()
        x[ih], x[iu], x[iv], x[iw], x[ispool] = h, vt, 0.0, 0.0, 1.0
        return float(f(x, trim.u, p))

    var = model.variables
    return EngineModel(max_thrust, float(var["propulsion/b747/idle-fraction"].default),
                       lag=float(var["propulsion/b747/spool-rate-per-s"].default),
                       rate=float(var["propulsion/b747/spool-rate-limit-per-s"].default))


def geometry(model, trim):
    """Reference geometry, mass and inertia tensor (SI) at a trim of the compiled model."""
    m = model._c.metrics
    names = ["inertia/weight-lbs", "inertia/ixx-slugs_ft2", "inertia/iyy-slugs_ft2", "inertia/izz-slugs_ft2",
             "inertia/ixz-slugs_ft2", "inertia/ixy-slugs_ft2", "inertia/iyz-slugs_ft2"]
    w, ixx, iyy, izz, ixz, ixy, iyz = (float(v) for v in
                                      np.array(model.output_function(names)(trim.x, trim.u, trim.p)).ravel())
    J = np.array([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]])
    return AircraftGeometry(m["wingarea"] * FT * FT, m["wingspan"] * FT, m["chord"] * FT, w / G0, J)


def prior_model(model, trim, effectors):
    """The a-priori aerodynamic model: the exact regression parameters of the intact aircraft at `trim`."""
    surfaces = [f"fcs/{e.position.replace('_', '-')}-pos-rad" for e in effectors if e.kind != "engine"]
    engines = [(f"propulsion/engine[{e.name[-1]}]/thrust-lbs", f"propulsion/engine[{e.name[-1]}]/spool-norm")
               for e in effectors if e.kind == "engine"]
    return model_derivatives(model, trim.x, trim.u, trim.p, surfaces, engines)


def trim_positions(model, trim, effectors):
    """Surface positions (rad) at the trim: where the fault-tolerant commands start."""
    props = [f"fcs/{e.position.replace('_', '-')}-pos-rad" for e in effectors if e.kind != "engine"]
    vals = np.array(model.output_function(props)(trim.x, trim.u, trim.p)).ravel()
    return {f"ftc.{e.name}": float(v) for e, v in zip([e for e in effectors if e.kind != "engine"], vals)}


def alpha_protection(model, trim, flaps=(0.0, 10.0, 20.0, 30.0), margin=math.radians(2.0)):
    """Angle of attack of maximum lift at each flap setting (deg), less `margin`, from the compiled model.

    Returns
    -------
    tuple
        ``((flaps rad, alpha rad), ...)`` for :attr:`afcs.laws.ndi.FTCSettings.alpha_protection`.
    """
    lift = model.lift_coefficient_function()
    x = np.array(trim.x, dtype=float)
    iu, iw = model.states.index("u"), model.states.index("w")
    vt = float(np.hypot(x[iu], x[iw]))
    iflap = model.states.index("fcs/flap-pos-deg")
    alphas = np.radians(np.arange(0.0, 25.0, 0.1))
    out = []
    for f in flaps:
        xs = x.copy()
        xs[iflap] = math.radians(f)
        cl = []
        for a in alphas:
            xs[iu], xs[iw] = vt * math.cos(a), vt * math.sin(a)
            cl.append(float(lift(xs, trim.u, trim.p)))
        out.append((math.radians(f), float(alphas[int(np.argmax(cl))]) - margin))
    return tuple(out)


def make_law(name, model, trim, plan, flaps, gear, settings=None, guidance=None):
    """The fault-tolerant law `name` ("andi" or "indi") for a run started at `trim`.

    The settings' angle-of-attack protection, if not given, is the compiled
    model's angle of maximum lift less 2 deg at each flap setting. `guidance`
    (:class:`afcs.laws.transport.AutopilotSettings`) sets the guidance's gains
    (the baseline autopilot's by default).
    """
    if name not in FTC_LAWS:
        raise ParameterError(f"fault-tolerant law {name!r}: known {', '.join(FTC_LAWS)}")
    s = settings or FTCSettings()
    if not s.alpha_protection:
        s.alpha_protection = alpha_protection(model, trim)
    eff = b747_effectors(model)
    return FTC_LAWS[name](plan, {"flaps": flaps, "gear": gear}, eff, geometry(model, trim),
                          prior_model(model, trim, eff), _engine_model(model, trim), s, guidance=guidance)


def state_at(model, trim, row):
    """The compiled model's state vector at one recorded row of a run (SI).

    Rigid states and the surfaces, flaps and gear from the record (truth, not
    sensed); the engines' spool states from the trim (they do not enter the
    aerodynamic coefficients).
    """
    x = np.array(trim.x, dtype=float)
    direct = {"lat": "lat", "lon": "lon", "h": "h", "u": "u", "v": "v", "w": "w", "phi": "phi",
              "theta": "theta", "psi": "psi", "p": "p", "q": "q", "r": "r",
              "fcs/flap-pos-deg": "flaps", "gear/gear-pos-norm": "gear"}
    for surf in B747_SURFACES:
        direct[f"fcs/{surf}-pos-rad"] = surf.replace("-", "_")
    for state, col in direct.items():
        x[model.states.index(state)] = float(row[col])
    # the record's h is above the terrain at sea level, the model's above the ellipsoid: the same
    # here to the geoid height, which moves no coefficient
    return x


def identification_truth(model, trim, row, failure_params, onboard=None):
    """The exact regression parameters of the (failed) aircraft at a recorded row, and the logged ones.

    The identification measures forces and moments through the mass and
    inertia it knows (`onboard`, the intact aircraft's): what it can reach is
    the failed aircraft's coefficients seen through them, ``m_onboard /
    m_true`` times the forces and ``J_onboard J_true^-1`` applied to the
    moments. With `onboard` None, the plain coefficients.

    Parameters
    ----------
    model : afcs.model.Model
    trim : afcs.model.TrimResult
        The run's starting trim (its parameters: mass, flaps command...).
    row : pandas.Series
        One row of the run's time history.
    failure_params : dict
        Failure channel values in force at `row`.

    Returns
    -------
    tuple
        ``(theta, logged)``: the full (regressors x 6) parameters, and
        ``{name: value}`` of :data:`afcs.laws.ndi.ID_LOGS`.
    """
    from ..laws.ndi import ID_LOGS, id_parameter

    eff = b747_effectors(model)
    values = dict(zip(model.params, map(float, trim.p)))
    values.update({k: float(v) for k, v in failure_params.items()})
    p = model.p0(**{k: v for k, v in values.items() if k in model.params})
    x = state_at(model, trim, row)
    surfaces = [f"fcs/{e.position.replace('_', '-')}-pos-rad" for e in eff if e.kind != "engine"]
    engines = [(f"propulsion/engine[{e.name[-1]}]/thrust-lbs", f"propulsion/engine[{e.name[-1]}]/spool-norm")
               for e in eff if e.kind == "engine"]
    theta = model_derivatives(model, x, trim.u, p, surfaces, engines)
    if onboard is not None:
        class _T:               # the failed aircraft's own mass properties at this state
            pass
        t = _T()
        t.x, t.u, t.p = x, trim.u, p
        true = geometry(model, t)
        ref = np.array([onboard.span, onboard.chord, onboard.span])
        mix = np.diag(1.0 / ref) @ onboard.inertia @ np.linalg.inv(true.inertia) @ np.diag(ref)
        theta = theta.copy()
        theta[:, 0:3] *= onboard.mass / true.mass
        theta[:, 3:6] = theta[:, 3:6] @ mix.T
    names = [e.name for e in eff if e.kind != "engine"]
    logged = {}
    for name in ID_LOGS:
        j, rows, signs = id_parameter(name, names)
        logged[name] = float(sum(sg * theta[r, j] for r, sg in zip(rows, signs)))
    return theta, logged


#: Tolerance of each logged identified parameter: relative to the truth, with a floor (its units).
ID_TOLERANCE = {"Cl0": 0.003, "Cm0": 0.005, "Cn0": 0.003, "Cl_beta": 0.02, "Cn_beta": 0.01, "CY_beta": 0.05,
                "Cl_p": 0.05, "Cn_r": 0.03, "Cm_alpha": 0.1, "Cm_q": 2.0, "Cl_da": 0.003, "Cm_de": 0.1,
                "Cn_dr": 0.01, "Cm_ih": 0.3}
ID_RELATIVE = 0.15


def identification_convergence(df, truth, t0, t1):
    """When the logged estimates reach their truth and stay there until `t1`.

    Parameters
    ----------
    df : pandas.DataFrame
        The run's time history (``id_<name>`` columns).
    truth : dict
        Name -> true value (:func:`identification_truth`).
    t0, t1 : float
        The failure time and the end of the identification phase, s.

    Returns
    -------
    tuple
        ``(seconds after t0 or nan, {name: |error| / tolerance at t1})``.
    """
    d = df[(df["t"] >= t0) & (df["t"] <= t1)]
    if d.empty:
        return math.nan, {}
    inside = np.ones(len(d), bool)
    ratio = {}
    for name, val in truth.items():
        tol = max(ID_TOLERANCE[name], ID_RELATIVE * abs(val))
        err = np.abs(d[f"id_{name}"].to_numpy() - val)
        ratio[name] = float(err[-1] / tol)
        inside &= err <= tol
    if not inside[-1]:
        return math.nan, ratio
    # the last sample outside, then the next one is where it stays inside
    out = np.flatnonzero(~inside)
    k = 0 if out.size == 0 else out[-1] + 1
    return float(d["t"].iloc[k] - t0), ratio


#: Sensor groups of the B747RECOVER and their signals.
SENSOR_GROUPS = {
    "gyros": ("p", "q", "r"),
    "accelerometers": ("fx_cg", "fy_cg", "fz_cg"),
    "airdata": ("vt", "vcas", "alpha", "beta", "qbar", "hdot"),
    "attitude": ("phi", "theta", "psi"),
    "position": ("lat", "lon", "h", "vn", "ve", "vd", "vground"),
    "surfaces": tuple(s.replace("-", "_") for s in B747_SURFACES),
    "engines": tuple(f"engine{n}.thrust" for n in range(1, 5)),
    "systems": tuple(f"{s.replace('-', '_')}.power" for s in B747_SURFACES)
    + ("rudder_upper_limit", "rudder_lower_limit", "outboard_aileron_enable", "flaps"),
    # the pilot's stick, pedals and lever as the laws read them (afcs fly), exact
    "pilot": PILOT_SIGNALS,
}

_D = math.radians


#: Default error models (SI). Sources, per line, in docs/scenarios/recover.md ("Sensors").
_KT, _FTM = 1852.0 / 3600.0, 0.3048 / 60.0
SENSOR_DEFAULTS = {
    # inertial reference unit: navigation-grade ring-laser gyros and accelerometers
    "p": SensorSpec(noise=_D(0.005), delay=0.05, resolution=_D(0.0039)),
    "fx_cg": SensorSpec(noise=5e-4 * G0, bias_std=25e-6 * G0, delay=0.05, resolution=0.0024),
    "phi": SensorSpec(noise=_D(0.005), bias_std=_D(0.025), delay=0.06),
    "psi": SensorSpec(noise=_D(0.005), bias_std=_D(0.1), delay=0.06, wrap="2pi"),
    # air data computer (vanes and pitot-static); sideslip estimated from the lateral acceleration
    "vt": SensorSpec(noise=0.1 * _KT, bias_std=1.5 * _KT, delay=0.12),
    "alpha": SensorSpec(noise=_D(0.05), bias_std=_D(0.25), delay=0.1),
    "beta": SensorSpec(noise=_D(0.03), bias_std=_D(0.2), delay=0.05),
    "qbar": SensorSpec(noise=5.0, bias_std=80.0, delay=0.12),
    "hdot": SensorSpec(noise=5.0 * _FTM, delay=0.1),
    # hybrid GPS/inertial position and velocity; height as radio/baro-inertial height over the runway
    "lat": SensorSpec(noise=0.5 / 6.37e6, markov=3.7 / 6.37e6, markov_time=300.0, delay=0.2),
    "h": SensorSpec(noise=0.5, markov=1.5, markov_time=100.0, delay=0.1),
    "vn": SensorSpec(noise=0.1, delay=0.2),
    # surface position transducers, engine thrust from the engine indication
    "surface": SensorSpec(noise=_D(0.02), bias_std=_D(0.1), delay=0.02),
    "thrust": SensorSpec(noise=670.0, bias_std=4450.0, delay=0.1),
}
_SAME = {"q": "p", "r": "p", "fy_cg": "fx_cg", "fz_cg": "fx_cg", "theta": "phi", "vcas": "vt",
         "lon": "lat", "ve": "vn", "vd": "vn", "vground": "vn"}


def _spec(group, name):
    """Default error model of one signal (:data:`SENSOR_DEFAULTS`; the system states are exact)."""
    if group == "surfaces":
        return SENSOR_DEFAULTS["surface"]
    if group == "engines":
        return SENSOR_DEFAULTS["thrust"]
    if group in ("systems", "pilot"):
        return SensorSpec()
    return SENSOR_DEFAULTS[_SAME.get(name, name)]


def b747_sensors(seed=0, noise=1.0, bias=1.0, delay=1.0, lost=()):
    """The B747RECOVER's sensors as the fault-tolerant laws fly on them.

    Parameters
    ----------
    seed : int
    noise, bias, delay : float
        Scales of the default noises, biases and delays (0: ideal).
    lost : sequence of str
        Sensor groups left out (e.g. ``("airdata",)``): a law that needs one
        is refused.
    """
    unknown = [g for g in lost if g not in SENSOR_GROUPS]
    if unknown:
        raise ParameterError(f"unknown sensor group {unknown[0]!r}; known: {', '.join(SENSOR_GROUPS)}")
    groups = []
    for gname, names in SENSOR_GROUPS.items():
        if gname in lost:
            continue
        groups.append(SensorGroup(gname, {n: _spec(gname, n) for n in names},
                                  passthrough=gname == "pilot").scaled(noise, bias, delay))
    return SensorSuite(groups, seed=seed)


__all__ = ["FTC_LAWS", "SENSOR_GROUPS", "b747_effectors", "b747_sensors", "geometry", "make_law", "prior_model",
           "trim_positions"]


def lateral_attainability(model, params, kcas=210.0, altitude=914.4, beta=math.radians(2.0), flaps=10.0):
    """Can the remaining effectors hold the lateral motion of a failed aircraft? A linear analysis.

    At a straight, wings-level trim of the failed aircraft (rudder pedal at
    zero: with the fin lost it does nothing), the lateral motion is
    linearised with the wheel (ailerons and spoilers through the mixing)
    and the outboard engines' levers as inputs. The function returns the
    lateral modes, whether they are controllable, and the peak inputs the
    linear-quadratic regulators that stabilise them ask to take out a
    `beta` sideslip, the least demanding of a sweep from aggressive to
    gentle: beside the travel (wheel 1, levers within 0..1 about their
    trim) and the levers' rate limit, it says whether a linear law can do
    it within the effectors' limits (necessary for flying the profile).

    Parameters
    ----------
    model : afcs.model.Model
        The compiled B747RECOVER (its own inputs are replaced here).
    params : dict
        Mass and failure parameters (SI), e.g. the loading and
        ``failures/vertical-tail/lost``.
    kcas, altitude : float
        Flight condition, kt and m.
    beta : float
        Sideslip disturbance, rad.
    flaps : float
        Flap setting, deg.

    Returns
    -------
    dict
        ``modes`` (lateral eigenvalues, 1/s), ``unstable`` (their positive
        real parts), ``stabilisable``, and of the least demanding regulator
        its ``peak_wheel``, ``peak_lever``, ``peak_lever_rate`` (1/s), with
        ``lever_margin`` (lever travel from the trim to the nearer stop),
        ``lever_rate_limit``, ``worst_ratio`` (largest peak over its limit)
        and ``attainable`` (``worst_ratio <= 1``).
    """
    import control as ct

    from ..model import load as load_model
    from ..model import trim as trim_model
    from ..model.linear import linearize
    from ..model.trim import Condition, true_airspeed

    inputs = ("fcs/stabilizer-cmd-deg", "fcs/aileron-cmd-norm", "fcs/rudder-cmd-norm") + \
        tuple(f"fcs/throttle-cmd-norm[{n}]" for n in range(1, 5))
    m = load_model(model.vehicle, inputs=inputs)
    r = trim_model(m, Condition(airspeed=true_airspeed(altitude, kcas=kcas), altitude=altitude,
                                params={**params, "fcs/flap-cmd-deg": math.radians(flaps)}, free_sideslip=True,
                                fixed={"fcs/rudder-cmd-norm": 0.0}))
    sys_ = linearize(r)
    names = list(sys_.state_labels)
    keep = [i for i, n in enumerate(names) if n in ("v", "p", "r", "phi") or "aileron" in n or "spoiler" in n
            or n in ("propulsion/engine[1]/spool-norm", "propulsion/engine[4]/spool-norm")]
    ins = [list(sys_.input_labels).index(n) for n in
           ("fcs/aileron-cmd-norm", "fcs/throttle-cmd-norm[1]", "fcs/throttle-cmd-norm[4]")]
    A, B = np.asarray(sys_.A)[np.ix_(keep, keep)], np.asarray(sys_.B)[np.ix_(keep, ins)]
    lat = [names[i] for i in keep]
    body = [lat.index(n) for n in ("v", "p", "r", "phi")]
    eig = np.linalg.eigvals(A)
    modes = sorted((complex(e) for e in eig if abs(e.real) < 5.0), key=lambda e: -e.real)
    # stabilisable: every mode not in the left half-plane is reached by the inputs (PBH test)
    n = len(keep)
    stab = all(np.linalg.matrix_rank(np.hstack([e * np.eye(n) - A, B])) == n for e in eig if e.real >= -1e-9)
    Q = np.zeros((n, n))
    Q[body[0], body[0]] = 1.0 / (r.value("vt") * beta) ** 2        # the sideslip, as a fraction of `beta`
    Q[body[3], body[3]] = 1.0 / math.radians(5.0) ** 2              # bank, per 5 deg
    x0 = np.zeros(n)
    x0[body[0]] = r.value("vt") * math.sin(beta)
    t = np.linspace(0.0, 60.0, 3001)
    levers = [r.inputs["fcs/throttle-cmd-norm[1]"], r.inputs["fcs/throttle-cmd-norm[4]"]]
    margin = min(min(lv, 1.0 - lv) for lv in levers)
    rate_limit = float(m.variables["propulsion/b747/spool-rate-limit-per-s"].default)
    best = None
    # from aggressive to gentle regulators: the gentlest that still stabilises asks the least
    for rho in np.logspace(-2, 5, 15):
        K, _, _ = ct.lqr(A, B, Q, rho * np.eye(3))
        resp = ct.initial_response(ct.ss(A - B @ K, B, np.eye(n), 0), t, x0)
        u = -(K @ resp.outputs)
        peaks = (float(np.abs(u[0]).max()), float(np.abs(u[1:]).max()),
                 float((np.abs(np.diff(u[1:], axis=1)).max(axis=1) / (t[1] - t[0])).max()))
        worst = max(peaks[0] / 1.0, peaks[1] / max(margin, 1e-9), peaks[2] / rate_limit)
        if best is None or worst < best[0]:
            best = (worst, rho, peaks)
    worst, rho, (wheel, lever, lever_rate) = best
    return {"modes": modes, "unstable": [e.real for e in modes if e.real > 1e-6], "stabilisable": bool(stab),
            "weight": float(rho), "peak_wheel": wheel, "peak_lever": lever, "peak_lever_rate": lever_rate,
            "lever_margin": float(margin), "lever_rate_limit": rate_limit, "worst_ratio": float(worst),
            "attainable": bool(worst <= 1.0)}


