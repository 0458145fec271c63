"""``fsmtool models``: every bundled model with the path of its MJCF, which MuJoCo can open."""

from __future__ import annotations

import json
from pathlib import Path

from fsmtool.cli.main import main


def test_models_lists_each_bundled_mjcf_with_a_path_that_exists(capsys):
    assert main(["models", "--json"]) == 0
    rows = json.loads(capsys.readouterr().out)
    assert [(r["name"], r["kind"]) for r in rows] == [("biped2d", "planar"), ("biped3d", "3d"),
                                                      ("biped3d_free", "3d")]
    path = Path(rows[0]["path"])
    assert path.is_file() and path.suffix == ".xml"
    import mujoco

    model = mujoco.MjModel.from_xml_path(str(path))
    assert model.nu == 6 and model.opt.timestep <= 0.001


def test_models_text_names_the_model_and_how_to_open_it(capsys):
    assert main(["models"]) == 0
    out = capsys.readouterr().out
    assert out.startswith("biped2d ") and "biped2d.xml" in out and "mujoco.viewer" in out
