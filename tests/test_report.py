"""Each run's report.html: parameters, metrics, verdicts and figures on one page that a real browser
renders from the folder alone (headless Chromium from the distribution's packages)."""

import re
import shutil
import subprocess

import pytest

from afcs.cli import main


@pytest.fixture(scope="module")
def run_folder(tmp_path_factory):
    out = tmp_path_factory.mktemp("run") / "sq18"
    assert main(["run", "qballx4-square", "-p", "loss=0.18", "--no-progress", "--out", str(out)]) == 0
    return out


def test_the_report_holds_parameters_criteria_metrics_and_every_figure(run_folder):
    import json

    page = (run_folder / "report.html").read_text()
    info = json.loads((run_folder / "metrics.json").read_text())
    assert "<title>qballx4-square: PASS</title>" in page
    assert re.search(r"<td>loss</td><td class='num'>0.18</td><td>1</td><td>0 .. 1</td>", page)
    for v in info["verdicts"]:
        assert f"<td>{v['name']}</td><td class='pass'>PASS</td>" in page
    assert f"{info['metrics']['rms_error_m']:.6g}" in page
    pngs = sorted(p.name for p in run_folder.glob("*.png"))
    assert len(pngs) >= 3 and sorted(re.findall(r"<img src='([^']+)'", page)) == pngs   # relative paths


def _chromium():
    for name in ("chromium", "chromium-browser", "google-chrome"):
        exe = shutil.which(name)
        if exe:
            return exe
    pytest.skip("no headless Chromium here (.ci/run installs Debian's chromium as root; "
                "apt-get install chromium to run this test)")


def _render(exe, page):
    p = subprocess.run([exe, "--headless", "--no-sandbox", "--disable-gpu", "--allow-file-access-from-files",
                        "--virtual-time-budget=5000", "--dump-dom", page.as_uri()],
                       capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stderr[-2000:]
    return p.stdout


def test_the_report_renders_in_a_browser_with_its_figures(run_folder, tmp_path):
    exe = _chromium()
    pngs = list(run_folder.glob("*.png"))
    dom = _render(exe, run_folder / "report.html")
    assert f'data-figures-loaded="{len(pngs)}/{len(pngs)}"' in dom, dom[-3000:]
    assert 'class="missing"' not in dom
    # the check can fail: the same page with a figure gone shows it and counts one fewer
    moved = tmp_path / "copy"
    shutil.copytree(run_folder, moved)
    (moved / pngs[0].name).unlink()
    dom = _render(exe, moved / "report.html")
    assert f'data-figures-loaded="{len(pngs) - 1}/{len(pngs)}"' in dom
    assert f"figure {pngs[0].name} did not load" in dom
