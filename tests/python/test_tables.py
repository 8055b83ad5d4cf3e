"""Table files: the golden phase-1 and policy tables read; a policy written and read back."""
from __future__ import annotations

import numpy as np
import pytest

import kicklab


def test_reads_the_golden_tables(golden):
    stand = kicklab.read_table(golden / "kick_stand.json")
    assert stand.kind == "phase1"
    assert 0.05 <= stand.payload["radius_m"] <= 1
    assert stand.config["skill"] in ("ut", "fast")
    policy = kicklab.read_table(golden / "policy.json", "policy")
    assert policy.q_values.shape == (1802, kicklab.NUM_ACTIONS)
    assert policy.q_visits.shape == policy.q_values.shape
    assert np.isfinite(policy.q_values).all()


def test_policy_round_trip(tmp_path):
    q = np.arange(1802 * 361, dtype=np.float64).reshape(1802, 361) / 1000
    t = kicklab.Table(kind="policy", payload={"note": "test"}, seed=42, config={"a": 1},
                      command_line="pytest", physics_fingerprint="0123456789abcdef", q_values=q)
    kicklab.write_table(tmp_path / "p.json", t)
    back = kicklab.read_table(tmp_path / "p.json")
    assert back.kind == "policy" and back.payload == {"note": "test"} and back.seed == 42
    assert back.config == {"a": 1} and back.physics_fingerprint == "0123456789abcdef"
    np.testing.assert_array_equal(back.q_values, q)


def test_errors_are_value_errors(tmp_path, golden):
    with pytest.raises(ValueError, match="kind"):
        kicklab.read_table(golden / "kick_stand.json", "policy")
    with pytest.raises(ValueError, match="missing.json"):
        kicklab.read_table(tmp_path / "missing.json")
    (tmp_path / "bad.json").write_text("{")
    with pytest.raises(ValueError, match="bad.json"):
        kicklab.read_table(tmp_path / "bad.json")
    with pytest.raises(ValueError, match="q_values"):
        kicklab.write_table(tmp_path / "x.json", kicklab.Table(kind="policy", payload={}))
    with pytest.raises(ValueError, match="payload"):
        kicklab.write_table(tmp_path / "x.json",
                            kicklab.Table(kind="report", payload={"x": float("nan")}))
