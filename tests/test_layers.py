"""The rooms of fsmtool and the order of imports between them (docs/architecture.md), read from the sources.

Every module of fsmtool/ is parsed, its imports collected wherever they are (at the top or inside a
function: a lazy import is an arrow all the same), and two rules are held: no module imports a room
above its own (nor a room beside it on the same floor), and no modules import each other in a circle.
"""

from __future__ import annotations

import ast
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
PACKAGE = ROOT / "fsmtool"

# The floors, lowest first; a room may import its own modules and any room on a lower floor, never one
# above nor one beside it. The package's own __init__ (its version) and the bundled models are data.
FLOORS = (
    ("fsmtool", "models"),
    ("errors",),
    ("findings",),
    ("reading",),
    ("spec",),
    ("perturb",),
    ("load", "body"),
    ("check", "interpreter"),
    ("analysis",),
    ("optimize", "report", "robust"),
    ("studio",),
    ("cli",),
    ("__main__",),
)
# Packages that make one room together: the interpreter and its native control step.
ROOM_OF_PACKAGE = {"sim": "interpreter", "native": "interpreter"}
# Lower rooms a room still may not import: the checks and the interpreter read specs, never files.
APART = {"check": ("load",), "interpreter": ("load",)}
def _module_name(path: Path) -> str:
    parts = list(path.relative_to(ROOT).with_suffix("").parts)
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


MODULES = {_module_name(p): p for p in sorted(PACKAGE.rglob("*.py"))}


def _room(module: str) -> str:
    parts = module.split(".")
    top = parts[1] if len(parts) > 1 else parts[0]
    return ROOM_OF_PACKAGE.get(top, top)


def _floor(room: str) -> int:
    return next(i for i, rooms in enumerate(FLOORS) if room in rooms)


def _imported(module: str, node: ast.AST) -> list[str]:
    """The fsmtool modules an import statement (or importlib.import_module("...")) of ``module`` names."""
    if isinstance(node, ast.Import):
        return [a.name for a in node.names]
    if isinstance(node, ast.ImportFrom):
        package = module if MODULES[module].name == "__init__.py" else module.rsplit(".", 1)[0]
        base = package.split(".")[:len(package.split(".")) - node.level + 1] if node.level else []
        source = ".".join(base + ([node.module] if node.module else []))
        # `from package import submodule` imports the submodule; `from module import name`, the module
        return [f"{source}.{a.name}" if f"{source}.{a.name}" in MODULES else source for a in node.names]
    called = getattr(node.func, "attr", getattr(node.func, "id", "")) if isinstance(node, ast.Call) else ""
    if called == "import_module" and node.args and isinstance(node.args[0], ast.Constant):
        return [node.args[0].value] if isinstance(node.args[0].value, str) else []
    return []


def _imports() -> list[tuple[str, str, int]]:
    """(importing module, imported module, line) of every import of an fsmtool module by another."""
    out = []
    for module, path in MODULES.items():
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            out += [(module, target, node.lineno) for target in _imported(module, node)
                    if target.split(".")[0] == "fsmtool" and target != module]
    return out


def _where(module: str, line: int) -> str:
    return f"{MODULES[module].relative_to(ROOT)}:{line}"


def _broken_rule(module: str, target: str) -> str | None:
    """Why ``module`` may not import ``target`` (a rule of FLOORS or APART), or None when it may."""
    room, theirs = _room(module), _room(target)
    if room == theirs:
        return None
    if theirs in APART.get(room, ()):
        return f"{room} may not import {theirs} (APART)"
    if _floor(theirs) >= _floor(room):
        where = "beside" if _floor(theirs) == _floor(room) else "above"
        return f"{room} (floor {_floor(room)}) may not import {theirs}, {where} it (floor {_floor(theirs)})"
    return None


def test_every_module_is_in_a_room_and_every_import_names_a_module():
    rooms = {room for floor in FLOORS for room in floor}
    assert not [m for m in MODULES if _room(m) not in rooms], "a package missing from FLOORS"
    unknown = [f"{_where(m, line)}: {target}" for m, target, line in _imports() if target not in MODULES]
    assert not unknown, "imports of no fsmtool module:\n" + "\n".join(unknown)


def test_no_module_imports_a_room_above_its_own():
    broken = []
    for module, target, line in _imports():
        rule = _broken_rule(module, target)
        if rule is not None:
            broken.append(f"{_where(module, line)}: {module} imports {target}: {rule}")
    assert not broken, "imports against the order of rooms:\n" + "\n".join(broken)


def _graph() -> dict[str, dict[str, int]]:
    """module -> {module it imports: the line of the first such import}."""
    graph: dict[str, dict[str, int]] = {m: {} for m in MODULES}
    for module, target, line in _imports():
        if target in MODULES:
            graph[module].setdefault(target, line)
    return graph


def _circles(graph: dict[str, dict[str, int]]) -> list[set[str]]:
    """The strongly connected components of more than one module (Tarjan's algorithm, without recursion)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    found = []
    for root in graph:
        if root in index:
            continue
        work = [(root, iter(graph[root]))]
        index[root] = low[root] = len(index)
        stack.append(root)
        on_stack.add(root)
        while work:
            node, successors = work[-1]
            for nxt in successors:
                if nxt not in index:
                    index[nxt] = low[nxt] = len(index)
                    stack.append(nxt)
                    on_stack.add(nxt)
                    work.append((nxt, iter(graph[nxt])))
                    break
                if nxt in on_stack:
                    low[node] = min(low[node], index[nxt])
            else:
                work.pop()
                if work:
                    low[work[-1][0]] = min(low[work[-1][0]], low[node])
                if low[node] == index[node]:
                    component = set()
                    while True:
                        member = stack.pop()
                        on_stack.discard(member)
                        component.add(member)
                        if member == node:
                            break
                    if len(component) > 1:
                        found.append(component)
    return found


def test_no_modules_import_each_other_in_a_circle():
    graph = _graph()
    circles = _circles(graph)
    lines = [f"{_where(m, graph[m][t])}: {m} imports {t}" for circle in circles for m in sorted(circle)
             for t in sorted(graph[m]) if t in circle]
    assert not circles, "modules importing each other in a circle:\n" + "\n".join(lines)


def test_the_circle_finder_finds_circles():
    graph = {"a": {"b": 1}, "b": {"c": 1}, "c": {"a": 1, "d": 1}, "d": {}, "e": {"e": 1}}
    assert _circles(graph) == [{"a", "b", "c"}]


