"""What the environments' tests share."""

import warnings

import numpy as np
import pytest


@pytest.fixture
def passes_checker():
    """``passes_checker(env)``: Gymnasium's env_checker on `env`, then its spaces held to a seeded episode.

    Returns the checker's warnings (a passing environment gives none) after asserting that a seeded reset
    and 20 steps of seeded random actions give observations inside the observation space and finite
    rewards: what the checker's own checks rely on, asserted here so that the test can fail on it.
    """
    from gymnasium.utils.env_checker import check_env

    def run(env):
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            check_env(env)
        obs, info = env.reset(seed=1)
        assert env.observation_space.contains(obs), obs
        env.action_space.seed(1)
        for _ in range(20):
            obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
            assert env.observation_space.contains(obs) and np.isfinite(reward)
            assert isinstance(terminated, bool) and isinstance(truncated, bool)
            if terminated or truncated:
                break
        return [str(w.message) for w in caught]

    return run
