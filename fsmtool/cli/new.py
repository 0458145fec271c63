"""``fsmtool new NAME``: a machine from a shipped one, its `$schema` line right for where it is written."""

from __future__ import annotations

import os
import re
from importlib import resources
from pathlib import Path

from fsmtool.errors import FsmtoolError, UsageError
from fsmtool.load.header import SCHEMA_LINE, schema_line

DEFAULT_TEMPLATE = "walk"
# Shipped machine files that are no starting point: a search's deliberately detuned start.
_NOT_TEMPLATES = ("searches",)


def _package_dir(name: str) -> Path:
    return Path(str(resources.files("fsmtool").joinpath(name)))


def templates() -> dict[str, Path]:
    """Shipped machine files by name ('walk', 'dm_walker/walk'): machines only, not composites or others."""
    from fsmtool.load.kinds import kind_of
    from fsmtool.load.yamlsafe import read_yaml

    root = _package_dir("machines")
    found = {}
    for path in sorted([*root.glob("*.yaml"), *root.glob("*/*.yaml")]):
        data, _, _ = read_yaml(path)
        if isinstance(data, dict) and kind_of(data) == "machine" and path.parent.name not in _NOT_TEMPLATES:
            found[path.relative_to(root).with_suffix("").as_posix()] = path
    return found


def add_parser(parser) -> None:
    names = ", ".join(templates())
    parser.add_argument("name", help="the machine's name: letters, digits, '_', '.', '-' (names runs/NAME)")
    parser.add_argument("--from", dest="template", default=DEFAULT_TEMPLATE, metavar="TEMPLATE",
                        help=f"the shipped machine to start from (default {DEFAULT_TEMPLATE}): {names}")
    parser.add_argument("--out", metavar="FILE",
                        help="the file to write (default NAME.yaml here; a folder: NAME.yaml in it); never "
                             "overwritten")


def machine_text(name: str, label: str, template: Path, out: Path) -> str:
    """The template's text with the name, the `$schema` line for ``out`` and where it comes from; the
    template's own description (its opening comments and `description:`, which tell how *it* was tuned)
    is replaced by one that asks for the new machine's."""
    from fsmtool.load.scalars import resolve_plain
    from fsmtool.load.yamlsafe import parse_yaml

    text = template.read_text(encoding="utf-8")
    _, source, _ = parse_yaml(text, str(template))
    position = source.keys.get("/name")
    if position is None or position.column != 1:
        raise FsmtoolError(f"template {template} has no top-level name line")  # a shipped file: never
    lines = text.split("\n")
    # a name YAML would read as a number or a boolean ('123', 'true') is quoted; names need no escaping
    lines[position.line - 1] = f"name: {name}" if isinstance(resolve_plain(name), str) else f"name: '{name}'"
    tops = sorted(p.line for k, p in source.keys.items() if k.count("/") == 1)  # top-level keys' lines
    described = source.keys.get("/description")
    if described is not None:  # its value runs to the next top-level key
        end = next((line for line in tops if line > described.line), len(lines) + 1)
        lines[described.line - 1:end - 1] = [
            "description: >-", f"  {name}: started from fsmtool's {label} by `fsmtool new`; say here what "
            "this gait does", "  and where its numbers come from."]
    first = min(tops) - 1  # the template's opening comments, above its first key, go
    lines = [line for i, line in enumerate(lines) if i >= first or not line.startswith("#")
             or SCHEMA_LINE.match(line)]
    text = "\n".join(lines)
    header = (f"{schema_line(out)}\n"
              f"# {name}: written by `fsmtool new` from fsmtool's {label}; edit its key poses,\n"
              "# durations and gains (docs/authoring.md).")
    text, count = SCHEMA_LINE.subn(lambda _: header, text, count=1)
    return text if count else header + "\n" + text


def _target(name: str, out: str | None) -> Path:
    path = Path(out) if out else Path(f"{name}.yaml")
    if path.is_dir():
        path = path / f"{name}.yaml"
    if path.exists() or path.is_symlink():
        raise UsageError(f"'{path}' exists; fsmtool new never overwrites a file (choose another --out)")
    if not path.parent.is_dir():
        raise UsageError(f"no such folder '{path.parent}' for '{path.name}'")
    return path


def run(args) -> int:
    from fsmtool.cli.checked import check_data
    from fsmtool.findings import Severity, quote
    from fsmtool.load import parse_yaml
    from fsmtool.spec.limits import NAME_PATTERN

    if not re.match(NAME_PATTERN, args.name):
        raise UsageError(f"machine name {quote(args.name)}: a name is 1-64 letters, digits, '_', '.' or '-', "
                         "starting with a letter or digit, without '..' (it names the folder runs/NAME)")
    shipped = templates()
    if args.template not in shipped:
        raise UsageError(f"no shipped machine {quote(args.template)}; choose one of: {', '.join(shipped)}")
    out = _target(args.name, args.out)
    text = machine_text(args.name, args.template, shipped[args.template], out)
    errors = [f for f in check_data(*parse_yaml(text, str(out))[:2])[1] if f.severity is Severity.ERROR]
    if errors:  # the template and the name were checked: this would be a bug of fsmtool's
        raise FsmtoolError(f"the machine written from {args.template} would be invalid: {errors[0].render()}")
    try:  # O_EXCL: a file that appeared since the check is not overwritten either
        fd = os.open(out, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o644)
    except FileExistsError:
        raise UsageError(f"'{out}' exists; fsmtool new never overwrites a file") from None
    except OSError as exc:
        raise UsageError(f"cannot write '{out}': {exc.strerror}") from None
    with os.fdopen(fd, "w", encoding="utf-8") as handle:
        handle.write(text)
    print(f"wrote {out} (machine '{args.name}' from {args.template}); next: fsmtool validate {out} && "
          f"fsmtool simulate {out}")
    return 0
