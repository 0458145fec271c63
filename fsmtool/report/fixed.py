"""Numbers as fixed-point decimal text, vectorised: a block of rows of a CSV in a few numpy operations.

Python's %-formatting costs about 0.15 us a number, which made a 20 s run's timeseries.csv (1.4 million
numbers) a third of a second; here a block's cells are looked up at once, three digits at a time, in a
table of every 3-digit string into a (rows, cells, characters) array, and the characters kept are cut
out with one mask.
A cell is ``-``, the integer digits without leading zeros, then ``.`` and the decimals without trailing
zeros (none, and no point, when they are all zero); a NaN is an empty cell.
"""

from __future__ import annotations

import re
from functools import lru_cache

import numpy as np

from fsmtool.findings import printable

PART = 3  # digits of a table entry; a number is two entries before the point and two after
MAX_DECIMALS = 2 * PART  # the most decimals a column may have
LIMIT = 10.0 ** (2 * PART) - 1  # numbers this large (or infinite) are not fixed_cells' (``fits``)
MINUS, POINT, ZERO = ord("-"), ord("."), ord("0")
SLOTS = 2 * PART + 1  # 0 to 6 integer digits, 0 to 6 decimals
NAN_CODE = 2 * SLOTS * SLOTS  # a cell's code: (minus * SLOTS + integer digits) * SLOTS + decimals; a NaN's
# A CSV cell starting with one of these is a formula to a spreadsheet (OWASP's CSV injection; a tab and a CR
# are escaped by printable() before the test), unless it is a number such as -0.5 or +3e-4.
FORMULA_START = ("=", "+", "-", "@")
NUMBER = re.compile(r"[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?")


@lru_cache(maxsize=1)
def _tables() -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The PART digits of every integer below 10**PART (leading zeros kept), how many digits it has (0 for
    0) and how many are left once trailing zeros go (0 for 0)."""
    n = np.arange(10 ** PART)
    digits = np.stack([(n // 10 ** (PART - 1 - j)) % 10 for j in range(PART)], axis=1).astype(np.uint8)
    length = np.array([len(str(v)) if v else 0 for v in n.tolist()], np.int8)
    kept = np.array([len(f"{v:0{PART}d}".rstrip("0")) for v in n.tolist()], np.int8)
    return digits + ZERO, length, kept


def _halves(values: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    return np.divmod(values, 10 ** PART)


def text_cell(text: str) -> str:
    """A text cell of a CSV made safe: control characters escaped (fsmtool.findings.printable), and a cell
    a spreadsheet would run as a formula (one starting with '=', '+', '-' or '@' that is not a number)
    prefixed with "'". Numbers never go through here: fixed_cells writes them, and no number is a formula."""
    text = printable(text)
    return "'" + text if text[:1] in FORMULA_START and not NUMBER.fullmatch(text) else text


def text_cells(texts: list[bytes]) -> tuple[np.ndarray, np.ndarray]:
    """(characters, mask) of byte strings padded to one width: row i of both is ``texts[i]``."""
    width = max((len(t) for t in texts), default=0)
    chars = np.zeros((len(texts), width), np.uint8)
    mask = np.zeros((len(texts), width), bool)
    for i, t in enumerate(texts):
        chars[i, :len(t)] = np.frombuffer(t, np.uint8)
        mask[i, :len(t)] = True
    return chars, mask


def fixed_cells(values: np.ndarray, decimals: np.ndarray, separators: bytes) -> tuple[np.ndarray, np.ndarray]:
    """(characters, mask) of a (rows, cells) block, each row laid out cell after cell, ``separators[k]``
    after cell k; cell k with ``decimals[k]`` (0 to MAX_DECIMALS). Every value must be NaN or below LIMIT
    in magnitude (``fits``)."""
    digits, length, kept = _tables()
    rows, cells = values.shape
    nan = np.isnan(values)
    decimals = np.asarray(decimals, np.int64)
    scaled = np.rint(np.abs(np.where(nan, 0.0, values)) * 10.0 ** decimals).astype(np.int64)
    whole, frac = np.divmod(scaled, 10 ** decimals)
    frac = frac * 10 ** (MAX_DECIMALS - decimals)  # every column's decimals as MAX_DECIMALS digits
    (w_hi, w_lo), (f_hi, f_lo) = _halves(whole), _halves(frac)
    int_len = np.where(w_hi > 0, length[w_hi] + PART, np.maximum(length[w_lo], 1))  # "0" has one digit
    shown = np.where(f_lo > 0, kept[f_lo] + PART, kept[f_hi])
    width = 2 * PART  # integer digits, and decimals
    chars = np.empty((rows, cells, 2 * width + 3), np.uint8)  # sign, integer, point, decimals, separator
    chars[..., 0] = MINUS
    for at, part in ((1, w_hi), (1 + PART, w_lo), (2 + width, f_hi), (2 + width + PART, f_lo)):
        chars[..., at:at + PART] = np.take(digits, part, axis=0)  # take: 20 times faster than []
    chars[..., 1 + width] = POINT
    chars[..., -1] = np.frombuffer(separators, np.uint8)
    minus = (values < 0) & (scaled > 0)  # no "-0"
    code = np.where(nan, NAN_CODE, (minus * SLOTS + int_len) * SLOTS + shown)
    return chars.reshape(rows, -1), np.take(_cell_masks(), code, axis=0).reshape(rows, -1)


@lru_cache(maxsize=1)
def _cell_masks() -> np.ndarray:
    """The characters a cell keeps, by its code (minus, integer digits, decimals): (99, 2 * 2 PART + 3)."""
    width = 2 * PART
    masks = np.zeros((NAN_CODE + 1, 2 * width + 3), bool)
    for minus in (0, 1):
        for int_len in range(width + 1):
            for shown in range(MAX_DECIMALS + 1):
                row = masks[(minus * SLOTS + int_len) * SLOTS + shown]
                row[0] = minus
                row[1 + width - int_len:1 + width] = True
                row[1 + width] = shown > 0
                row[2 + width:2 + width + shown] = True
    masks[:, -1] = True  # the separator, a NaN's too
    return masks


def fits(values: np.ndarray) -> bool:
    """Whether every value is NaN or a finite number below LIMIT in magnitude: what fixed_cells takes."""
    return bool(np.all(np.isnan(values) | (np.abs(values) < LIMIT)))
