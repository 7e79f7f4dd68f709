"""Strict reading of the recorder's CSV files: every error names the file, the line and the column."""
import csv
import math
import os
import re

import numpy as np


class RecordingError(Exception):
    """Bad or missing data in a recording folder (exit code 1)."""


INT = "int"      # int64: times [ns], sequence numbers, counters (exact, never through a float)
FLOAT = "float"  # float64, finite unless the table allows non-finite values
BOOL = "bool"    # 0/1 (also true/false), stored as bool
STR = "str"      # free text


class Table:
    """A CSV file as named numpy columns, one row per recorded sample (file order kept)."""

    def __init__(self, path, header, columns, n_rows):
        self.path = path
        self.header = header
        self.columns = columns
        self.n_rows = n_rows

    def __len__(self):
        return self.n_rows

    def __getitem__(self, name):
        return self.columns[name]

    def __contains__(self, name):
        return name in self.columns

    def stack(self, names):
        """Columns side by side as an (n_rows, len(names)) float array."""
        if self.n_rows == 0:
            return np.zeros((0, len(names)))
        return np.column_stack([np.asarray(self.columns[n], dtype=float) for n in names])


def _parse_bool(text):
    t = text.strip().lower()
    if t in ("1", "true"):
        return True
    if t in ("0", "false"):
        return False
    raise ValueError("expected 0 or 1")


def _parse_int(text):
    t = text.strip()
    if not re.fullmatch(r"[+-]?\d+", t):
        raise ValueError("expected an integer")
    return int(t)


def _parse_float(text, allow_nonfinite):
    value = float(text.strip())  # raises ValueError with a message of its own
    if not allow_nonfinite and not math.isfinite(value):
        raise ValueError("expected a finite number")
    return value


def read_table(path, schema, extra_pattern=None, min_extra=0, allow_nonfinite=False,
               empty_ok=False):
    """Reads one CSV file.

    schema: ordered {column name: INT | FLOAT | BOOL | STR} of the columns that must be in the
    header (any order; further columns are read as text and otherwise ignored).
    extra_pattern: (regex, type) for a numbered family such as q1..qN; at least min_extra of them.
    empty_ok: a file of zero bytes is a table with no columns and no rows (status.csv).
    Raises RecordingError naming the file, the line and the column.
    """
    name = os.path.basename(path)
    if not os.path.isfile(path):
        raise RecordingError(f"{path}: file not found")
    try:
        with open(path, newline="", encoding="utf-8") as stream:
            # escapechar: status messages are written with std::quoted (\" inside quotes).
            rows = list(csv.reader(stream, escapechar="\\"))
    except (OSError, UnicodeDecodeError, csv.Error) as err:
        raise RecordingError(f"{path}: cannot read: {err}") from err

    if not rows or all(not r for r in rows):
        if empty_ok:
            return Table(path, [], {c: np.zeros(0, dtype=_dtype(t)) for c, t in schema.items()}, 0)
        raise RecordingError(f"{path}: line 1: empty file, expected a header with columns "
                             + ",".join(schema))
    header = [h.strip() for h in rows[0]]
    for index, column in enumerate(header):
        if column == "":
            raise RecordingError(f"{path}: line 1: column {index + 1} has an empty name")
        if header.index(column) != index:
            raise RecordingError(f"{path}: line 1: column '{column}' appears twice")
    types = {}
    for column, kind in schema.items():
        if column not in header:
            raise RecordingError(f"{path}: line 1: missing column '{column}' (header: "
                                 f"{','.join(header)})")
        types[column] = kind
    if extra_pattern is not None:
        regex, kind = extra_pattern
        extra = [c for c in header if re.fullmatch(regex, c)]
        if len(extra) < min_extra:
            raise RecordingError(f"{path}: line 1: expected at least {min_extra} columns matching "
                                 f"'{regex}', found {len(extra)}")
        for c in extra:
            types[c] = kind
    for c in header:
        types.setdefault(c, STR)

    values = {c: [] for c in header}
    n_rows = 0
    for line_index, row in enumerate(rows[1:], start=2):
        if not row:  # a blank line (the last newline of a file, or a stray one)
            continue
        if len(row) != len(header):
            raise RecordingError(f"{path}: line {line_index}: {len(row)} fields, the header of "
                                 f"{name} has {len(header)}")
        for column, text in zip(header, row):
            kind = types[column]
            try:
                if kind == INT:
                    value = _parse_int(text)
                elif kind == FLOAT:
                    value = _parse_float(text, allow_nonfinite)
                elif kind == BOOL:
                    value = _parse_bool(text)
                else:
                    value = text
            except ValueError as err:
                raise RecordingError(f"{path}: line {line_index}, column '{column}': "
                                     f"bad value '{text}' ({err})") from None
            values[column].append(value)
        n_rows += 1

    columns = {}
    for c in header:
        dtype = _dtype(types[c])
        columns[c] = np.array(values[c], dtype=dtype) if values[c] else np.zeros(0, dtype=dtype)
    return Table(path, header, columns, n_rows)


def _dtype(kind):
    return {INT: np.int64, FLOAT: np.float64, BOOL: bool, STR: object}[kind]
