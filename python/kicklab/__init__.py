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

# the package's own data (robot, meshes, skills): the C++ data lookup reads KICKLAB_DATA_DIR first,
# so an installed kicklab runs from any directory; a value the user set wins
_DATA_DIR = Path(__file__).resolve().parent / "data"
if _DATA_DIR.is_dir():
    os.environ.setdefault("KICKLAB_DATA_DIR", str(_DATA_DIR))

from . import _core  # noqa: E402  (after the data hook)

__all__ = [
    "NUM_ACTIONS", "KickResult", "Table", "kick", "render_kick", "read_table", "write_table",
    "angle_of_action", "data_dir", "__version__",
]

__version__: str = _core.program_version()
NUM_ACTIONS: int = _core.NUM_ACTIONS  # the phase-2 kick angles: -pi/2 + a * pi/360, a in [0, 361)
SKILLS = ("ut", "fast")  # built in; a path to a .skl file also works
GOALIES = ("none", "standing", "diving")


def data_dir() -> Path:
    """The folder the C++ side reads the robot, meshes and skills from (KICKLAB_DATA_DIR)."""
    return Path(os.environ.get("KICKLAB_DATA_DIR", str(_DATA_DIR)))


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


def _skill(value: Any) -> str:
    if isinstance(value, os.PathLike):
        value = os.fspath(value)
    if not isinstance(value, str) or not value:
        raise ValueError(f"skill: expected ut, fast or a path to a .skl file, got {value!r}")
    return value


_SEED_MAX = 2**64 - 1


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
