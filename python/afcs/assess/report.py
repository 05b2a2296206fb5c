"""One page per run: ``report.html`` beside the run's files, readable in a browser without a server.

It holds the scenario and why it stopped, the parameters (with units and
ranges), the metrics, each criterion with its verdict, and the figures (the
PNG files next to it, by relative path, so that the folder can be moved or
archived whole). A small inline script marks a figure that does not load and
writes the count of loaded figures on the page (``data-figures-loaded``),
which the browser test reads.
"""

from __future__ import annotations

import html
import math
import time
from pathlib import Path

from .criteria import with_unit

_STYLE = """
body { font: 14px/1.4 system-ui, sans-serif; margin: 2em auto; max-width: 70em; color: #222; }
h1 { font-size: 1.5em; } h2 { font-size: 1.15em; margin-top: 1.6em; border-bottom: 1px solid #ccc; }
table { border-collapse: collapse; margin: 0.5em 0; } td, th { padding: 2px 10px; border-bottom: 1px solid #eee; }
th { text-align: left; background: #f4f4f4; } td.num { text-align: right; font-variant-numeric: tabular-nums; }
.pass { color: #17672d; font-weight: 600; } .fail { color: #a11; font-weight: 600; }
figure { margin: 1em 0; } figure img { max-width: 100%; border: 1px solid #ddd; }
.missing { color: #a11; border: 1px dashed #a11; padding: 1em; }
"""

_SCRIPT = """
window.addEventListener("load", function () {
  var imgs = document.querySelectorAll("figure img"), ok = 0;
  imgs.forEach(function (im) {
    if (im.complete && im.naturalWidth > 0) { ok += 1; return; }
    var p = document.createElement("p"); p.className = "missing";
    p.textContent = "figure " + im.getAttribute("src") + " did not load";
    im.replaceWith(p);
  });
  document.body.setAttribute("data-figures-loaded", ok + "/" + imgs.length);
});
"""


def _num(v):
    if isinstance(v, bool):
        return str(v)
    if isinstance(v, (int, float)):
        return "-" if isinstance(v, float) and not math.isfinite(v) else f"{v:.6g}"
    return html.escape(str(v))


def write_report(folder, result, scenario=None, figures=()):
    """Write ``folder/report.html`` for `result` (an :class:`afcs.scenarios.ScenarioResult`).

    Parameters
    ----------
    folder : path-like
        The run's folder; the figures are files in it.
    result : ScenarioResult
    scenario : afcs.scenarios.Scenario, optional
        For its description and the parameters' units, ranges and meanings.
    figures : sequence of str
        File names of the figures in `folder`, in the order to show them.

    Returns
    -------
    pathlib.Path
        The page written.
    """
    folder = Path(folder)
    e = html.escape
    known = {p.name: p for p in getattr(scenario, "parameters", ())}
    verdict = "PASS" if result.passed else "FAIL"
    parts = [f"<!DOCTYPE html><html lang='en'><head><meta charset='utf-8'>",
             f"<title>{e(result.scenario)}: {verdict}</title><style>{_STYLE}</style></head><body>",
             f"<h1>{e(result.scenario)} <span class='{verdict.lower()}'>{verdict}</span></h1>"]
    if scenario is not None and scenario.description:
        parts.append(f"<p>{e(scenario.description)}</p>")
    parts.append(f"<p>Stopped: {e(str(result.reason))}. Written {e(time.strftime('%Y-%m-%d %H:%M:%S'))}; "
                 f"time histories in <a href='timeseries.csv'>timeseries.csv</a>, the numbers in "
                 f"<a href='metrics.json'>metrics.json</a>.</p>")
    parts.append("<h2>Parameters</h2><table><tr><th>name</th><th>value</th><th>unit</th><th>range</th>"
                 "<th>meaning</th></tr>")
    for name, value in result.parameters.items():
        p = known.get(name)
        unit = e(p.unit) if p is not None and p.unit else ""
        rng = f"{p.min:g} .. {p.max:g}" if p is not None and p.min is not None else ""
        desc = e(p.description) if p is not None else ""
        parts.append(f"<tr><td>{e(name)}</td><td class='num'>{_num(value)}</td><td>{unit}</td>"
                     f"<td>{rng}</td><td>{desc}</td></tr>")
    parts.append("</table><h2>Criteria</h2><table><tr><th>criterion</th><th>verdict</th><th>metric</th>"
                 "<th>value</th><th>needs</th><th>why</th></tr>")
    for v in result.verdicts:
        mark = "PASS" if v.passed else "FAIL"
        parts.append(f"<tr><td>{e(v.name)}</td><td class='{mark.lower()}'>{mark}</td><td>{e(v.metric)}</td>"
                     f"<td class='num'>{e(with_unit(v.value, v.unit))}</td>"
                     f"<td>{e(v.op)} {e(with_unit(v.threshold, v.unit))}</td>"
                     f"<td>{e(v.description)}</td></tr>")
    if not result.verdicts:
        parts.append("<tr><td colspan='6'>no criteria</td></tr>")
    parts.append("</table><h2>Metrics</h2><p>Units are in the names (_m, _deg, _s, ...).</p>"
                 "<table><tr><th>metric</th><th>value</th></tr>")
    for key, val in result.metrics.items():
        shown = ", ".join(_num(x) for x in val) if isinstance(val, (list, tuple)) else _num(val)
        parts.append(f"<tr><td>{e(key)}</td><td class='num'>{shown}</td></tr>")
    parts.append("</table><h2>Figures</h2>")
    for name in figures:
        parts.append(f"<figure><img src='{e(name)}' alt='{e(name)}'><figcaption>{e(name)}</figcaption></figure>")
    if not figures:
        parts.append("<p>This scenario draws no figure.</p>")
    parts.append(f"<script>{_SCRIPT}</script></body></html>\n")
    page = folder / "report.html"
    page.write_text("".join(parts), encoding="utf-8")
    return page


__all__ = ["write_report"]
