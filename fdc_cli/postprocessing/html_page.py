"""A small, strict HTML writer for the `fdc report` pages: one self-contained HTML5 document
(styles inline, figures as base64 PNG), every piece of text escaped.

The markup is also well-formed XML (every element closed, attributes quoted), so the page
parses both as HTML and with a strict XML parser.
"""

from __future__ import annotations

import base64
import io
from collections.abc import Iterable, Sequence
from html import escape

STYLE = """
body { font-family: system-ui, -apple-system, "Segoe UI", sans-serif; margin: 1.5em auto;
       max-width: 72em; padding: 0 1em; color: #1d1d1f; line-height: 1.4; }
h1 { font-size: 1.5em; margin-bottom: 0.2em; } h2 { font-size: 1.2em; margin-top: 1.6em;
       border-bottom: 1px solid #ccc; }
table { border-collapse: collapse; margin: 0.5em 0; font-size: 0.9em; }
th, td { border: 1px solid #ccc; padding: 0.2em 0.6em; text-align: left; vertical-align: top; }
th { background: #f2f2f2; } td.num { text-align: right; font-variant-numeric: tabular-nums; }
.pass { color: #176f2c; font-weight: bold; } .fail { color: #b00020; font-weight: bold; }
.warn { color: #8a5a00; } pre { background: #f7f7f7; padding: 0.8em; overflow-x: auto;
       font-size: 0.85em; border: 1px solid #ddd; }
figure { margin: 1em 0; } figure img { max-width: 100%; height: auto; border: 1px solid #eee; }
figcaption { font-size: 0.9em; color: #555; } .small { font-size: 0.85em; color: #555; }
"""


def text(value) -> str:
    """Escaped text (quotes too: safe in attributes)."""
    return escape("" if value is None else str(value), quote=True)


def element(tag: str, content: str = "", **attributes) -> str:
    """<tag attr="…">content</tag>; content is markup (escape text with `text`)."""
    attrs = "".join(
        f' {name.rstrip("_").replace("_", "-")}="{text(value)}"'
        for name, value in attributes.items()
        if value is not None
    )
    return f"<{tag}{attrs}>{content}</{tag}>"


def paragraph(value: str, cls: str | None = None) -> str:
    return element("p", text(value), class_=cls)


def table(
    header: Sequence[str], rows: Iterable[Sequence], numeric: Sequence[bool] | None = None
) -> str:
    """A table of text cells (escaped); a cell given as ('markup', html) is inserted as is."""
    head = element("tr", "".join(element("th", text(h)) for h in header))
    body = []
    for row in rows:
        cells = []
        for k, cell in enumerate(row):
            is_markup = isinstance(cell, tuple) and len(cell) == 2 and cell[0] == "markup"
            content = cell[1] if is_markup else text(cell)
            cls = "num" if numeric and k < len(numeric) and numeric[k] else None
            cells.append(element("td", content, class_=cls))
        body.append(element("tr", "".join(cells)))
    return element("table", element("thead", head) + element("tbody", "".join(body)))


def key_values(pairs: Iterable[tuple[str, object]]) -> str:
    """A table of names (row headers) and values; empty values are left out."""
    rows = [
        element("tr", element("th", text(k), scope="row") + element("td", text(v)))
        for k, v in pairs
        if v not in (None, "")
    ]
    return element("table", element("tbody", "".join(rows)))


def verdict(passed: bool | None, error: bool = False) -> tuple[str, str]:
    """A PASS / FAIL / ERROR cell."""
    word = "ERROR" if error else "PASS" if passed else "FAIL"
    return ("markup", element("span", word, class_="pass" if passed and not error else "fail"))


def png_data(figure, dpi: int = 80) -> bytes:
    """The PNG bytes of a matplotlib Figure."""
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", dpi=dpi)
    return buffer.getvalue()


def figure_block(figure, caption: str, dpi: int = 80) -> str:
    """<figure> with the figure embedded as a base64 PNG and its caption."""
    data = base64.b64encode(png_data(figure, dpi)).decode("ascii")
    image = f'<img src="data:image/png;base64,{data}" alt="{text(caption)}" />'
    return element("figure", image + element("figcaption", text(caption)))


def section(title: str, content: str, anchor: str | None = None) -> str:
    return element("section", element("h2", text(title)) + content, id=anchor)


def preformatted(value: str) -> str:
    return element("pre", text(value))


def document(title: str, body: Sequence[str], subtitle: str = "") -> str:
    """The whole page: <!DOCTYPE html>, head with the title and the styles, the body."""
    head = (
        '<meta charset="utf-8" />'
        '<meta name="viewport" content="width=device-width, initial-scale=1" />'
        '<meta name="generator" content="fdc report" />'
        + element("title", text(title))
        + element("style", STYLE)
    )
    heading = element("h1", text(title)) + (paragraph(subtitle, "small") if subtitle else "")
    main = element("main", heading + "\n".join(body))
    return "<!DOCTYPE html>\n" + element("html", element("head", head) + element("body", main),
                                         lang="en") + "\n"  # fmt: skip
