"""The table writers: plain Python rows and columns (the simulation jobs, which do not import pandas) give
the same files as DataFrames (issue 22: objective tables bit for bit unchanged by the overhead work)."""

import numpy as np
import pandas as pd
import pyarrow.parquet as pq
import pytest

from wpfts.tables import read_csv_columns, read_parquet, write_csv_table, write_parquet

# every kind of value the one-row tables hold: Python and numpy numbers, flags, text, missing values
ROW = {
    "pid": "s01",
    "v_cr": 281.07,
    "RD": np.float64(0.0579),
    "y_max": np.float32(0.1),
    "steps": 3,
    "n": np.int64(4),
    "n32": np.int32(7),
    "ok": True,
    "hunting": np.bool_(False),
    "note": None,
    "wear_depth": float("nan"),
    "CCI": np.float64("nan"),
    "status": "ok",
    "limit": np.inf,
}


def test_parquet_from_rows_is_the_dataframe_file(tmp_path):
    units = {"v_cr": "km/h", "RD": "nm"}
    write_parquet([ROW], tmp_path / "rows.parquet", units)
    write_parquet(pd.DataFrame([ROW]), tmp_path / "frame.parquet", units)
    a, ua = read_parquet(tmp_path / "rows.parquet")
    b, ub = read_parquet(tmp_path / "frame.parquet")
    pd.testing.assert_frame_equal(a, b, check_exact=True)
    assert ua == ub == units
    sa, sb = pq.read_schema(tmp_path / "rows.parquet"), pq.read_schema(tmp_path / "frame.parquet")
    assert [(f.name, f.type) for f in sa] == [(f.name, f.type) for f in sb]
    for name in ("wear_depth", "CCI"):  # NaN stored as null both ways
        assert pq.read_table(tmp_path / "rows.parquet").column(name).null_count == 1
        assert pq.read_table(tmp_path / "frame.parquet").column(name).null_count == 1


def test_parquet_rows_must_share_their_columns(tmp_path):
    with pytest.raises(ValueError, match="row 1 has columns"):
        write_parquet([{"a": 1.0, "b": 2.0}, {"b": 2.0, "a": 1.0}], tmp_path / "x.parquet", {})
    with pytest.raises(ValueError, match="no rows"):
        write_parquet([], tmp_path / "x.parquet", {})
    assert not (tmp_path / "x.parquet").exists()


def test_csv_from_columns_is_the_dataframe_file(tmp_path):
    cols = {
        "y_mm": np.array([1.0, np.nan, 1e-300, -0.0, 123456789.123456, np.inf, 1 / 3]),
        "bin": np.arange(7),
        "density_per_mm": np.linspace(0.1, 0.7, 7, dtype=np.float32),
        "flag": np.array([True, False] * 3 + [True]),
    }
    write_csv_table(cols, tmp_path / "cols.csv", "line one\nline two")
    write_csv_table(pd.DataFrame(cols), tmp_path / "frame.csv", "line one\nline two")
    assert (tmp_path / "cols.csv").read_text() == (tmp_path / "frame.csv").read_text()
    write_csv_table({"theta_deg": []}, tmp_path / "empty.csv", "no curves")
    write_csv_table(pd.DataFrame({"theta_deg": []}), tmp_path / "empty_frame.csv", "no curves")
    assert (
        (tmp_path / "empty.csv").read_text() == (tmp_path / "empty_frame.csv").read_text() == "# no curves\ntheta_deg\n"
    )


def test_csv_columns_read_back_as_pandas_reads_them(tmp_path):
    rng = np.random.default_rng(3)
    cols = {"y_mm": np.round(rng.normal(0, 3, 500), 1), "density_per_mm": rng.random(500) ** 3 / 7}
    cols["density_per_mm"][5] = np.nan
    write_csv_table(cols, tmp_path / "d.csv", "a distribution")
    mine = read_csv_columns(tmp_path / "d.csv")
    theirs = pd.read_csv(tmp_path / "d.csv", comment="#")
    assert list(mine) == list(theirs.columns)
    for k in mine:  # the same doubles from the ten-digit text (NaN where the field is empty)
        np.testing.assert_array_equal(mine[k], theirs[k].to_numpy())
    write_csv_table({"y_mm": []}, tmp_path / "e.csv")
    assert read_csv_columns(tmp_path / "e.csv")["y_mm"].size == 0
    (tmp_path / "short.csv").write_text("# a\ny_mm,density_per_mm\n0.1\n0.2,0.5\n")
    with pytest.raises(ValueError, match="data row 1 has 1 fields, the header 2"):
        read_csv_columns(tmp_path / "short.csv")


def test_csv_columns_must_be_numbers_of_one_length(tmp_path):
    with pytest.raises(ValueError, match="one length"):
        write_csv_table({"a": np.zeros(3), "b": np.zeros(4)}, tmp_path / "x.csv")
    with pytest.raises(TypeError, match="numbers only"):
        write_csv_table({"a": np.array(["x", "y"])}, tmp_path / "x.csv")
    assert list(tmp_path.iterdir()) == []  # nothing written, no temporary file left


@pytest.mark.parametrize(
    "values",
    [
        [True, np.bool_(False)],
        [3, np.int64(-4), 2**62],
        [281.07, np.float64(0.0579), float("nan"), -0.0, np.inf],
        [float("nan")],
        ["ok", "", "derailed: |y| > 15 mm é"],
    ],
)
def test_plain_columns_are_pyarrows_own(values):
    """The columns built from buffers (so that a simulation job does not import pandas) equal pyarrow's own
    inference from the values, NaN stored as null."""
    import pyarrow as pa

    from wpfts.tables import _plain_column

    kind = pa.array(values).type
    kind = pa.large_string() if kind == pa.string() else kind
    want = pa.array(values, type=kind, from_pandas=True)
    got = _plain_column(values)
    assert got.type == want.type and got.null_count == want.null_count
    assert got.equals(want)


def test_writing_a_row_does_not_import_pandas(tmp_path):
    """pyarrow's ``pa.array`` imports pandas (about 0.4 s) to ask whether a list is a pandas object; the
    simulation jobs' one-row tables are built without it."""
    import subprocess
    import sys

    code = (
        "import sys; from wpfts.tables import write_parquet; "
        f"write_parquet([{{'pid': 's1', 'v_cr': 281.07, 'RD': float('nan'), 'steps': 3, 'ok': True}}], "
        f"{str(tmp_path / 'r.parquet')!r}, {{'v_cr': 'km/h'}}); print('pandas' in sys.modules)"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "False"
