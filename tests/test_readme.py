"""The README's Python examples run as written, and the README stays short (the rest is in docs/)."""
import pathlib
import re

import pytest

README = pathlib.Path(__file__).resolve().parents[1] / "README.md"
BLOCKS = re.findall(r"```python\n(.*?)```", README.read_text(), re.S)


@pytest.mark.parametrize("index", range(len(BLOCKS)))
def test_readme_example_runs(index):
    namespace = {}
    exec(compile(BLOCKS[index], f"README.md block {index}", "exec"), namespace)
    if "history" in namespace:
        assert namespace["history"]["status"].ok
    if "frame" in namespace:
        assert namespace["frame"].shape == (400, 640, 3)


def test_readme_is_short():
    """At most 250 lines: what it is, the set-up, the quick starts, the tasks, the leaderboard, links."""
    assert len(README.read_text().splitlines()) <= 250
