"""The atomic-write helper: complete files only, and the mode any new file would get (group-readable under
umask 022), so results can be shared on a cluster project."""

import os
import stat

import pytest

from wpfts.files import atomic_path


def test_atomic_file_is_group_readable_under_umask_022(tmp_path):
    old = os.umask(0o022)
    try:
        with atomic_path(tmp_path / "out" / "table.csv") as tmp:
            tmp.write_text("x\n")
            assert stat.S_IMODE(tmp.stat().st_mode) == 0o600  # private while being written
        mode = stat.S_IMODE((tmp_path / "out" / "table.csv").stat().st_mode)
        assert mode == 0o644 and mode & stat.S_IRGRP
        os.umask(0o077)  # a stricter umask is respected
        with atomic_path(tmp_path / "private.csv") as tmp:
            tmp.write_text("x\n")
        assert stat.S_IMODE((tmp_path / "private.csv").stat().st_mode) == 0o600
    finally:
        os.umask(old)


def test_failed_write_leaves_nothing(tmp_path):
    with pytest.raises(RuntimeError):
        with atomic_path(tmp_path / "t.csv") as tmp:
            tmp.write_text("half")
            raise RuntimeError("killed")
    assert list(tmp_path.iterdir()) == []


def test_resume_sees_a_running_snakemake(tmp_path):
    """wpfts.resume finds a Snakemake process working in a directory (and none in another), and leaves the
    temporary files alone while it runs."""
    import subprocess
    import sys
    import time

    from wpfts.resume import remove_stale_parts, running_snakemake, stale_parts

    work, other = tmp_path / "work", tmp_path / "other"
    work.mkdir()
    other.mkdir()
    fake = tmp_path / "bin" / "snakemake"
    fake.parent.mkdir()
    fake.write_text("import time\ntime.sleep(30)\n")
    part = work / "results" / "run" / ".table.abc123.part.csv"
    part.parent.mkdir(parents=True)
    part.write_text("half")
    p = subprocess.Popen([sys.executable, str(fake), "--cores", "1"], cwd=work)
    try:
        for _ in range(50):
            if running_snakemake(work):
                break
            time.sleep(0.1)
        assert running_snakemake(work) == [p.pid]
        assert running_snakemake(other) == []
        assert remove_stale_parts(work / "results", work) == [] and part.exists()
    finally:
        p.kill()
        p.wait()
    assert stale_parts(work / "results") == [part]
    assert remove_stale_parts(work / "results", work) == [part] and not part.exists()
