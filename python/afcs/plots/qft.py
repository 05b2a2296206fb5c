"""QFT figures (book ch. 2): Nichols chart with bounds, closed-loop Bode plots against B_U/B_L,
step-response envelopes, and the lateral experiments.

Each ``*_plot`` takes the result object of the matching computation
(:class:`afcs.design.qft.Bounds`, :class:`afcs.design.lateral.LoopDesign`,
a :class:`afcs.scenarios.ScenarioResult`) and returns a Figure.
"""

from __future__ import annotations

import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from ..design import qft  # noqa: E402

_M_DB = (-12, -6, -3, -1, 0, 0.5, 1, 3, 6)


def _nichols_grid(ax, phase=(-360.0, 0.0), gain=(-40.0, 40.0)):
    ph = np.linspace(phase[0], phase[1], 721)
    for m in _M_DB:
        up, lo = qft.m_contour(10 ** (m / 20.0), ph)
        for g in (up, lo):
            ax.plot(ph, g, color="0.8", lw=0.6)
    ax.axvline(-180, color="0.7", lw=0.6)
    ax.axhline(0, color="0.7", lw=0.6)
    ax.set_xlim(*phase)
    ax.set_ylim(*gain)
    ax.set_xlabel("open-loop phase [deg]")
    ax.set_ylabel("open-loop gain [dB]")
    ax.grid(False)


def nichols_plot(bounds, controller=None, mu=None, templates=True, w_loop=None, ax=None):
    """Nichols chart: M-contours, templates, the composite bound at each design frequency, U-contour and L_o.

    Parameters
    ----------
    bounds : afcs.design.qft.Bounds
    controller : control.TransferFunction, optional
        G(s); L_o = G P_o is drawn with its design-frequency points marked.
    mu : float, optional
        Draws the U-contour (the M = mu contour).
    templates : bool
        Draw the templates, placed at the nominal point of L_o when a
        controller is given (else of P_o).
    w_loop : array_like, optional
        Frequencies of the L_o curve.
    """
    fig = None
    if ax is None:
        fig, ax = plt.subplots(figsize=(8, 6))
    _nichols_grid(ax)
    colors = plt.cm.viridis(np.linspace(0, 0.9, len(bounds.w)))
    p_o = bounds.plants.response(bounds.w)[bounds.plants.nominal]
    g_w = qft.frequency_response(controller, bounds.w) if controller is not None else np.ones(len(bounds.w))
    for wi, c, po, gw in zip(bounds.w, colors, p_o, g_w):
        for ph, g in bounds.curves(wi):
            ax.plot(ph, g, color=c, lw=1.2)
        if templates:
            t = bounds.plants.template(wi)
            ph, mg = t.outline()
            shift_db = 20 * np.log10(abs(gw))
            shift_ph = math.degrees(np.angle(gw))
            base = math.degrees(np.angle(po)) + shift_ph
            ph = ((ph + shift_ph - base + 180) % 360) - 180 + ((base % 360) - 360)
            ax.fill(ph, mg + shift_db, color=c, alpha=0.25, lw=0)
        ax.plot([], [], color=c, label=f"{wi:g} rad/s")
    if mu is not None:
        ph = np.linspace(-360, 0, 721)
        up, lo = qft.m_contour(mu, ph)
        ax.plot(ph, up, "r", lw=1.5, label=f"U-contour (mu = {mu:g})")
        ax.plot(ph, lo, "r", lw=1.5)
    if controller is not None:
        w = np.logspace(np.log10(bounds.w.min()) - 1, np.log10(bounds.w.max()) + 1, 800) if w_loop is None else w_loop
        lo_w = qft.frequency_response(controller, w) * bounds.plants.response(w)[bounds.plants.nominal]
        ph = np.degrees(np.unwrap(np.angle(lo_w)))
        ph -= 360.0 * np.ceil((ph[len(ph) // 2] - 0.0) / 360.0)
        ax.plot(ph, 20 * np.log10(np.abs(lo_w)), "k", lw=1.5, label="L_o")
        lo_d = g_w * p_o
        ph_d = np.interp(bounds.w, w, ph)
        ax.plot(ph_d, 20 * np.log10(np.abs(lo_d)), "ko", ms=4)
    ax.legend(fontsize=7, loc="lower left")
    return fig or ax.figure


def closed_loop_bode_plot(loop, w=None, ax=None):
    """|T_R(jw)| of every plant with the prefilter, against B_U = Lm T_RU and B_L = Lm T_RL (Fig. 24).

    Parameters
    ----------
    loop : afcs.design.lateral.LoopDesign
    """
    fig = None
    if ax is None:
        fig, ax = plt.subplots(figsize=(7, 4))
    tracking = next(s for s in loop.specs if isinstance(s, qft.Tracking))
    w = np.logspace(-2, 1.5, 400) if w is None else np.asarray(w)
    _, t = qft.closed_loop_response(loop.plants, loop.controller, loop.prefilter.filter, w)
    for name, ti in zip(loop.plants.names, t):
        ax.semilogx(w, ti, lw=1, label=name)
    for model, lab, st in ((tracking.upper, "B_U", "k--"), (tracking.lower, "B_L", "k:")):
        ax.semilogx(w, 20 * np.log10(np.abs(qft.frequency_response(model, w))), st, lw=1.5, label=lab)
    ax.set_xlabel("frequency [rad/s]")
    ax.set_ylabel("Lm T_R [dB]")
    ax.set_ylim(-40, 6)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    return fig or ax.figure


def step_envelope_plot(envelope, responses, ax=None, ylabel="y / r"):
    """Step responses (dict label -> (t, y)) against the envelope of the tracking models (Fig. 25)."""
    fig = None
    if ax is None:
        fig, ax = plt.subplots(figsize=(7, 4))
    low, high = envelope.limits(envelope.t)
    ax.fill_between(envelope.t, low, high, color="0.85", label="acceptable")
    ax.plot(envelope.t, envelope.upper, "k--", lw=1, label="T_RU")
    ax.plot(envelope.t, envelope.lower, "k:", lw=1, label="T_RL")
    for lab, (t, y) in responses.items():
        ax.plot(t, y, lw=1.1, label=lab)
    ax.set_xlabel("time after the step [s]")
    ax.set_ylabel(ylabel)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7)
    return fig or ax.figure


def lateral_steps_plot(result, t_step, labels=None):
    """uav-qft-lateral: beta and phi step responses at every flight state in their envelopes.

    Parameters
    ----------
    result : afcs.scenarios.ScenarioResult
        The uav-qft-lateral result, one case per flight state and step.
    t_step : float
        Time of the steps in the runs, s.
    labels : dict, optional
        Flight state (the case name's first part, ``"s0"``) -> its legend text.
    """
    labels = labels or {}
    from ..design.lateral import T_RL_BETA, T_RL_PHI, T_RU_BETA, T_RU_PHI

    dur = result.parameters["duration"]
    t_env = np.linspace(0, dur, 1001)
    fig, axes = plt.subplots(2, 2, figsize=(11, 7))
    for row, (kind, other, tru, trl, step_deg) in enumerate(
            (("beta", "phi", T_RU_BETA, T_RL_BETA, result.parameters["beta_step_deg"]),
             ("phi", "beta", T_RU_PHI, T_RL_PHI, result.parameters["phi_step_deg"]))):
        if step_deg == 0:
            continue
        env = qft.step_envelope(tru, trl, t_env)
        resp, cross = {}, {}
        for name, sim in result.cases.items():
            if not name.endswith(f"-{kind}"):
                continue
            ts = sim.timeseries
            t = ts["t"].to_numpy() - t_step
            step = math.radians(step_deg)
            state = name.split("-")[0]
            resp[labels.get(state, state)] = (t, (ts[kind] - ts[kind].iloc[0]).to_numpy() / step)
            cross[labels.get(state, state)] = (t, np.degrees((ts[other] - ts[other].iloc[0]).to_numpy()))
        step_envelope_plot(env, resp, ax=axes[row, 0], ylabel=f"{kind} / {kind}_c")
        axes[row, 0].set_xlim(0, dur - t_step)
        for lab, (t, y) in cross.items():
            axes[row, 1].plot(t, y, lw=1, label=lab)
        axes[row, 1].set_ylabel(f"{other} [deg] for a {step_deg:g} deg {kind} step")
        axes[row, 1].set_xlabel("time after the step [s]")
        axes[row, 1].grid(True, alpha=0.3)
        axes[row, 1].legend(fontsize=7)
    fig.tight_layout()
    return fig


def initial_condition_plot(result, labels=None):
    """uav-qft-initial: beta, phi, p and r from the initial offsets (Figs 28-29).

    `labels` maps a flight state (the case name's first part, ``"s0"``) to its legend text.
    """
    labels = labels or {}
    fig, axes = plt.subplots(2, 4, figsize=(14, 6), sharex=True)
    for row, kind in enumerate(("phi0", "beta0")):
        for name, sim in result.cases.items():
            if not name.endswith(kind):
                continue
            ts = sim.timeseries
            for col, sig in enumerate(("beta", "phi", "r", "p")):
                state = name.split("-")[0]
                axes[row, col].plot(ts["t"], np.degrees(ts[sig]), lw=1, label=labels.get(state, state))
        for col, sig in enumerate(("beta [deg]", "phi [deg]", "r [deg/s]", "p [deg/s]")):
            axes[row, col].set_title(f"{sig}, {kind} case", fontsize=9)
            axes[row, col].grid(True, alpha=0.3)
        axes[row, 0].legend(fontsize=7)
    for ax in axes[1]:
        ax.set_xlabel("time [s]")
    fig.tight_layout()
    return fig
