"""Profile files: CSV (the project's own format) and the SIMPACK wheel/rail formats (.prw, .prr).

CSV
    ``#`` comment lines carry metadata as ``# key: value`` (name, kind, source, units, convention), then a
    header row ``y_mm,z_mm`` and one point per row, mm. Files without a header row are read as two (or
    more) numeric columns, the first two being y and z in mm.

SIMPACK .prw / .prr
    ``header.begin … header.end`` (``type`` 1 = wheel, 0 = rail) and ``spline.begin … spline.end`` with
    the processing settings and the ``point.begin … point.end`` block (y z [weight] per line in the file's
    length unit; ``!`` starts a comment). Reading applies the processing in SIMPACK's numbered order:
    shift (2), rotation (3, only 0 is accepted: its sign convention is not verified here), y/z bounds (4,
    active when min < max), mirroring (5), inversion of the point order (6), unit factor (7, l_user/l_m).
    The processed coordinates are taken as the profile's frame: for wheels EN 13715 (y < 0 towards the
    flange, z > 0 = larger radius), which the Manchester benchmark file ``MBench_S1002_v3.prw``
    confirms (it reproduces the analytic S1002 to 1.6e-6 mm); for rails the file's own frame, z down.
    Writing produces an unprocessed file (no shift, rotation, mirroring or inversion; mm).

MiniProf .whl (wheels) and .ban (rails)
    See :mod:`wpfts.profiles.miniprof`: three wheel-file layouts, converted to the EN 13715 wheel frame
    with the file's taping line; rail files keep their frame; .ban is also written.
"""

from __future__ import annotations

import datetime as _dt
import io
import os
import re
from pathlib import Path

import numpy as np

from wpfts.errors import InputError
from wpfts.files import atomic_path
from wpfts.profiles.miniprof import read_ban, read_whl, write_ban
from wpfts.profiles.profile import Profile

WHEEL_CONVENTION = (
    "y = 0 at the taping line (70 mm from the back face), y < 0 towards the flange, z > 0 = larger radius (EN 13715)"
)
RAIL_CONVENTION = "frame of the rail file it came from; z positive down"


# ----------------------------------------------------------------------------------------------- CSV
def read_csv(path: str | os.PathLike, kind: str | None = None) -> Profile:
    """Read a profile CSV (mm) into a :class:`Profile` (m). ``kind`` overrides the file's ``# kind:``."""
    path = Path(path)
    try:
        text = path.read_text()
    except OSError as e:
        raise InputError(f"profile file '{path}': cannot be read ({e.strerror})") from e
    meta: dict[str, str] = {}
    rows: list[str] = []
    for line in text.splitlines():
        s = line.strip()
        if not s:
            continue
        if s.startswith("#"):
            m = re.match(r"#\s*([A-Za-z_]+)\s*:\s*(.*)$", s)
            if m:
                meta.setdefault(m.group(1).lower(), m.group(2).strip())
            continue
        rows.append(s)
    if not rows:
        raise InputError(f"profile file '{path}': no data rows")
    iy, iz = 0, 1
    first = [c.strip() for c in rows[0].split(",")]
    try:
        float(first[0])
    except ValueError:
        cols = [c.lower() for c in first]
        if "y_mm" not in cols or "z_mm" not in cols:
            raise InputError(f"profile file '{path}': header row {rows[0]!r} has no 'y_mm' and 'z_mm' columns")
        iy, iz = cols.index("y_mm"), cols.index("z_mm")
        rows = rows[1:]
    y, z = [], []
    for k, r in enumerate(rows):
        parts = [c.strip() for c in r.split(",")]
        try:
            y.append(float(parts[iy]))
            z.append(float(parts[iz]))
        except (ValueError, IndexError) as e:
            raise InputError(f"profile file '{path}': data row {k + 1} ({r!r}) is not two numbers y_mm, z_mm") from e
    kind = kind or meta.get("kind", "wheel")
    name = meta.get("name", path.stem)
    source = meta.get("source", f"file {path.name}")
    try:
        return Profile.from_mm(y, z, name=name, source=source, kind=kind)
    except InputError as e:
        raise InputError(f"profile file '{path}': {e}") from e


def write_csv(profile: Profile, path: str | os.PathLike) -> None:
    """Write a profile as CSV in mm with its name, kind, source and convention in the header (atomic)."""
    conv = WHEEL_CONVENTION if profile.kind == "wheel" else RAIL_CONVENTION
    buf = io.StringIO()
    buf.write("# wpfts profile\n")
    buf.write(f"# name: {profile.name}\n# kind: {profile.kind}\n# source: {profile.source}\n")
    buf.write(f"# units: mm\n# convention: {conv}\n")
    buf.write("y_mm,z_mm\n")
    np.savetxt(buf, np.column_stack([profile.y_mm, profile.z_mm]), fmt="%.9f", delimiter=",")
    with atomic_path(path) as tmp:
        tmp.write_text(buf.getvalue())


# ------------------------------------------------------------------------------------------ SIMPACK
def _value(raw: str) -> str:
    return raw.split("!", 1)[0].strip().strip("'").strip()


def read_simpack(path: str | os.PathLike) -> Profile:
    """Read a SIMPACK .prw (wheel) or .prr (rail) file, applying its processing settings (module doc)."""
    path = Path(path)
    try:
        lines = path.read_text(errors="replace").splitlines()
    except OSError as e:
        raise InputError(f"profile file '{path}': cannot be read ({e.strerror})") from e
    settings: dict[str, str] = {}
    pts: list[list[float]] = []
    in_points = False
    block = ""
    for n, line in enumerate(lines, 1):
        s = line.strip()
        if not s or s.startswith("!"):
            continue
        m = re.match(r"(header|spline)\.(begin|end)\b", s)
        if m:
            block = m.group(1) if m.group(2) == "begin" else ""
            continue
        if s.startswith("point.begin"):
            in_points = True
            continue
        if s.startswith("point.end"):
            in_points = False
            continue
        if in_points:
            fields = s.split("!", 1)[0].split()
            try:
                pts.append([float(fields[0]), float(fields[1])])
            except (ValueError, IndexError) as e:
                raise InputError(f"profile file '{path}', line {n}: {s!r} is not a point 'y z [weight]'") from e
            continue
        if "=" in s:
            k, v = s.split("=", 1)
            # keys are per block: header.type is the profile type, spline.type the original file type
            settings[f"{block}.{k.strip()}" if block == "header" else k.strip()] = _value(v)
    if not pts:
        raise InputError(f"profile file '{path}': no point.begin … point.end block with points")

    def num(key, default):
        try:
            return float(settings.get(key, default))
        except ValueError as e:
            raise InputError(f"profile file '{path}': setting {key} = {settings[key]!r} is not a number") from e

    a = np.asarray(pts)
    y, z = a[:, 0] + num("shift.y", 0.0), a[:, 1] + num("shift.z", 0.0)
    if num("rotate", 0.0) != 0.0:
        raise InputError(
            f"profile file '{path}': a non-zero 'rotate' setting is not supported (its sign is unverified)"
        )
    for ax, key in ((0, "y"), (1, "z")):
        lo, hi = num(f"bound.{key}.min", 1.0), num(f"bound.{key}.max", 0.0)
        if lo < hi:
            v = y if ax == 0 else z
            keep = (v >= lo) & (v <= hi)
            y, z = y[keep], z[keep]
    if int(num("mirror.y", 0)):
        y = -y
    if int(num("mirror.z", 0)):
        z = -z
    if int(num("inversion", 0)):
        y, z = y[::-1], z[::-1]
    f = num("units.len.f", 1000.0)
    if not f > 0:
        raise InputError(f"profile file '{path}': units.len.f must be positive, got {f}")
    ptype = int(num("header.type", 1 if path.suffix.lower() == ".prw" else 0))
    kind = "wheel" if ptype == 1 else "rail"
    comment = settings.get("comment", "")
    source = f"SIMPACK file {path.name}" + (f" ({comment})" if comment else "")
    try:
        return Profile(y / f, z / f, name=path.stem, source=source, kind=kind)
    except InputError as e:
        raise InputError(f"profile file '{path}': {e}") from e


def write_simpack(profile: Profile, path: str | os.PathLike) -> None:
    """Write a SIMPACK .prw (wheel) / .prr (rail) file in mm with no processing (atomic)."""
    path = Path(path)
    ptype = 1 if profile.kind == "wheel" else 0
    now = _dt.datetime.now(_dt.timezone.utc).strftime("%Y-%m-%d %H:%M:%S")
    comment = f"{profile.name}: {profile.source}".replace("'", "")
    out = io.StringIO()
    out.write("! *************************************************\n")
    out.write("! ***        SIMPACK Rail-Wheel Profile         ***\n")
    out.write("! *************************************************\n")
    out.write(f"! File Name      : {path.name}\n! Creation Date  : {now}\n! Written by wpfts\n\n")
    out.write("  header.begin\n    version       =  1                       ! Version flag\n")
    out.write(f"    type          =  {ptype}                       ! 0=rail profile, 1=wheel profile\n")
    out.write("  header.end\n\n  spline.begin\n")
    out.write("    approx.smooth  = +0.000000000000000e+00   ! Approximation smoothing value\n")
    out.write(f"    comment        = '{comment}'   ! Comment\n")
    for key, val in (
        ("shift.y", "+0.000000000000000e+00"),
        ("shift.z", "+0.000000000000000e+00"),
        ("rotate", "+0.000000000000000e+00"),
        ("bound.y.min", "+1.000000000000000e+00"),
        ("bound.y.max", "+0.000000000000000e+00"),
        ("bound.z.min", "+1.000000000000000e+00"),
        ("bound.z.max", "+0.000000000000000e+00"),
        ("mirror.y", " 0"),
        ("mirror.z", " 0"),
        ("inversion", " 0"),
        ("units.len.f", "+1.000000000000000e+03"),
        ("units.ang.f", "+1.000000000000000e+00"),
    ):
        out.write(f"    {key:<14} = {val}\n")
    out.write("    point.begin\n")
    np.savetxt(out, np.column_stack([profile.y_mm, profile.z_mm]), fmt="%.15E", delimiter="\t")
    out.write("    point.end\n  spline.end\n")
    with atomic_path(path) as tmp:
        tmp.write_text(out.getvalue())


# --------------------------------------------------------------------------------------- dispatch
READERS = {".csv": read_csv, ".prw": read_simpack, ".prr": read_simpack, ".whl": read_whl, ".ban": read_ban}
WRITERS = {".csv": write_csv, ".prw": write_simpack, ".prr": write_simpack, ".ban": write_ban}


def read_profile(path: str | os.PathLike) -> Profile:
    """Read a profile file by its suffix (.csv, .prw, .prr; MiniProf .whl wheels and .ban rails)."""
    path = Path(path)
    reader = READERS.get(path.suffix.lower())
    if reader is None:
        raise InputError(f"profile file '{path}': unknown format '{path.suffix}' (known: {', '.join(READERS)})")
    if not path.is_file():
        raise InputError(f"profile file '{path}' does not exist")
    return reader(path)


def write_profile(profile: Profile, path: str | os.PathLike) -> None:
    """Write a profile file by its suffix (.csv, .prw, .prr, .ban)."""
    path = Path(path)
    writer = WRITERS.get(path.suffix.lower())
    if writer is None:
        raise InputError(f"output file '{path}': unknown profile format '{path.suffix}' (known: {', '.join(WRITERS)})")
    writer(profile, path)
