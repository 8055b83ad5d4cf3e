"""Registers ``kicklab/Kick-v0`` with Gymnasium (called through the ``gymnasium.envs`` entry
point and on ``import kicklab.gym``); imports nothing heavy."""


def register_envs() -> None:
    """Registers kicklab's environments (idempotent)."""
    import gymnasium

    if "kicklab/Kick-v0" not in gymnasium.registry:
        gymnasium.register(id="kicklab/Kick-v0", entry_point="kicklab.gym:KickEnv",
                           vector_entry_point="kicklab.gym:KickVectorEnv")
