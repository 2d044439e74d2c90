"""A strict check of the `fdc report` pages: well-formed (parsed as XML), only HTML5 elements
nested where HTML allows them, a title and a charset, unique ids, every image embedded and
decodable. Returns the parsed tree for further checks."""

from __future__ import annotations

import base64
import io
import xml.etree.ElementTree as ET
from html.parser import HTMLParser

ELEMENTS = {
    "html", "head", "body", "main", "section", "title", "meta", "style", "h1", "h2", "h3", "p",
    "table", "thead", "tbody", "tr", "th", "td", "figure", "figcaption", "img", "pre", "span",
    "ul", "li", "a", "code",
}  # fmt: skip
VOID = {"meta", "img", "br", "hr"}
PARENTS = {  # element -> the elements it may be a child of
    "head": {"html"}, "body": {"html"}, "title": {"head"}, "meta": {"head"}, "style": {"head"},
    "tr": {"thead", "tbody"}, "th": {"tr"}, "td": {"tr"}, "thead": {"table"},
    "tbody": {"table"}, "li": {"ul"}, "figcaption": {"figure"},
}  # fmt: skip
PHRASING_ONLY = {"p", "h1", "h2", "h3", "span", "figcaption", "pre", "th", "title"}
BLOCK = {"section", "table", "figure", "p", "ul", "pre", "main", "h1", "h2", "h3"}


class _Tags(HTMLParser):
    """The page as the HTML tokenizer sees it: every start tag must have an end tag."""

    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.stack: list[str] = []
        self.problems: list[str] = []
        self.doctype = None

    def handle_decl(self, decl):
        self.doctype = decl

    def handle_starttag(self, tag, attrs):
        if tag not in ELEMENTS:
            self.problems.append(f"unknown element <{tag}>")
        parent = self.stack[-1] if self.stack else None
        if tag in PARENTS and parent not in PARENTS[tag]:
            self.problems.append(f"<{tag}> inside <{parent}>")
        if parent in PHRASING_ONLY and tag in BLOCK:
            self.problems.append(f"block <{tag}> inside <{parent}>")
        if tag not in VOID:
            self.stack.append(tag)

    def handle_startendtag(self, tag, attrs):
        if tag not in VOID:
            self.problems.append(f"<{tag} /> is not a void element")
        self.handle_starttag(tag, attrs)

    def handle_endtag(self, tag):
        if not self.stack or self.stack[-1] != tag:
            self.problems.append(f"</{tag}> closes {self.stack[-1] if self.stack else 'nothing'}")
        else:
            self.stack.pop()


def check_page(text: str) -> ET.Element:
    """Assert the page is valid as described above; return its root element."""
    from PIL import Image

    assert text.startswith("<!DOCTYPE html>\n")
    tags = _Tags()
    tags.feed(text)
    tags.close()
    assert tags.doctype == "DOCTYPE html"
    assert tags.problems == [] and tags.stack == [], tags.problems[:5]
    root = ET.fromstring(text.split("\n", 1)[1])  # strict: raises on any malformed markup
    assert root.tag == "html" and root.get("lang")
    head, body = list(root)
    assert head.tag == "head" and body.tag == "body"
    assert head.find("title") is not None and (head.find("title").text or "").strip()
    assert any(m.get("charset") == "utf-8" for m in head.iter("meta"))
    ids = [e.get("id") for e in root.iter() if e.get("id")]
    assert len(ids) == len(set(ids))
    for img in root.iter("img"):
        src, alt = img.get("src"), img.get("alt")
        assert alt and src.startswith("data:image/png;base64,")
        data = base64.b64decode(src.split(",", 1)[1], validate=True)
        with Image.open(io.BytesIO(data)) as image:
            image.verify()
            assert image.format == "PNG" and image.size[0] > 200 and image.size[1] > 100
    assert 'src="http' not in text and "<script" not in text  # self-contained, no scripts
    return root


def all_text(root: ET.Element) -> str:
    return " ".join(t for t in root.itertext())
