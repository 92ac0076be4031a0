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
    the exception: its tests on the shared ``test_run`` form one group, each of its other tests (a pipeline
    run of its own) is free to run beside it. The pipeline's tests come first (the longest work first, so
    the workers end together; ``--no-loadscope-reorder`` keeps this order)."""

    def rank(item):
        if not item.module.__name__.endswith("test_pipeline"):
            return 2
        return 0 if "test_run" in item.fixturenames else 1

    for item in items:
        if rank(item) != 1:
            group = "test_run" if rank(item) == 0 else item.module.__name__
            item.add_marker(pytest.mark.xdist_group(group))
    items.sort(key=rank)
