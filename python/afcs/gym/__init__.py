"""Gymnasium environments with failure channels, for learning-based fault-tolerant control.

``import afcs.gym`` registers them (or name the module in the id:
``gymnasium.make("afcs.gym:afcs/QballX4-Hover-v0")``):

========================  ============================================  =======================
id                        task                                          failures drawn at reset
========================  ============================================  =======================
afcs/QballX4-Hover-v0     hold a 1 m hover point (ch. 5)                rotor loss, propeller
                                                                        damage, thrust loss
afcs/B747-Recover-v0      hold the trimmed cruise through a RECOVER     the RECOVER failures
                          failure (ch. 7)
afcs/CH47-SlungLoad-v0    hover with the container through a sling      a sling's failure
                          failure (ch. 6)
========================  ============================================  =======================

Needs gymnasium (``pip install afcs[gym]``). docs/gym.md documents every
channel, failure and reward.
"""

from __future__ import annotations

try:
    import gymnasium
except ModuleNotFoundError as exc:        # an optional extra: say how to get it
    raise ModuleNotFoundError("afcs.gym needs gymnasium: pip install 'afcs[gym]'", name="gymnasium") from exc

#: Environment id -> entry point.
ENVIRONMENTS = {
    "afcs/QballX4-Hover-v0": "afcs.gym.quadrotor:QballX4HoverEnv",
    "afcs/B747-Recover-v0": "afcs.gym.transport:B747RecoverEnv",
    "afcs/CH47-SlungLoad-v0": "afcs.gym.slung_load:CH47SlungLoadEnv",
}


def register_envs():
    """Register the environments with Gymnasium (done on import; again is harmless)."""
    for env_id, entry in ENVIRONMENTS.items():
        if env_id not in gymnasium.registry:
            gymnasium.register(id=env_id, entry_point=entry)


register_envs()

__all__ = ["ENVIRONMENTS", "register_envs"]
