"""The Gymnasium environments of the Qball-X4 and the B747RECOVER (afcs.gym): the API, the failures, the physics."""

import math

import numpy as np
import pytest

gym = pytest.importorskip("gymnasium", reason="gymnasium is a test dependency (make test installs it)")

import afcs.gym  # noqa: E402,F401  (registers the environments)
from afcs.errors import ParameterError, UnknownNameError  # noqa: E402
from afcs.gym.quadrotor import QballX4HoverEnv  # noqa: E402
from afcs.gym.transport import B747RecoverEnv  # noqa: E402


@pytest.fixture(scope="module")
def b747():
    """One B747 environment for the module: its trim is computed once, as in an RL loop."""
    return gym.make("afcs/B747-Recover-v0", residual_to="baseline").unwrapped


@pytest.mark.parametrize("env_id, kwargs", [("afcs/QballX4-Hover-v0", {}),
                                            ("afcs/QballX4-Hover-v0", {"residual_to": "baseline"}),
                                            ("afcs/B747-Recover-v0", {})], ids=["qballx4", "qballx4-residual", "b747"])
def test_the_environments_pass_gymnasium_s_checker_without_a_warning(env_id, kwargs, passes_checker):
    assert passes_checker(gym.make(env_id, **kwargs).unwrapped) == []


def test_the_residual_b747_passes_the_checker(b747, passes_checker):
    assert passes_checker(b747) == []


def test_the_ids_are_registered_and_make_builds_them():
    for env_id in ("afcs/QballX4-Hover-v0", "afcs/B747-Recover-v0"):
        assert env_id in gym.registry
    env = gym.make("afcs/QballX4-Hover-v0", residual_to="baseline")
    assert isinstance(env.unwrapped, QballX4HoverEnv)
    assert env.observation_space.shape == (12,) and env.action_space.shape == (4,)


def _episode(env, seed, steps, options=None):
    obs, info = env.reset(seed=seed, options=options)
    env.action_space.seed(seed)
    out = [(obs, 0.0, info["failure"])]
    for _ in range(steps):
        obs, r, term, trunc, info = env.step(env.action_space.sample())
        out.append((obs, r, info["failure"]))
        if term or trunc:
            break
    return out


def test_the_same_seed_gives_the_same_episode_bit_for_bit_and_another_seed_another():
    """Failure drawn, observations and rewards: equal under one seed (two environments, and one environment
    reset twice), different under another."""
    a, b = QballX4HoverEnv(residual_to="baseline"), QballX4HoverEnv(residual_to="baseline")
    ea, eb = _episode(a, 7, 150), _episode(b, 7, 150)
    again = _episode(a, 7, 150)
    for x, y, z in zip(ea, eb, again):
        assert np.array_equal(x[0], y[0]) and np.array_equal(x[0], z[0])
        assert x[1] == y[1] == z[1] and x[2] == y[2] == z[2]
    other = _episode(a, 8, 150)
    assert other[0][2] != ea[0][2]


def test_failures_are_drawn_from_their_declared_distributions():
    """Over 60 seeds: every mode, every alternative channel set and the whole size and time ranges are
    drawn, and nothing outside them."""
    env = QballX4HoverEnv()
    seen = {}
    for seed in range(60):
        _, info = env.reset(seed=seed)
        f = info["failure"]
        mode = next(m for m in env.failures if m.name == f["name"])
        assert f["channels"] in mode.channels
        assert mode.size[0] <= f["size"] <= mode.size[1]
        assert env.failure_time[0] <= f["time"] <= env.failure_time[1]
        seen.setdefault(f["name"], []).append(f)
    assert set(seen) == {m.name for m in env.failures}
    loss = seen["rotor-loss"]
    assert {f["channels"] for f in loss} == set(next(m for m in env.failures if m.name == "rotor-loss").channels)
    sizes = [f["size"] for f in loss]
    assert min(sizes) < 0.6 and max(sizes) > 0.9
    none = QballX4HoverEnv(failures=())
    assert none.reset(seed=1)[1]["failure"] is None
    some = QballX4HoverEnv(no_failure_probability=0.5)
    drawn = [some.reset(seed=s)[1]["failure"] is None for s in range(40)]
    assert 8 < sum(drawn) < 32


def test_a_rotor_loss_has_its_effect_at_its_time():
    """A 25 % loss of rotor 4 at 2 s: the channel switches at the drawn time (the recorded failure column),
    the vehicle holds its hover before it and is pushed off it after (0.5 m here), and the baseline
    brings it back: over the last 2 s within a third of that peak."""
    env = QballX4HoverEnv(residual_to="baseline")
    env.reset(seed=0, options={"failure": "rotor-loss", "channels": ("failures/rotor[4]/effectiveness",),
                               "size": 0.75, "time": 2.0})
    errs = []
    for _ in range(500):
        obs, r, term, trunc, info = env.step(np.zeros(4, np.float32))
        errs.append(math.dist(obs[:3], env.target))
        assert not term
    ts = env.result().timeseries
    eff = ts["failures/rotor[4]/effectiveness"]
    assert eff[ts["t"] < 2.0].eq(1.0).all() and eff[ts["t"] >= 2.0].eq(0.75).all()
    before, after = max(errs[:95]), max(errs[100:200])
    assert before < 1e-3 and after > 0.2
    assert max(errs[-100:]) < after / 3


def test_zero_residual_flies_the_baseline_exactly():
    """With no failure, a residual of zero is the baseline law: the episode's time histories are those of the
    same Simulation flown by the cascaded PID alone, bit for bit."""
    from afcs.laws import CascadedPID, Waypoints
    from afcs.scenarios.qballx4 import hover_simulation

    env = QballX4HoverEnv(residual_to="baseline")
    env.reset(seed=3, options={"failure": None})
    env.step(np.array([0.004, 0.0, 0.0, 0.0], np.float32))          # a kick off the point, then nothing
    for _ in range(99):
        env.step(np.zeros(4, np.float32))
    mine = env.result().timeseries

    sim, geo = hover_simulation()
    from afcs.gym.quadrotor import AwayFromPoint

    sim.add_condition(AwayFromPoint(env.target, env.radius))
    law = CascadedPID(geo, Waypoints([0.0], [env.target]))
    sim.add_law(law)

    base_step = law.step_vector

    kick = float(np.float32(0.004))       # the action's value, as the residual received it

    def kicked(t, v):                 # pwm1 raised by the kick for the first 0.02 s, as the residual did
        out = list(base_step(t, v))
        if t < 0.02 - 1e-9:
            out[0] = min(geo.pwm_max, out[0] + kick)
        return out

    law.step_vector = kicked
    run = sim.start(record_hz=env.control_hz)
    for _ in range(100):
        run.advance(8)
    theirs = run.sim._result(run._rows, run._rec, "running", run.t, run._applied).timeseries
    assert mine["x"].abs().max() > 1e-4, "the kick did not move the vehicle"
    assert list(mine.columns) == list(theirs.columns) and mine.equals(theirs)


def test_bad_input_gets_a_clear_error():
    env = QballX4HoverEnv()
    with pytest.raises(UnknownNameError, match="failure"):
        QballX4HoverEnv(failures=("wing-loss",))
    with pytest.raises(UnknownNameError, match="wing-loss"):
        env.reset(seed=0, options={"failure": "wing-loss"})
    with pytest.raises(ParameterError, match=r"size = 1.5: must lie in \[0.5, 1\]"):
        env.reset(seed=0, options={"failure": "rotor-loss", "size": 1.5})
    with pytest.raises(ParameterError, match=r"failure time = 99.0 s: must lie in \[0, 10\) s"):
        env.reset(seed=0, options={"failure": "rotor-loss", "time": 99.0})
    for bad in ("big", "0.7", True, None, float("nan")):
        with pytest.raises(ParameterError, match="not a real number|must be finite"):
            env.reset(seed=0, options={"failure": "rotor-loss", "size": bad})
    # numpy's numbers are numbers
    env.reset(seed=0, options={"failure": "rotor-loss", "size": np.float32(0.75), "time": np.int64(2)})
    with pytest.raises(ParameterError, match="unknown reset option"):
        env.reset(seed=0, options={"fialure": "rotor-loss"})
    with pytest.raises(ParameterError, match="residual_to"):
        QballX4HoverEnv(residual_to="pid")
    with pytest.raises(ParameterError, match="before step"):
        QballX4HoverEnv().step(np.zeros(4))
    env.reset(seed=0)
    with pytest.raises(ParameterError, match="shape"):
        env.step(np.zeros(3))
    with pytest.raises(ParameterError, match="not finite"):
        env.step(np.array([0.02, np.nan, 0.02, 0.02]))


def test_an_episode_ends_on_the_simulation_s_named_conditions_with_the_penalty_for_the_time_left():
    """Direct mode with the motors off: the vehicle drops, the episode terminates on the ground condition
    with its reason in info, and the last reward carries the penalty for the seconds left."""
    env = QballX4HoverEnv()
    env.reset(seed=0, options={"failure": None})
    for n in range(1, 500):
        obs, r, term, trunc, info = env.step(np.zeros(4, np.float32))
        if term:
            break
    assert term and not trunc and info["reason"].startswith("ground-impact")
    left = env.episode_s - n / env.control_hz
    assert info["reward_terms"]["termination"] == pytest.approx(-env.worst_rate * left)
    assert r == pytest.approx(sum(info["reward_terms"].values()))
    assert env.observation_space.contains(obs)


def test_truncation_at_the_episode_s_length():
    env = QballX4HoverEnv(residual_to="baseline", failures=())
    env.reset(seed=0)
    steps = 0
    while True:
        _, r, term, trunc, info = env.step(np.zeros(4, np.float32))
        steps += 1
        if term or trunc:
            break
    assert trunc and not term and steps == env.episode_s * env.control_hz
    assert info["t"] == pytest.approx(env.episode_s)


def test_the_b747_baseline_holds_the_trim_and_a_runaway_upsets_it(b747):
    """No failure, zero residual: 20 s on the trim (reward near 0). An upper-rudder runaway at 5 s: bank,
    rates and the reward leave it, the failure column switching at its time."""
    b747.reset(seed=0, options={"failure": None})
    total = sum(b747.step(np.zeros(7, np.float32))[1] for _ in range(200))
    assert -0.05 < total <= 0.0
    b747.reset(seed=0, options={"failure": "rudder-runaway", "channels": ("failures/rudder-upper/runaway",),
                                "size": 1.0, "time": 5.0})
    rewards, phis = [], []
    for _ in range(200):
        obs, r, term, trunc, info = b747.step(np.zeros(7, np.float32))
        rewards.append(r)
        phis.append(obs[3])
        if term:
            break
    ts = b747.result().timeseries
    run = ts["failures/rudder-upper/runaway"]
    assert run[ts["t"] < 5.0].eq(0.0).all() and run[ts["t"] >= 5.0].eq(1.0).all()
    assert sum(rewards[:50]) > -0.01 and sum(rewards[60:]) < 100 * sum(rewards[:50]) - 0.1
    assert max(abs(p) for p in phis[60:]) > math.radians(2.0)


def test_the_b747_direct_actions_go_to_the_controls(b747):
    """Direct mode: the agent's column, wheel, pedals and throttles reach the model's command properties."""
    env = B747RecoverEnv()
    env._trim = b747._trim                        # the same trim, not computed again
    env.reset(seed=0, options={"failure": None})
    a = np.array([0.1, -0.2, 0.3, 0.5, 0.6, 0.7, 0.8], np.float32)
    env.step(a)
    sim = env._sim
    got = [sim.get(c.name) for c in env.actions]
    assert got == pytest.approx(a.astype(float).tolist())


@pytest.mark.parametrize("mode", ["sync", "async"])
def test_vector_environments_step_as_the_single_ones_do(mode):
    """gymnasium.vector (sync and async): two Qball-X4 environments under seeds 3 and 4 give what two single
    environments give."""
    make = gym.make_vec("afcs/QballX4-Hover-v0", num_envs=2, vectorization_mode=mode, residual_to="baseline")
    obs, info = make.reset(seed=[3, 4])
    singles = [QballX4HoverEnv(residual_to="baseline") for _ in range(2)]
    for k, e in enumerate(singles):
        o, _ = e.reset(seed=3 + k)
        assert np.array_equal(o, obs[k])
    actions = np.zeros((2, 4), np.float32)
    actions[1, 0] = 0.002
    for _ in range(30):
        obs, rew, term, trunc, info = make.step(actions)
        for k, e in enumerate(singles):
            o, r, *_ = e.step(actions[k])
            assert np.array_equal(o, obs[k]) and r == rew[k]
    make.close()


def test_docs_gym_lists_every_channel_and_failure_with_its_bounds(repo):
    """docs/gym.md's tables are the environments' declarations: every observation and action with its
    bounds, every failure with its channels and range."""
    from afcs.gym.slung_load import CH47SlungLoadEnv

    text = (repo / "docs" / "gym.md").read_text()
    for cls in (QballX4HoverEnv, B747RecoverEnv, CH47SlungLoadEnv):
        for c in cls.observations:
            assert f"| `{c.name}` | {c.low:.6g} | {c.high:.6g} | {c.unit} |" in text, c.name
        for c, r in zip(cls.actions, cls.residual_bounds):
            assert f"| `{c.name}` | {c.low:.6g} | {c.high:.6g} | +-{r:g} | {c.unit} |" in text, c.name
        for f in cls.failures:
            assert f"| `{f.name}` |" in text and all(f"`{ch}`" in text for alt in f.channels for ch in alt)


def test_a_failure_distribution_of_one_s_own_is_drawn_and_checked_against_the_declared_channels():
    """failures= takes a FailureMode of the caller's: drawn from (and fixable by name); its size range must
    lie within its channels' declared ranges (systems/QballX4-failures.xml: effectiveness 0-1) and its
    channels must be failure channels of the vehicle, or the constructor refuses it."""
    from afcs.gym.core import FailureMode

    narrow = FailureMode("rotor4-quarter", (("failures/rotor[4]/effectiveness",),), (0.74, 0.76))
    env = QballX4HoverEnv(failures=(narrow,))
    sizes = {env.reset(seed=s)[1]["failure"]["size"] for s in range(10)}
    assert len(sizes) == 10 and all(0.74 <= v <= 0.76 for v in sizes)
    assert env.reset(seed=0, options={"failure": "rotor4-quarter", "size": 0.75})[1]["failure"]["size"] == 0.75
    with pytest.raises(ParameterError, match="outside .*declared range"):
        QballX4HoverEnv(failures=(FailureMode("overdrive", (("failures/rotor[1]/effectiveness",),), (0.5, 1.2)),))
    with pytest.raises(UnknownNameError, match="failure channel"):
        QballX4HoverEnv(failures=(FailureMode("wing", (("failures/wing/lost",),), (0.0, 1.0)),))
    with pytest.raises(ParameterError, match="size range"):
        FailureMode("upside-down", (("failures/rotor[1]/effectiveness",),), (0.9, 0.5))


def test_the_b747_episode_under_a_seed_is_the_same_bit_for_bit(b747):
    """Two episodes of 80 env steps (8 s) under seed 11, with random actions and a drawn failure: the same
    draws, observations and rewards."""
    first, again = _episode(b747, 11, 80), _episode(b747, 11, 80)
    assert first[0][2] is not None
    for x, y in zip(first, again):
        assert np.array_equal(x[0], y[0]) and x[1] == y[1] and x[2] == y[2]
    assert len(first) == len(again)


def test_the_constructors_refuse_what_they_cannot_fly():
    """Every constructor input is checked: the B747's weight and speed against the RECOVER scenario's own
    ranges, the no-failure probability as a number in [0, 1]; the base environment cannot be made without a
    task (its model and its reward are abstract)."""
    from afcs.gym.core import AfcsEnv

    for kw in ({"weight_t": float("nan")}, {"weight_t": 1e4}, {"cruise_kias": "fast"}, {"cruise_kias": 50.0}):
        with pytest.raises(ParameterError, match=next(iter(kw))):
            B747RecoverEnv(**kw)
    for p in (float("nan"), 1.5, "half"):
        with pytest.raises(ParameterError, match="no_failure_probability"):
            QballX4HoverEnv(no_failure_probability=p)
    with pytest.raises(TypeError, match="abstract"):
        AfcsEnv()
    # failures: a sequence, not a name read letter by letter
    with pytest.raises(ParameterError, match="a sequence of failure names"):
        QballX4HoverEnv(failures="rotor-loss")
    # a failure mode of the user's own is checked where it is made
    from afcs.gym.core import FailureMode

    rotor = "failures/rotor[1]/effectiveness"
    for kw, msg in (({"channels": (rotor,)}, "alternatives"), ({"channels": rotor}, "alternatives"),
                    ({"channels": ((rotor,),), "size": ("a", 1.0)}, "not a real number"),
                    ({"channels": ((rotor,),), "size": (0.5,)}, "range"),
                    ({"channels": ((rotor,),), "size": (0.9, 0.5)}, "low end above"),
                    ({"channels": ((rotor,),), "size": (0.5, 0.9), "values": (1.0,)}, "value = 1.0")):
        with pytest.raises(ParameterError, match=msg):
            FailureMode("mine", **({"size": (0.5, 0.9)} | kw))


def test_the_quadrotor_s_pwm_bound_is_the_model_s():
    """The action space's PWM limit is the one the model declares (read from its XML, not typed again)."""
    from afcs.scenarios.qballx4 import hover_simulation

    sim, geo = hover_simulation()
    assert QballX4HoverEnv().action_space.high[0] == np.float32(geo.pwm_max) == np.float32(
        sim.get("propulsion/qballx4/pwm-max"))
