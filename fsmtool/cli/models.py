"""``fsmtool models``: the bundled biped models and where their MJCF files are."""

from __future__ import annotations

import json


def add_parser(parser) -> None:
    parser.add_argument("--json", action="store_true", help="print a JSON list")


def run(args) -> int:
    from fsmtool.body.locate import bundled_names as list_models
    from fsmtool.body.locate import bundled_path as model_path
    from fsmtool.spec.model import is_spatial

    rows = [{"name": name, "kind": "3d" if is_spatial(name) else "planar", "path": str(model_path(name))}
            for name in list_models()]
    if args.json:
        print(json.dumps(rows, indent=2))
        return 0
    width = max(len(r["name"]) for r in rows)
    for row in rows:
        print(f"{row['name']:<{width}}  {row['kind']:<6}  {row['path']}")
    print("\nOpen one in MuJoCo's viewer: python -m mujoco.viewer --mjcf=PATH")
    return 0
