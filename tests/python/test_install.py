"""The tests run against the installed package, which carries its own data."""
from __future__ import annotations

from pathlib import Path

import kicklab
from conftest import ROOT


def test_installed_package_carries_its_data():
    pkg = Path(kicklab.__file__).resolve().parent
    assert ROOT not in pkg.parents, "tests must import the installed kicklab, not the source tree"
    data = kicklab.data_dir()
    for rel in ("robot_models/nao_type4.urdf", "robot_models/skills/ut.skl",
                "robot_models/skills/fast.skl", "robot_models/skills/goalie_dive.skl",
                "robot_models/meshes/unit_box.obj"):
        assert (data / rel).is_file(), rel
    assert kicklab.__version__ and kicklab.NUM_ACTIONS == 361


def test_load_robot(tmp_path):
    robot = kicklab.load_robot()
    assert robot.name == "nao_type4" and len(robot.bodies) == len(robot.joints) + 1 >= 23
    assert 4 < robot.total_mass_kg < 6
    assert str(kicklab.data_dir()) in robot.source_path
    (tmp_path / "bad.urdf").write_text("<robot")
    import pytest
    with pytest.raises(ValueError, match="bad.urdf"):
        kicklab.load_robot(tmp_path / "bad.urdf")
