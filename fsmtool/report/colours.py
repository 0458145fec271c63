"""The report's colours: a state's colour from its name (the same in every report), the legs', the fall's.

A state's colour is a hash of "machine/state" into a fixed palette, so that "walk/lift" is the same colour
in the walk's report, in a composite's and in the next version's. Two states of one run that hash to the
same colour: the later name (alphabetically) takes the next free one, so no two states of a report share
a colour while the run has fewer states than the palette.
"""

from __future__ import annotations

import zlib

from fsmtool.spec.model import SIDE_NAMES

# matplotlib's tab20 without its greys (which read as "no state"): 18 light and dark pairs, as hex
PALETTE = ("#1f77b4", "#aec7e8", "#ff7f0e", "#ffbb78", "#2ca02c", "#98df8a", "#d62728", "#ff9896",
           "#9467bd", "#c5b0d5", "#8c564b", "#c49c94", "#e377c2", "#f7b6d2", "#bcbd22", "#dbdb8d",
           "#17becf", "#9edae5")
LEG = dict(zip(SIDE_NAMES, ("#2ca02c", "#ff7f0e"), strict=True))  # each leg in plots and in the video
FALL = "#c00000"  # the fall's mark, its label in the video and the page
# Which leg carries, as the strip along the top of a state band (hatching costs seconds on long runs)
STANCE_COLOUR = {**LEG, "both": "#7f7f7f"}
STANCE_MARK = {**{side: side[0].upper() for side in SIDE_NAMES}, "both": "L+R"}


def state_key(machine: str, state: str) -> str:
    """The name a state's colour is derived from."""
    return f"{machine}/{state}"


def preferred(key: str) -> int:
    """The palette slot of ``key`` alone: a stable hash (crc32, not Python's salted hash())."""
    return zlib.crc32(key.encode("utf-8")) % len(PALETTE)


def state_colours(keys) -> dict[str, str]:
    """Each key's colour: its preferred slot, or the next free one where an earlier key took it."""
    taken: dict[int, str] = {}
    out = {}
    for key in sorted(set(keys)):
        slot = preferred(key)
        for probe in range(len(PALETTE)):
            candidate = (slot + probe) % len(PALETTE)
            if candidate not in taken:
                slot = candidate
                break
        taken[slot] = key
        out[key] = PALETTE[slot]
    return out


def rgba(colour: str, alpha: float = 1.0) -> tuple[float, float, float, float]:
    """"#rrggbb" as an (r, g, b, a) tuple in [0, 1] (MuJoCo's geom_rgba)."""
    return (int(colour[1:3], 16) / 255, int(colour[3:5], 16) / 255, int(colour[5:7], 16) / 255, alpha)
