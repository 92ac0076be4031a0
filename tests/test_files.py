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
