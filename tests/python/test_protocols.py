"""Phase 1, phase-2 training and Table III from Python: the library's results as objects, the
same tables the CLI writes for the same settings."""
from __future__ import annotations

import dataclasses
import subprocess

import numpy as np
import pytest

import kicklab


def run(cli, *args):
    subprocess.run([str(cli), *map(str, args)], check=True, capture_output=True)


def test_phase1_as_the_cli(tmp_path, cli):
    r = kicklab.phase1(iterations=2, kicks=2, final_kicks=2, seed=3, jobs=2,
                       out=tmp_path / "py.json")
    assert r.evaluations == 3 and r.trace.shape == (3, len(r.TRACE_COLUMNS))
    assert (r.radius, r.offset) == tuple(r.trace[-1, 9:11])
    assert r.at_optimum["trials"] == 2
    run(cli, "phase1", "--iterations", 2, "--kicks", 2, "--final-kicks", 2, "--seed", 3,
        "--jobs", 1, "--quiet", "--out", tmp_path / "cli.json")
    py, ref = kicklab.read_table(tmp_path / "py.json"), kicklab.read_table(tmp_path / "cli.json")
    assert py.payload.pop("trace_csv") == "py_trace.csv"
    assert ref.payload.pop("trace_csv") == "cli_trace.csv"
    assert py.payload == ref.payload and py.physics_fingerprint == ref.physics_fingerprint
    assert py.payload["radius_m"] == r.radius and py.payload["offset_m"] == r.offset


def test_train_as_the_cli(tmp_path, cli, golden):
    stand = golden / "kick_stand.json"
    r = kicklab.train(stand=stand, blocks="12,0", episodes=16, seed=2, jobs=2,
                      out=tmp_path / "py.json")
    assert r.episodes == 16 and 0 <= r.goals <= 16 and r.q_values.shape == (1802, 361)
    assert r.start_blocks == [kicklab._core.block_of(12.0, 0.0)]
    assert len(r.greedy_checks) == 1 and r.config["episodes"] == 16
    assert -np.pi / 2 <= r.greedy_angle(12.1, 0.1) <= np.pi / 2
    assert r.greedy_angle(-10.0, 5.0) == 0.0  # an unvisited block: all ties, the straight kick
    run(cli, "phase2", "--stand", stand, "--blocks", "12,0", "--episodes", 16, "--seed", 2,
        "--jobs", 1, "--quiet", "--out", tmp_path / "cli.json")
    ref = kicklab.read_table(tmp_path / "cli.json")
    np.testing.assert_array_equal(r.q_values, ref.q_values)
    assert r.greedy_checks == ref.payload["evaluated"]
    np.testing.assert_array_equal(kicklab.read_table(tmp_path / "py.json").q_values, ref.q_values)


def test_train_in_the_goal_frame_as_the_cli(tmp_path, cli, golden):
    stand = golden / "kick_stand.json"
    r = kicklab.train(stand=stand, blocks="12,2", episodes=8, seed=3, jobs=2, aim="goal",
                      out=tmp_path / "py.json")
    assert r.config["aim"] == "goal"
    # an unvisited block's straight action aims at the goal centre from the ball
    assert r.greedy_angle(-10.0, 5.0) == pytest.approx(np.arctan2(-5.0, 25.0), abs=1e-15)
    run(cli, "phase2", "--stand", stand, "--blocks", "12,2", "--episodes", 8, "--seed", 3,
        "--aim", "goal", "--jobs", 1, "--quiet", "--out", tmp_path / "cli.json")
    ref = kicklab.read_table(tmp_path / "cli.json")
    np.testing.assert_array_equal(r.q_values, ref.q_values)
    assert ref.config["aim"] == "goal"


def test_train_with_the_gap_action_as_the_cli(tmp_path, cli, golden):
    stand = golden / "kick_stand.json"
    r = kicklab.train(stand=stand, blocks="12,2", episodes=8, seed=3, jobs=2, aim="goal",
                      gap_action=True, out=tmp_path / "py.json")
    assert r.config["gap_action"] is True and r.config["actions"] == kicklab.NUM_ACTIONS + 1
    assert r.q_values.shape == (1802, kicklab.NUM_ACTIONS + 1)
    run(cli, "phase2", "--stand", stand, "--blocks", "12,2", "--episodes", 8, "--seed", 3,
        "--aim", "goal", "--gap-action", "--jobs", 1, "--quiet", "--out", tmp_path / "cli.json")
    np.testing.assert_array_equal(r.q_values, kicklab.read_table(tmp_path / "cli.json").q_values)
    # where the gap kick is greedy, the ball is kicked at the middle of the larger gap beside the
    # goalie: against the standing one (at y = 0) the gap at +y, centred at y = 0.575
    q = r.q_values.copy()
    q[kicklab._core.block_of(12.1, 1.9), kicklab.NUM_ACTIONS] = 1e3
    gap = dataclasses.replace(r, q_values=q)
    assert gap.greedy_angle(12.1, 1.9) == kicklab._core.gap_kick_angle("diving", 12.1, 1.9)
    assert kicklab._core.gap_kick_angle("standing", 12.0, 2.0) == pytest.approx(
        np.arctan2(0.575 - 2.0, 3.0), abs=1e-12)
    report = kicklab.evaluate(tmp_path / "py.json", points="12,2", set_kicks=1, test_kicks=2,
                              max_kicks=2, seed=1, jobs=2)
    assert len(report.points) == 1
    with pytest.raises(ValueError, match="gap_action: expected True or False"):
        kicklab.train(stand=stand, blocks="12,2", episodes=1, gap_action="yes")


def test_train_on_another_grid_from_the_goal_outward_as_the_cli(tmp_path, cli, golden):
    stand = golden / "kick_stand.json"
    r = kicklab.train(stand=stand, blocks="12,0;12,2", episodes=8, seed=3, jobs=2, grid="20x10",
                      start_order="outward", out=tmp_path / "py.json")
    assert r.config["grid"] == [20, 10] and r.config["start_order"] == "outward"
    assert r.q_values.shape == (20 * 10 + 2, kicklab.NUM_ACTIONS)
    run(cli, "phase2", "--stand", stand, "--blocks", "12,0;12,2", "--episodes", 8, "--seed", 3,
        "--grid", "20x10", "--start-order", "outward", "--jobs", 1, "--quiet",
        "--out", tmp_path / "cli.json")
    np.testing.assert_array_equal(r.q_values, kicklab.read_table(tmp_path / "cli.json").q_values)
    # greedy_angle reads the run's grid: (12.1, 0.1) lies in column 18, row 5 of 20 x 10
    q = r.q_values.copy()
    q[5 * 20 + 18] = 0.0
    q[5 * 20 + 18, 100] = 1.0
    assert dataclasses.replace(r, q_values=q).greedy_angle(12.1, 0.1) == kicklab.angle_of_action(100)
    with pytest.raises(ValueError, match="grid: '20x'"):
        kicklab.train(stand=stand, blocks="12,0", episodes=1, grid="20x")
    with pytest.raises(ValueError, match="start_order: expected one of random, outward"):
        kicklab.train(stand=stand, blocks="12,0", episodes=1, start_order="inward")


def test_train_with_the_confirmation_as_the_cli(tmp_path, cli, golden):
    stand = golden / "kick_stand.json"
    r = kicklab.train(stand=stand, blocks="12,2", episodes=4, seed=3, jobs=2, confirm=2,
                      confirm_top=1)
    assert r.config["confirm_chains"] == 2 and r.config["confirm_top"] == 1
    assert r.confirmed["blocks"] == 1 and r.confirmed["chains"] >= 2
    assert r.confirmed["unsettled"] == 0
    run(cli, "phase2", "--stand", stand, "--blocks", "12,2", "--episodes", 4, "--seed", 3,
        "--confirm", 2, "--confirm-top", 1, "--jobs", 1, "--quiet", "--out", tmp_path / "cli.json")
    np.testing.assert_array_equal(r.q_values, kicklab.read_table(tmp_path / "cli.json").q_values)
    plain = kicklab.train(stand=stand, blocks="12,2", episodes=4, seed=3, jobs=2)
    assert plain.confirmed == {"blocks": 0, "chains": 0, "kicks": 0, "changed": 0, "unsettled": 0}
    # the same episodes; each confirmation chain is one more visit of its start block's action
    assert r.kicks == plain.kicks
    assert (r.q_visits - plain.q_visits).sum() == r.confirmed["chains"]
    with pytest.raises(ValueError, match=r"confirm_top: expected an integer in \[1, 362\]"):
        kicklab.train(stand=stand, blocks="12,2", episodes=1, confirm=1, confirm_top=0)


def test_evaluate_table3_point(golden, tmp_path):
    r = kicklab.evaluate(golden / "policy.json", points="12,0", set_kicks=1, test_kicks=4,
                         max_kicks=3, seed=1, jobs=0, out=tmp_path / "report.json")
    assert r.goalie in kicklab.GOALIES and len(r.points) == 1
    p = r.points[0]
    assert (p["x"], p["y"]) == (12.0, 0.0) and p["kicks"] == 4
    assert 0 <= p["learned_success_rate"] <= 100 and 0 <= p["handcoded_success_rate"] <= 100
    assert 0 <= p["successful_parameter_sets"] <= 361
    assert "| 12.0 | 0.0 |" in r.markdown
    assert kicklab.read_table(tmp_path / "report.json", "report").payload == r.payload


def test_evaluate_field_as_the_cli(golden, tmp_path, cli):
    policy = golden / "policy.json"
    r = kicklab.evaluate_field(policy, region=(12.0, 12.6, -0.4, 0.4), starts_per_block=2,
                               max_kicks=3, chains_to_draw=1, seed=4, jobs=2,
                               out=tmp_path / "py.json")
    # the two blocks whose centre lies in the region: x 12.25, y -1/3 and 1/3
    assert [(b["x"], round(b["y"], 6)) for b in r.blocks] == [(12.25, -0.333333), (12.25, 0.333333)]
    assert all(b["starts"] == 2 for b in r.blocks) and r.summary["starts"] == 4
    assert 0 <= r.summary["learned_goal_rate"] <= 100 and r.summary["blocks"] == 2
    assert len(r.chains) == 1 and "| 12.25 |" in r.markdown
    assert kicklab.read_table(tmp_path / "py.json", "report").payload == r.payload
    run(cli, "evaluate", "--policy", policy, "--field", "--region", "12,12.6,-0.4,0.4",
        "--starts-per-block", 2, "--max-kicks", 3, "--chains-to-draw", 1, "--seed", 4,
        "--jobs", 1, "--quiet", "--out", tmp_path / "cli.json")
    assert kicklab.read_table(tmp_path / "cli.json", "report").payload == r.payload
    other = kicklab.evaluate_field(policy, region=(12.0, 12.6, -0.4, 0.4), starts_per_block=2,
                                   max_kicks=3, chains_to_draw=1, seed=5, jobs=2)
    assert other.chains[0]["path"][0] != r.chains[0]["path"][0]  # the seed draws other starts


@pytest.mark.parametrize("call, field", [
    (lambda: kicklab.phase1(iterations=0), "iterations"),
    (lambda: kicklab.phase1(skill=""), "skill"),
    (lambda: kicklab.train(alpha=2.0), "alpha"),
    (lambda: kicklab.train(blocks="99,0", episodes=1), "blocks"),
    (lambda: kicklab.train(goalie="x"), "goalie"),
    (lambda: kicklab.train(aim="ball"), "aim"),
    (lambda: kicklab.train(epsilon=float("inf")), "epsilon"),
    (lambda: kicklab.evaluate("missing_policy.json"), "missing_policy.json"),
    (lambda: kicklab.evaluate_field("missing_policy.json"), "missing_policy.json"),
    (lambda: kicklab.evaluate_field("p.json", region=(0, 1, 2)), "region"),
    (lambda: kicklab.evaluate_field("p.json", region="0,1,2,3"), "region"),
    (lambda: kicklab.evaluate_field("p.json", region=(0, float("nan"), 2, 3)), "region"),
    (lambda: kicklab.evaluate_field("p.json", shot_range=0), "shot_range"),
    (lambda: kicklab.evaluate_field("p.json", starts_per_block=0), "starts_per_block"),
])
def test_bad_input(call, field):
    with pytest.raises(ValueError, match=field):
        call()
