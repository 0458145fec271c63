"""YAML events to plain data: PyYAML's safe parser's event stream built into dicts, lists and scalars with
the position of every key and value, every problem a Finding.

Building from events rather than with PyYAML's constructors means nothing is ever constructed from a tag,
an alias is counted as the nodes it expands to, and nesting is a stack of frames, not recursion.
fsmtool/load/yamlsafe.py drives it and words the parser's own errors.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from yaml import events

from fsmtool.findings import Finding, Location, error, quote
from fsmtool.load.scalars import MAX_INT_DIGITS, escape_pointer, is_integer, resolve_plain
from fsmtool.spec.source import Position

# Limits that keep a hostile file cheap: an alias bomb expands to millions of nodes from a few lines.
MAX_NODES = 10_000  # nodes after alias expansion
MAX_DEPTH = 64  # nesting of mappings and lists

_CORE = "tag:yaml.org,2002:"
_ALLOWED_TAGS = {_CORE + t for t in ("str", "int", "float", "bool", "null", "seq", "map")}


class Stop(Exception):
    """Parsing cannot go on (the finding is already recorded)."""


@dataclass
class _Frame:
    kind: str  # "map" or "seq"
    container: dict | list
    pointer: str
    anchor: str | None
    size: int = 1
    key: str | None = None  # a mapping's pending key
    key_pos: Position | None = None
    merge_pending: bool = False  # the pending key is a `<<` merge key
    seen: dict = field(default_factory=dict)  # key -> Position of its first occurrence
    merges: list = field(default_factory=list)  # mappings given by `<<` merge keys


def mark_position(mark) -> Position:
    """A PyYAML mark (0-based) as a Position (1-based line and column)."""
    return Position(mark.line + 1, mark.column + 1)


def _show_tag(tag: str) -> str:
    return "!!" + tag[len(_CORE):] if tag.startswith(_CORE) else tag


class Builder:
    """Turns a YAML event stream into plain data (no recursion, so deep nesting cannot crash it)."""

    def __init__(self, file: str):
        self.file = file
        self.findings: list[Finding] = []
        self.fatal = False  # a finding that makes the data unusable
        self.keys: dict[str, Position] = {}
        self.values: dict[str, Position] = {}
        self.stack: list[_Frame] = []
        self.anchors: dict[str, tuple] = {}  # name -> (value, node count, pointer of its definition)
        self.open_anchors: set[str] = set()  # anchors of containers still being read (recursion)
        self.nodes = 0
        self.expanded = 0  # of those nodes, how many came from aliases
        self.documents = 0
        self.root = None

    def fail(self, message: str, rule: str, pos: Position, *, stop: bool = False, fatal: bool = True) -> None:
        self.findings.append(error(message, rule, Location(self.file, pos.line, pos.column, "")))
        self.fatal = self.fatal or fatal
        if stop:
            raise Stop

    def count(self, n: int, pos: Position, *, alias: bool = False) -> None:
        self.nodes += n
        self.expanded += n if alias else 0
        if self.nodes > MAX_NODES:
            # the reason said is the one that holds: plain keys by the ten thousand are no alias bomb
            why = "expands to more than {} nodes (alias bombs are refused)" if self.expanded else \
                "has more than {} nodes (keys, values and list items; fsmtool's files have a few hundred)"
            self.fail(f"the document {why.format(MAX_NODES)}", "yaml.too-large", pos, stop=True)

    # -- placing a value into its parent ------------------------------------------------------------
    def child_pointer(self, pos: Position) -> str | None:
        """The pointer of the next value in the current container, or None if it is a mapping key."""
        if not self.stack:
            return ""
        top = self.stack[-1]
        if top.kind == "seq":
            return f"{top.pointer}/{len(top.container)}"
        if top.key is None:
            return None
        return f"{top.pointer}/{escape_pointer(top.key)}"

    def place(self, value, size: int, pointer: str, pos: Position) -> None:
        self.values[pointer] = pos
        if not self.stack:
            self.root = value
            return
        top = self.stack[-1]
        top.size += size
        if top.kind == "seq":
            top.container.append(value)
            return
        if top.merge_pending:
            self.add_merge(top, value, pos)
        else:
            top.container[top.key] = value
        top.key, top.merge_pending = None, False

    def add_key(self, text: str, pos: Position, merge: bool) -> None:
        top = self.stack[-1]
        if merge:
            top.key, top.key_pos, top.merge_pending = "<<", pos, True
            return
        if text in top.seen:
            first = top.seen[text]
            self.fail(f"duplicate key {quote(text)} (first at line {first.line}, column {first.column})",
                      "yaml.duplicate-key", pos, fatal=False)  # the data stays usable: the last value wins
        else:
            top.seen[text] = pos
        top.key, top.key_pos = text, pos
        self.keys[f"{top.pointer}/{escape_pointer(text)}"] = pos

    def add_merge(self, top: _Frame, value, pos: Position) -> None:
        sources = value if isinstance(value, list) else [value]
        if not all(isinstance(s, dict) for s in sources):
            self.fail("a merge key '<<' takes a mapping or a list of mappings", "yaml.merge", pos)
            return
        top.merges.extend((s, pos, top.key_pos) for s in sources)

    def finish_merges(self, frame: _Frame) -> None:
        for source, pos, key_pos in frame.merges:
            for key, value in source.items():
                if key not in frame.container:
                    frame.container[key] = value
                    pointer = f"{frame.pointer}/{escape_pointer(key)}"
                    self.keys[pointer] = key_pos
                    self.values[pointer] = pos

    # -- events -------------------------------------------------------------------------------------
    def check_tag(self, tag: str | None, pos: Position) -> bool:
        if tag is None or tag == "!" or tag in _ALLOWED_TAGS:
            return True
        self.fail(f"tag {quote(_show_tag(tag))} is not allowed: machine files hold plain data "
                  "(mappings, lists, strings, numbers, booleans)", "yaml.tag", pos)
        return False

    def scalar(self, ev: events.ScalarEvent) -> None:
        pos = mark_position(ev.start_mark)
        self.count(1, pos)
        tag_ok = self.check_tag(ev.tag, pos)
        pointer = self.child_pointer(pos)
        if pointer is None:  # a mapping key: always its text, never a number or a boolean
            self.remember_anchor(ev.anchor, ev.value, 1, None)
            self.add_key(ev.value, pos, merge=ev.value == "<<" and ev.style is None and ev.tag is None)
            return
        if not tag_ok:
            value = None
        elif ev.style is not None or ev.tag in ("!", _CORE + "str"):
            value = ev.value
        else:
            value = self.plain(ev.value, pos)
            if ev.tag is not None and ev.tag != "!":
                value = self.tagged(ev.tag, value, ev.value, pos)
        self.remember_anchor(ev.anchor, value, 1, pointer)
        self.place(value, 1, pointer, pos)

    def plain(self, text: str, pos: Position):
        if len(text) > MAX_INT_DIGITS and is_integer(text):
            self.fail(f"an integer of {len(text)} digits; fsmtool reads at most {MAX_INT_DIGITS}",
                      "yaml.too-large", pos)
            return None
        return resolve_plain(text)

    def tagged(self, tag: str, value, text: str, pos: Position):
        want = {"int": int, "float": (int, float), "bool": bool, "null": type(None)}.get(tag[len(_CORE):])
        if want is None or (isinstance(value, want) and not (want is int and isinstance(value, bool))):
            return float(value) if tag.endswith("float") and isinstance(value, int) else value
        self.fail(f"{quote(text)} is not a valid {quote(_show_tag(tag))}", "yaml.tag", pos)
        return None

    def start(self, ev, kind: str) -> None:
        pos = mark_position(ev.start_mark)
        self.count(1, pos)
        self.check_tag(ev.tag, pos)
        pointer = self.child_pointer(pos)
        if pointer is None:
            self.fail("a mapping key must be a plain name, not a " + ("mapping" if kind == "map" else "list"),
                      "yaml.key-type", pos, stop=True)
        if len(self.stack) >= MAX_DEPTH:
            self.fail(f"nesting deeper than {MAX_DEPTH} levels", "yaml.too-deep", pos, stop=True)
        self.values[pointer] = pos
        if ev.anchor is not None:
            self.open_anchors.add(ev.anchor)
        self.stack.append(_Frame(kind, {} if kind == "map" else [], pointer, ev.anchor))

    def end(self) -> None:
        frame = self.stack.pop()
        if frame.kind == "map":
            self.finish_merges(frame)
        if frame.anchor is not None:
            self.open_anchors.discard(frame.anchor)
            self.remember_anchor(frame.anchor, frame.container, frame.size, frame.pointer)
        self.place(frame.container, frame.size, frame.pointer, self.values[frame.pointer])

    def remember_anchor(self, anchor: str | None, value, size: int, pointer: str | None) -> None:
        if anchor is not None:
            self.anchors[anchor] = (value, size, pointer)

    def alias(self, ev: events.AliasEvent) -> None:
        pos = mark_position(ev.start_mark)
        pointer = self.child_pointer(pos)
        if ev.anchor in self.open_anchors:
            self.fail(f"recursive alias {quote('*' + ev.anchor)} (it refers to a node that contains it)",
                      "yaml.alias", pos, stop=True)
        if ev.anchor not in self.anchors:
            self.fail(f"undefined alias {quote('*' + ev.anchor)}", "yaml.alias", pos, stop=True)
        value, size, origin = self.anchors[ev.anchor]
        self.count(size, pos, alias=True)
        if pointer is None:
            if not isinstance(value, str):
                self.fail("a mapping key must be a plain name", "yaml.key-type", pos, stop=True)
            self.add_key(value, pos, merge=False)
            return
        merging = bool(self.stack) and self.stack[-1].merge_pending
        if origin is not None and not merging:
            self.copy_positions(origin, pointer)
        self.place(value, size, pointer, pos)

    def copy_positions(self, origin: str, pointer: str) -> None:
        """Findings inside an aliased value point at its definition (the anchor)."""
        for table in (self.keys, self.values):
            inner = [(p, q) for p, q in table.items() if p.startswith(origin + "/")]
            for p, q in inner:
                table[pointer + p[len(origin):]] = q

    def feed(self, ev) -> None:
        if isinstance(ev, events.ScalarEvent):
            self.scalar(ev)
        elif isinstance(ev, events.MappingStartEvent):
            self.start(ev, "map")
        elif isinstance(ev, events.SequenceStartEvent):
            self.start(ev, "seq")
        elif isinstance(ev, (events.MappingEndEvent, events.SequenceEndEvent)):
            self.end()
        elif isinstance(ev, events.AliasEvent):
            self.alias(ev)
        elif isinstance(ev, events.DocumentStartEvent):
            self.documents += 1
            if self.documents > 1:
                self.fail("a file holds one YAML document; a second one starts here",
                          "yaml.multi-document", mark_position(ev.start_mark), stop=True)
