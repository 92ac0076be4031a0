from pathlib import Path

import pytest

DATA = Path(__file__).parent / "data"
REPO = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="session")
def data_dir():
    return DATA


@pytest.fixture(scope="session")
def repo():
    return REPO


@pytest.hookimpl(tryfirst=True)
def pytest_collection_modifyitems(config, items):
    """Groups for pytest-xdist's ``--dist loadgroup`` (``make test``): a test module's tests share its
    module-scoped fixtures, so they run on one worker and each fixture is built once. test_pipeline.py is
    the exception: the shared run ``test_run`` is built once per session (tests/test_pipeline.py), its tests
    that work in place on it form one group, those that copy it and run on the copy another
    (``@pytest.mark.copies_the_test_run``, the longest), and each of the module's other tests (a pipeline
    run of its own) is free. The in-place group comes first (it builds the run), then the free pipeline tests,
    then the copying group (on the other worker, by when the run is there or nearly), then the rest;
    ``--no-loadscope-reorder`` keeps this order."""

    def rank(item):
        if not item.module.__name__.endswith("test_pipeline"):
            return 3
        if "test_run" not in item.fixturenames:
            return 1
        return 2 if item.get_closest_marker("copies_the_test_run") else 0

    groups = {0: "test_run", 2: "test_run_copies"}
    for item in items:
        r = rank(item)
        if r != 1:
            item.add_marker(pytest.mark.xdist_group(groups.get(r, item.module.__name__)))
    # the package-file edits first in their group, right after the shared run is built: the other worker is
    # then in its shorter free pipeline tests, which the edits wait for
    items.sort(key=lambda item: (rank(item), item.get_closest_marker("edits_package_files") is None))
