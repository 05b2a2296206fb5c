"""The 4-DOF example of book ch. 4, sections 3-4 (Tables 1 and 2, Figs 5 and 6).

Band-limited white noise drives mass 1 of the chain of eq. (13); the
acceleration of mass 4 is measured with additive noise. PolyMAX identifies
the modes from the H1 FRF; FIR filters of orders 50-1000 and an ORTFIR on
the identified poles are fitted by least squares, and each model's
simulation-error variance is measured on a second, independent record.
"""

from __future__ import annotations

import math

import control
import numpy as np
import pandas as pd
from scipy import signal

from ..assess import Criterion, evaluate
from ..design.sysid import LumpedChain, OrthonormalBasis, fit_fir, fit_ortfir, frf_h1, stabilisation_diagram
from ..sim.simulation import SimResult
from .base import Parameter, Scenario, ScenarioResult

#: Table 1's FIR orders.
FIR_ORDERS = (50, 100, 200, 300, 400, 500, 1000)


def chain_record(duration, fs, noise, seed, band_hz=25.0):
    """Input force and measured acceleration of mass 4: band-limited white noise in, noisy output."""
    rng = np.random.default_rng(seed)
    n = int(round(duration * fs))
    d = control.c2d(LumpedChain().state_space(force_at=0, measure_at=-1), 1.0 / fs)
    b, a = signal.butter(8, band_hz, fs=fs)
    u = signal.lfilter(b, a, rng.standard_normal(n))
    _, y, _ = signal.dlsim((d.A, d.B, d.C, d.D, 1.0 / fs), u)
    y = y[:, 0]
    return u, y + noise * np.std(y) * rng.standard_normal(n), y


class Gust4DOFScenario(Scenario):
    """PolyMAX identification and FIR against ORTFIR fits on the 4-DOF chain (Tables 1-2)."""

    name = "gust-4dof"
    vehicle = ""
    description = ("ch. 4, 4-DOF chain: PolyMAX modes against Table 2, FIR (50-1000) and 8th-order ORTFIR "
                   "simulation-error variances (Table 1)")
    parameters = (
        Parameter("duration", 600.0, "length of each record", "s", 100.0, 3600.0),
        Parameter("fs", 100.0, "sampling rate", "Hz", 40.0, 400.0),
        Parameter("noise", 0.05, "output noise standard deviation, fraction of the output's", "", 0.0, 1.0),
        Parameter("max_order", 40, "highest PolyMAX order of the stabilisation diagram", "", 8, 80),
        Parameter("seed", 0, "seed of the estimation record (validation: seed + 1)", "", 0, 2**31 - 2),
    )

    def simulate(self, params, progress=None):
        fs, dur = params["fs"], params["duration"]
        u, y, _ = chain_record(dur, fs, params["noise"], params["seed"])
        uv, yv, yv_true = chain_record(dur, fs, params["noise"], params["seed"] + 1)
        nper = 1 << int(np.floor(np.log2(min(len(u) / 4, 327.68 * fs))))
        f, g = frf_h1(u, y, fs, nperseg=nper)
        keep = (f > 1.0) & (f < 20.0)
        sd = stabilisation_diagram(f[keep], g[keep], range(2, params["max_order"] + 1), 1.0 / fs)
        modes = sd.select(band=(1.0, 20.0), min_orders=5)
        metrics = {"identified_frequencies_hz": [p.frequency_hz for p in modes],
                   "identified_damping_pct": [100 * p.damping for p in modes],
                   "modes_found": len(modes)}
        fits = {}
        if modes:
            basis = OrthonormalBasis.from_modes([p.frequency_hz for p in modes], [p.damping for p in modes],
                                                1.0 / fs)
            fits["ortfir"] = fit_ortfir(u, y, basis)
            metrics["ortfir_order"] = basis.size
            metrics["ortfir_error_variance"] = fits["ortfir"].error_variance(uv, yv)
        fir_var = {}
        for order in FIR_ORDERS:
            fits[order] = fit_fir(u, y, order)
            fir_var[order] = fits[order].error_variance(uv, yv)
        metrics["fir_error_variance"] = fir_var
        metrics["best_fir_order"] = min(fir_var, key=fir_var.get)
        metrics["best_fir_error_variance"] = fir_var[metrics["best_fir_order"]]
        metrics["noise_variance"] = float(np.var(yv - yv_true))
        metrics["fir_over_ortfir"] = metrics["best_fir_error_variance"] / metrics.get("ortfir_error_variance",
                                                                                     math.nan)
        t = np.arange(len(uv)) / fs
        cols = {"t": t, "u": uv, "y": yv, "y_true": yv_true}
        for key, fit in fits.items():
            cols[f"y_{key if key == 'ortfir' else f'fir{key}'}"] = fit.simulate(uv)
        sim = SimResult(pd.DataFrame(cols), "completed", float(t[-1]), vehicle="4-DOF chain", dt=1.0 / fs)
        result = ScenarioResult(self.name, params, sim, metrics, evaluate(self.criteria(params), metrics))
        result.diagram = sd
        result.frf = (f[keep], g[keep])
        return result

    def criteria(self, params):
        return [Criterion("four-modes", "modes_found", "==", 4, "PolyMAX finds the chain's four modes"),
                Criterion("ortfir-beats-fir", "fir_over_ortfir", ">", 1.0,
                          "8th-order ORTFIR below every FIR order 50-1000 (book: 36.18 / 13.18)")]

    figure_titles = {
        "stabilisation": "PolyMAX stabilisation diagram of the 4-DOF chain",
        "models": "Measured FRF against the ORTFIR and FIR models",
    }

    def draw(self, result):
        from ..plots.sysid import model_frf_plot, stabilisation_plot

        return {"stabilisation": stabilisation_plot(result.diagram, *result.frf),
                "models": model_frf_plot(result)}
