"""The Law interface: what every control law looks like to a Simulation.

A law names the signals it measures and the signals it commands, and maps
measurements to commands at its own rate. It knows nothing of JSBSim: the
same law runs in a Simulation, in a test against a hand-made plant, or in a
campaign.
"""

from __future__ import annotations


class Law:
    """Base class of control laws.

    Attributes
    ----------
    rate_hz : float
        How often :meth:`step` runs, Hz.
    measures : tuple of str
        Signal names it reads (SI), e.g. ``("phi", "p", "h")``.
    commands : tuple of str
        Signal names it writes, e.g. ``("pwm1", "pwm2", "pwm3", "pwm4")``.
    logs : tuple of str
        Extra values :meth:`step` returns for recording (references, errors).
    brief_measures : int
        For a law with a step on sequences (:func:`vector_step_of`) that needs only some of its
        measurements on some steps: how many of the first :attr:`measures` it needs while its
        :attr:`brief` is true (0, the default: all of them at every step). A Simulation reads only
        those before such a step, and hands ``step_vector`` a shorter sequence; a caller that gives
        the whole sequence anyway is not wrong, only slower. A law flown through sensors is read in
        full at every step (its sensors measure every signal).
    reset_measures : tuple of str
        Names (signals or JSBSim properties) read once, when the law is reset, and given to
        :meth:`reset` beside its measurements, never to :meth:`step`: settings of the run it may
        need and no step does (JSBSim's time step and integrators: :class:`afcs.nav.onboard.Navigator`).
        Not through sensors; a name also in :attr:`measures` keeps its measured value.
    brief : bool
        Set by the law after each step: whether its next step needs only its first
        :attr:`brief_measures` measurements; set back to False by its :meth:`reset` (the
        Simulation reads it before the first step too).
    """

    rate_hz: float = 200.0
    measures: tuple = ()
    commands: tuple = ()
    logs: tuple = ()
    brief_measures: int = 0
    reset_measures: tuple = ()
    brief: bool = False

    def reset(self, t0, measurements):
        """Prepare for a run starting at `t0` (s) from `measurements` (SI)."""

    def native_step(self, steps=1):
        """The law's step compiled, for the closed loop's compiled segments, or None (the default: none).

        A law with a step on sequences (:func:`vector_step_of`) may return ``(kernel, state)``:
        `kernel` a numba function at a module's top level, ``kernel(meas, out, t, *state)``, that does
        what its ``step_vector`` does at `t` (s) with its measurements in `meas` (SI, :attr:`measures`
        order, all of them: a law's :attr:`brief_measures` are for the interpreter), writing its
        commands then its logs into `out`; `state` the arrays it updates in place, the same objects its
        ``step_vector`` uses, so that either path may take the next step, and as many at every call.
        The segment takes at most `steps` of the law's steps before the law is asked again (a law with
        a reserve of draws makes it that deep). :func:`afcs.laws.kernels.cascaded_pid_native` is one; a
        law flying another gives an :class:`afcs.sim.native.Wrap` of that one's. The Simulation
        composes the kernels of a run's laws into one segment (:func:`afcs.sim.native.compose`) that
        reads and writes the laws' signals and steps JSBSim (the law never sees JSBSim). Asked again
        at every compiled call, one sample or many (a law whose reference becomes one it cannot
        compile returns None then, and the instant is the interpreter's). The Simulation uses it only while it would call the
        ``step_vector`` of the class that defines it, neither replaced on the instance, without
        sensors (docs/performance.md).
        """
        return None

    def step(self, t, measurements):
        """Return a dict with a value for every name in :attr:`commands`.

        Parameters
        ----------
        t : float
            Time, s.
        measurements : dict
            Signal name -> SI value, for the names in :attr:`measures`.

        Returns
        -------
        dict
            Command name -> value, plus any names in :attr:`logs`.
        """
        raise TypeError(f"{type(self).__name__} must define step()")


def vector_step_of(step, per_instance=False):
    """Mark a law's ``step_vector`` as its `step` on sequences: what a Simulation may call instead.

    ``step_vector(t, values)`` takes the measurements as a sequence in :attr:`Law.measures`
    order and returns the commands then the logs, in :attr:`Law.commands` + :attr:`Law.logs`
    order: no dict is built on either side. The Simulation calls it only while the law's
    ``step`` is still the `step` named here (a subclass or a patch that replaces ``step`` is
    obeyed) and its measures, commands and logs are its class's, or, with `per_instance`,
    whatever the instance has (a law that sets them in its constructor and whose
    ``step_vector`` follows them).
    """
    def mark(fn):
        fn.stands_for = step
        fn.per_instance = bool(per_instance)
        return fn

    return mark
