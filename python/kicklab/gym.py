"""The paper's phase-2 MDP as a Gymnasium environment, ``kicklab/Kick-v0``, and its vector form.

An episode is a chain of kicks: the ball starts in a start block (or where ``reset`` is told),
each step is one simulated kick at the chosen angle, and the chain ends with a goal (reward
100 + 10 |ballY|, terminated), a fail (the goalie touched the ball, it left the field, the striker
fell: reward 0, terminated), or after ``max_kicks`` kicks (truncated). Every random draw (the start
point, each kick's placement noise and the goalie's perception) comes from the generator ``reset``
seeds, so the same seed gives the same episode bit for bit.
"""
from __future__ import annotations

import math
import os
from typing import Any, Optional, Sequence, SupportsFloat

import gymnasium
import numpy as np
from gymnasium import spaces
from gymnasium.vector import AutoresetMode, VectorEnv

from . import (GOALIES, NUM_ACTIONS, _choice, _core, _integer, _number, _point, _skill,
               angle_of_action, read_table, render_kick)

__all__ = ["KickEnv", "KickVectorEnv", "TABLE3_POINTS"]

# the paper's Table III points: X in {10, 10.5, ..., 13}, Y in {0, 2}
TABLE3_POINTS: tuple[tuple[float, float], ...] = tuple(
    (10 + 0.5 * i, y) for y in (0.0, 2.0) for i in range(7))
_HALF_LENGTH, _HALF_WIDTH = 15.0, 10.0
_SEED_BOUND = 2**63


def _start_blocks(points: Sequence[tuple[float, float]]) -> list[int]:
    if isinstance(points, str) or len(points) == 0:
        raise ValueError(f"start_points: expected a non-empty list of (x, y), got {points!r}")
    blocks = []
    for i, p in enumerate(points):
        x, y = _point(f"start_points[{i}]", p)
        b = _core.block_of(x, y)
        if b < 0:
            raise ValueError(f"start_points[{i}]: ({x}, {y}) is off the field "
                             "(x in [-15, 15], y in [-10, 10])")
        blocks.append(b)
    return blocks


class KickEnv(gymnasium.Env):
    """``kicklab/Kick-v0``: kick the ball into the opponent goal (at x = +15) in as few kicks as
    it takes, against a goalie.

    Observation: the ball's (x, y) in m (float32); with ``observe_goalie`` also the goalie's
    (x, y). Action: ``Discrete(361)`` kick angles -pi/2 + a pi/360 (the paper's), or with
    ``action="box"`` a ``Box`` angle in [-pi/2, pi/2] rad (0 = straight toward +x).
    ``info``: block and next_block (the paper's 60 x 30 grid; 1800 = goal, 1801 = fail), outcome
    (continue, goal, fail), terminal (how the simulated kick ended), kick_range_m, kick_offset_m,
    ball (the exact float64 position the observation rounds; after a goal or a fail the kick's
    start), ball_final (where the kicked ball ended), kick_seed and kicks (so far).

    The stand (radius, offset) and the skill come from the arguments or from a phase-1 table
    (``stand="kick_stand.json"``). ``cached_wind_up`` replays the striker's wind-up from a cache as
    phase 2 does (faster; the same statistics, not the same bits as the exact simulation).
    ``render_mode="rgb_array"``: ``render()`` returns the last kick, re-simulated exactly with its
    seed and drawn as ``kicklab.render_kick`` draws it.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 1}

    def __init__(self, *, stand: Optional[str | os.PathLike[str]] = None,
                 skill: str | os.PathLike[str] = "ut", radius: float = 0.202,
                 offset: float = 0.053, goalie: str = "diving", action: str = "discrete",
                 observe_goalie: bool = False,
                 start_points: Sequence[tuple[float, float]] = TABLE3_POINTS,
                 max_kicks: int = 10, cached_wind_up: bool = True,
                 render_mode: Optional[str] = None, render_size: tuple[int, int] = (240, 320),
                 _mdp: Any = None) -> None:
        if stand is not None:
            t = read_table(stand, "phase1")
            skill, radius, offset = t.config["skill"], t.payload["radius_m"], t.payload["offset_m"]
        self.skill = _skill(skill)
        self.radius = _number("radius", radius)
        self.offset = _number("offset", offset)
        self.goalie = _choice("goalie", goalie, GOALIES)
        self.action_kind = _choice("action", action, ("discrete", "box"))
        self.observe_goalie = bool(observe_goalie)
        if self.observe_goalie and self.goalie == "none":
            raise ValueError("observe_goalie: there is no goalie (goalie='none')")
        self.start_blocks = _start_blocks(start_points)
        self.max_kicks = _integer("max_kicks", max_kicks, 1, 100)
        self.cached_wind_up = bool(cached_wind_up)
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode: expected None or 'rgb_array', got {render_mode!r}")
        self.render_mode = render_mode
        h, w = render_size
        self.render_size = (_integer("render_size[0]", h, 16, 4096),
                            _integer("render_size[1]", w, 16, 4096))
        # the simulator (one world, built once); a vector env shares its own
        self._mdp = _mdp or _core.KickMdp(self.skill, self.radius, self.offset, self.goalie,
                                          self.cached_wind_up)

        if self.action_kind == "discrete":
            self.action_space: spaces.Space = spaces.Discrete(NUM_ACTIONS)
        else:
            self.action_space = spaces.Box(-math.pi / 2, math.pi / 2, shape=(1,), dtype=np.float32)
        n = 4 if self.observe_goalie else 2
        bound = np.array([_HALF_LENGTH, _HALF_WIDTH] * (n // 2), dtype=np.float32)
        self.observation_space = spaces.Box(-bound, bound, dtype=np.float32)

        self._ball = (0.0, 0.0)
        self._kicks = 0
        self._done = True
        self._last_kick: Optional[tuple[float, float, float, int]] = None

    # --- the pieces a vector env batches -------------------------------------------------------

    def _obs(self) -> np.ndarray:
        x, y = self._ball
        if not self.observe_goalie:
            return np.array([x, y], dtype=np.float32)
        gx, gy = self._mdp.goalie_position(x, y)
        return np.array([x, y, gx, gy], dtype=np.float32)

    def _angle(self, action: Any) -> float:
        if self.action_kind == "discrete":
            a = action.item() if isinstance(action, np.ndarray) else action
            return angle_of_action(_integer("action", a, 0, NUM_ACTIONS - 1))
        a = np.asarray(action, dtype=np.float64).reshape(-1)
        if a.size != 1 or not math.isfinite(a[0]):
            raise ValueError(f"action: expected one finite angle in [-pi/2, pi/2], got {action!r}")
        return float(np.clip(a[0], -math.pi / 2, math.pi / 2))

    def _prepare(self, action: Any) -> tuple[float, float, float, int]:
        """The kick this action asks for: (ball_x, ball_y, angle, simulator seed)."""
        if self._done:
            raise RuntimeError("step() after the episode ended: call reset()")
        seed = int(self.np_random.integers(0, _SEED_BOUND))
        return (*self._ball, self._angle(action), seed)

    def _apply(self, kick: tuple[float, float, float, int], step: dict[str, Any]
               ) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        self._last_kick = kick
        self._kicks += 1
        terminated = step["outcome"] != "continue"
        if not terminated:
            self._ball = step["ball_final"]
        truncated = not terminated and self._kicks >= self.max_kicks
        self._done = terminated or truncated
        info = {"block": step["block"], "next_block": step["next_block"],
                "outcome": step["outcome"], "terminal": step["terminal"],
                "kick_range_m": step["kick_range_m"], "kick_offset_m": step["kick_offset_m"],
                "ball": self._ball, "ball_final": step["ball_final"], "kick_seed": kick[3],
                "kicks": self._kicks}
        return self._obs(), float(step["reward"]), terminated, truncated, info

    # --- gymnasium.Env -------------------------------------------------------------------------

    def reset(self, *, seed: Optional[int] = None, options: Optional[dict[str, Any]] = None
              ) -> tuple[np.ndarray, dict[str, Any]]:
        """Starts a chain: the ball at ``options["ball"]`` if given, else at a uniform point in a
        uniformly chosen start block. The same seed gives the same episode."""
        super().reset(seed=seed)
        options = options or {}
        unknown = set(options) - {"ball"}
        if unknown:
            raise ValueError(f"options: unknown keys {sorted(unknown)}; expected 'ball'")
        if "ball" in options:
            x, y = _point("options['ball']", options["ball"])
            if _core.block_of(x, y) < 0:
                raise ValueError(f"options['ball']: ({x}, {y}) is off the field "
                                 "(x in [-15, 15], y in [-10, 10])")
            self._ball = (x, y)
        else:
            block = self.start_blocks[int(self.np_random.integers(len(self.start_blocks)))]
            x0, y0, x1, y1 = _core.block_bounds(block)
            u = self.np_random.random(2)
            self._ball = (x0 + u[0] * (x1 - x0), y0 + u[1] * (y1 - y0))
        self._kicks = 0
        self._done = False
        self._last_kick = None
        return self._obs(), {"block": _core.block_of(*self._ball), "ball": self._ball}

    def step(self, action: Any) -> tuple[np.ndarray, SupportsFloat, bool, bool, dict[str, Any]]:
        """One simulated kick at the action's angle."""
        kick = self._prepare(action)
        return self._apply(kick, self._mdp.step([kick], 1)[0])

    def render(self) -> Optional[np.ndarray]:
        """The last kick as an (H, W, 3) uint8 array (None before the first kick or without
        render_mode="rgb_array")."""
        if self.render_mode != "rgb_array":
            return None
        h, w = self.render_size
        if self._last_kick is None:
            return np.zeros((h, w, 3), dtype=np.uint8)
        x, y, angle, seed = self._last_kick
        return _core.render_kick(self.skill, self.radius, self.offset, angle, x, y, self.goalie,
                                 seed, w, h, "side", -1, False)


class KickVectorEnv(VectorEnv):
    """``num_envs`` KickEnvs stepped as one batch of kicks over ``jobs`` worker processes
    (0 = all cores), with the same results as ``gymnasium.vector.SyncVectorEnv`` over the same
    KickEnvs: sub-env i is seeded ``seed + i``, and an ended sub-env resets on the next step
    (Gymnasium's next-step autoreset). Keyword arguments go to each KickEnv."""

    metadata = {"render_modes": [], "autoreset_mode": AutoresetMode.NEXT_STEP}

    def __init__(self, num_envs: int, jobs: int = 0, **env_kwargs: Any) -> None:
        self.num_envs = _integer("num_envs", num_envs, 1, 4096)
        self.jobs = _integer("jobs", jobs, 0, 1024)
        first = KickEnv(**env_kwargs)
        self.envs = [first] + [KickEnv(**env_kwargs, _mdp=first._mdp) for _ in range(num_envs - 1)]
        self.single_observation_space = first.observation_space
        self.single_action_space = first.action_space
        self.observation_space = gymnasium.vector.utils.batch_space(first.observation_space, num_envs)
        self.action_space = gymnasium.vector.utils.batch_space(first.action_space, num_envs)
        self._autoreset = np.zeros(num_envs, dtype=bool)

    def reset(self, *, seed: Optional[int | list[Optional[int]]] = None,
              options: Optional[dict[str, Any]] = None) -> tuple[np.ndarray, dict[str, Any]]:
        if seed is None or isinstance(seed, int):
            seeds = [None if seed is None else seed + i for i in range(self.num_envs)]
        else:
            seeds = list(seed)
            if len(seeds) != self.num_envs:
                raise ValueError(f"seed: expected {self.num_envs} seeds, got {len(seeds)}")
        obs, infos = [], {}
        for i, (env, s) in enumerate(zip(self.envs, seeds)):
            o, info = env.reset(seed=s, options=options)
            obs.append(o)
            infos = self._add_info(infos, info, i)
        self._autoreset[:] = False
        return np.stack(obs), infos

    def step(self, actions: Any) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray,
                                          dict[str, Any]]:
        kicks, kicking = [], []
        for i, env in enumerate(self.envs):
            if not self._autoreset[i]:
                kicks.append(env._prepare(actions[i]))
                kicking.append(i)
        steps = self._mdp_step(kicks)
        obs = [None] * self.num_envs
        rewards = np.zeros(self.num_envs)
        terminated = np.zeros(self.num_envs, dtype=bool)
        truncated = np.zeros(self.num_envs, dtype=bool)
        infos: dict[str, Any] = {}
        results = dict(zip(kicking, zip(kicks, steps)))
        for i, env in enumerate(self.envs):
            if self._autoreset[i]:
                obs[i], info = env.reset()
            else:
                obs[i], rewards[i], terminated[i], truncated[i], info = env._apply(*results[i])
            infos = self._add_info(infos, info, i)
        self._autoreset = terminated | truncated
        return np.stack(obs), rewards, terminated, truncated, infos

    def _mdp_step(self, kicks: list[tuple[float, float, float, int]]) -> list[dict[str, Any]]:
        return self.envs[0]._mdp.step(kicks, self.jobs) if kicks else []


from ._register import register_envs  # noqa: E402

register_envs()
