"""kicklab in Python: RoboCup 3D soccer kicks simulated in-process (SimSpark field, Nao type 4).

The functions here check their arguments, make one call into the C++ libraries (``kicklab._core``)
and wrap the result; all the logic is C++. Bad input raises ``ValueError`` naming the argument.

    >>> import kicklab
    >>> r = kicklab.kick(trials=4, seed=1, jobs=1)
    >>> r.stats["kick_range_m"]["mean"]          # as ``kicklab kick --json`` prints it
    >>> r.kick_range_m                           # one NumPy value per kick

The Gymnasium environment is ``kicklab.gym.KickEnv`` (id ``kicklab/Kick-v0``).
"""
from __future__ import annotations

import json
import math
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Optional, Sequence

import numpy as np

# the package's own data (robot, meshes, skills) is in kicklab_data/ beside the extension module,
# where the C++ run-time lookup (core/data_path.h) finds it, so an installed kicklab runs from any
# directory; KICKLAB_DATA_DIR, when set, comes first
from . import _core

__all__ = [
    "NUM_ACTIONS", "KickResult", "Table", "kick", "render_kick", "read_table", "write_table",
    "angle_of_action", "data_dir", "load_robot", "Robot", "phase1", "Phase1Result", "train", "TrainResult", "evaluate",
    "Table3Result", "evaluate_field", "FieldResult", "__version__",
]

__version__: str = _core.program_version()
NUM_ACTIONS: int = _core.NUM_ACTIONS  # the phase-2 kick angles: -pi/2 + a * pi/360, a in [0, 361)
SKILLS = ("ut", "fast")  # built in; a path to a .skl file also works
GOALIES = ("none", "standing", "diving")
AIMS = ("field", "goal")
START_ORDERS = ("random", "outward")


def data_dir() -> Path:
    """The folder the C++ side reads the robot, meshes and skills from: $KICKLAB_DATA_DIR if
    set, else the package's kicklab_data/ (the first of core::DataDirs() holding the robot)."""
    return Path(_core.data_path("robot_models/nao_type4.urdf")).parent.parent


# --- argument checks: ValueError naming the argument and what was expected ---------------------

def _number(name: str, value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise ValueError(f"{name}: expected a number, got {value!r}")
    v = float(value)
    if not math.isfinite(v):
        raise ValueError(f"{name}: expected a finite number, got {v}")
    return v


def _integer(name: str, value: Any, lo: int, hi: int) -> int:
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
        raise ValueError(f"{name}: expected an integer in [{lo}, {hi}], got {value!r}")
    v = int(value)
    if not lo <= v <= hi:
        raise ValueError(f"{name}: expected an integer in [{lo}, {hi}], got {v}")
    return v


def _point(name: str, value: Any) -> tuple[float, float]:
    try:
        x, y = value
    except (TypeError, ValueError):
        raise ValueError(f"{name}: expected (x, y) in m, got {value!r}") from None
    return _number(f"{name}[0]", x), _number(f"{name}[1]", y)


def _choice(name: str, value: Any, choices: Sequence[str]) -> str:
    if not isinstance(value, str) or value not in choices:
        raise ValueError(f"{name}: expected one of {', '.join(choices)}, got {value!r}")
    return value


def _flag(name: str, value: Any) -> bool:
    if not isinstance(value, (bool, np.bool_)):
        raise ValueError(f"{name}: expected True or False, got {value!r}")
    return bool(value)


def _skill(value: Any) -> str:
    if isinstance(value, os.PathLike):
        value = os.fspath(value)
    if not isinstance(value, str) or not value:
        raise ValueError(f"skill: expected ut, fast or a path to a .skl file, got {value!r}")
    return value


_SEED_MAX = 2**64 - 1


# --- the robot -----------------------------------------------------------------------------------

@dataclass(frozen=True)
class Robot:
    """A robot model as kicklab loads it from URDF: its bodies (name, mass_kg, collisions,
    parent_joint) and hinge joints (name, parent_body, child_body, axis, limits, max speed and
    torque), the root body first."""

    name: str
    source_path: str
    total_mass_kg: float
    bodies: list[dict[str, Any]]
    joints: list[dict[str, Any]]


def load_robot(path: Optional[str | os.PathLike[str]] = None) -> Robot:
    """Loads and checks a URDF robot (default: the package's Nao type 4); ValueError naming the
    file and element for a bad one."""
    return Robot(**_core.load_robot("" if path is None else os.fspath(path)))


# --- kicks --------------------------------------------------------------------------------------

@dataclass(frozen=True)
class KickResult:
    """N kicks from one stand: ``stats`` is exactly ``kicklab kick --json``'s object; the arrays
    hold one entry per kick (positions in m on the field, x toward the opponent goal)."""

    stats: dict[str, Any]
    terminal: np.ndarray          # (N,) str: rest, goal, own_goal, out, goalie, time_limit, invalid
    kick_range_m: np.ndarray      # (N,) travel along the kick direction
    kick_offset_m: np.ndarray     # (N,) lateral deviation, + to the left of the kick direction
    time_to_contact_s: np.ndarray  # (N,) first striker-ball contact from the first kick frame; -1 none
    max_ball_height_m: np.ndarray  # (N,)
    fitness: np.ndarray           # (N,) the paper's phase-1 fitness (Eq. 1)
    ball_start: np.ndarray        # (N, 3)
    ball_final: np.ndarray        # (N, 3)
    launch_velocity: np.ndarray   # (N, 3) m/s over the first step the ball moved
    fell: np.ndarray              # (N,) bool
    touched: np.ndarray           # (N,) bool, the striker touched the ball
    goalie_touched: np.ndarray    # (N,) bool
    goalie_dived: np.ndarray      # (N,) bool
    ball_path: Optional[list[np.ndarray]] = None  # with trajectories=True: (cycles, 3) per kick


def kick(skill: str | os.PathLike[str] = "ut", radius: float = 0.202, offset: float = 0.053,
         angle: float = 0.0, ball: tuple[float, float] = (0.0, 0.0), goalie: str = "none",
         trials: int = 10, seed: int = 1, jobs: int = 0, noise: bool = True,
         cached_wind_up: bool = False, trajectories: bool = False) -> KickResult:
    """Runs ``trials`` kicks of ``skill`` from the stand (``radius`` m behind the ball along the
    kick, ``offset`` m to its side) toward ``angle`` rad (0 = +x) with the ball at ``ball``, as
    ``kicklab kick --json`` with the same flags does (same seeds, same statistics, bit for bit).

    ``jobs`` worker processes share the kicks (0 = all cores, 1 = this process); the results do
    not depend on it. ``noise=False`` places the striker exactly. ``trajectories=True`` records
    each kick's ball path (simulated in this process).
    """
    x, y = _point("ball", ball)
    stats_json, arrays = _core.kick(
        _skill(skill), _number("radius", radius), _number("offset", offset),
        _number("angle", angle), x, y, _choice("goalie", goalie, GOALIES),
        _integer("trials", trials, 1, 1_000_000), _integer("seed", seed, 0, _SEED_MAX),
        _integer("jobs", jobs, 0, 1024), bool(noise), bool(cached_wind_up), bool(trajectories))
    arrays["terminal"] = np.array(arrays["terminal"], dtype=str)
    return KickResult(stats=json.loads(stats_json), **arrays)


def render_kick(skill: str | os.PathLike[str] = "ut", radius: float = 0.202,
                offset: float = 0.053, angle: float = 0.0, ball: tuple[float, float] = (0.0, 0.0),
                goalie: str = "none", seed: int = 1, width: int = 640, height: int = 360,
                camera: str = "side", cycle: int = -1) -> np.ndarray:
    """One recorded kick (the first trial of ``kick(..., seed=seed)``) drawn with OSMesa as
    ``kicklab render kick`` draws its still: an (height, width, 3) ``uint8`` RGB array.
    ``camera``: side, behind, goal or top; ``cycle`` = -1 shows the whole kick, else that cycle."""
    x, y = _point("ball", ball)
    return _core.render_kick(
        _skill(skill), _number("radius", radius), _number("offset", offset),
        _number("angle", angle), x, y, _choice("goalie", goalie, GOALIES),
        _integer("seed", seed, 0, _SEED_MAX), _integer("width", width, 16, 4096),
        _integer("height", height, 16, 4096), camera if isinstance(camera, str) else repr(camera),
        _integer("cycle", cycle, -1, 10**7), True)


def angle_of_action(action: int) -> float:
    """The kick angle (rad) of phase-2 action ``action`` in [0, 361): -pi/2 + action * pi/360."""
    return _core.angle_of_action(_integer("action", action, 0, NUM_ACTIONS - 1))


# --- table files (docs/table-format.md) ---------------------------------------------------------

KINDS = ("phase1", "policy", "report", "checkpoint")


@dataclass
class Table:
    """A kicklab table file: the header, the payload and, for a policy (or a checkpoint that has
    one), the Q-table as (states, actions) arrays."""

    kind: str
    payload: dict[str, Any]
    seed: int = 0
    config: dict[str, Any] = field(default_factory=dict)
    command_line: str = ""
    physics_fingerprint: str = "0000000000000000"
    program_version: str = ""
    format_version: int = 1
    q_values: Optional[np.ndarray] = None  # float64 (states, actions)
    q_visits: Optional[np.ndarray] = None  # visit counts (states, actions), read only


def read_table(path: str | os.PathLike[str], kind: Optional[str] = None) -> Table:
    """Reads a table file strictly (as the CLI does); ``kind`` (phase1, policy, report,
    checkpoint) is checked when given. Raises ValueError naming the file and field."""
    if kind is not None:
        _choice("kind", kind, KINDS)
    d = _core.read_table(os.fspath(path), kind)
    return Table(kind=d["kind"], payload=json.loads(d["payload"]), seed=d["seed"],
                 config=json.loads(d["config"]), command_line=d["command_line"],
                 physics_fingerprint=d["physics_fingerprint"],
                 program_version=d["program_version"], format_version=d["format_version"],
                 q_values=d.get("q_values"), q_visits=d.get("q_visits"))


def write_table(path: str | os.PathLike[str], table: Table) -> None:
    """Writes ``table`` atomically in kicklab's format (a policy's Q-table into its sidecar).
    Visit counts are not written (they are zero in the file)."""
    _choice("kind", table.kind, KINDS)
    try:
        payload = json.dumps(table.payload, allow_nan=False)
        config = json.dumps(table.config, allow_nan=False)
    except (TypeError, ValueError) as e:
        raise ValueError(f"payload, config: expected JSON-serialisable dicts of finite numbers ({e})") from None
    _core.write_table(os.fspath(path), table.kind, payload,
                      _integer("seed", table.seed, 0, _SEED_MAX), config, str(table.command_line),
                      str(table.physics_fingerprint), table.q_values)


# --- the paper's experiments (C++: learning/protocols) ------------------------------------------

@dataclass(frozen=True)
class Phase1Result:
    """Phase 1 (simulated annealing of the stand): the best (radius, offset), its fitness in the
    search, the optimum's statistics over fresh kicks (``kick --json``'s object) and the search
    trace, one row per evaluation with the columns TRACE_COLUMNS."""

    radius: float
    offset: float
    best_fitness: float
    evaluations: int
    at_optimum: dict[str, Any]
    trace: np.ndarray
    wall_s: float
    TRACE_COLUMNS = ("iteration", "temperature", "candidate_radius", "candidate_offset",
                     "candidate_fitness", "accepted", "current_radius", "current_offset",
                     "current_fitness", "best_radius", "best_offset", "best_fitness")


def phase1(skill: str | os.PathLike[str] = "ut", iterations: int = 40, kicks: int = 10,
           final_kicks: int = 100, seed: int = 1, jobs: int = 0,
           out: Optional[str | os.PathLike[str]] = None) -> Phase1Result:
    """Phase 1 as ``kicklab phase1``: ``iterations`` annealing moves, each stand judged on
    ``kicks`` kicks (common random numbers), the optimum re-measured on ``final_kicks`` fresh
    kicks. ``out``: also write the phase-1 table (and its trace CSV beside it)."""
    d = _core.phase1(_skill(skill), _integer("iterations", iterations, 1, 100_000),
                     _integer("kicks", kicks, 1, 10_000),
                     _integer("final_kicks", final_kicks, 1, 100_000),
                     _integer("seed", seed, 0, _SEED_MAX), _integer("jobs", jobs, 0, 1024),
                     "" if out is None else os.fspath(out))
    return Phase1Result(**d)


@dataclass(frozen=True)
class TrainResult:
    """Phase 2 (tabular Q-learning of the kick angle): the Q-table over the grid's blocks plus
    the goal and fail states, (1802, 361) on the paper's 60 x 30, or (1802, 362) with
    ``gap_action`` (column 361, ``NUM_ACTIONS``, the gap kick); the run's counts; the greedy
    checks per start block (what ``kicklab regress`` repeats) and the config the policy file
    records (``config["grid"]``: [columns, rows])."""

    q_values: np.ndarray
    q_visits: np.ndarray
    start_blocks: list[int]
    episodes: int
    kicks: int
    goals: int
    fails: int
    capped: int
    greedy_checks: list[dict[str, Any]]
    config: dict[str, Any]
    # with ``confirm``: the start blocks confirmed, the chains and kicks, the blocks whose greedy
    # action it changed and those it left unconfirmed; zeros without
    confirmed: dict[str, int]

    def greedy_angle(self, x: float, y: float) -> float:
        """The learned greedy kick angle (rad, from +x) for a ball at (x, y), ties broken as the
        C++ learner breaks them (the action nearest angle 0), measured in the run's ``aim``
        frame (``config["aim"]``, absent for the paper's field frame); the gap kick, if that is
        the greedy action, aimed from (x, y) beside the run's goalie."""
        b = _core.block_of(_number("x", x), _number("y", y), *self.config["grid"])
        if b < 0:
            raise ValueError(f"x, y: ({x}, {y}) is off the field")
        action = _core.greedy_action(self.q_values[b])
        if action == NUM_ACTIONS:
            return _core.gap_kick_angle(self.config["goalie"], x, y)
        return _core.kick_angle(self.config.get("aim", "field"), action, x, y)


def train(stand: Optional[str | os.PathLike[str]] = None, skill: str = "ut",
          radius: float = 0.202, offset: float = 0.053, goalie: str = "diving",
          blocks: str = "table3", episodes: int = 2000, epsilon: float = 0.1,
          gamma: float = 0.9, alpha: float | str = 1.0, initial_q: float = 0.0,
          start_mouth_q: float = 0.0, aim: str = "field", gap_action: bool = False,
          phi: float = 10.0, max_kicks: int = 10, batch_size: int = 16, seed: int = 1, jobs: int = 0,
          cached_wind_up: bool = True, eval_kicks: int = 20, confirm: int = 0,
          confirm_top: int = 8, confirm_within: float = 0.0, grid: str = "60x30",
          start_order: str = "random",
          out: Optional[str | os.PathLike[str]] = None) -> TrainResult:
    """Phase 2 as ``kicklab phase2``: Q-learning from the start ``blocks`` (table3, half, all or
    "X,Y;X,Y") against ``goalie``, from the stand of a phase-1 table (``stand``) or the given
    skill, radius and offset. ``alpha="visits"`` is the running mean 1/n(s,a). ``aim="goal"``
    measures the kick angles from the ball's bearing to the goal centre (``--aim goal``);
    ``gap_action=True`` adds the hand-coded gap kick as action ``NUM_ACTIONS`` (``--gap-action``);
    ``phi`` is Eq. 4's reward per metre of ``|ballY|`` (``--phi``; 0: every goal earns 100).
    ``confirm=N`` checks each start block's greedy choice after training with N fresh chains per
    candidate, the first ``confirm_top`` in greedy order, in the start blocks within
    ``confirm_within`` m of the goal centre (0: all) (``--confirm``, ``--confirm-top``,
    ``--confirm-within``). ``grid="COLSxROWS"`` sets the uniform grid (``--grid``; default the
    paper's 60x30); ``start_order="outward"`` starts the episodes in one sweep from the goal
    outward (``--start-order``; default random, the paper's), as the whole-field runs do.
    ``out``: also write the policy table (with its Q-table sidecar), which ``evaluate`` reads."""
    if stand is not None:
        t = read_table(stand, "phase1")
        skill, radius, offset = t.config["skill"], t.payload["radius_m"], t.payload["offset_m"]
    by_visits = alpha == "visits"
    a = 1.0 if by_visits else _number("alpha", alpha)
    if not by_visits and not 0 < a <= 1:
        raise ValueError(f"alpha: expected a number in (0, 1] or 'visits', got {alpha!r}")
    if not isinstance(blocks, str):
        raise ValueError(f"blocks: expected table3, half, all or 'X,Y[;X,Y...]', got {blocks!r}")
    if not isinstance(grid, str):
        raise ValueError(f"grid: expected 'COLSxROWS' (the paper's '60x30'), got {grid!r}")
    d = _core.phase2(_skill(skill), _number("radius", radius), _number("offset", offset),
                     _choice("goalie", goalie, GOALIES), blocks,
                     _integer("episodes", episodes, 1, 2**40), _number("epsilon", epsilon),
                     _number("gamma", gamma), a, by_visits, _number("initial_q", initial_q),
                     _number("start_mouth_q", start_mouth_q), _choice("aim", aim, AIMS),
                     _flag("gap_action", gap_action), _number("phi", phi),
                     _integer("max_kicks", max_kicks, 1, 100),
                     _integer("batch_size", batch_size, 1, 4096),
                     _integer("seed", seed, 0, _SEED_MAX), _integer("jobs", jobs, 0, 1024),
                     bool(cached_wind_up), _integer("eval_kicks", eval_kicks, 0, 100_000),
                     _integer("confirm", confirm, 0, 100_000),
                     _integer("confirm_top", confirm_top, 1, NUM_ACTIONS + 1),
                     _number("confirm_within", confirm_within),
                     grid,
                     _choice("start_order", start_order, START_ORDERS),
                     "" if out is None else os.fspath(out))
    d["greedy_checks"] = json.loads(d["greedy_checks"])
    d["config"] = json.loads(d["config"])
    return TrainResult(**d)


@dataclass(frozen=True)
class Table3Result:
    """Table III: per point, the successful parameter sets and the learned and hand-coded
    success rates (percent), as the report table's payload holds them; ``markdown`` is the
    report beside the paper's numbers."""

    goalie: str
    points: list[dict[str, Any]]
    markdown: str
    payload: dict[str, Any]


def evaluate(policy: str | os.PathLike[str], goalie: Optional[str] = None, points: str = "",
             set_kicks: int = 10, test_kicks: int = 100, max_kicks: int = 10,
             angle_bound_kicks: int = 0, seed: int = 1, jobs: int = 0,
             cached_wind_up: bool = True,
             out: Optional[str | os.PathLike[str]] = None) -> Table3Result:
    """Table III as ``kicklab evaluate --table3``, for the policy table at ``policy`` (its stand,
    skill and, unless ``goalie`` is given, its goalie); ``points``: a subset "X,Y;X,Y" of the 14
    points (all by default). ``out``: also write the report table."""
    if not isinstance(points, str):
        raise ValueError(f"points: expected 'X,Y[;X,Y...]' of Table III points, got {points!r}")
    d = _core.evaluate(os.fspath(policy), "" if goalie is None else _choice("goalie", goalie, GOALIES),
                       points, _integer("set_kicks", set_kicks, 1, 1000),
                       _integer("test_kicks", test_kicks, 1, 100_000),
                       _integer("max_kicks", max_kicks, 1, 100),
                       _integer("angle_bound_kicks", angle_bound_kicks, 0, 100_000),
                       _integer("seed", seed, 0, _SEED_MAX), _integer("jobs", jobs, 0, 1024),
                       bool(cached_wind_up), "" if out is None else os.fspath(out))
    payload = json.loads(d["payload"])
    return Table3Result(goalie=payload["goalie"], points=payload["points"],
                        markdown=d["markdown"], payload=payload)


@dataclass(frozen=True)
class FieldResult:
    """The whole-field evaluation, as the report table's payload holds it: per block of the region
    (``blocks``: ``x``, ``y``, ``starts``, ``learned_goal_rate``, ``handcoded_goal_rate`` in
    percent, ``learned_mean_kicks``, ``handcoded_mean_kicks`` over the chains that scored, None
    where none did, …), the same over every start (``summary``, with ``blocks_not_worse`` and
    ``blocks_better``), the drawn learned chains (``chains``) and the Markdown summary."""

    goalie: str
    blocks: list[dict[str, Any]]
    summary: dict[str, Any]
    chains: list[dict[str, Any]]
    markdown: str
    payload: dict[str, Any]


def evaluate_field(policy: str | os.PathLike[str], goalie: Optional[str] = None,
                   region: Sequence[float] = (-15.0, 15.0, -10.0, 10.0), starts_per_block: int = 4,
                   max_kicks: int = 10, shot_range: float = 5.0, chains_to_draw: int = 6,
                   seed: int = 1, jobs: int = 0, cached_wind_up: bool = True,
                   out: Optional[str | os.PathLike[str]] = None) -> FieldResult:
    """The whole field as ``kicklab evaluate --field``: from ``starts_per_block`` random starts in
    every block of the policy's grid whose centre lies in ``region`` (x0, x1, y0, y1 in m), the
    learned greedy chain and the hand-coded chain (at the goal centre until within ``shot_range``
    m of it, then the gap kick beside the goalie), up to ``max_kicks`` kicks, from the same starts
    with the same kick seeds. ``out``: also write the report table (``render field`` draws it)."""
    try:
        if isinstance(region, (str, bytes)):
            raise TypeError
        x0, x1, y0, y1 = region
    except (TypeError, ValueError):
        raise ValueError(f"region: expected (x0, x1, y0, y1) in m, got {region!r}") from None
    shot = _number("shot_range", shot_range)
    if not 0 < shot <= 30:
        raise ValueError(f"shot_range: expected a distance in (0, 30] m, got {shot}")
    d = _core.evaluate_field(os.fspath(policy),
                             "" if goalie is None else _choice("goalie", goalie, GOALIES),
                             [_number("region", v) for v in (x0, x1, y0, y1)],
                             _integer("starts_per_block", starts_per_block, 1, 10_000),
                             _integer("max_kicks", max_kicks, 1, 100),
                             shot,
                             _integer("chains_to_draw", chains_to_draw, 0, 100),
                             _integer("seed", seed, 0, _SEED_MAX), _integer("jobs", jobs, 0, 1024),
                             bool(cached_wind_up), "" if out is None else os.fspath(out))
    payload = json.loads(d["payload"])
    return FieldResult(goalie=payload["goalie"], blocks=payload["blocks"],
                       summary=payload["summary"], chains=payload["chains"],
                       markdown=d["markdown"], payload=payload)
