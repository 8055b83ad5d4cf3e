"""kicklab.gym: KickEnv passes Gymnasium's checker in every option, is deterministic, and the
vector env gives what N single envs give."""
from __future__ import annotations

import math

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import kicklab.gym as kg

FAST = dict(goalie="diving", start_points=[(12.0, 2.0)], max_kicks=3)


@pytest.mark.parametrize("options", [
    dict(),
    dict(action="box"),
    dict(observe_goalie=True),
    dict(action="box", observe_goalie=True, goalie="standing"),
    dict(goalie="none", cached_wind_up=False),
    dict(render_mode="rgb_array", render_size=(48, 64)),
])
def test_check_env(options):
    env = kg.KickEnv(**{**FAST, **options})
    check_env(env, skip_render_check=False)


def test_registered_and_made():
    env = gymnasium.make("kicklab/Kick-v0", goalie="none", max_kicks=2)
    obs, info = env.reset(seed=0)
    assert env.observation_space.contains(obs)
    assert isinstance(env.unwrapped, kg.KickEnv)


def rollout(env, seed, actions, options=None):
    out = [env.reset(seed=seed, options=options)]
    for a in actions:
        step = env.step(a)
        out.append(step)
        if step[2] or step[3]:
            break
    return out


def same(a, b):
    assert len(a) == len(b)
    for x, y in zip(a, b):
        assert len(x) == len(y)
        for u, v in zip(x, y):
            if isinstance(u, np.ndarray):
                np.testing.assert_array_equal(u, v)
            else:
                assert u == v


def test_reset_seed_is_deterministic_bit_for_bit():
    env = kg.KickEnv(**FAST)
    actions = [180, 170, 190]
    first = rollout(env, 11, actions)
    rollout(env, 99, actions)  # something else in between
    same(first, rollout(env, 11, actions))
    same(first, rollout(kg.KickEnv(**FAST), 11, actions))  # a new env too
    assert first[0][1]["ball"] != rollout(env, 12, actions)[0][1]["ball"]


def test_step_semantics():
    env = kg.KickEnv(**FAST)
    obs, info = env.reset(seed=3, options={"ball": (12.0, 2.0)})
    np.testing.assert_array_equal(obs, np.float32([12.0, 2.0]))
    straight = kg.KickEnv(goalie="none", max_kicks=1)
    straight.reset(seed=1, options={"ball": (12.0, 0.0)})
    obs, reward, terminated, truncated, info = straight.step(180)  # at the goal, no goalie
    assert info["outcome"] == "goal" and terminated and not truncated
    assert reward == pytest.approx(100 + 10 * abs(info["ball_final"][1]), rel=1e-12)
    assert info["next_block"] == 1800 and info["block"] == kg._core.block_of(12.0, 0.0)
    away = kg.KickEnv(goalie="none", max_kicks=1)
    away.reset(seed=1, options={"ball": (0.0, 0.0)})
    _, reward, terminated, truncated, info = away.step(0)  # sideways, far from goal: one kick cap
    assert reward == 0 and not terminated and truncated and info["outcome"] == "continue"
    with pytest.raises(RuntimeError):
        away.step(0)


def test_bad_input():
    with pytest.raises(ValueError, match="goalie"):
        kg.KickEnv(goalie="x")
    with pytest.raises(ValueError, match="action"):
        kg.KickEnv(action="multi")
    with pytest.raises(ValueError, match="observe_goalie"):
        kg.KickEnv(goalie="none", observe_goalie=True)
    with pytest.raises(ValueError, match="start_points"):
        kg.KickEnv(start_points=[(30.0, 0.0)])
    with pytest.raises(ValueError, match="radius"):
        kg.KickEnv(radius=-1.0)
    env = kg.KickEnv(**FAST)
    with pytest.raises(ValueError, match="ball"):
        env.reset(options={"ball": (99.0, 0.0)})
    env.reset(seed=0)
    with pytest.raises(ValueError, match="action"):
        env.step(361)
    box = kg.KickEnv(**FAST, action="box")
    box.reset(seed=0)
    with pytest.raises(ValueError, match="action"):
        box.step(np.array([math.nan]))


def test_render_is_the_last_kick():
    env = kg.KickEnv(**FAST, render_mode="rgb_array", render_size=(60, 80))
    env.reset(seed=2)
    env.step(180)
    img = env.render()
    assert img.shape == (60, 80, 3) and img.dtype == np.uint8 and img.std() > 5


@pytest.mark.parametrize("jobs", [1, 2])
def test_vector_env_equals_single_envs(jobs):
    n, steps = 3, 5
    kwargs = dict(goalie="diving", start_points=[(12.0, 2.0), (11.0, 0.0)], max_kicks=2)
    vec = kg.KickVectorEnv(n, jobs=jobs, **kwargs)
    ref = gymnasium.vector.SyncVectorEnv([lambda: kg.KickEnv(**kwargs) for _ in range(n)])
    rng = np.random.default_rng(0)
    a_obs, _ = vec.reset(seed=5)
    b_obs, _ = ref.reset(seed=5)
    np.testing.assert_array_equal(a_obs, b_obs)
    for _ in range(steps):
        actions = rng.integers(150, 211, size=n)
        a = vec.step(actions)
        b = ref.step(actions)
        for u, v in zip(a[:4], b[:4]):
            np.testing.assert_array_equal(u, v)


def test_make_vec():
    vec = gymnasium.make_vec("kicklab/Kick-v0", num_envs=2, vectorization_mode="vector_entry_point",
                             jobs=1, goalie="none", max_kicks=1)
    obs, _ = vec.reset(seed=0)
    assert obs.shape == (2, 2)


def test_stand_from_a_phase1_table(golden):
    env = kg.KickEnv(stand=golden / "kick_stand.json", **FAST)
    t = kg.read_table(golden / "kick_stand.json")
    assert (env.radius, env.offset, env.skill) == (t.payload["radius_m"], t.payload["offset_m"],
                                                   t.config["skill"])
