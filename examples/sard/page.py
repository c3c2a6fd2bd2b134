"""A report page as data, written both as Markdown and as self-contained HTML, with every text escaped.

A page is a sequence of blocks (:class:`Heading`, :class:`Paragraph`, :class:`Table`); their text is a sequence
of inline pieces: a plain ``str``, :class:`Code`, :class:`Bold`, :class:`Link` or :class:`Image`. Plain text and
code are *text*, never markup: :func:`escape_markdown` and :func:`html.escape` make any string (a method name
from ``experiment.json``, a point name, a run path) show as itself on both pages, so nothing read from a run file
can add a link, an image, a table column or an HTML tag. :func:`to_markdown` and :func:`to_html` write the two
pages; the HTML page has its style inline (no external CSS or JS) and shows the pictures that lie beside it.

Examples
--------
>>> blocks = [Heading(1, "Report"), Paragraph(("method ", Code("<b>|x"), ": ", Link("table", "table.md")))]
>>> print(to_markdown(blocks))
# Report
<BLANKLINE>
method `<b>\\|x`: [table](table.md)
<BLANKLINE>
>>> "<code>&lt;b&gt;|x</code>" in to_html(blocks, "Report")
True
"""

from __future__ import annotations

import html
import re
from collections.abc import Sequence
from dataclasses import dataclass
from urllib.parse import quote

__all__ = ["Bold", "Code", "Heading", "Image", "Link", "Paragraph", "Table", "escape_markdown", "to_html",
           "to_markdown"]


@dataclass(frozen=True)
class Code:
    """Inline code: shown verbatim in a monospace font.

    Examples
    --------
    >>> Code("H_{2,0}").text
    'H_{2,0}'
    """

    text: str


@dataclass(frozen=True)
class Bold:
    """Bold text.

    Examples
    --------
    >>> Bold("best").text
    'best'
    """

    text: str


@dataclass(frozen=True)
class Link:
    """A link to a file of the report (``href`` relative to the page).

    Examples
    --------
    >>> Link("PNG", "curves.png").href
    'curves.png'
    """

    text: str
    href: str


@dataclass(frozen=True)
class Image:
    """A picture of the report (``src`` relative to the page).

    Examples
    --------
    >>> Image("curves", "curves.png").src
    'curves.png'
    """

    alt: str
    src: str


Inline = str | Code | Bold | Link | Image
Cell = Inline | tuple[Inline, ...]


@dataclass(frozen=True)
class Heading:
    """A heading of level 1 to 6.

    Examples
    --------
    >>> to_markdown([Heading(2, "Runs")])
    '## Runs\\n'
    """

    level: int
    text: str


@dataclass(frozen=True)
class Paragraph:
    """A paragraph: inline pieces written one after the other.

    Examples
    --------
    >>> to_markdown([Paragraph(("a ", Bold("b")))])
    'a **b**\\n'
    """

    parts: tuple[Inline, ...]


@dataclass(frozen=True)
class Table:
    """A table: a header row and body rows of cells (each an inline piece or a tuple of them).

    Examples
    --------
    >>> print(to_markdown([Table(("Task", "Return"), (("Flat", "1.00"),))]), end="")
    | Task | Return |
    |---|---|
    | Flat | 1.00 |
    """

    header: tuple[Cell, ...]
    rows: tuple[tuple[Cell, ...], ...]


Block = Heading | Paragraph | Table

# Markdown characters escaped wherever they appear (CommonMark: any ASCII punctuation may be backslash-escaped)
_MD_ALWAYS = re.compile(r"([\\`*\[\]<>|&!~#])")
# "_" opens emphasis only where it does not follow a letter or digit
_MD_UNDERSCORE = re.compile(r"(?<![A-Za-z0-9])_")
# what would start a list item, a heading underline or a numbered item at the start of a paragraph
_MD_LEADING = re.compile(r"^([-+=])|^(\d+)([.)])")


def escape_markdown(text: str) -> str:
    """``text`` as Markdown that shows it literally: markup characters backslash-escaped, line breaks as spaces.

    Examples
    --------
    >>> escape_markdown("fixed:H_{2,0}")
    'fixed:H_{2,0}'
    >>> escape_markdown("<img src=x>|[a](b) _c_ *d*")
    '\\\\<img src=x\\\\>\\\\|\\\\[a\\\\](b) \\\\_c_ \\\\*d\\\\*'
    """
    if not isinstance(text, str):
        raise TypeError(f"text must be a str, got {type(text).__name__}")
    text = re.sub(r"[\r\n]+", " ", text)
    return _MD_UNDERSCORE.sub(r"\\_", _MD_ALWAYS.sub(r"\\\1", text))


def _md_paragraph_start(text: str) -> str:
    """``text`` (a paragraph's Markdown) with what would make it a list item or a heading underline escaped.

    Examples
    --------
    >>> print(_md_paragraph_start("- 1. item"), _md_paragraph_start("2) x"))
    \\- 1. item 2\\) x
    """
    return _MD_LEADING.sub(lambda m: f"\\{m.group(1)}" if m.group(1) else f"{m.group(2)}\\{m.group(3)}", text)


def _md_code(text: str) -> str:
    """A Markdown code span holding ``text`` verbatim (a fence longer than any backtick run in it; ``|`` escaped
    for tables)."""
    text = re.sub(r"[\r\n]+", " ", text).replace("|", "\\|")
    fence = "`" * (max((len(run) for run in re.findall(r"`+", text)), default=0) + 1)
    pad = " " if text.startswith(("`", " ")) or text.endswith(("`", " ")) else ""
    return f"{fence}{pad}{text}{pad}{fence}"


def _md_url(href: str) -> str:
    return quote(href, safe="/#")


def _md_inline(piece: Inline) -> str:
    if isinstance(piece, str):
        return escape_markdown(piece)
    if isinstance(piece, Code):
        return _md_code(piece.text)
    if isinstance(piece, Bold):
        return f"**{escape_markdown(piece.text)}**"
    if isinstance(piece, Link):
        return f"[{escape_markdown(piece.text)}]({_md_url(piece.href)})"
    if isinstance(piece, Image):
        return f"![{escape_markdown(piece.alt)}]({_md_url(piece.src)})"
    raise TypeError(f"not an inline piece: {piece!r}")


def _cell_parts(cell: Cell) -> tuple[Inline, ...]:
    return cell if isinstance(cell, tuple) else (cell,)


def _md_block(block: Block) -> str:
    if isinstance(block, Heading):
        return "#" * block.level + " " + escape_markdown(block.text)
    if isinstance(block, Paragraph):
        text = "".join(_md_inline(p) for p in block.parts)
        return _md_paragraph_start(text) if block.parts and isinstance(block.parts[0], str) else text
    if isinstance(block, Table):
        def row(cells: Sequence[Cell]) -> str:
            return "| " + " | ".join("".join(_md_inline(p) for p in _cell_parts(c)) for c in cells) + " |"
        return "\n".join([row(block.header), "|" + "---|" * len(block.header), *(row(r) for r in block.rows)])
    raise TypeError(f"not a block: {block!r}")


def to_markdown(blocks: Sequence[Block]) -> str:
    """The page as Markdown: the blocks separated by blank lines.

    Examples
    --------
    >>> to_markdown([Heading(1, "A"), Paragraph(("b",))])
    '# A\\n\\nb\\n'
    """
    return "\n\n".join(_md_block(b) for b in blocks) + "\n"


def _html_url(href: str) -> str:
    return html.escape(quote(href, safe="/#"))


def _html_inline(piece: Inline) -> str:
    if isinstance(piece, str):
        return html.escape(piece)
    if isinstance(piece, Code):
        return f"<code>{html.escape(piece.text)}</code>"
    if isinstance(piece, Bold):
        return f"<strong>{html.escape(piece.text)}</strong>"
    if isinstance(piece, Link):
        return f'<a href="{_html_url(piece.href)}">{html.escape(piece.text)}</a>'
    if isinstance(piece, Image):
        return f'<img src="{_html_url(piece.src)}" alt="{html.escape(piece.alt)}">'
    raise TypeError(f"not an inline piece: {piece!r}")


def _html_block(block: Block) -> str:
    if isinstance(block, Heading):
        return f"<h{block.level}>{html.escape(block.text)}</h{block.level}>"
    if isinstance(block, Paragraph):
        return "<p>" + "".join(_html_inline(p) for p in block.parts) + "</p>"
    if isinstance(block, Table):
        def row(cells: Sequence[Cell], tag: str) -> str:
            return "<tr>" + "".join(f"<{tag}>" + "".join(_html_inline(p) for p in _cell_parts(c)) + f"</{tag}>"
                                    for c in cells) + "</tr>"
        body = "\n".join(row(r, "td") for r in block.rows)
        return f"<table>\n<thead>{row(block.header, 'th')}</thead>\n<tbody>\n{body}\n</tbody>\n</table>"
    raise TypeError(f"not a block: {block!r}")


_STYLE = """body { font-family: sans-serif; max-width: 1200px; margin: 2em auto; padding: 0 1em; line-height: 1.4; }
img { max-width: 100%; }
table { border-collapse: collapse; margin: 1em 0; }
th, td { border: 1px solid #bbb; padding: 0.3em 0.6em; text-align: left; }
th { background: #eee; }
code { background: #f4f4f4; padding: 0 0.2em; }"""


def to_html(blocks: Sequence[Block], title: str) -> str:
    """The page as one self-contained HTML document: the style inline, no script, the pictures by relative path.

    Examples
    --------
    >>> page = to_html([Heading(1, "A & B")], "A & B")
    >>> page.startswith("<!DOCTYPE html>"), "<h1>A &amp; B</h1>" in page
    (True, True)
    """
    body = "\n".join(_html_block(b) for b in blocks)
    return (f'<!DOCTYPE html>\n<html lang="en">\n<head>\n<meta charset="utf-8">\n<title>{html.escape(title)}</title>\n'
            f"<style>\n{_STYLE}\n</style>\n</head>\n<body>\n{body}\n</body>\n</html>\n")
