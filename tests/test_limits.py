"""Every number of every file schema has finite bounds, and they are fsmtool/spec/limits.py's numbers."""

from __future__ import annotations

import fnmatch
import json
import math
import re
from pathlib import Path

import pytest

from fsmtool.perturb import treadmill
from fsmtool.spec import limits as L
from fsmtool.spec import settings

SCHEMAS = Path(__file__).resolve().parent.parent / "schemas"
FILE_SCHEMAS = ("machine", "composite", "scenario", "search")
TERMS = "/properties/objective/properties"
TIME = (L.MIN_TIME, L.MAX_DURATION)
KP, KD = (0, L.MAX_KP), (0, L.MAX_KD)
# JSON pointer (fnmatch pattern) of every number in the schemas -> (lowest, highest) allowed.
NUMBERS = {
    "machine": {
        "/properties/feasibility/properties/velocity_limit": (L.MIN_VELOCITY_LIMIT, L.MAX_VELOCITY_LIMIT),
        "/properties/feasibility/properties/velocity_limit/properties/*":
            (L.MIN_VELOCITY_LIMIT, L.MAX_VELOCITY_LIMIT),
        "/properties/feasibility/properties/ground_tolerance": (0, L.MAX_GROUND_TOLERANCE),
        "/properties/feasibility/properties/support_margin": (0, L.MAX_SUPPORT_MARGIN),
        "/definitions/gains/properties/kp": KP,
        "/definitions/gains/properties/kd": KD,
        "/definitions/balance/properties/*": (-L.MAX_BALANCE_DEG, L.MAX_BALANCE_DEG),
        "/definitions/state/properties/duration": TIME,
        "/definitions/state/properties/targets/properties/*": (-L.MAX_ANGLE_DEG, L.MAX_ANGLE_DEG),
        "/properties/physics/properties/timestep": (L.MIN_TIMESTEP, L.MAX_TIMESTEP),
        "/definitions/jointRef/properties/offset": (-L.MAX_JOINT_OFFSET, L.MAX_JOINT_OFFSET),
        "/properties/model/properties/held/items/properties/target":
            (-L.MAX_HELD_TARGET, L.MAX_HELD_TARGET),
        "/properties/model/properties/held/items/properties/kp": KP,
        "/properties/model/properties/held/items/properties/kd": KD,
        "/properties/model/properties/start/properties/height": (0, L.MAX_START_HEIGHT),
        "/properties/model/properties/start/properties/pose/items/properties/angle":
            (-L.MAX_HELD_TARGET, L.MAX_HELD_TARGET),
        "/properties/model/properties/axis_tolerance": (0, L.MAX_AXIS_TOLERANCE),
        "/properties/model/properties/turn": (-L.MAX_TURN_DEG, L.MAX_TURN_DEG),
    },
    "composite": {
        "/properties/schedule/items/properties/until": TIME,
        "/properties/schedule/items/properties/durations/properties/*": TIME,
        "/properties/schedule/items/properties/gain_scale/properties/*": (L.MIN_GAIN_SCALE, L.MAX_GAIN_SCALE),
        "/properties/schedule/items/properties/heading": (-L.MAX_ANGLE, L.MAX_ANGLE),
        "/properties/schedule/items/properties/gains/properties/*/properties/kp": KP,
        "/properties/schedule/items/properties/gains/properties/*/properties/kd": KD,
    },
    "scenario": {
        "/properties/duration": TIME,
        "/properties/friction": (L.MIN_FRICTION, L.MAX_FRICTION),
        "/properties/start_noise": (0, L.MAX_START_NOISE),
        "/definitions/push/properties/at": (0, L.MAX_DURATION),
        "/definitions/push/properties/force": (-L.MAX_PUSH_FORCE, L.MAX_PUSH_FORCE),
        "/definitions/push/properties/duration": TIME,
        "/definitions/push/properties/every": TIME,
        "/definitions/push/properties/until": (0, L.MAX_DURATION),
        "/definitions/push/properties/angle": (-L.MAX_PUSH_ANGLE_DEG, L.MAX_PUSH_ANGLE_DEG),
        "/definitions/ball/properties/at": (0, L.MAX_DURATION),
        "/definitions/ball/properties/mass": (L.MIN_BALL_MASS, L.MAX_BALL_MASS),
        "/definitions/ball/properties/speed": (L.MIN_BALL_SPEED, L.MAX_BALL_SPEED),
        "/definitions/ball/properties/height": (L.MIN_BALL_HEIGHT, L.MAX_BALL_HEIGHT),
        "/definitions/ball/properties/radius": (L.MIN_BALL_RADIUS, L.MAX_BALL_RADIUS),
        "/definitions/terrain/properties/x": (L.MIN_TERRAIN_X, L.MAX_TERRAIN_X),
        "/definitions/terrain/properties/height": (-L.MAX_STEP_HEIGHT, L.MAX_STEP_HEIGHT),
        "/definitions/terrain/properties/degrees": (-L.MAX_SLOPE_DEG, L.MAX_SLOPE_DEG),
        # a perturbation kind's own bounds live in its module (fsmtool/perturb)
        "/definitions/treadmill/properties/speed": (0, treadmill.MAX_BELT_SPEED),
        "/definitions/treadmill/properties/left": (0, treadmill.MAX_BELT_SPEED),
        "/definitions/treadmill/properties/right": (0, treadmill.MAX_BELT_SPEED),
        "/definitions/treadmill/properties/ramp": (0, treadmill.MAX_RAMP),
    },
    "search": {
        "/properties/generations": (1, L.MAX_GENERATIONS),
        "/properties/population": (1, L.MAX_POPULATION),
        "/properties/sigma": (0, L.MAX_SIGMA),
        "/properties/duration": TIME,
        "/properties/seed": (0, L.MAX_SEED),
        "/properties/holdout_every": (1, L.MAX_GENERATIONS),
        # every declared term (fsmtool/spec/settings.py) has a weight, and no other term is in the schema
        **{f"{TERMS}/{name}": (0, L.MAX_WEIGHT) for name in settings.TERMS},
        **{f"{TERMS}/{name}/properties/weight": (0, L.MAX_WEIGHT) for name in settings.TERMS},
        f"{TERMS}/speed/properties/target": (0, L.MAX_SPEED),
        f"{TERMS}/distance/properties/allowance": (0, L.MAX_ALLOWANCE),
        "/$defs/parameter/properties/low": (-L.MAX_PARAMETER_VALUE, L.MAX_PARAMETER_VALUE),
        "/$defs/parameter/properties/high": (-L.MAX_PARAMETER_VALUE, L.MAX_PARAMETER_VALUE),
        "/$defs/parameter/properties/range": (1, L.MAX_GAIN_RANGE),
        "/$defs/parameter/properties/spread": (0, L.MAX_PARAMETER_VALUE),
        "/$defs/draw/properties/count": (1, L.MAX_SET_SCENARIOS),
        "/$defs/draw/properties/drop": (0, L.MAX_STEP_HEIGHT),
        "/$defs/draw/properties/step": (0, L.MAX_STEP_HEIGHT),
        "/$defs/draw/properties/slope": (0, L.MAX_SLOPE_DEG),
        "/$defs/draw/properties/spacing/items": (L.MIN_SPACING, L.MAX_SPACING),
        "/$defs/draw/properties/impulse/items": (0, L.MAX_DRAW_IMPULSE),
        "/$defs/draw/properties/at/items": (0, L.MAX_DURATION),
        "/$defs/draw/properties/duration": TIME,
        "/$defs/draw/properties/directions": (1, L.MAX_DIRECTIONS),
        "/properties/aggregate/oneOf/1": (0.5, 1),
    },
}
# Lists with a length bound of their own (the reader's node limit bounds every other list).
LISTS = {
    ("composite", "/properties/schedule"): L.MAX_SEGMENTS,
    ("scenario", "/properties/pushes"): L.MAX_PUSHES,
    ("scenario", "/properties/balls"): L.MAX_BALLS,
    ("scenario", "/properties/terrain"): L.MAX_TERRAIN,
    ("search", "/properties/parameters"): L.MAX_PARAMETERS,
    ("search", "/properties/scenarios/properties/training"): L.MAX_SCENARIOS,
    ("search", "/properties/scenarios/properties/heldout"): L.MAX_SCENARIOS,
    ("machine", "/properties/model/properties/passive"): L.MAX_STATED_JOINTS,
    ("machine", "/properties/model/properties/held"): L.MAX_STATED_JOINTS,
    ("machine", "/properties/model/properties/start/properties/pose"): L.MAX_STATED_JOINTS,
}


def _schema(name: str) -> dict:
    return json.loads((SCHEMAS / f"{name}.schema.json").read_text(encoding="utf-8"))


def _nodes(node, pointer: str = ""):
    """(pointer, node) of every schema object inside ``node``."""
    if isinstance(node, dict):
        yield pointer, node
        for key, value in node.items():
            yield from _nodes(value, f"{pointer}/{key}")
    elif isinstance(node, list):
        for i, value in enumerate(node):
            yield from _nodes(value, f"{pointer}/{i}")


def _numbers(schema: dict) -> dict[str, dict]:
    out = {}
    for pointer, node in _nodes(schema):
        types = node.get("type", [])
        types = types if isinstance(types, list) else [types]
        if "number" in types or "integer" in types:
            out[pointer] = node
    return out


def _bounds(node: dict) -> tuple[float | None, float | None]:
    low = node.get("minimum", node.get("exclusiveMinimum"))
    high = node.get("maximum", node.get("exclusiveMaximum"))
    return low, high


@pytest.mark.parametrize("name", FILE_SCHEMAS)
def test_every_number_has_finite_bounds(name):
    for pointer, node in _numbers(_schema(name)).items():
        low, high = _bounds(node)
        assert low is not None and high is not None, f"{name}{pointer} is unbounded"
        assert math.isfinite(low) and math.isfinite(high) and low < high, f"{name}{pointer}"


@pytest.mark.parametrize("name", FILE_SCHEMAS)
def test_schema_bounds_are_the_limits_module(name):
    numbers = _numbers(_schema(name))
    table = NUMBERS[name]
    for pointer, node in numbers.items():
        patterns = [p for p in table if fnmatch.fnmatchcase(pointer, p)]
        assert len(patterns) == 1, f"{name}{pointer}: no single entry in NUMBERS ({patterns})"
        assert _bounds(node) == table[patterns[0]], f"{name}{pointer}"
    for pattern in table:
        assert any(fnmatch.fnmatchcase(p, pattern) for p in numbers), f"{name}{pattern} matches nothing"


def test_the_search_schema_states_the_search_defaults():
    """The defaults the search schema's descriptions repeat are fsmtool/spec/settings.py's."""
    props = _schema("search")["properties"]
    assert props["method"]["enum"] == list(settings.METHODS)
    assert f"{settings.METHODS[0]}: the course project's random local search (default)" in \
        props["method"]["description"]
    assert f"within a factor of {settings.DEFAULT_RANGE:g}" in props["parameters"]["description"]
    allowance = props["objective"]["properties"]["distance"]["properties"]["allowance"]["description"]
    assert f"(default {settings.DRIFT_ALLOWANCE:g})" in allowance


def test_list_lengths_are_the_limits_module():
    for (name, pointer), most in LISTS.items():
        node = dict(_nodes(_schema(name)))[pointer]
        assert node["maxItems"] == most, f"{name}{pointer}"


@pytest.mark.parametrize("name", FILE_SCHEMAS)
def test_names_are_the_safe_pattern(name):
    schema = _schema(name)
    assert schema["properties"]["name"]["pattern"] == L.NAME_PATTERN
    for pointer, node in _nodes(schema):
        if pointer.endswith(("/state/properties/name", "/state/properties/next", "/properties/initial")):
            assert node["maxLength"] == L.MAX_NAME_LENGTH, f"{name}{pointer}"
            assert node["pattern"] == L.STATE_NAME_PATTERN, f"{name}{pointer}"


@pytest.mark.parametrize(("name", "good"), [
    ("walk", True), ("walk_run", True), ("jostled-start", True), ("v1.2", True), ("a" * 64, True),
    ("", False), ("a" * 65, False), ("../../escaped", False), ("/tmp/x/victim", False), ("a..b", False),
    (".hidden", False), ("-x", False), ("walk\n", False), ("x y", False), ("a/b", False), ("a\\b", False),
    ("wälk", False),
])
def test_safe_name(name, good):
    # searched as jsonschema does (re.search), where a bare $ would also match before a final newline
    assert (re.search(L.NAME_PATTERN, name) is not None) is good


@pytest.mark.parametrize(("name", "good"), [
    ("lift", True), ("stance_2", True), ("swing-up", True), ("_x", True), ("", True),  # "": minLength's
    ("-x", False), ("a.b", False), ("a b", False), ("lift\n", False), ("a\x1b[2J", False), ("l\x07", False),
    ("wälk", False), ("=cmd", False), ("@x", False),
])
def test_safe_state_name(name, good):
    assert (re.search(L.STATE_NAME_PATTERN, name) is not None) is good


def test_finite_within():
    assert L.finite_within(1, 0, 2) and L.finite_within(0.5, 0, 1)
    for bad in (math.inf, math.nan, -1, True, "1", None):
        assert not L.finite_within(bad, 0, 2)


def test_a_push_period_below_the_minimum_is_refused_not_enumerated():
    from fsmtool.errors import FsmtoolError
    from fsmtool.spec.scenario import Push

    for every in (1e-300, 1e-6, 0.0, -1.0, math.nan, math.inf):
        with pytest.raises(FsmtoolError, match="the period must be"):
            Push(at=0.0, force=1.0, every=every).times(10.0)


def test_push_repeats_stop_at_the_longest_run():
    from fsmtool.spec.scenario import Push

    times = Push(at=0.0, force=1.0, duration=L.MIN_TIME, every=L.MIN_TIME).times(math.inf)
    assert len(times) == L.MAX_PUSH_REPEATS
    assert times[-1][0] < L.MAX_DURATION


@pytest.mark.parametrize(("units", "value", "rule"), [
    ("radians", 7.0, "schema.maximum"), ("radians", -7.0, "schema.minimum"), ("degrees", 7.0, None),
    ("degrees", 400.0, "schema.maximum"), ("radians", 6.0, None),
])
def test_angles_are_held_to_a_turn_in_either_unit(units, value, rule):
    from fsmtool.load import load_data, parse_yaml

    text = (f"version: 1\nname: x\nunits: {units}\ngains: {{torso: {{kp: 1, kd: 1}}, hip: {{kp: 1, kd: 1}}, "
            "knee: {kp: 1, kd: 1}, ankle: {kp: 1, kd: 1}}\nstates:\n  - name: a\n    duration: 0.3\n"
            f"    targets: {{swing_hip: {value}}}\n")
    data, source, _ = parse_yaml(text, "m.yaml")
    findings = [f for f in load_data(data, source).findings if f.rule.startswith("schema.")]
    if rule is None:
        assert not findings, [f.render() for f in findings]
    else:
        assert [(f.rule, f.location.line) for f in findings] == [(rule, 8)], [f.render() for f in findings]
