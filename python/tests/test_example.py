"""The Python example: python/example.py is the text docs/python.md shows, and it runs."""
import os
import pathlib
import subprocess
import sys

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
EXAMPLE = os.path.join(ROOT, "python", "example.py")


def test_python_page_shows_the_example_verbatim() -> None:
    with open(EXAMPLE) as f:
        example = f.read()
    with open(os.path.join(ROOT, "docs", "python.md")) as f:
        readme = f.read()
    assert f"```python\n{example}```" in readme


def test_example_runs_and_plots(request: pytest.FixtureRequest, tmp_path: pathlib.Path) -> None:
    pytest.importorskip("matplotlib")
    module_dir = os.path.abspath(request.config.getoption("--module-dir"))
    env = dict(os.environ, PYTHONPATH=module_dir, MPLBACKEND="Agg")
    result = subprocess.run([sys.executable, EXAMPLE], cwd=tmp_path, env=env, capture_output=True,
                            text=True, timeout=120)
    assert result.returncode == 0, result.stderr
    assert result.stdout.startswith("1 switch at t = ")  # the paper: one switch
    assert (tmp_path / "parking.png").stat().st_size > 10000
