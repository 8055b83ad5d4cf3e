"""kicklab.kick: the same statistics as `kicklab kick --json`, per-kick arrays, bad input."""
from __future__ import annotations

import json
import subprocess

import numpy as np
import pytest

import kicklab


def test_stats_equal_the_cli_json(cli):
    args = dict(radius=0.21, offset=0.05, angle=0.1, ball=(3.0, -1.0), goalie="none",
                trials=3, seed=7)
    r = kicklab.kick(**args, jobs=1)
    out = subprocess.run([str(cli), "kick", "--json", "--radius", "0.21", "--offset", "0.05",
                          "--angle", "0.1", "--ball", "3,-1", "--trials", "3", "--seed", "7",
                          "--jobs", "1"], check=True, capture_output=True, text=True).stdout
    assert r.stats == json.loads(out)  # every number parsed from the same digits: bit for bit


def test_arrays_match_the_stats_and_do_not_depend_on_jobs():
    one = kicklab.kick(trials=4, seed=3, jobs=1)
    two = kicklab.kick(trials=4, seed=3, jobs=2)
    assert one.stats == two.stats
    for name in ("kick_range_m", "kick_offset_m", "time_to_contact_s", "ball_final", "fitness"):
        np.testing.assert_array_equal(getattr(one, name), getattr(two, name))
    assert one.kick_range_m.shape == (4,) and one.ball_final.shape == (4, 3)
    assert one.terminal.dtype.kind == "U" and one.fell.dtype == bool
    assert one.stats["kick_range_m"]["mean"] == pytest.approx(one.kick_range_m.mean(), rel=1e-12)
    assert one.stats["kick_range_m"]["max"] == one.kick_range_m.max()


def test_trajectories_record_the_same_kicks():
    plain = kicklab.kick(trials=2, seed=5, jobs=1)
    rec = kicklab.kick(trials=2, seed=5, jobs=1, trajectories=True)
    assert rec.stats == plain.stats
    assert len(rec.ball_path) == 2
    for path, final in zip(rec.ball_path, rec.ball_final):
        assert path.ndim == 2 and path.shape[1] == 3 and len(path) > 100
        np.testing.assert_allclose(path[-1], final, atol=0.05)


@pytest.mark.parametrize("kwargs, field", [
    (dict(radius=0.0), "radius"),
    (dict(radius=float("nan")), "radius"),
    (dict(offset=2.0), "offset"),
    (dict(angle=4.0), "angle"),
    (dict(ball=(20.0, 0.0)), "ball"),
    (dict(ball=(1.0,)), "ball"),
    (dict(ball="0,0"), "ball"),
    (dict(goalie="keeper"), "goalie"),
    (dict(trials=0), "trials"),
    (dict(trials=2.5), "trials"),
    (dict(seed=-1), "seed"),
    (dict(jobs=-1), "jobs"),
    (dict(skill="no_such_skill"), "no_such_skill"),
])
def test_bad_input_is_a_value_error_naming_the_field(kwargs, field):
    with pytest.raises(ValueError, match=field):
        kicklab.kick(**{"trials": 1, "jobs": 1, **kwargs})
