"""NMPC with and without fault estimation on the Qball-X4, book ch. 5 section 4.5 (Fig. 11)."""

from __future__ import annotations

import numpy as np

from ..assess import Criterion, evaluate
from ..errors import ParameterError
from ..sim.events import Event
from .base import Parameter, Scenario, ScenarioResult
from .qballx4_ftc import RATES
from .qballx4 import LAB_LAT, LAB_LON, qballx4_geometry

#: The chapter's fault: alpha = (0.9, 0.7, 0.8, 1.0) at 5 s.
BOOK_ALPHA = (0.9, 0.7, 0.8, 1.0)


def _alpha(text):
    try:
        vals = tuple(float(v) for v in text.split(","))
    except ValueError:
        vals = ()
    if len(vals) != 4 or any(not 0.05 <= v <= 1.0 for v in vals):
        raise ParameterError(f"alpha {text!r}: four comma-separated effectiveness values in [0.05, 1]")
    return vals


class MPCFaultScenario(Scenario):
    """From the ground to (2, 3, 4) m; three actuators partly lost at 5 s; NMPC without and with MHE."""

    name = "qballx4-mpc-fault"
    vehicle = "QballX4"
    description = ("NMPC on the compiled Qball-X4 model from the ground to (2, 3, 4) m; alpha = "
                   "(0.9, 0.7, 0.8, 1.0) at 5 s; Problem 1 (no fault estimate) against Problem 2 with a "
                   "moving-horizon estimate (ch. 5 section 4.5, Fig. 11)")
    parameters = (
        Parameter("alpha", "0.9,0.7,0.8,1.0", "effectiveness of rotors 1-4 after the fault"),
        Parameter("fault_time", 5.0, "time of the fault", "s", 0.5, 30.0),
        Parameter("north", 2.0, "x^d", "m", -10.0, 10.0),
        Parameter("east", 3.0, "y^d", "m", -10.0, 10.0),
        Parameter("height", 4.0, "hover height, z^d", "m", 1.0, 10.0),
        Parameter("duration", 20.0, "length of each run", "s", 8.0, 60.0),
        Parameter("solver", "rti", "NMPC: rti (real-time iteration at 50 Hz, the default) or ipopt (solved to "
                  "convergence at 10 Hz, the book's formulation as first built)"),
        RATES[1],
    )
    #: Reached: within this distance of the set point at the end (ours).
    REACH_M = 0.1
    #: Estimation: every alpha within this of the truth ...
    ALPHA_TOL = 0.02
    #: ... this long after the fault (ours; the window is 1 s).
    ALPHA_TIME_S = 1.5

    def simulate(self, params, progress=None):
        from ..laws.mpc import LocalFrame, MovingHorizonEstimator, MPCSettings, NonlinearMPC
        from ..model import load
        from ..sim.simulation import Simulation

        alpha = _alpha(params["alpha"])
        # MPCSettings refuses an unknown solver
        settings = MPCSettings.ipopt() if params["solver"] == "ipopt" else MPCSettings(solver=params["solver"])
        tf = params["fault_time"]
        model = load("QballX4", bare=True)
        target = (params["north"], params["east"], params["height"])
        cases, metrics = {}, {}
        for name, faulty, estimate in (("fault-free", False, False), ("no-estimate", True, False),
                                       ("estimated", True, True)):
            sim = Simulation("QballX4", dt=1.0 / params["sim_rate"])
            sim.set_initial(lat=LAB_LAT, lon=LAB_LON)          # on the floor, as in the chapter
            geo = qballx4_geometry(sim, params["height"])
            frame = LocalFrame(LAB_LAT, LAB_LON)
            law = NonlinearMPC(model, geo, (*target, sim.get("psi")), frame, settings)
            if estimate:
                law.estimator = MovingHorizonEstimator(model, law.dt, frame)
            sim.add_law(law)
            if faulty:
                sim.add_event(Event(tf, {f"failures/rotor[{i}]/effectiveness": a for i, a in enumerate(alpha, 1)},
                                    label="alpha = (" + ", ".join(f"{a:g}" for a in alpha) + ")"))
            res = sim.run(params["duration"], progress=progress)
            cases[name] = res
            df = res.timeseries
            err = np.sqrt((df["x"] - target[0]) ** 2 + (df["y"] - target[1]) ** 2 + (df["h"] - target[2]) ** 2)
            late = df["t"] >= params["duration"] - 5.0
            metrics[f"{name}.final_error_m"] = float(err.iloc[-1])
            metrics[f"{name}.max_late_error_m"] = float(err[late].max())
            metrics[f"{name}.final_speed_m_s"] = float(np.sqrt(df["vn"] ** 2 + df["ve"] ** 2 + df["vd"] ** 2).iloc[-1])
            metrics[f"{name}.solved_share"] = float(df["mpc_ok"].mean())      # QP or IPOPT successes
            metrics[f"{name}.completed"] = 1.0 if res.completed else 0.0
            if estimate:
                est = np.array(law.estimator.history)
                gap = np.abs(est[:, 1:] - np.array(alpha)).max(axis=1)
                after = est[:, 0] >= tf
                bad = after & (gap > self.ALPHA_TOL)
                metrics["alpha_error_final"] = float(gap[-1])
                last_bad = est[bad, 0].max() if bad.any() else tf
                metrics["alpha_converged_s"] = float(last_bad - tf)
        metrics["min_completed"] = min(metrics[f"{n}.completed"] for n in cases)
        return ScenarioResult(self.name, params, cases["estimated"], metrics, evaluate(self.criteria(params), metrics),
                              cases)

    def criteria(self, params):
        return [
            Criterion("all cases fly", "min_completed", "==", 1.0, "no case stopped early"),
            Criterion("fault-free reaches", "fault-free.final_error_m", "<=", self.REACH_M,
                      "the fault-free NMPC reaches (2, 3, 4) m"),
            Criterion("estimated reaches", "estimated.final_error_m", "<=", self.REACH_M,
                      "with the estimated alpha (Problem 2) it reaches the set point after the fault"),
            Criterion("without the estimate it does not", "no-estimate.final_error_m", ">", 5 * self.REACH_M,
                      "without fault information (Problem 1) the states do not converge (section 4.5)"),
            Criterion("alpha found", "alpha_converged_s", "<=", self.ALPHA_TIME_S,
                      f"every estimated alpha within {self.ALPHA_TOL} of the injected one "
                      f"{self.ALPHA_TIME_S} s after the fault"),
        ]

    figure_titles = {
        "states": "Position and heading, each case",
        "alpha": "Estimated rotor effectiveness against time",
    }

    def draw(self, result):
        from ..plots.quadrotor import cases_time_plot

        return {"states": cases_time_plot(result, ["x", "y", "h", "psi"], ylabels=["north x [m]", "east y [m]",
                                                                                   "height [m]", "heading [deg]"]),
                "alpha": cases_time_plot(result, ["alpha1", "alpha2", "alpha3", "alpha4"], cases=["estimated"],
                                         ylabels=["alpha 1", "alpha 2", "alpha 3", "alpha 4"])}


__all__ = ["BOOK_ALPHA", "MPCFaultScenario"]
