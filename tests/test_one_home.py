"""One home per fact: the side names, the search's defaults and the channel planes are imported, not copied.

Each test reads the code, or compares what the copies' owners see with the home: a new copy spelled out
again, or a copy that drifted from its home, fails here.
"""

from __future__ import annotations

import ast
from dataclasses import fields
from pathlib import Path

from fsmtool.spec import settings
from fsmtool.spec.model import SIDE_NAMES

PACKAGE = Path(__file__).resolve().parents[1] / "fsmtool"


def _trees():
    for path in sorted(PACKAGE.rglob("*.py")):
        yield path.relative_to(PACKAGE).as_posix(), ast.parse(path.read_text(encoding="utf-8"))


def _constant_tuple(node) -> tuple | None:
    if isinstance(node, ast.Tuple | ast.List) and all(isinstance(e, ast.Constant) for e in node.elts):
        return tuple(e.value for e in node.elts)
    return None


def test_the_side_names_are_spelled_once():
    """('left', 'right') is written in fsmtool/spec/model.py only; everything else imports SIDE_NAMES."""
    copies = [f"{name}:{node.lineno}" for name, tree in _trees() for node in ast.walk(tree)
              if _constant_tuple(node) in (SIDE_NAMES, SIDE_NAMES[::-1]) and name != "spec/model.py"]
    assert not copies, copies


def test_planes_are_read_by_name():
    """No `.planes[2]`: a plane is ChannelSet.plane(name), so a reordered channel set cannot misread it."""
    copies = [f"{name}:{node.lineno}" for name, tree in _trees() for node in ast.walk(tree)
              if isinstance(node, ast.Subscript) and isinstance(node.value, ast.Attribute)
              and node.value.attr == "planes" and isinstance(node.slice, ast.Constant)]
    assert not copies, copies


def test_every_search_default_is_the_settings_one():
    """A search file's omitted keys, the command line's absent flags and the engine's config agree."""
    from fsmtool.cli.optimize import DEFAULTS as CLI
    from fsmtool.load.search import DEFAULTS as LOADER
    from fsmtool.optimize.search import SearchConfig
    from fsmtool.spec.search import Search, Term

    assert LOADER == settings.DEFAULTS
    assert CLI == {k: v for k, v in settings.DEFAULTS.items() if k != "holdout_every"}
    for cls in (Search, SearchConfig):
        stated = {f.name: f.default for f in fields(cls) if f.name in settings.DEFAULTS}
        assert stated == {k: settings.DEFAULTS[k] for k in stated}, cls.__name__
    assert Term("distance", 1.0).allowance == settings.DRIFT_ALLOWANCE


def test_a_search_file_refuses_the_quick_runs_flags_from_one_table():
    from fsmtool.cli import search
    from fsmtool.optimize.quick import FLAG_NAMES

    assert search.FLAG_NAMES is FLAG_NAMES
    assert set(FLAG_NAMES.values()) == {"--gain-range", "--min-speed", "--scenario"}


def test_the_machine_schema_names_the_legs_and_stances_as_the_side_names():
    """The schema repeats the side names (a binding's legs, a state's stance and its default): they are
    SIDE_NAMES, in their order, and Stance's values."""
    import json

    from fsmtool.spec.machine import Stance

    schema = json.loads((PACKAGE.parent / "schemas" / "machine.schema.json").read_text(encoding="utf-8"))
    legs = schema["properties"]["model"]["properties"]["legs"]
    assert tuple(legs["required"]) == SIDE_NAMES and tuple(legs["properties"]) == SIDE_NAMES
    stance = schema["definitions"]["state"]["properties"]["stance"]
    assert stance["enum"] == [s.value for s in Stance] == [*SIDE_NAMES, "both"]
    assert Stance(stance["default"]) is Stance.LEFT and Stance.LEFT.value == SIDE_NAMES[0]


def test_the_optimize_guide_states_the_settings_defaults():
    """docs/optimize.md repeats the gain range, the drift allowance and the default speed share: they are
    settings.py's."""
    text = (PACKAGE.parent / "docs" / "optimize.md").read_text(encoding="utf-8")
    assert f"default {settings.DEFAULT_RANGE:g}, clipped" in text
    assert f"`[start / F, start * F]`, default {settings.DEFAULT_RANGE:g})" in text
    assert f"(default {settings.DRIFT_ALLOWANCE:g} m), for a stand" in text
    assert f"(default: {100 * settings.SPEED_SHARE:.0f} % of the starting machine's own speed;" in text


def test_the_scenario_schema_states_the_spec_defaults():
    """A push's and a ball's defaults live on their dataclasses (the loader passes only what a file gives);
    the schema's stated ``default`` of each is that value."""
    from fsmtool.load import load_schema
    from fsmtool.spec.scenario import Ball, Push

    definitions = load_schema("scenario")["definitions"]
    spelled = {"from": "side"}  # a ball's file key and its field
    for name, kind in (("push", Push), ("ball", Ball)):
        defaults = {f.name: f.default for f in fields(kind)}
        stated = {key: node["default"] for key, node in definitions[name]["properties"].items()
                  if "default" in node}
        assert stated, name
        for key, value in stated.items():
            field = defaults[spelled.get(key, key)]
            assert getattr(field, "value", field) == value, (name, key)


def test_the_schemas_name_the_roles_and_gain_keys_of_the_role_table():
    """A key pose's roles, the gain keys and a 3D leg's binding parts come from spec/machine.py ROLE_TABLE
    (one declaration per role); the schemas repeat them and must say the same."""
    from fsmtool.load import load_schema
    from fsmtool.spec.machine import ALL_GAIN_KEYS, ALL_ROLES, ROLE_TABLE
    from fsmtool.spec.model import SPATIAL_LEG_PARTS

    machine = load_schema("machine")["definitions"]
    assert list(machine["state"]["properties"]["targets"]["properties"]) == list(ALL_ROLES)
    assert list(machine["gainTable"]["properties"]) == list(ALL_GAIN_KEYS)
    composite = load_schema("composite")["properties"]["schedule"]["items"]["properties"]["gains"]
    assert list(composite["properties"]) == list(ALL_GAIN_KEYS)
    legs = {r.kind for r in ROLE_TABLE if r.leg is not None and r.spatial}
    assert set(SPATIAL_LEG_PARTS) == legs and set(SPATIAL_LEG_PARTS) <= set(machine["leg"]["properties"])
