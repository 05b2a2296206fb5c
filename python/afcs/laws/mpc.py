"""Nonlinear model predictive control and a moving-horizon fault estimator, book ch. 5 section 3.5.

Both are built with CasADi on the model compiled from the vehicle's JSBSim
XML (:func:`afcs.model.load`): the prediction is the same physics JSBSim
flies, with no copy of the dynamics. The fault parameter matrix alpha of
eq. (65) is the vector of the rotors' effectiveness parameters
(``failures/rotor[i]/effectiveness``): thrust_i = alpha_i K u_i at steady
state, so ``f(x, alpha u)`` of eq. (67) is the model with those parameters.

* :class:`NonlinearMPC` solves Problem 1 (eqs 59-63, alpha = 1) or, given
  an estimator, Problem 2 (eqs 66-69) with its alpha, every sample by
  multiple shooting, warm-started, and applies the first input (Algorithm
  1). Two solvers (``MPCSettings.solver``): ``"rti"``, the default, a
  real-time iteration (one Gauss-Newton SQP step and one QP a sample, at
  50 Hz, on model functions compiled to C); ``"ipopt"``, the problem solved
  to convergence with IPOPT and the exact Hessian (10 Hz, 81-87 ms a step:
  the book's formulation run as stated). The terminal region (64)/(70) is
  not imposed as a constraint: the terminal cost stands for it.
* :class:`MovingHorizonEstimator` is the FDD module: over a window of past
  samples it fits the window's initial state and alpha to the measured
  states under the inputs that were applied, with an arrival cost on both.

Cost (59) penalises ``u`` itself; we penalise its deviation from the hover
PWM, which is what makes the hover the unconstrained optimum (with ``||u||``
the optimum sits below the hover and the vehicle sinks).

Real time (issue 24; measurements in docs/performance.md, section NMPC).
The IPOPT solve spent 68 % of its time in the exact Hessian of the
Lagrangian and 29 % in the constraint Jacobian, and iterated to
convergence every sample. The real-time path removes each cost in turn:

* the Hessian: the cost (59) is a sum of squares of residuals that each
  depend on one variable (the heading's ``2 (1 - cos d)`` is
  ``(2 sin(d/2))^2``), so its Gauss-Newton Hessian is diagonal, exact for
  the cost, and needs no second derivative of the dynamics at all;
* the Jacobian: one shooting stage and its Jacobians (x_next, dF/dx,
  dF/du; and dF/dalpha for the estimator) are generated as C, compiled
  once with the compiler on the machine (16 s, ``-O1``) and cached on disk
  by a hash of the source: 10 stages take 0.2 ms instead of 3 ms
  interpreted. The whole NLP as C (32 MB) did not compile; one stage is
  1.3 MB. Without a compiler (or with ``compile=False``) the same
  functions run interpreted: the same numbers, slower;
* the iterations: one Gauss-Newton step per sample (the real-time
  iteration scheme), warm-started from the last solution shifted in time, with
  its QP (diagonal Hessian, banded dynamics) solved by OSQP or another
  CasADi conic. At 50 Hz the solution moves little between samples, so one
  step a sample tracks it; the first sample iterates to convergence.

The look-ahead is kept in seconds, not in samples: the prediction grid's
interval (``MPCSettings.interval``, 0.1 s, 10 intervals: 1 s) is independent
of the law's rate. At 200 Hz with a 10-sample horizon (50 ms) the verdicts
failed; a 1 s grid at 0.02 s would need 50 intervals.
"""

from __future__ import annotations

import hashlib
import logging
import math
import os
import shutil
import subprocess
import tempfile
from dataclasses import dataclass
from pathlib import Path

import casadi as ca
import numpy as np

from ..errors import ParameterError
from ..validation import check_numbers, check_real
from .base import Law

#: Parameter names of alpha, the fault matrix of eq. (65), in rotor order.
ALPHA_PARAMS = tuple(f"failures/rotor[{i}]/effectiveness" for i in range(1, 5))
LAG_STATES = tuple(f"propulsion/rotor[{i}]/pwm-lagged" for i in range(1, 5))

log = logging.getLogger(__name__)


def discrete_dynamics(model, dt, substeps=2):
    """``F(x, u, alpha) -> x(t + dt)``: RK4 steps of the compiled model with alpha placed in p.

    Parameters
    ----------
    model : afcs.model.Model
        Compiled Qball-X4 (its states and inputs in SI).
    dt : float
        Sample time, s.
    substeps : int
        RK4 steps per sample.

    Returns
    -------
    casadi.Function
    """
    nx, nu = len(model.states), len(model.inputs)
    x, u, a = ca.SX.sym("x", nx), ca.SX.sym("u", nu), ca.SX.sym("alpha", len(ALPHA_PARAMS))
    return ca.Function("F", [x, u, a], [_rk4(model, x, u, _with_alpha(model, a), dt, substeps)], ["x", "u", "alpha"],
                       ["x_next"])


def _with_alpha(model, alpha):
    """The model's parameters with the rotor effectiveness `alpha` (CasADi symbols) in their places."""
    p = ca.SX(ca.DM(np.array(model.p0()).ravel()))
    for k, name in enumerate(ALPHA_PARAMS):
        p[model.index("p", name)] = alpha[k]
    return p


def _swapped(model, x, position):
    """The state `x` with its latitude and longitude replaced by ``position(lat_entry, lon_entry)``'s two
    values (the local frame's conversions, on CasADi symbols)."""
    ilat, ilon = model.index("x", "lat"), model.index("x", "lon")
    a, b = position(x[ilat], x[ilon])
    return ca.vertcat(*[a if k == ilat else (b if k == ilon else x[k]) for k in range(len(model.states))])


def _rk4(model, x, u, p, dt, substeps):
    """The model's state after `dt` s from `x` under `u`, `p`: `substeps` classical Runge-Kutta steps."""
    h = dt / substeps
    for _ in range(substeps):
        k1 = model.f(x, u, p)
        k2 = model.f(x + 0.5 * h * k1, u, p)
        k3 = model.f(x + 0.5 * h * k2, u, p)
        k4 = model.f(x + h * k3, u, p)
        x = x + h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)
    return x


class LocalFrame:
    """Local north-east coordinates about an origin, and the model's geodetic states.

    Parameters
    ----------
    lat0, lon0 : float
        Origin, rad.
    """

    def __init__(self, lat0, lon0):
        from ..earth import radii_of_curvature

        r_m, r_n = radii_of_curvature(lat0)
        self.lat0, self.lon0 = float(lat0), float(lon0)
        self.r_m, self.r_ne = r_m, r_n * math.cos(lat0)

    def lat_lon(self, north, east):
        """Geodetic latitude and longitude (rad) of a local point (m; works on CasADi symbols)."""
        return self.lat0 + north / self.r_m, self.lon0 + east / self.r_ne

    def north_east(self, lat, lon):
        """Local north and east (m) of a latitude and longitude (works on CasADi symbols)."""
        return (lat - self.lat0) * self.r_m, (lon - self.lon0) * self.r_ne


def local_dynamics(F, model, frame):
    """`F` with the latitude and longitude states replaced by local north and east, m."""
    nx = len(model.states)
    x, u, a = ca.SX.sym("x", nx), ca.SX.sym("u", len(model.inputs)), ca.SX.sym("alpha", len(ALPHA_PARAMS))
    out = _swapped(model, F(_swapped(model, x, frame.lat_lon), u, a), frame.north_east)
    return ca.Function("F_local", [x, u, a], [out], ["x", "u", "alpha"], ["x_next"])


def local_state(model, m, lags):
    """The state vector of :func:`local_dynamics` from a law's measurements and its motor-lag estimates.

    Parameters
    ----------
    m : dict
        Signals ``x, y, h, u, v, w, phi, theta, psi, p, q, r`` (SI): the
        ``lat`` and ``lon`` slots hold the local north ``x`` and east ``y``.
    lags : sequence of float
        The four lagged PWMs.
    """
    vals = {"lat": m["x"], "lon": m["y"], "h": m["h"], "u": m["u"], "v": m["v"], "w": m["w"], "phi": m["phi"],
            "theta": m["theta"], "psi": m["psi"], "p": m["p"], "q": m["q"], "r": m["r"]}
    vals.update(dict(zip(LAG_STATES, lags)))
    return np.array(model.vector("x", vals)).ravel()


def stage_functions(model, frame, substeps=1):
    """One shooting stage in the local frame with its Jacobians, as SX functions.

    Both take ``(x, u, alpha, h)``: the local state of :func:`local_dynamics`,
    the PWMs held over the stage, alpha and the stage's length h (s), and
    integrate the compiled model over h by `substeps` RK4 steps.

    Parameters
    ----------
    model : afcs.model.Model
    frame : LocalFrame
    substeps : int
        RK4 steps per stage.

    Returns
    -------
    (casadi.Function, casadi.Function)
        ``mpc_stage -> (x_next, dx_next/dx, dx_next/du)`` and
        ``mhe_stage -> (x_next, dx_next/dx, dx_next/dalpha)``.
    """
    nx, nu = len(model.states), len(model.inputs)
    x, u, a, h = ca.SX.sym("x", nx), ca.SX.sym("u", nu), ca.SX.sym("alpha", len(ALPHA_PARAMS)), ca.SX.sym("h")
    xk = _rk4(model, _swapped(model, x, frame.lat_lon), u, _with_alpha(model, a), h, substeps)
    xn = _swapped(model, xk, frame.north_east)
    names = ["x", "u", "alpha", "h"]
    return (ca.Function("mpc_stage", [x, u, a, h], [xn, ca.jacobian(xn, x), ca.jacobian(xn, u)], names,
                        ["x_next", "dx", "du"]),
            ca.Function("mhe_stage", [x, u, a, h], [xn, ca.jacobian(xn, x), ca.jacobian(xn, a)], names,
                        ["x_next", "dx", "dalpha"]))


def find_compiler():
    """Path of the C compiler for the compiled stages (``$CC``, gcc or cc), or None if there is none."""
    for name in (os.environ.get("CC"), "gcc", "cc"):
        if name:
            path = shutil.which(name)
            if path:
                return path
    return None


def cache_dir():
    """Where compiled stages are kept: ``$AFCS_CACHE`` or ``~/.cache/afcs``, then ``casadi/``."""
    from ..cache import cache_root

    return cache_root() / "casadi"


def compile_functions(functions, name, flags=("-O1",)):
    """The CasADi `functions` generated as C, compiled to a shared library and loaded, or None.

    The library is cached under :func:`cache_dir` by a hash of its source
    and the flags, so a model is compiled once per machine (16 s for the
    two Qball-X4 stages at ``-O1``); it is written to a temporary name and
    renamed, so runs in parallel do not load a half-written file.

    Parameters
    ----------
    functions : sequence of casadi.Function
    name : str
        Stem of the generated file.
    flags : sequence of str
        Compiler flags.

    Returns
    -------
    list of casadi.Function or None
        The compiled functions, in order; None when no compiler is found or
        the compile fails (the caller then runs `functions` interpreted).
    """
    cc = find_compiler()
    if cc is None:
        log.info("no C compiler found: the NMPC's stages run interpreted")
        return None
    with tempfile.TemporaryDirectory() as tmp:
        cg = ca.CodeGenerator(f"{name}.c", {"with_header": False})
        for f in functions:
            cg.add(f)
        cg.generate(tmp + os.sep)
        source = Path(tmp, f"{name}.c")
        digest = hashlib.sha256(source.read_bytes() + " ".join(flags).encode()).hexdigest()[:16]
        target = cache_dir() / f"{name}-{digest}.so"
        if not target.exists():
            try:
                target.parent.mkdir(parents=True, exist_ok=True)
                part = target.with_suffix(f".{os.getpid()}.part")
                subprocess.run([cc, *flags, "-shared", "-fPIC", "-o", str(part), str(source), "-lm"], check=True,
                               stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
                os.replace(part, target)
            except (OSError, subprocess.CalledProcessError) as exc:
                log.warning("compiling %s failed (%s): the NMPC's stages run interpreted", name, exc)
                return None
    return [ca.external(f.name(), str(target)) for f in functions]


_STAGES = {}


def stages(model, frame, substeps=1, compile=True):
    """The two stage functions of :func:`stage_functions`, compiled where a compiler is found.

    Built once per model, frame, `substeps` and `compile` in a process.

    Returns
    -------
    (casadi.Function, casadi.Function, bool)
        ``mpc_stage``, ``mhe_stage`` and whether they are compiled.
    """
    key = (id(model), frame.lat0, frame.lon0, int(substeps), bool(compile))
    hit = _STAGES.get(key)
    if hit is not None and hit[0] is model:
        return hit[1:]
    funcs = stage_functions(model, frame, substeps)
    done = compile_functions(funcs, "qballx4_stages") if compile else None
    out = (*(done or funcs), done is not None)
    _STAGES[key] = (model, *out)
    return out


@dataclass
class MPCSettings:
    """Settings of :class:`NonlinearMPC` (defaults in one place).

    Weights are on errors in m, m/s, rad, rad/s and on PWM deviations from
    the hover (ours): a move of a few metres in about 7 s at under 7 deg of
    tilt with the heading held within 2 deg; more aggressive weights tilt to
    the 0.3 rad bound, where the Euler-rate coupling of eq. (3) swings the
    heading. The terminal weight is ``terminal`` times the stage weight (the
    quasi-infinite horizon's P of eq. 59, read as a scaled Q).

    The defaults are the real-time law: 50 Hz, a real-time iteration on
    compiled stages, a 1 s look-ahead of 10 intervals of 0.1 s. The book's
    formulation solved to convergence (IPOPT, exact Hessian, 10 Hz, about
    0.1 s a solve) is :meth:`ipopt`.

    Parameters
    ----------
    rate_hz : float
        Rate of the law, Hz.
    horizon : int
        N of eq. (59): intervals of the prediction grid.
    interval : float or None
        Length of a prediction interval, s; None: one law sample. The
        look-ahead is ``horizon * interval``.
    substeps : int
        RK4 steps per interval.
    q_position, q_height, q_velocity, q_attitude, q_yaw, q_rates : float
        Stage weights, 1/m^2, 1/(m/s)^2, 1/rad^2, 1/rad^2 (on ``2 (1 - cos)``
        of the heading error), 1/(rad/s)^2.
    r_pwm : float
        Weight on the PWMs' deviation from the hover.
    terminal : float
        Terminal weight over the stage weight.
    max_tilt : float
        Bound on roll and pitch over the horizon, rad.
    solver : str
        ``"rti"`` (real-time iteration) or ``"ipopt"`` (to convergence).
    max_iter : int
        IPOPT iterations at most (``"ipopt"``).
    qp_solver : str
        CasADi conic for the real-time iteration's QP: ``"osqp"``,
        ``"qrqp"``, ``"hpipm"``...
    iterations : int
        Gauss-Newton steps per sample (``"rti"``; 1 is the real-time iteration).
    first_iterations : int
        Gauss-Newton steps at the first sample, from the cold start.
    compile : bool
        Compile the model's stages to C when a compiler is found
        (:func:`compile_functions`); otherwise they run interpreted.
    """

    rate_hz: float = 50.0
    horizon: int = 10
    interval: float = 0.1
    substeps: int = 1
    q_position: float = 1.0
    q_height: float = 5.0
    q_velocity: float = 4.0
    q_attitude: float = 2.0
    q_yaw: float = 50.0
    q_rates: float = 0.2
    r_pwm: float = 3.0e5
    terminal: float = 20.0
    max_tilt: float = 0.3
    solver: str = "rti"
    max_iter: int = 30
    qp_solver: str = "daqp"
    iterations: int = 1
    first_iterations: int = 10
    compile: bool = True

    SOLVERS = ("rti", "ipopt")

    def __post_init__(self):
        check_numbers(self)
        _whole(self, "horizon", "substeps", "max_iter", "iterations", "first_iterations")
        if not (self.rate_hz > 0.0 and 0.0 < self.max_tilt < 1.5):
            raise ParameterError(f"MPCSettings: rate_hz {self.rate_hz} must be positive, max_tilt {self.max_tilt} "
                                 f"in (0, 1.5) rad")
        if self.interval is not None:
            check_real("MPCSettings.interval", self.interval, "s", 0.0, math.inf, open_low=True)
        if not isinstance(self.solver, str) or self.solver not in self.SOLVERS:
            raise ParameterError(f"MPCSettings.solver = {self.solver!r}: one of {', '.join(self.SOLVERS)}")
        # the QP solver serves the real-time iteration only: IPOPT's settings need no conic plugin
        if self.solver == "rti" and not (isinstance(self.qp_solver, str) and ca.has_conic(self.qp_solver)):
            raise ParameterError(f"MPCSettings.qp_solver = {self.qp_solver!r}: not a CasADi conic here")

    @property
    def look_ahead(self):
        """The prediction's length, s (needs the rate when ``interval`` is None)."""
        return self.horizon * (self.interval if self.interval is not None else 1.0 / self.rate_hz)

    @classmethod
    def ipopt(cls, **changes):
        """The book's formulation as first built: 10 Hz, 10 intervals of one sample, IPOPT, exact Hessian."""
        return cls(**{"rate_hz": 10.0, "interval": None, "solver": "ipopt", **changes})


def _whole(settings, *names):
    """Counts (horizon, iterations...) must be whole numbers of at least 1."""
    for name in names:
        v = getattr(settings, name)
        if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or v < 1:
            raise ParameterError(f"{type(settings).__name__}.{name} = {v!r}: a whole number of at least 1")


class NonlinearMPC(Law):
    """NMPC of the Qball-X4 to a set point: Problem 1, or Problem 2 with an alpha estimator.

    Parameters
    ----------
    model : afcs.model.Model
        The compiled Qball-X4 (``load("QballX4", bare=True)``).
    geometry : afcs.laws.QuadrotorGeometry
        For the hover PWMs the input cost is measured from.
    target : (float, float, float, float)
        x^d: north, east, height (m) and heading (rad) to reach and hold.
    frame : LocalFrame
        The local origin the ``x``, ``y`` signals are measured from.
    settings : MPCSettings, optional
    estimator : MovingHorizonEstimator, optional
        With it the law solves Problem 2 with the estimated alpha; without,
        Problem 1 (alpha = 1).

    Attributes
    ----------
    compiled : bool
        Whether the real-time iteration runs on compiled stages.
    """

    measures = ("x", "y", "h", "u", "v", "w", "phi", "theta", "psi", "p", "q", "r")
    commands = ("pwm1", "pwm2", "pwm3", "pwm4")
    logs = ("x_ref", "y_ref", "z_ref", "alpha1", "alpha2", "alpha3", "alpha4", "mpc_cost", "mpc_ok")

    def __init__(self, model, geometry, target, frame, settings=None, estimator=None):
        self.model, self.frame, self.geometry = model, frame, geometry
        self.settings = s = settings or MPCSettings()
        self.estimator = estimator
        self.target = tuple(float(v) for v in target)
        self.rate_hz = s.rate_hz
        self.dt = 1.0 / s.rate_hz
        self.interval = s.interval if s.interval is not None else self.dt
        p0 = np.array(model.p0()).ravel()
        self.omega = float(p0[model.index("p", "propulsion/qballx4/motor-bandwidth-rad_sec")])
        self.u_max = float(p0[model.index("p", "propulsion/qballx4/pwm-max")])
        self.compiled = False
        self._build()
        self.reset(0.0, None)

    def hover_pwm(self, alpha):
        """PWMs that hold a hover with rotor effectiveness `alpha`: each rotor gives m g / 4."""
        return np.array([self.geometry.hover_pwm / max(a, 0.05) for a in alpha])

    def _residuals(self):
        """Residuals whose squares sum to the stage cost: ``(r_x(x, xd), r_u(u, uh))``, each entry of one variable."""
        s, model, ix = self.settings, self.model, self._ix
        nx, nu = len(model.states), len(model.inputs)
        xs, us = ca.SX.sym("x", nx), ca.SX.sym("u", nu)
        xds, uhs = ca.SX.sym("xd", 4), ca.SX.sym("uh", nu)
        rx = ca.SX.zeros(nx)
        for name, weight, ref in (("lat", s.q_position, xds[0]), ("lon", s.q_position, xds[1]),
                                  ("h", s.q_height, xds[2]), ("u", s.q_velocity, 0), ("v", s.q_velocity, 0),
                                  ("w", s.q_velocity, 0), ("phi", s.q_attitude, 0), ("theta", s.q_attitude, 0),
                                  ("p", s.q_rates, 0), ("q", s.q_rates, 0), ("r", s.q_rates, 0)):
            rx[ix[name]] = math.sqrt(weight) * (xs[ix[name]] - ref)
        # 2 (1 - cos d) = (2 sin(d / 2))^2
        rx[ix["psi"]] = math.sqrt(s.q_yaw) * 2.0 * ca.sin(0.5 * (xs[ix["psi"]] - xds[3]))
        ru = math.sqrt(s.r_pwm) * (us - uhs)
        return (ca.Function("rx", [xs, xds], [rx, ca.diag(ca.jacobian(rx, xs))]),
                ca.Function("ru", [us, uhs], [ru]))

    def _build(self):
        s, model, n = self.settings, self.model, self.settings.horizon
        nx, nu = len(model.states), len(model.inputs)
        self._ix = ix = {name: model.index("x", name) for name in model.states}
        self._nx, self._nu = nx, nu
        lbx = -np.inf * np.ones((nx, n + 1))
        ubx = np.inf * np.ones((nx, n + 1))
        for name in ("phi", "theta"):
            lbx[ix[name], 1:], ubx[ix[name], 1:] = -s.max_tilt, s.max_tilt
        # inside the PWM range: the model clips at both ends, and a kink at the
        # bound leaves the solver no gradient to settle on
        self._lbw = np.concatenate([lbx.ravel(order="F"), 1e-3 * self.u_max * np.ones(nu * n)])
        self._ubw = np.concatenate([ubx.ravel(order="F"), 0.999 * self.u_max * np.ones(nu * n)])
        self._ng = nx * (n + 1)
        if s.solver == "ipopt":
            self._build_ipopt()
        else:
            self._build_rti()

    def _build_ipopt(self):
        s, model, n = self.settings, self.model, self.settings.horizon
        nx, nu = self._nx, self._nu
        # decision variables in local metres, not radians of latitude and
        # longitude (1 cm is 1.6e-9 rad: IPOPT could not tell it from zero)
        Fl = local_dynamics(discrete_dynamics(model, self.interval, s.substeps), model, self.frame)
        xs, us = ca.SX.sym("x", nx), ca.SX.sym("u", nu)
        xds, uhs = ca.SX.sym("xd", 4), ca.SX.sym("uh", nu)
        # the stage cost (59): the sum of the squared residuals the real-time iteration's Gauss-Newton
        # steps use (one formula for both)
        rx, ru = self._residuals()
        r, e = rx(xs, xds)[0], ru(us, uhs)
        c = ca.dot(r, r)
        L = ca.Function("L", [xs, us, xds, uhs], [c + ca.dot(e, e)])
        V = ca.Function("V", [xs, xds], [s.terminal * c])
        X = ca.MX.sym("X", nx, n + 1)
        U = ca.MX.sym("U", nu, n)
        x0, alpha = ca.MX.sym("x0", nx), ca.MX.sym("alpha", 4)
        xd, uh = ca.MX.sym("xd", 4), ca.MX.sym("uh", nu)
        nxt = Fl.map(n)(X[:, :n], U, ca.repmat(alpha, 1, n))
        cost = ca.sum2(L.map(n)(X[:, :n], U, ca.repmat(xd, 1, n), ca.repmat(uh, 1, n))) + V(X[:, n], xd)
        g = ca.vertcat(X[:, 0] - x0, ca.vec(nxt - X[:, 1:]))
        w = ca.vertcat(ca.vec(X), ca.vec(U))
        self._nlp = {"x": w, "p": ca.vertcat(x0, alpha, xd, uh), "f": cost, "g": g}
        opts = {"ipopt.print_level": 0, "print_time": 0, "ipopt.max_iter": s.max_iter, "ipopt.tol": 1e-5,
                "ipopt.acceptable_tol": 1e-3, "ipopt.acceptable_iter": 3,
                "ipopt.warm_start_init_point": "yes", "ipopt.mu_init": 1e-3, "ipopt.sb": "yes", "expand": True}
        self.solver = ca.nlpsol("mpc", "ipopt", self._nlp, opts)

    def _build_rti(self):
        """The Gauss-Newton QP of the multiple-shooting problem at a point, condensed, and its solver.

        With ``w = (vec X, vec U)`` the QP in the step ``d`` is: minimise
        ``1/2 d' diag(h) d + g' d`` subject to ``d_x0 = x0 - X_0``,
        ``d_x(k+1) = A_k d_xk + B_k d_uk + F(X_k, U_k) - X_(k+1)`` and the
        bounds on ``w + d``; ``h`` and ``g`` are the Gauss-Newton Hessian
        (diagonal: every residual is of one variable) and the gradient. The
        state steps are eliminated (condensing: ``d_xk = c_k + Phi_k d_u``),
        which leaves a dense QP in the 4 N input steps with the tilt bounds
        as 2 N general constraints: a few hundred microseconds for a dense
        active-set solver, against 3-4 ms for the sparse QP of 216
        variables under OSQP or QRQP.
        """
        s, model, n, ix = self.settings, self.model, self.settings.horizon, self._ix
        nx, nu = self._nx, self._nu
        mpc_stage, _, self.compiled = stages(model, self.frame, s.substeps, s.compile)
        rx, ru = self._residuals()
        w = ca.MX.sym("w", nx * (n + 1) + nu * n)
        X = ca.reshape(w[:nx * (n + 1)], nx, n + 1)
        U = ca.reshape(w[nx * (n + 1):], nu, n)
        x0, alpha = ca.MX.sym("x0", nx), ca.MX.sym("alpha", 4)
        xd, uh = ca.MX.sym("xd", 4), ca.MX.sym("uh", nu)
        xn, fx, fu = mpc_stage.map(n)(X[:, :n], U, ca.repmat(alpha, 1, n), self.interval)
        # residuals and their (diagonal) derivatives; the terminal one scaled by sqrt(terminal)
        wt = np.ones(n + 1)
        wt[n] = s.terminal
        r_x, j_x = rx.map(n + 1)(X, ca.repmat(xd, 1, n + 1))
        scale = ca.DM(np.tile(np.sqrt(wt), (nx, 1)))
        r_x, j_x = r_x * scale, j_x * scale
        r_u = ca.vec(ru.map(n)(U, ca.repmat(uh, 1, n)))
        j_u = math.sqrt(s.r_pwm)
        cost = ca.sumsqr(r_x) + ca.sumsqr(r_u)
        hx, gx = j_x * j_x, j_x * r_x
        # condensing: d_xk = c_k + Phi_k d_u
        nv = nu * n
        c, phi = x0 - X[:, 0], ca.MX(nx, nv)
        hc = ca.MX(ca.DM.eye(nv) * j_u ** 2)
        gc = j_u * r_u
        rows, lo, hi = [], [], []
        tilt = [ix["phi"], ix["theta"]]
        cs, phis = [c], [phi]
        for k in range(n + 1):
            if k > 0:
                a_k = fx[:, (k - 1) * nx:k * nx]
                b_k = ca.horzcat(ca.MX(nx, (k - 1) * nu), fu[:, (k - 1) * nu:k * nu], ca.MX(nx, nv - k * nu))
                c = ca.mtimes(a_k, c) + xn[:, k - 1] - X[:, k]
                phi = ca.mtimes(a_k, phi) + b_k
                cs.append(c)
                phis.append(phi)
                rows.append(phi[tilt, :])
                lo.append(-s.max_tilt - X[tilt, k] - c[tilt])
                hi.append(s.max_tilt - X[tilt, k] - c[tilt])
            hc = hc + ca.mtimes(phi.T, ca.diag(hx[:, k]) @ phi)
            gc = gc + ca.mtimes(phi.T, hx[:, k] * c + gx[:, k])
        a = ca.vertcat(*rows)
        self._qp_data = ca.Function(
            "mpc_qp", [w, ca.vertcat(x0, alpha, xd, uh)],
            [ca.densify(hc), gc, ca.densify(a), ca.vertcat(*lo), ca.vertcat(*hi), ca.vertcat(*cs),
             ca.densify(ca.vertcat(*phis)), cost], ["w", "p"], ["h", "g", "a", "lba", "uba", "c", "phi", "cost"])
        opts = {"print_time": False, "error_on_fail": False}
        if s.qp_solver == "osqp":
            opts["osqp"] = {"verbose": False, "eps_abs": 1e-7, "eps_rel": 1e-7, "polish": True, "max_iter": 4000}
        elif s.qp_solver == "qrqp":
            opts.update({"print_iter": False, "print_header": False, "print_info": False})
        elif s.qp_solver == "qpoases":
            opts["printLevel"] = "none"
        self.qp = ca.conic("mpc_qp", s.qp_solver, {"h": ca.Sparsity.dense(nv, nv), "a": ca.Sparsity.dense(2 * n, nv)},
                           opts)
        self._lbu, self._ubu = self._lbw[nx * (n + 1):], self._ubw[nx * (n + 1):]

    def reset(self, t0, m):
        self._lags = None
        self._w = None
        self._lam = None
        self._u = None
        self.alpha = np.ones(4)
        if self.estimator is not None:
            self.estimator.reset()

    def step(self, t, m):
        s = self.settings
        if self._lags is None:
            # resting on the floor the motors idle; in the air they hold the hover
            self._lags = np.zeros(4) if m["h"] < 0.5 else self.hover_pwm(np.ones(4))
            self._u = self._lags.copy()
        x = local_state(self.model, m, self._lags)
        if self.estimator is not None:
            self.alpha = self.estimator.update(t, x, self._u)
        # the heading within half a turn of the target's: JSBSim's psi wraps at 0 / 2 pi, and the
        # Gauss-Newton residual 2 sin(d / 2) is periodic in 4 pi, not 2 pi (its square is)
        ipsi = self._ix["psi"]
        x = x.copy()
        x[ipsi] = self.target[3] + math.remainder(x[ipsi] - self.target[3], 2.0 * math.pi)
        uh = self.hover_pwm(self.alpha)
        xd = np.array(self.target)
        p = np.concatenate([x, self.alpha, xd, uh])
        n, nx, nu = s.horizon, self._nx, self._nu
        if self._w is None:
            w0 = np.concatenate([np.tile(x, n + 1), np.tile(uh, n)])
            iterations = s.first_iterations
        else:
            w0 = self._shift(self._w, x)
            iterations = s.iterations
        if s.solver == "ipopt":
            cost, ok = self._solve_ipopt(w0, p)
        else:
            cost, ok = self._solve_rti(w0, p, iterations)
        u = self._w[nx * (n + 1):nx * (n + 1) + nu]
        u = np.clip(u, 0.0, self.u_max)
        # the motors' lag over the sample, as the compiled model has it
        self._lags = self._lags + (1.0 - math.exp(-self.omega * self.dt)) * (u - self._lags)
        self._u = u
        north, east, height, _ = self.target
        return {"pwm1": u[0], "pwm2": u[1], "pwm3": u[2], "pwm4": u[3], "x_ref": north, "y_ref": east,
                "z_ref": -height, "alpha1": self.alpha[0], "alpha2": self.alpha[1], "alpha3": self.alpha[2],
                "alpha4": self.alpha[3], "mpc_cost": cost, "mpc_ok": 1.0 if ok else 0.0}

    def _solve_ipopt(self, w0, p):
        args = dict(x0=w0, p=p, lbx=self._lbw, ubx=self._ubw, lbg=np.zeros(self._ng), ubg=np.zeros(self._ng))
        if self._lam is not None:
            args["lam_g0"] = self._lam
        sol = self.solver(**args)
        self._w = np.array(sol["x"]).ravel()
        self._lam = np.array(sol["lam_g"]).ravel()
        return float(sol["f"]), bool(self.solver.stats()["success"])

    def _solve_rti(self, w, p, iterations):
        """`iterations` Gauss-Newton steps from `w`; the cost is the one at the last linearisation point."""
        nxw = self._nx * (self.settings.horizon + 1)
        ok = True
        for _ in range(iterations):
            h, g, a, lba, uba, c, phi, cost = self._qp_data(w, p)
            u = w[nxw:]
            sol = self.qp(h=h, g=g, a=a, lba=lba, uba=uba, lbx=self._lbu - u, ubx=self._ubu - u)
            du = np.array(sol["x"]).ravel()
            ok = bool(self.qp.stats()["success"]) and bool(np.all(np.isfinite(du)))
            if not ok:
                break
            dx = np.array(c).ravel(order="F") + np.array(phi) @ du
            w = w + np.concatenate([dx, du])
        self._w = w
        return float(cost), ok

    def _shift(self, w, x):
        """The last solution moved one law sample on along the prediction grid, starting from `x`."""
        nx, nu, n = self._nx, self._nu, self.settings.horizon
        X = w[:nx * (n + 1)].reshape(n + 1, nx)
        U = w[nx * (n + 1):].reshape(n, nu)
        frac = self.dt / self.interval
        if abs(frac - 1.0) < 1e-9:
            X = np.vstack([x, X[2:], X[-1]])
            U = np.vstack([U[1:], U[-1]])
        else:
            # linear interpolation at t + dt of the grid's states and inputs, held past its end
            tq = np.arange(n + 1) + frac
            X = np.column_stack([np.interp(tq, np.arange(n + 1), X[:, i]) for i in range(nx)])
            X[0] = x
            U = np.column_stack([np.interp(tq[:n], np.arange(n), U[:, i]) for i in range(nu)])
        return np.concatenate([X.ravel(), U.ravel()])


@dataclass
class MHESettings:
    """Settings of :class:`MovingHorizonEstimator` (defaults in one place).

    Parameters
    ----------
    window : int
        Samples in the horizon (1 s at 0.1 s).
    interval : float or None
        The estimator's sample, s: a whole number of the law's samples (the
        PWMs of each within it are integrated as applied); None: the law's.
    sigma_position, sigma_velocity, sigma_attitude, sigma_rate : float
        Measurement standard deviations weighting the fit, m, m/s, rad, rad/s.
    sigma_alpha : float
        Arrival-cost standard deviation of alpha between solves: how far the
        estimate may move from the last one per sample.
    alpha_min : float
        Lower bound on alpha.
    max_iter : int
        Gauss-Newton steps per sample at most.
    tol : float
        The steps stop when one lowers the cost by less than this share of
        it (plus one) ...
    alpha_step : float
        ... or when a nearly undamped step would move no alpha by this much.
        With the cost test alone at 1e-10 (as first built) every sample ran
        all `max_iter` steps (30 ms at 10 Hz): the model's mismatch to
        JSBSim leaves a cost floor that each step still lowers by 1e-9 of it.
        2e-5 is a hundredth of the 2e-3 the book case is checked to; in the
        book case a law sample then averages 1-1.4 evaluations.
    compile : bool
        Run on the compiled stages when a compiler is found
        (:func:`compile_functions`).
    """

    window: int = 10
    interval: float = 0.1
    sigma_position: float = 0.01
    sigma_velocity: float = 0.01
    sigma_attitude: float = 0.002
    sigma_rate: float = 0.005
    sigma_alpha: float = 0.5
    alpha_min: float = 0.05
    max_iter: int = 8
    tol: float = 1e-6
    alpha_step: float = 2e-5
    compile: bool = True

    def __post_init__(self):
        check_numbers(self)
        _whole(self, "window", "max_iter")
        if not (0.0 < self.alpha_min < 1.0 and self.tol > 0.0 and self.alpha_step >= 0.0 and min(self.sigma_position, self.sigma_velocity, self.sigma_attitude,
                                                   self.sigma_rate, self.sigma_alpha) > 0.0):
            raise ParameterError("MHESettings: alpha_min in (0, 1), tol and every sigma positive, alpha_step >= 0")
        if self.interval is not None:
            check_real("MHESettings.interval", self.interval, "s", 0.0, math.inf, open_low=True)


class MovingHorizonEstimator:
    """Moving-horizon estimate of the fault matrix alpha (the FDD module of section 3.5.3).

    Over the last `window` samples it finds the window's initial state and a
    constant alpha that make the compiled model, driven by the PWMs that were
    applied, reproduce the measured states, with an arrival cost tying both
    to the previous estimate; the lagged PWMs (not measured) are part of the
    initial state, with the law's own estimate as their prior. The
    least-squares problem is solved by a few projected Gauss-Newton
    (Levenberg-Marquardt) steps per sample, warm-started, alpha kept in
    [alpha_min, 1]. The estimate is 1 until the window is full.

    The chapter asks for an MHE and says no more (section 4.5), so this one
    stays a full moving-horizon fit. It is made
    cheap, not replaced by a filter: its sample (``interval``, 0.1 s) is
    kept when the law runs faster, the law's PWMs within a sample being
    integrated one law sample at a time, so a 1 s window is 10 residual
    samples; the residuals' Jacobian is the stages' own Jacobians chained
    (forward sensitivities, ``S <- A S + [0, dF/dalpha]``), on the compiled
    stages of :func:`stages`. A window's steps are spread over the law
    samples until the next window (``steps_per_call``, 2 of the 8 at 50 Hz),
    so no law sample carries a whole fit: a step takes a millisecond, a
    whole fit up to ten.

    Parameters
    ----------
    model : afcs.model.Model
    dt : float
        The law's sample time, s: the PWMs are held this long.
    frame : LocalFrame
        The local origin the measured positions are from (its latitude sets
        the gravity the model flies in).
    settings : MHESettings, optional
    substeps : int
        RK4 steps per law sample.
    """

    def __init__(self, model, dt, frame, settings=None, substeps=1):
        self.model, self.dt = model, float(dt)
        self.settings = s = settings or MHESettings()
        interval = s.interval if s.interval is not None else self.dt
        self.per_sample = max(1, round(interval / self.dt))
        if abs(self.per_sample * self.dt - interval) > 1e-9 * interval:
            raise ParameterError(f"MHESettings.interval {interval} s: not a whole number of law samples of {dt} s")
        #: Levenberg-Marquardt steps per call: a sample's max_iter spread over its law samples
        self.steps_per_call = -(-s.max_iter // self.per_sample)
        nx = len(model.states)
        _, mhe_stage, self.compiled = stages(model, frame, substeps, s.compile)
        m, d = s.window, self.per_sample
        w = np.zeros(nx)
        for name, sig in (("lat", s.sigma_position), ("lon", s.sigma_position), ("h", s.sigma_position),
                          ("u", s.sigma_velocity), ("v", s.sigma_velocity), ("w", s.sigma_velocity),
                          ("phi", s.sigma_attitude), ("theta", s.sigma_attitude), ("psi", s.sigma_attitude),
                          ("p", s.sigma_rate), ("q", s.sigma_rate), ("r", s.sigma_rate)):
            w[model.index("x", name)] = 1.0 / sig
        ipsi = model.index("x", "psi")
        measured = [k for k in range(nx) if w[k] > 0]
        # the residuals of one sample and their derivative in its state
        xs, ys = ca.SX.sym("x", nx), ca.SX.sym("y", nx)
        rk = ca.vertcat(*[w[i] * (ca.sin(xs[i] - ys[i]) if i == ipsi else xs[i] - ys[i]) for i in measured])
        res = ca.Function("mhe_res", [xs, ys], [rk, ca.jacobian(rk, xs)])
        # arrival cost: the window's start near the measurement (and the law's lag estimate)
        zs, xp, ap = ca.SX.sym("z", nx + 4), ca.SX.sym("x_prior", nx), ca.SX.sym("a_prior", 4)
        prior_w = np.where(w > 0, 0.1 * w, 1.0 / 0.002)
        rp = ca.vertcat(*[prior_w[i] * (ca.sin(zs[i] - xp[i]) if i == ipsi else zs[i] - xp[i]) for i in range(nx)],
                        (zs[nx:] - ap) / s.sigma_alpha)
        prior = ca.Function("mhe_prior", [zs, xp, ap], [rp, ca.jacobian(rp, zs)])
        z = ca.MX.sym("z", nx + 4)
        Y = ca.MX.sym("Y", nx, m + 1)
        Uw = ca.MX.sym("U", 4, m * d)
        x_prior, a_prior = ca.MX.sym("x_prior", nx), ca.MX.sym("a_prior", 4)
        xk, alpha = z[:nx], z[nx:]
        sens = ca.MX(ca.DM(np.hstack([np.eye(nx), np.zeros((nx, 4))])))
        rs, js = [], []
        for k in range(m + 1):
            r_k, dr = res(xk, Y[:, k])
            rs.append(r_k)
            js.append(ca.mtimes(dr, sens))
            if k < m:
                for j in range(d):
                    xk, fx, fa = mhe_stage(xk, Uw[:, k * d + j], alpha, self.dt)
                    sens = ca.mtimes(fx, sens) + ca.horzcat(ca.MX(nx, nx), fa)
        r_p, j_p = prior(z, x_prior, a_prior)
        pars = ca.vertcat(ca.vec(Y), ca.vec(Uw), x_prior, a_prior)
        self._rj = ca.Function("mhe_rj", [z, pars], [ca.vertcat(*rs, r_p), ca.densify(ca.vertcat(*js, j_p))])
        self._nx = nx
        self.reset()

    def reset(self):
        """Forget the window; alpha back to 1."""
        self._y, self._u, self._pending = [], [], []
        self._job = None
        self.alpha = np.ones(4)
        self.history = []
        self.cost = float("nan")

    def _start(self, z0, pars):
        """Begin the fit of a new window from `z0`: its first evaluation."""
        r, J = (np.array(v) for v in self._rj(z0, pars))
        r = r.ravel()
        self._job = {"z": z0.copy(), "r": r, "J": J, "cost": float(r @ r), "mu": 1e-3, "pars": pars,
                     "left": self.settings.max_iter}

    def _iterate(self, steps):
        """Up to `steps` projected Levenberg-Marquardt steps of the current fit; alpha and cost from its iterate."""
        job, s, nx = self._job, self.settings, self._nx
        z, r, J, cost, mu = job["z"], job["r"], job["J"], job["cost"], job["mu"]
        done = False
        for _ in range(min(steps, job["left"])):
            job["left"] -= 1
            JtJ, g = J.T @ J, J.T @ r
            step = np.linalg.solve(JtJ + mu * np.diag(np.diag(JtJ) + 1e-12), -g)
            zn = z + step
            zn[nx:] = np.clip(zn[nx:], s.alpha_min, 1.0)
            rn, Jn = (np.array(v) for v in self._rj(zn, job["pars"]))
            rn = rn.ravel()
            cn = float(rn @ rn)
            if cn < cost:
                # a short step counts only when it is nearly Gauss-Newton's (not one damped short) and
                # before the bounds (a step that the bound on alpha cuts to nothing is not converged)
                done = (cost - cn < s.tol * (1.0 + cost)
                        or (mu <= 1e-3 and float(np.abs(step[nx:]).max()) < s.alpha_step))
                z, r, J, cost, mu = zn, rn, Jn, cn, max(mu / 10.0, 1e-9)
                if done:
                    break
            else:
                mu *= 10.0
                if mu > 1e8:
                    done = True
                    break
        job.update(z=z, r=r, J=J, cost=cost, mu=mu)
        if done or job["left"] <= 0:
            self._job = None
        self.alpha = z[nx:].copy()
        self.cost = cost

    def update(self, t, x, u_applied):
        """Add the state `x` measured at `t` and the PWMs applied over the law's sample before it.

        Every ``per_sample`` calls the state joins the window and the fit is
        solved; in between the PWMs are stored.

        Parameters
        ----------
        t : float
            s.
        x : array
            State in the local frame of :func:`local_state` (lags from the law).
        u_applied : array
            The PWMs held since the previous call (one law sample).

        Returns
        -------
        numpy.ndarray
            The alpha estimate.
        """
        m, d = self.settings.window, self.per_sample
        if not self._y:
            self._y.append(np.asarray(x, dtype=float))
        else:
            self._pending.append(np.asarray(u_applied, dtype=float))
            if len(self._pending) == d:
                self._u.append(np.column_stack(self._pending))
                self._pending = []
                self._y.append(np.asarray(x, dtype=float))
                self._y, self._u = self._y[-(m + 1):], self._u[-m:]
                if len(self._y) == m + 1:
                    Y = np.column_stack(self._y)
                    U = np.hstack(self._u)
                    pars = np.concatenate([Y.ravel(order="F"), U.ravel(order="F"), self._y[0], self.alpha])
                    self._start(np.concatenate([self._y[0], self.alpha]), pars)
        if self._job is not None:
            self._iterate(self.steps_per_call)
        self.history.append((float(t), *self.alpha))
        return self.alpha


__all__ = ["ALPHA_PARAMS", "LocalFrame", "MHESettings", "MPCSettings", "MovingHorizonEstimator", "NonlinearMPC",
           "cache_dir", "compile_functions", "discrete_dynamics", "find_compiler", "local_dynamics", "local_state",
           "stage_functions", "stages"]
