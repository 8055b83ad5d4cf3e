"""A real RL client learns on KickEnv: Stable-Baselines3's DQN, trained for a short budget from one
Table III block against the diving goalie, scores more often than the straight-at-goal kick (at
the goal's centre, where the goalie stands) from that block. Fixed seeds; the assertion is on the
measured rates with their binomial margin."""
from __future__ import annotations

import math

import numpy as np
import pytest

import kicklab
import kicklab.gym as kg

sb3 = pytest.importorskip("stable_baselines3")
torch = pytest.importorskip("torch")

BLOCK = (12.0, 2.0)  # Table III point: the hand-coded kick scores 30 % there in the paper
TRAIN_STEPS = 400
EVAL_EPISODES = 120


def goal_rate(env: kg.KickEnv, angles_of, episodes: int) -> tuple[float, int]:
    """Goals over `episodes` one-kick episodes (start seeds 10000 + i), the angle from angles_of."""
    kicks = []
    for i in range(episodes):
        obs, info = env.reset(seed=10000 + i)
        x, y, _, seed = env._prepare(0)
        kicks.append((x, y, angles_of(obs, x, y), seed))
    steps = env._mdp.step(kicks, 0)  # all cores; the same results for any job count
    goals = sum(s["outcome"] == "goal" for s in steps)
    return goals / episodes, episodes


def test_dqn_beats_the_straight_kick():
    torch.set_num_threads(1)
    env = kg.KickEnv(goalie="diving", start_points=[BLOCK], max_kicks=1)
    model = sb3.DQN("MlpPolicy", env, learning_starts=120, buffer_size=5000, batch_size=32,
                    learning_rate=1e-3, gamma=0.9, train_freq=1, target_update_interval=40,
                    exploration_fraction=0.6, exploration_final_eps=0.02, seed=0, device="cpu",
                    policy_kwargs=dict(net_arch=[64, 64]))
    model.learn(total_timesteps=TRAIN_STEPS)

    def learned(obs, x, y):
        action, _ = model.predict(obs, deterministic=True)
        return kicklab.angle_of_action(int(action))

    def straight(obs, x, y):
        return math.atan2(0.0 - y, 15.0 - x)

    p1, n1 = goal_rate(env, learned, EVAL_EPISODES)
    p0, n0 = goal_rate(env, straight, EVAL_EPISODES)
    margin = 1.96 * math.sqrt(p1 * (1 - p1) / n1 + p0 * (1 - p0) / n0)
    print(f"\nDQN ({TRAIN_STEPS} kicks) from {BLOCK}: {p1:.3f} vs straight-at-goal {p0:.3f}; "
          f"difference {p1 - p0:+.3f}, 95 % margin {margin:.3f}")
    assert p1 - p0 > margin
