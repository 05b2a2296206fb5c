"""The CH-47 slung-load environment (afcs/CH47-SlungLoad-v0): the API, the sling failures, the hover."""

import math

import numpy as np
import pytest

gym = pytest.importorskip("gymnasium", reason="gymnasium is a test dependency (make test installs it)")

import afcs.gym  # noqa: E402,F401  (registers the environments)
from afcs.errors import ParameterError, UnknownNameError  # noqa: E402
from afcs.gym.slung_load import CH47SlungLoadEnv  # noqa: E402

#: Short episodes: the coupled pair runs a few times faster than real time.
SHORT = {"episode_s": 2.0, "failure_time": (0.5, 1.0)}


@pytest.fixture(scope="module")
def env():
    """One residual environment for the module: its coupled trim is computed once, as in an RL loop."""
    return CH47SlungLoadEnv(residual_to="baseline", **SHORT)


def _episode(env, seed, actions, options=None):
    """Observations, rewards and infos of an episode flown with `actions` (one per step at most)."""
    obs, info = env.reset(seed=seed, options=options)
    out = [(obs, None, info)]
    for a in actions:
        obs, r, term, trunc, info = env.step(a)
        out.append((obs, r, info))
        if term or trunc:
            break
    return out


@pytest.mark.parametrize("residual_to", [None, "baseline"], ids=["direct", "residual"])
def test_the_environment_passes_gymnasium_s_checker_without_a_warning(residual_to, passes_checker):
    assert passes_checker(gym.make("afcs/CH47-SlungLoad-v0", residual_to=residual_to, **SHORT).unwrapped) == []


def test_the_spaces_are_named_bounded_and_in_si(env):
    names = [c.name for c in env.observations]
    assert len(set(names)) == len(names) == env.observation_space.shape[0]
    assert {"phi", "theta", "psi", "p", "q", "r", "vn", "ve", "vd", "h", "swing_fwd", "swing_right"} <= set(names)
    assert all(c.description and c.unit and c.low < c.high for c in env.observations + env.actions)
    assert [c.name for c in env.actions] == ["longitudinal", "lateral", "collective", "pedal"]
    # the residual: a quarter of each stick's half travel (m)
    assert env.action_space.high.tolist() == pytest.approx([0.0325, 0.0325, 0.02725, 0.02])
    direct = CH47SlungLoadEnv(**SHORT)
    assert direct.action_space.low.tolist() == pytest.approx([-0.13, -0.13, 0.0, -0.08])
    assert direct.action_space.high.tolist() == pytest.approx([0.13, 0.13, 0.218, 0.08])


def test_the_same_seed_gives_the_same_episode_bit_for_bit(env):
    rng = np.random.default_rng(5)
    actions = rng.uniform(env.action_space.low, env.action_space.high, size=(100, 4)).astype(np.float32)
    first = _episode(env, 11, actions)
    second = _episode(env, 11, actions)
    assert first[0][2]["failure"] is not None        # a failure was drawn
    assert len(first) == len(second)
    for (o1, r1, i1), (o2, r2, i2) in zip(first, second):
        assert np.array_equal(o1, o2) and r1 == r2
        assert i1["failure"] == i2["failure"] and i1["broken"] == i2["broken"] and i1["t"] == i2["t"]
        assert i1["reward_terms"] == i2["reward_terms"]
    # a fresh environment (its own trim) draws and flies the same
    other = _episode(CH47SlungLoadEnv(residual_to="baseline", **SHORT), 11, actions)
    assert all(np.array_equal(a[0], b[0]) and a[1] == b[1] for a, b in zip(first, other))


def test_bad_failures_and_actions_raise_clear_errors(env):
    with pytest.raises(UnknownNameError, match="rotor-loss"):
        CH47SlungLoadEnv(failures=("rotor-loss",))
    with pytest.raises(UnknownNameError, match="hook-release"):     # the error lists the known ones
        env.reset(seed=0, options={"failure": "cable-cut"})
    with pytest.raises(ParameterError, match=r"size = 0.5: must lie in \[1, 1\]"):
        env.reset(seed=0, options={"failure": "hook-release", "size": 0.5})
    with pytest.raises(ParameterError, match=rf"failure time = {env.episode_s} s: must lie in \[0, {env.episode_s:g}\) s"):
        env.reset(seed=0, options={"failure": "sling-break", "time": env.episode_s})
    # the pair's own failures: one hook or one sling, all the way
    from afcs.gym.core import FailureMode

    for channels, size in (((("hook3",),), (1.0, 1.0)), ((("hook1", "front-left"),), (1.0, 1.0)),
                           ((("front-left",),), (0.5, 1.0))):
        with pytest.raises(ParameterError, match="failure mode 'mine'"):
            CH47SlungLoadEnv(failures=(FailureMode("mine", channels, size),))
    for kw in ({"failure_time": (1.0,)}, {"failure_time": "soon"}, {"failure_time": (1.0, "x")},
               {"episode_s": float("inf")}, {"load_kg": True}):
        with pytest.raises(ParameterError, match=next(iter(kw))):
            CH47SlungLoadEnv(**kw)
    with pytest.raises(ParameterError, match="not among"):
        env.reset(seed=0, options={"failure": "sling-break", "channels": ("hook1",)})
    with pytest.raises(ParameterError, match="speed_kt"):
        CH47SlungLoadEnv(speed_kt=80.0)
    env.reset(seed=0)
    with pytest.raises(ParameterError, match="not finite"):
        env.step(np.array([0.0, math.nan, 0.0, 0.0]))
    with pytest.raises(ParameterError, match="shape"):
        env.step(np.zeros(3))


@pytest.mark.parametrize("failure, channel, gone", [("hook-release", "hook1", {"front-left", "front-right"}),
                                                    ("sling-break", "rear-right", {"rear-right"})],
                         ids=["front-hook", "one-sling"])
def test_the_drawn_failure_strikes_at_its_time(env, failure, channel, gone):
    t_f = 0.73
    steps = _episode(env, 3, [np.zeros(4)] * 60, {"failure": failure, "channels": (channel,), "time": t_f})
    dt = 1.0 / 400.0
    for _, _, info in steps:
        if info["t"] < t_f - 0.5 * dt:
            assert info["broken"] == {}             # nothing before its time
    info = steps[-1][2]
    assert info["failure"] == {"name": failure, "channels": (channel,), "size": 1.0, "time": t_f}
    assert set(info["broken"]) == gone              # only the slings of the failure
    assert all(abs(t - t_f) <= 0.5 * dt for t in info["broken"].values())
    df = env.result().timeseries
    for s in gone:
        assert (df.loc[df["t"] > t_f, f"active.{s}"] == 0.0).all()
        assert (df.loc[df["t"] < t_f - dt, f"active.{s}"] == 1.0).all()
    # the transient costs: the first steps after the failure against those before it
    before = [r for _, r, i in steps[1:] if i["t"] <= t_f]
    after = [r for _, r, i in steps[1:] if i["t"] > t_f]
    assert min(after) < 10 * min(before) and min(after) < -1e-3


def test_the_baseline_holds_the_hover_without_a_failure():
    """No failure, no residual: the PID pilot holds the coupled trim (reward near 0 for 3 s)."""
    env = CH47SlungLoadEnv(residual_to="baseline", failures=(), episode_s=3.0, failure_time=(1.0, 2.0))
    steps = _episode(env, 0, [np.zeros(4)] * 1000)
    assert len(steps) == 1 + 150                     # 3 s at 50 Hz, truncated at the end
    rewards = [r for _, r, _ in steps[1:]]
    info = steps[-1][2]
    assert info["reason"] is None and info["failure"] is None and info["broken"] == {}
    # the return: minus the integral of (change / Level-1 limit)^2, < 0.1 means within a fifth of them
    assert -0.1 < sum(rewards) <= 0.0
    v0, v = steps[0][2]["values"], info["values"]
    assert abs(v["theta"] - v0["theta"]) < math.radians(0.5) and abs(v["h"] - v0["h"]) < 0.1
    assert abs(v["swing_fwd"] - v0["swing_fwd"]) < math.radians(1.0)


def test_a_terminated_episode_pays_for_the_seconds_left():
    """Collective down at 50 m: the helicopter falls, its ground impact ends the episode, named."""
    env = CH47SlungLoadEnv(failures=(), altitude_m=50.0, episode_s=8.0)
    obs, info = env.reset(seed=0)
    down = np.array([0.0, 0.0, 0.0, 0.0], dtype=np.float32)
    for _ in range(400):
        obs, r, term, trunc, info = env.step(down)
        if term or trunc:
            break
    assert term and info["reason"].startswith(("helicopter: ground-impact", "load: ground-impact")), info["reason"]
    left = env.episode_s - info["t"]
    assert info["reward_terms"]["termination"] == pytest.approx(-env.worst_rate * left, abs=env.worst_rate / 50)
    assert env.result().reason == info["reason"]


def test_the_id_is_registered():
    assert "afcs/CH47-SlungLoad-v0" in gym.registry
    e = gym.make("afcs/CH47-SlungLoad-v0", **SHORT)
    assert isinstance(e.unwrapped, CH47SlungLoadEnv)
