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
