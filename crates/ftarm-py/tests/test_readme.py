"""The README's Python example, run as written there, prints what its comments say."""

import contextlib
import io
import re
from pathlib import Path

README = Path(__file__).resolve().parents[3] / "README.md"


def test_the_readme_python_example_runs_and_prints_its_comment():
    text = README.read_text(encoding="utf-8")
    blocks = re.findall(r"```python\n(.*?)```", text, re.S)
    assert len(blocks) == 1, "one Python example in the README"
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        exec(compile(blocks[0], str(README), "exec"), {})
    lines = out.getvalue().splitlines()
    # `print(round(m.k, 6), m.worst_joint)   # 0.366752 2`
    assert lines[0] == "0.366752 2", lines
    assert re.fullmatch(r"K > 0\.2 at \d+\.\d% of random configurations", lines[1]), lines
