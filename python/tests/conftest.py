"""pytest set-up: import the module from the build tree given by --module-dir (never another
copy on sys.path), and fail the run unless every test file here contributed tests."""
import glob
import os
import sys

import pytest


def pytest_addoption(parser: pytest.Parser) -> None:
    parser.addoption("--module-dir", required=True, help="directory of the built module")
    parser.addoption("--parallel-parking", default="", help="the C++ parallel_parking example")
    parser.addoption("--work-dir", default="", help="scratch directory for the example's CSVs")


def pytest_configure(config: pytest.Config) -> None:
    module_dir = os.path.abspath(config.getoption("--module-dir"))
    sys.path.insert(0, module_dir)
    import unicycle_control

    found = os.path.dirname(os.path.abspath(unicycle_control.__file__))
    if found != module_dir:
        raise pytest.UsageError(f"imported unicycle_control from {found}, not {module_dir}")


# before -k / -m deselect anything (pluggy's decorator is untyped)
@pytest.hookimpl(tryfirst=True)  # type: ignore[misc]
def pytest_collection_modifyitems(session: pytest.Session, config: pytest.Config,
                                  items: list[pytest.Item]) -> None:
    # A file whose tests all vanished (a syntax slip in a decorator, a renamed function) would
    # otherwise pass silently; pytest itself fails (exit 5) only when nothing is collected.
    files: set[str] = set()
    for arg in config.args:
        path = os.path.abspath(arg.split("::")[0])
        if os.path.isdir(path):
            files |= {os.path.abspath(p) for p in glob.glob(os.path.join(path, "test_*.py"))}
        else:
            files.add(path)
    collected = {os.path.abspath(str(item.fspath)) for item in items}
    missing = sorted(os.path.basename(f) for f in files - collected)
    if not files or missing:
        raise pytest.UsageError(f"no tests collected from {missing or 'this directory'}")


@pytest.fixture(scope="session")
def parking_binary(request: pytest.FixtureRequest) -> str:
    path = str(request.config.getoption("--parallel-parking"))
    if not path:
        pytest.fail("--parallel-parking not given: the examples are not built")
    return path


@pytest.fixture(scope="session")
def work_dir(request: pytest.FixtureRequest, tmp_path_factory: pytest.TempPathFactory) -> str:
    path = str(request.config.getoption("--work-dir"))
    if not path:
        return str(tmp_path_factory.mktemp("work"))
    os.makedirs(path, exist_ok=True)
    return path
