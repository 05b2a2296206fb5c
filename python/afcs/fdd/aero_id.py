"""Online aerodynamic model identification: the second step of the two-step method.

From the flight-path reconstruction (:mod:`afcs.fdd.reconstruction`) the
specific force and the body rates are free of sensor bias; with the mass and
inertia they give the six body-axis force and moment coefficients::

    CX, CY, CZ = m f / (qbar S)
    Cl, Cm, Cn = (J omega_dot + omega x J omega) / (qbar S (b, c, b))

Each is fitted, linear in the parameters, on one regressor vector::

    phi = (1, alpha, beta, p b/2V, q c/2V, r b/2V, delta_1 .. delta_k, T_1/(qbar S) .. T_m/(qbar S))

every control surface deflection and the thrust of every engine among
them, so that a change of any one (a stuck surface, a lost fin, a separated
engine, damage) shows in its own parameter. All signals pass through the
same second-order filter (:class:`afcs.fdd.filters.SecondOrderBank`), whose
derivative output gives the angular accelerations.

The estimator is recursive least squares with stabilised forgetting
(Kulhavy and Zarrop, Int. J. Control 58(4), 1993): the information matrix
forgets towards the a-priori model's, ``R <- lam R + (1 - lam) R0 + phi
phi'``, so that directions the flight does not excite fall back to the prior
(the model of the intact aircraft) instead of winding up, and excited
directions follow a change within a few memory lengths ``1 / (1 - lam)``
steps. The parameter covariance is ``sigma^2 R^-1`` with ``sigma^2`` the
running variance of each output's prediction error.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.linalg.lapack import dposv as _dposv

from ..errors import ParameterError
from ..validation import check_numbers
from .filters import SecondOrderBank

#: The six outputs, in order.
OUTPUTS = ("CX", "CY", "CZ", "Cl", "Cm", "Cn")
#: The state part of the regressor, before the surfaces and engines.
STATE_REGRESSORS = ("1", "alpha", "beta", "p_hat", "q_hat", "r_hat")


@dataclass(frozen=True)
class AircraftGeometry:
    """Reference geometry and mass properties the identification uses (SI).

    Attributes
    ----------
    area, span, chord : float
        Wing reference area (m^2), span and mean aerodynamic chord (m).
    mass : float
        Mass, kg (the on-board value: a separated engine is not known).
    inertia : numpy.ndarray
        3x3 inertia tensor about the centre of mass, body axes, kg m^2.
    """

    area: float
    span: float
    chord: float
    mass: float
    inertia: np.ndarray

    def __post_init__(self):
        j = np.asarray(self.inertia, dtype=float)
        if j.shape != (3, 3) or not np.all(np.isfinite(j)) or np.any(np.linalg.eigvalsh(0.5 * (j + j.T)) <= 0):
            raise ParameterError("inertia must be a 3x3 positive definite tensor")
        if not all(v > 0 and math.isfinite(v) for v in (self.area, self.span, self.chord, self.mass)):
            raise ParameterError("area, span, chord and mass must be positive")
        object.__setattr__(self, "inertia", j)


@dataclass(frozen=True)
class AeroIdentificationSettings:
    """Settings of :class:`AeroModelIdentification`.

    Attributes
    ----------
    forgetting : float
        lambda per update (0.998 at 20 Hz: a memory of 25 s).
    prior_samples : float
        Weight of the a-priori model, as that many steps of data with the
        regressor excursions `scales` (the information it falls back to).
    filter_omega, filter_zeta : float
        Second-order filter on every signal, rad/s and damping.
    min_qbar : float
        Below this dynamic pressure (Pa) no update is made.
    solve_every : int
        The estimate is solved from the information every that many updates
        (the information itself is updated every time).
    """

    forgetting: float = 0.998
    prior_samples: float = 5.0
    filter_omega: float = 12.0
    filter_zeta: float = 0.8
    min_qbar: float = 1000.0
    solve_every: int = 2

    def __post_init__(self):
        check_numbers(self)
        if not 0.0 < self.forgetting <= 1.0:
            raise ParameterError(f"forgetting {self.forgetting} must be in (0, 1]")
        if not self.prior_samples > 0:
            raise ParameterError("prior_samples must be positive")


class AeroModelIdentification:
    """Recursive identification of the six aerodynamic coefficients (module docstring).

    Parameters
    ----------
    geometry : AircraftGeometry
    surfaces : sequence of str
        Signal names of the surface positions in the regressor (rad).
    engines : sequence of str
        Signal names of the engine thrusts (N).
    dt : float
        Step, s.
    prior : numpy.ndarray
        A-priori parameters, (n regressors x 6) in the :attr:`regressors`
        and :data:`OUTPUTS` order (e.g. :func:`model_derivatives` of the
        intact aircraft).
    scales : numpy.ndarray, optional
        Typical excursion of each regressor, for the prior's weight.
    settings : AeroIdentificationSettings, optional
    """

    def __init__(self, geometry, surfaces, engines, dt, prior, scales=None, settings=None):
        self.geo = geometry
        self.s = settings or AeroIdentificationSettings()
        self.surfaces, self.engines = tuple(surfaces), tuple(engines)
        self.regressors = STATE_REGRESSORS + self.surfaces + tuple(f"{e}/qS" for e in self.engines)
        n = len(self.regressors)
        prior = np.asarray(prior, dtype=float)
        if prior.shape != (n, 6) or not np.all(np.isfinite(prior)):
            raise ParameterError(f"prior must be a finite {n} x 6 array (regressors x outputs)")
        self.dt = float(dt)
        if scales is None:
            # the constant's prior is the weakest: an unexplained steady moment (damage, a CG shift)
            # goes to the constant, not to a surface that happens to sit still at a deflection
            scales = np.concatenate([[0.005, 0.02, 0.02, 0.005, 0.005, 0.005],
                                     np.full(len(self.surfaces), 0.02), np.full(len(self.engines), 0.005)])
        self.scales = np.asarray(scales, dtype=float)
        self.prior = self._prior0 = prior
        self.R0 = self.s.prior_samples * np.diag(self.scales ** 2)
        self._R0f = (1.0 - self.s.forgetting) * self.R0
        self._r0f = self._R0f @ self.prior
        # raw signals: 3 specific forces, 3 rates, alpha, beta, vt, qbar, surfaces, thrusts
        self._nraw = 10 + len(self.surfaces) + len(self.engines)
        self.bank = SecondOrderBank(self._nraw, self.s.filter_omega, self.s.filter_zeta, self.dt)
        self.reset()

    def reset(self, raw=None):
        """Back to the a-priori model given (undoing :meth:`anchor`); the filters start on `raw` signals if given."""
        self.prior = self._prior0
        self._r0f = self._R0f @ self.prior
        self.R = self.R0.copy()
        self.r = self.R0 @ self.prior
        self.theta = self.prior.copy()
        self.sigma2 = np.full(6, 1e-6)
        self.updates = 0
        self.phi = None
        if raw is not None:
            self.bank.reset(raw)
        self._started = raw is not None

    def anchor(self):
        """Make the present estimate the a-priori model the forgetting falls back to.

        Called once a failure has been identified (at the end of an
        excitation phase): directions the later flight does not excite then
        return to the failed aircraft found, not to the intact one (a lost
        fin's weathercock instability is no longer forgotten in straight
        flight). The prior's weight is unchanged.
        """
        self.prior = self.theta.copy()
        self._r0f = self._R0f @ self.prior

    @staticmethod
    def raw(rec, m, surfaces, engines, qbar):
        """The filtered signals' inputs: reconstruction, surface positions, thrusts, dynamic pressure."""
        return np.concatenate([rec.specific_force, rec.rates, (rec.alpha, rec.beta, rec.vt, qbar),
                               [m[s] for s in surfaces], [m[e] for e in engines]])

    def update(self, rec, m, qbar):
        """One step with reconstruction `rec`, measurements `m` (surfaces, thrusts) and `qbar` (Pa).

        Returns
        -------
        numpy.ndarray or None
            The a-priori prediction error of the six coefficients, or None
            when no update was made (filters starting, dynamic pressure low).
        """
        raw = self.raw(rec, m, self.surfaces, self.engines, qbar)
        if not self._started:
            self.bank.reset(raw)
            self._started = True
        y, ydot = self.bank.step(raw)
        g = self.geo
        f, om, omdot = y[0:3], y[3:6], ydot[3:6]
        alpha, beta, vt, qb = y[6], y[7], y[8], y[9]
        if qb < self.s.min_qbar or vt < 1.0:
            return None
        qs = qb * g.area
        k = 10 + len(self.surfaces)
        phi = np.concatenate([(1.0, alpha, beta, om[0] * g.span / (2 * vt), om[1] * g.chord / (2 * vt),
                               om[2] * g.span / (2 * vt)), y[10:k], y[k:] / qs])
        J = g.inertia
        jw = J @ om
        mom = J @ omdot + np.array([om[1] * jw[2] - om[2] * jw[1], om[2] * jw[0] - om[0] * jw[2],
                                    om[0] * jw[1] - om[1] * jw[0]])
        out = np.concatenate([g.mass * f / qs, mom / (qs * np.array([g.span, g.chord, g.span]))])
        return self.fit(phi, out)

    def fit(self, phi, out):
        """The recursive least-squares step itself: regressor `phi`, the six coefficients `out`.

        Returns
        -------
        numpy.ndarray
            The a-priori prediction error.
        """
        e = out - phi @ self.theta
        lam = self.s.forgetting
        R, r = self.R, self.r
        R *= lam
        R += self._R0f
        R += phi[:, None] * phi
        r *= lam
        r += self._r0f
        r += phi[:, None] * out
        if self.updates % self.s.solve_every == 0:
            _, theta, info = _dposv(R, r)
            if info == 0:
                self.theta = theta
        self.sigma2 = lam * self.sigma2 + (1.0 - lam) * e * e
        self.phi = phi
        self.updates += 1
        return e

    def index(self, regressor):
        """Position of a regressor name."""
        try:
            return self.regressors.index(regressor)
        except ValueError:
            raise ParameterError(f"no regressor {regressor!r}; known: {', '.join(self.regressors)}") from None

    def estimate(self, output, regressor):
        """The estimate of d(output)/d(regressor), e.g. ``("Cn", "beta")``."""
        return float(self.theta[self.index(regressor), OUTPUTS.index(output)])

    def std(self, output, regressor):
        """Standard deviation of that estimate (``sigma^2 R^-1``)."""
        j = self.index(regressor)
        rinv_jj = np.linalg.solve(self.R, np.eye(len(self.regressors))[:, j])[j]
        return float(math.sqrt(self.sigma2[OUTPUTS.index(output)] * rinv_jj))

    def covariance(self, output):
        """Covariance matrix of the parameters of one output."""
        return self.sigma2[OUTPUTS.index(output)] * np.linalg.inv(self.R)


def model_derivatives(model, x, u, p, surfaces, engines):
    """The exact parameters of the regression at one state of a compiled model.

    The partial derivatives of the six body-axis coefficients with respect to
    the regressors of :class:`AeroModelIdentification`, by CasADi's exact
    Jacobian, and the constant term that makes the linear model equal the
    coefficients at `x`. It is the a-priori model (at the intact aircraft's
    trim) and the truth the identification is checked against (at the failed
    aircraft's state).

    Parameters
    ----------
    model : afcs.model.Model
    x, u, p : array_like
        State, inputs and parameters (SI).
    surfaces : sequence of str
        Position properties of the surfaces (``fcs/<surface>-pos-rad``),
        each an actuator state of the model.
    engines : sequence of (str, str)
        Per engine, its thrust property and the state it follows
        (``("propulsion/engine[1]/thrust-lbs", "propulsion/engine[1]/spool-norm")``):
        the thrust column is d(coefficients)/d(state) over d(thrust)/d(state),
        NaN for an engine without thrust (separated).

    Returns
    -------
    numpy.ndarray
        (6 + surfaces + engines) x 6 parameters.
    """
    import casadi as ca

    from ..units import FT

    x = np.asarray(x, dtype=float).reshape(-1)
    metrics = model._c.metrics
    area = metrics["wingarea"] * FT * FT
    span, chord = metrics["wingspan"] * FT, metrics["chord"] * FT
    vt0, a0, b0 = (float(v) for v in np.array(model.output_function(["vt", "alpha", "beta"])(x, u, p)).ravel())
    air0 = vt0 * np.array([math.cos(a0) * math.cos(b0), math.sin(b0), math.sin(a0) * math.cos(b0)])
    i_uvw = [model.states.index(n) for n in ("u", "v", "w")]
    i_pqr = [model.states.index(n) for n in ("p", "q", "r")]
    i_s = [model.states.index(s) for s in surfaces]
    i_e = [model.states.index(state) for _, state in engines]
    z = ca.SX.sym("z", 5 + len(surfaces) + len(engines))     # alpha, beta, p, q, r, surfaces, engine states
    xs = ca.SX(ca.DM(x))
    wind_b = x[i_uvw] - air0                                  # kept: the attitude does not move
    al, be = a0 + z[0], b0 + z[1]
    air = ca.vertcat(vt0 * ca.cos(al) * ca.cos(be), vt0 * ca.sin(be), vt0 * ca.sin(al) * ca.cos(be))
    for k, i in enumerate(i_uvw):
        xs[i] = air[k] + wind_b[k]
    for k, i in enumerate(i_pqr + i_s + i_e):
        xs[i] = x[i] + z[2 + k]
    F, M = model.forces_moments(xs, u, p)[0:2]
    qs = model.output_function(["qbar"])(xs, u, p) * area
    coef = ca.vertcat(F / qs, M[0] / (qs * span), M[1] / (qs * chord), M[2] / (qs * span))
    thrust = ca.vertcat(*[model.output_function([t])(xs, u, p) for t, _ in engines]) if engines \
        else ca.SX(0, 1)
    f = ca.Function("derivs", [z], [coef, ca.jacobian(coef, z), thrust, ca.jacobian(thrust, z)])
    c0, J, t0, Jt = (np.array(v, dtype=float) for v in f(np.zeros(z.numel())))
    c0, t0 = c0.ravel(), t0.ravel()
    qs0 = float(model.output_function(["qbar"])(x, u, p)) * area
    ns, ne = len(surfaces), len(engines)
    theta = np.zeros((6 + ns + ne, 6))
    theta[1], theta[2] = J[:, 0], J[:, 1]
    theta[3:6] = (J[:, 2:5] * np.array([2 * vt0 / span, 2 * vt0 / chord, 2 * vt0 / span])).T
    theta[6:6 + ns] = J[:, 5:5 + ns].T
    for k in range(ne):
        col = 5 + ns + k
        dt_ds = Jt[k, col]
        # per newton of thrust, times qS: the parameter of T / (qbar S)
        theta[6 + ns + k] = J[:, col] / dt_ds * qs0 if dt_ds != 0.0 else np.nan
    pqr = x[i_pqr] * np.array([span, chord, span]) / (2 * vt0)
    phi0 = np.concatenate([[a0, b0], pqr, x[i_s], t0 / qs0])
    theta[0] = c0 - phi0 @ np.nan_to_num(theta[1:])
    return theta


__all__ = ["AeroIdentificationSettings", "AeroModelIdentification", "AircraftGeometry", "OUTPUTS",
           "STATE_REGRESSORS", "model_derivatives"]
