"""Marks shared by the figures: labelled events (a failure, a wind shear) and the ends of a track.

An event is anything with ``t`` (s) and ``label``, as :class:`afcs.sim.Event`.
"""

from __future__ import annotations

import numpy as np


def events_of(result):
    """The events of a result's run (``result.sim.events``), none when it has no record of them."""
    return list(getattr(getattr(result, "sim", None), "events", None) or [])


def event_text(event):
    """What an event's mark says: its label and time, e.g. ``"rudder-runaway, 20 s"``.

    Examples
    --------
    >>> from types import SimpleNamespace
    >>> event_text(SimpleNamespace(t=20.0, label="rudder-runaway"))
    'rudder-runaway, 20 s'
    >>> event_text(SimpleNamespace(t=3.25, label=""))
    'event, 3.25 s'
    """
    return f"{event.label or 'event'}, {event.t:.3g} s"


def mark_events(axes, events, labelled=None):
    """A dashed red line at each event on every axes, its text on `labelled` only.

    The text stands vertical against the top of the axes, beside its line,
    so that it names the event without covering the traces below.

    Parameters
    ----------
    axes : matplotlib Axes or sequence of them
    events : sequence of events (``t`` in s, ``label``)
    labelled : Axes or sequence of Axes, optional
        Those that carry the texts (default: the first of `axes`; ``()``: none).
    """
    axes = _flat(axes)
    labelled = axes[:1] if labelled is None else _flat(labelled)
    for ev in events:
        for ax in axes:
            ax.axvline(ev.t, color="tab:red", lw=0.8, ls="--")
        for ax in labelled:
            ax.annotate(event_text(ev), (ev.t, 1.0), xycoords=("data", "axes fraction"), xytext=(2, -3),
                        textcoords="offset points", fontsize=7, color="tab:red", ha="left", va="top",
                        rotation=90)


def _flat(axes):
    """A list of Axes from one Axes, a sequence or an array of them."""
    return np.atleast_1d(np.asarray(axes, dtype=object)).ravel().tolist()


def mark_track_ends(ax, x, y, reason="completed"):
    """Mark a track's start (green dot) and its end (black square) or where a condition stopped it
    (red cross, the condition in the legend).

    Parameters
    ----------
    ax : matplotlib Axes
    x, y : sequence of float
        The track as drawn (its first and last points are marked).
    reason : str
        The run's stop reason, ``"completed"`` when it ran to its end.
    """
    if not len(x):
        return
    ax.plot(x[0], y[0], "o", color="tab:green", ms=5, label="start", zorder=5)
    stopped = reason != "completed"
    ax.plot(x[-1], y[-1], "X" if stopped else "s", color="tab:red" if stopped else "k", ms=7 if stopped else 4,
            label=f"stopped: {reason.split(':')[0]}" if stopped else "end", zorder=5)


__all__ = ["event_text", "events_of", "mark_events", "mark_track_ends"]
