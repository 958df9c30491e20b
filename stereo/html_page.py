"""Pieces of self-contained HTML pages (no external URL; images embedded as base64 PNG): the
style, number formatting, tables and images shared by the harness's report
(:mod:`sim.harness.report`) and ``stereonav eval``'s."""

from __future__ import annotations

import base64
import html
import math
from collections.abc import Sequence

CSS = """
body{font-family:sans-serif;margin:1.5em;color:#222}
table{border-collapse:collapse;margin:.5em 0 1.5em}
td,th{border:1px solid #bbb;padding:2px 8px;font-size:13px;text-align:right}
th{background:#eee} td.l{text-align:left}
tr.pass td{background:#e3f6e3} tr.fail td{background:#f9d0d0} tr.regress td{background:#fbe3b8}
tr.info td{background:#fff} tr.failed td{background:#f9d0d0}
.verdict{font-size:20px;font-weight:bold} .ok{color:#1a7f1a} .bad{color:#b00}
img{max-width:100%;border:1px solid #ddd;margin:4px 0}
details{margin:.3em 0} pre{background:#f4f4f4;padding:6px;white-space:pre-wrap}
"""


def fmt(v: object) -> str:
    if isinstance(v, float):
        return "NaN" if math.isnan(v) else f"{v:.4g}"
    return html.escape(str(v))


def table(headers: Sequence[str], rows: Sequence[Sequence[object]],
           classes: Sequence[str] | None = None, left: int = 1) -> str:
    head = "".join(f"<th>{html.escape(h)}</th>" for h in headers)
    body = []
    for i, row in enumerate(rows):
        cls = f' class="{classes[i]}"' if classes else ""
        cells = "".join(f'<td class="l">{fmt(c)}</td>' if j < left else f"<td>{fmt(c)}</td>"
                        for j, c in enumerate(row))
        body.append(f"<tr{cls}>{cells}</tr>")
    return f"<table><tr>{head}</tr>{''.join(body)}</table>"


def img(png: bytes, alt: str) -> str:
    data = base64.b64encode(png).decode("ascii")
    return f'<img alt="{html.escape(alt)}" src="data:image/png;base64,{data}">'
