"""Scenario files: YAML -> schema -> Scenario spec, with the checks the schema cannot express."""

from __future__ import annotations

from fsmtool.findings import Finding, error, locate
from fsmtool.load.loaded import Loaded
from fsmtool.load.schema import sort_findings, validate_against_schema
from fsmtool.spec.scenario import PUSH_DIRECTIONS, Ball, BallSide, Push, Scenario, Terrain, TerrainKind
from fsmtool.spec.source import SourceMap

SCHEMA = "scenario"
# Each terrain kind's own key, and the other kind's key it must not carry.
TERRAIN_KEYS = {"step": ("height", "degrees"), "slope": ("degrees", "height")}


def load_scenario_data(data, source: SourceMap) -> Loaded:
    """Schema findings of parsed scenario data, then those of the rules the schema cannot express (the
    terrain's order, a push's repeats); the Scenario when it could be built. What a scenario asks of the
    model it runs on is checked above, where both are known (fsmtool/check/scenario.py)."""
    findings = validate_against_schema(data, SCHEMA, source)
    if any(f.rule != "schema.unknown-key" for f in findings):
        return Loaded(None, tuple(findings))
    findings += _semantics(data, source)
    if any(f.rule != "schema.unknown-key" for f in findings):
        return Loaded(None, tuple(sort_findings(findings)))
    return Loaded(build_scenario(data, source), tuple(sort_findings(findings)))


def _semantics(data: dict, source: SourceMap) -> list[Finding]:
    findings = []
    for i, raw in enumerate(data.get("terrain") or []):
        own, other = TERRAIN_KEYS[raw["kind"]]
        if own not in raw:
            findings.append(error(f"terrain[{i}] ({raw['kind']}) needs '{own}'", "scenario.terrain",
                                  locate(source, f"/terrain/{i}")))
        if other in raw:
            findings.append(error(f"terrain[{i}] is a {raw['kind']}: '{other}' belongs to a "
                                  f"{'slope' if raw['kind'] == 'step' else 'step'}", "scenario.terrain",
                                  locate(source, f"/terrain/{i}/{other}", at_key=True)))
    xs = [raw["x"] for raw in data.get("terrain") or []]
    for i in range(1, len(xs)):
        if xs[i] <= xs[i - 1]:
            findings.append(error(f"terrain[{i}] x = {xs[i]:g} m is not beyond terrain[{i - 1}] x = "
                                  f"{xs[i - 1]:g} m; list terrain changes in increasing x",
                                  "scenario.terrain-order", locate(source, f"/terrain/{i}/x")))
    for i, raw in enumerate(data.get("pushes") or []):
        duration, every = raw.get("duration", 0.1), raw.get("every")
        if every is not None and every < duration:
            findings.append(error(f"push {i + 1}: 'every' {every:g} s is shorter than its duration "
                                  f"{duration:g} s; repeats would overlap", "scenario.push-overlap",
                                  locate(source, f"/pushes/{i}/every")))
        if "direction" in raw and "angle" in raw:
            findings.append(error(f"push {i + 1} gives both 'direction' ({raw['direction']}) and 'angle' "
                                  f"({raw['angle']:g} deg); give one", "scenario.push-direction",
                                  locate(source, f"/pushes/{i}/angle", at_key=True)))
    return findings


def _push_angle(raw: dict) -> float:
    """[deg] a push's direction: its 'angle', its named 'direction', else forward (0)."""
    if "angle" in raw:
        return float(raw["angle"])
    return PUSH_DIRECTIONS[raw.get("direction", "forward")]


def build_scenario(data: dict, source: SourceMap | None = None) -> Scenario:
    """A Scenario from schema-valid data."""
    pushes = tuple(Push(at=float(p["at"]), force=float(p["force"]), duration=float(p.get("duration", 0.1)),
                        body=p.get("body", "torso"), every=p.get("every"), until=p.get("until"),
                        alternate=bool(p.get("alternate", False)), angle=_push_angle(p))
                   for p in data.get("pushes") or [])
    balls = tuple(Ball(at=float(b["at"]), mass=float(b.get("mass", 3.0)), speed=float(b.get("speed", 8.0)),
                       height=float(b.get("height", 1.2)), side=BallSide(b.get("from", "front")),
                       radius=float(b.get("radius", 0.1))) for b in data.get("balls") or [])
    terrain = tuple(Terrain(TerrainKind(t["kind"]), float(t["x"]), height=float(t.get("height", 0.0)),
                            degrees=float(t.get("degrees", 0.0))) for t in data.get("terrain") or [])
    return Scenario(name=data["name"], description=data.get("description", ""),
                    duration=data.get("duration"), friction=data.get("friction"),
                    start_noise=float(data.get("start_noise", 0.0)), pushes=pushes,
                    balls=balls, terrain=terrain, version=data["version"],
                    source=source if source is not None else SourceMap())
