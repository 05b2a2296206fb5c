"""docs/gym.md's cross-entropy example runs as written, and its learned gains beat the baseline."""

import re

import pytest

pytest.importorskip("gymnasium", reason="gymnasium is a test dependency (make test installs it)")


def test_the_cem_example_learns_gains_that_beat_the_baseline_on_a_held_out_seed(repo, capsys):
    text = (repo / "docs" / "gym.md").read_text()
    code = re.search(r"## Example: a residual hover law.*?```python\n(.*?)```", text, re.S).group(1)
    assert "import afcs" in code and "torch" not in code          # numpy and gymnasium alone
    scope = {}
    exec(compile(code, "docs/gym.md", "exec"), scope)
    baseline, learned, gains = scope["baseline"], scope["learned"], scope["gains"]
    assert learned > baseline, f"learned {learned} does not beat the baseline {baseline}"
    assert abs(gains).max() > 1e-3                                # the search moved off the zero residual
    assert "held-out seed" in capsys.readouterr().out
