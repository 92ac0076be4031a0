"""Scalar tables (design, dimensions, objectives): Parquet with column units in the file's metadata, and CSV.

The writers take a pandas DataFrame, or plain Python: a list of row dicts (Parquet) or a dict of columns (CSV).
The per-profile simulation jobs write their one-row tables and curves the plain way, so that they do not
import pandas: about 0.4 s of every such job's start (BENCHMARKS.md). Both ways give the same file: the same
column types, NaN stored as null, the CSV's floats as ``%.10g`` and NaN as an empty field
(``tests/test_tables.py``)."""

from __future__ import annotations

import json
import os

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq

from wpfts.files import atomic_path

UNITS_KEY = b"wpfts.units"
FLOAT_FORMAT = "%.10g"


def _table_from_rows(rows: list[dict]) -> pa.Table:
    """A pyarrow table from row dicts (all with the same keys, in the same order): each column's type as
    pyarrow infers it from the values, NaN as null, as ``pa.Table.from_pandas`` of the rows' DataFrame."""
    if not rows:
        raise ValueError("write_parquet: no rows (a table needs at least one row to know its columns)")
    names = list(rows[0])
    for i, r in enumerate(rows):
        if list(r) != names:
            raise ValueError(f"write_parquet: row {i} has columns {list(r)}, row 0 has {names}")
    columns = []
    for k in names:
        values = [r[k] for r in rows]
        column = _plain_column(values)
        if column is None:
            # the type from the values first: a lone NaN is a float64 column with a null, not a column of
            # nulls; text as large_string, as from_pandas stores an object column
            kind = pa.array(values).type
            kind = pa.large_string() if kind == pa.string() else kind
            column = pa.array(values, type=kind, from_pandas=True)
        columns.append(column)
    return pa.Table.from_arrays(columns, names=names)


def _plain_column(values: list) -> pa.Array | None:
    """The column of ``values`` built from its buffers when they are all of one plain kind (flags; Python or
    int64 integers; Python or float64 numbers, NaN as null; text), as ``pa.array`` infers and stores them;
    None for any other mix. Why: ``pa.array`` on a list imports pandas to ask whether it is a pandas object,
    about 0.4 s of every simulation job that writes its row."""
    n = len(values)
    if all(isinstance(v, (bool, np.bool_)) for v in values):
        bits = np.packbits(np.array(values, dtype=bool), bitorder="little")
        return pa.Array.from_buffers(pa.bool_(), n, [None, pa.py_buffer(bits)])
    if all(type(v) in (int, np.int64) for v in values) and all(-(2**63) <= v < 2**63 for v in values):
        return pa.Array.from_buffers(pa.int64(), n, [None, pa.py_buffer(np.array(values, dtype=np.int64))])
    if all(type(v) in (float, np.float64) for v in values):
        data = np.array(values, dtype=np.float64)
        null = np.isnan(data)
        valid = pa.py_buffer(np.packbits(~null, bitorder="little")) if null.any() else None
        return pa.Array.from_buffers(pa.float64(), n, [valid, pa.py_buffer(data)], null_count=int(null.sum()))
    if all(type(v) is str for v in values):
        text = [v.encode() for v in values]
        offsets = np.concatenate(([0], np.cumsum([len(t) for t in text]))).astype(np.int64)
        return pa.Array.from_buffers(pa.large_string(), n, [None, pa.py_buffer(offsets), pa.py_buffer(b"".join(text))])
    return None


def write_parquet(rows, path: str | os.PathLike, units: dict[str, str]) -> None:
    """Write ``rows`` (a DataFrame, or a list of row dicts) to Parquet (atomically) with ``units``
    (column -> unit string) in the schema metadata."""
    if isinstance(rows, list):
        table = _table_from_rows(rows)
    else:
        table = pa.Table.from_pandas(rows, preserve_index=False)
    meta = dict(table.schema.metadata or {})
    meta[UNITS_KEY] = json.dumps(units).encode()
    table = table.replace_schema_metadata(meta)
    with atomic_path(path) as tmp:
        pq.write_table(table, tmp)


def read_parquet(path: str | os.PathLike):
    """Read a table written by :func:`write_parquet`; returns (pandas DataFrame, units)."""
    table = pq.read_table(path)
    meta = table.schema.metadata or {}
    units = json.loads(meta[UNITS_KEY].decode()) if UNITS_KEY in meta else {}
    return table.to_pandas(), units


def _csv_field(column: np.ndarray) -> np.ndarray:
    """One column's CSV fields as pandas' ``to_csv(float_format="%.10g")`` writes them."""
    if column.dtype.kind == "f":
        out = np.char.mod(FLOAT_FORMAT, column).astype(object)
        out[np.isnan(column)] = ""
        return out
    if column.dtype.kind in "iub":
        return column.astype(str)
    raise TypeError(f"write_csv_table: a column of dtype {column.dtype} (numbers only; pass a DataFrame)")


def as_in_csv(column) -> np.ndarray:
    """A float column as :func:`write_csv_table` writes it and :func:`read_csv_columns` reads it back (10
    significant digits): for a number computed from a table that another job reads from its CSV file."""
    return np.char.mod(FLOAT_FORMAT, np.asarray(column, float)).astype(float)


def _csv_lines(columns: dict) -> list[str]:
    arrays = {k: np.asarray(v) for k, v in columns.items()}
    lengths = {k: a.shape for k, a in arrays.items()}
    if len(set(lengths.values())) > 1 or any(len(s) != 1 for s in lengths.values()):
        raise ValueError(f"write_csv_table: the columns must be 1-D and of one length, got shapes {lengths}")
    fields = [_csv_field(a) for a in arrays.values()]
    return [",".join(arrays), *(",".join(r) for r in zip(*fields))]


def write_csv_table(table, path: str | os.PathLike, header: str = "") -> None:
    """Write a table (a DataFrame, or a dict of numeric 1-D columns) as CSV (atomically), with optional
    ``# ...`` header lines."""
    lines = _csv_lines(table) if isinstance(table, dict) else None  # bad columns: an error before any file
    with atomic_path(path) as tmp:
        with open(tmp, "w") as f:
            for line in header.splitlines():
                f.write(f"# {line}\n")
            if lines is not None:
                f.write("".join(line + "\n" for line in lines))
            else:
                table.to_csv(f, index=False, float_format=FLOAT_FORMAT)


def read_csv_columns(path: str | os.PathLike) -> dict[str, np.ndarray]:
    """The numeric columns of a CSV written by :func:`write_csv_table` (``#`` lines skipped, an empty field
    NaN), without pandas."""
    with open(path) as f:
        lines = [line.rstrip("\n") for line in f if not line.startswith("#")]
    if not lines:
        raise ValueError(f"'{path}': no header line")
    names = lines[0].split(",")
    rows = [line.split(",") for line in lines[1:] if line]
    if (bad := next((i for i, r in enumerate(rows) if len(r) != len(names)), None)) is not None:
        raise ValueError(f"'{path}': data row {bad + 1} has {len(rows[bad])} fields, the header {len(names)}")
    data = np.array([[float(v) if v else np.nan for v in r] for r in rows], dtype=float).reshape(-1, len(names))
    return {k: data[:, i] for i, k in enumerate(names)}
