"""Strict reading of the recorder's CSV files: every error names the file, the line and the column."""
import csv
import io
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


# What read_table does with a row holding a non-finite number (NaN, inf) in a FLOAT column.
NONFINITE_REJECT = "reject"    # error naming file, line and column
NONFINITE_ALLOW = "allow"      # keep the row and its values
NONFINITE_EXCLUDE = "exclude"  # leave the row out, count it (a rejected sample a foreign writer sent)


class Table:
    """A CSV file as named numpy columns, one row per recorded sample (file order kept).

    excluded_lines: file line numbers of rows left out because they hold non-finite values
    (NONFINITE_EXCLUDE); partial_line: the line number of a last row cut short (a recorder killed
    mid-write), left out, or None; warnings: one sentence per such fact, for the report."""

    def __init__(self, path, header, columns, n_rows, excluded_lines=(), partial_line=None):
        self.path = path
        self.header = header
        self.columns = columns
        self.n_rows = n_rows
        self.excluded_lines = list(excluded_lines)
        self.partial_line = partial_line
        self.warnings = []
        name = os.path.basename(path)
        if partial_line is not None:
            self.warnings.append(f"{name}: line {partial_line}: last row cut short (recording ended "
                                 f"mid-write), left out")
        if self.excluded_lines:
            shown = ", ".join(str(n) for n in self.excluded_lines[:5])
            more = "" if len(self.excluded_lines) <= 5 else f" and {len(self.excluded_lines) - 5} more"
            self.warnings.append(f"{name}: {len(self.excluded_lines)} row(s) with non-finite values "
                                 f"(rejected samples, e.g. a NaN command) left out of the "
                                 f"statistics: line(s) {shown}{more}")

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
               empty_ok=False, partial_last_row_ok=False):
    """Reads one CSV file.

    schema: ordered {column name: INT | FLOAT | BOOL | STR} of the columns that must be in the
    header (any order; further columns are read as text and otherwise ignored).
    extra_pattern: (regex, type) for a numbered family such as q1..qN; at least min_extra of them.
    allow_nonfinite: False (or NONFINITE_REJECT), True (or NONFINITE_ALLOW), or
    NONFINITE_EXCLUDE: rows with a non-finite FLOAT are counted in Table.excluded_lines and left out.
    empty_ok: a file of zero bytes is a table with no columns and no rows (status.csv).
    partial_last_row_ok: a last line without its newline, or with too few fields, is a row cut
    short by a recorder killed mid-write: it is left out (Table.partial_line), not an error.
    Raises RecordingError naming the file, the line and the column.
    """
    if allow_nonfinite is True:
        allow_nonfinite = NONFINITE_ALLOW
    elif allow_nonfinite is False:
        allow_nonfinite = NONFINITE_REJECT
    if allow_nonfinite not in (NONFINITE_REJECT, NONFINITE_ALLOW, NONFINITE_EXCLUDE):
        raise ValueError(f"allow_nonfinite: unknown mode {allow_nonfinite!r}")
    name = os.path.basename(path)
    if not os.path.isfile(path):
        raise RecordingError(f"{path}: file not found")
    try:
        with open(path, newline="", encoding="utf-8") as stream:
            text = stream.read()
        # RFC 4180 quoting (the recorder doubles a quote inside a quoted field).
        rows = list(csv.reader(io.StringIO(text, newline="")))
    except (OSError, UnicodeDecodeError, csv.Error) as err:
        raise RecordingError(f"{path}: cannot read: {err}") from err
    partial_line = None
    if partial_last_row_ok and len(rows) > 1 and text and not text.endswith("\n"):
        partial_line = len(rows)  # the last line has no newline: cut short, whatever it holds
        rows = rows[:-1]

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
    excluded = []
    for line_index, row in enumerate(rows[1:], start=2):
        if not row:  # a blank line (the last newline of a file, or a stray one)
            continue
        if len(row) != len(header) and partial_last_row_ok and line_index == len(rows) \
                and len(row) < len(header):
            partial_line = line_index
            continue
        if len(row) != len(header):
            raise RecordingError(f"{path}: line {line_index}: {len(row)} fields, the header of "
                                 f"{name} has {len(header)}")
        parsed = []
        finite = True
        for column, text in zip(header, row):
            kind = types[column]
            try:
                if kind == INT:
                    value = _parse_int(text)
                elif kind == FLOAT:
                    value = _parse_float(text, allow_nonfinite != NONFINITE_REJECT)
                    finite = finite and math.isfinite(value)
                elif kind == BOOL:
                    value = _parse_bool(text)
                else:
                    value = text
            except ValueError as err:
                raise RecordingError(f"{path}: line {line_index}, column '{column}': "
                                     f"bad value '{text}' ({err})") from None
            parsed.append(value)
        if not finite and allow_nonfinite == NONFINITE_EXCLUDE:
            excluded.append(line_index)
            continue
        for column, value in zip(header, parsed):
            values[column].append(value)
        n_rows += 1

    columns = {}
    for c in header:
        dtype = _dtype(types[c])
        columns[c] = np.array(values[c], dtype=dtype) if values[c] else np.zeros(0, dtype=dtype)
    return Table(path, header, columns, n_rows, excluded, partial_line)


def _dtype(kind):
    return {INT: np.int64, FLOAT: np.float64, BOOL: bool, STR: object}[kind]
