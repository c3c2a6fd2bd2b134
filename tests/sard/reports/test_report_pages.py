"""The report's two pages: index.html parses with balanced tags, every image and link of both pages exists, the
symmetry-search table counts the points, and text from the run files is escaped (a hostile method name)."""

from __future__ import annotations

import json
import re
from html.parser import HTMLParser
from pathlib import Path

import pytest

from sard.config import TrainConfig
from sard.page import Code, Paragraph, Table, escape_markdown, to_html, to_markdown
from sard.report import load_runs, search_summary, write_report
from sard.train import train

TINY = dict(timesteps=600, batch_size=300, minibatch_size=100, num_envs=4, max_episode_steps=50, gnn=(16,),
            jsmlp=(16,))
HOSTILE = "<script>alert(1)</script> | ![x](http://evil/x.png) [a](b) **b** _c_ `d` &amp; # h\n- item"
VOID = {"img", "meta", "br", "hr", "link", "input"}


class StrictParser(HTMLParser):
    """Collects every tag, src and href; fails on a closing tag that does not match the open one."""

    def __init__(self) -> None:
        super().__init__(convert_charrefs=True)
        self.stack: list[str] = []
        self.refs: list[str] = []
        self.tags: list[str] = []
        self.text: list[str] = []

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        self.tags.append(tag)
        self.refs += [v for k, v in attrs if k in ("src", "href") and v is not None]
        if tag not in VOID:
            self.stack.append(tag)

    def handle_endtag(self, tag: str) -> None:
        assert self.stack and self.stack[-1] == tag, f"</{tag}> closes {self.stack[-1:]}"
        self.stack.pop()

    def handle_data(self, data: str) -> None:
        self.text.append(data)


def parse(page: str) -> StrictParser:
    parser = StrictParser()
    parser.feed(page)
    parser.close()
    assert parser.stack == [], f"unclosed tags {parser.stack}"
    return parser


@pytest.fixture(scope="module")
def report(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """Two real tiny runs, one of them with a hostile method name in its experiment.json."""
    root = tmp_path_factory.mktemp("runs")
    for name, symmetry in (("search", "search"), ("fixed", "fixed:H_{2,0}")):
        train(TrainConfig(symmetry=symmetry, seed=0, **TINY), root / name, progress=False)
    (root / "fixed" / "experiment.json").write_text(json.dumps({"method": HOSTILE, "task": "LocomotionFlat",
                                                                 "seed": 0}))
    best = json.loads((root / "fixed" / "best_design.json").read_text())
    (root / "fixed" / "best_design.json").write_text(json.dumps({**best, "point": "<i>H</i>|`x`"}))
    return write_report([root], root / "report", render=False)


def test_the_html_parses_and_every_image_and_link_exists(report: Path) -> None:
    out = report.parent
    html = (out / "index.html").read_text()
    parser = parse(html)
    assert parser.tags[:1] == ["html"] and "script" not in parser.tags and "style" in parser.tags
    assert not re.search(r"<link|<script|https?://(?!evil)", html)  # self-contained: no external CSS or JS
    assert parser.refs and all((out / ref).is_file() for ref in parser.refs), parser.refs
    assert {"table.md", "overview.png", "curves-LocomotionFlat.png"} <= set(parser.refs)
    md_refs = re.findall(r"(?<!\\)\]\(([^)]*)\)", report.read_text())
    assert sorted(set(md_refs)) == sorted(set(parser.refs))
    assert all((out / ref).is_file() for ref in md_refs)


def test_a_hostile_method_name_is_shown_as_text(report: Path) -> None:
    html = (report.parent / "index.html").read_text()
    text = "".join(parse(html).text)
    assert HOSTILE.replace("\n", " ") in text or HOSTILE in text
    assert "<i>H</i>|`x`" in text
    assert not any(":" in ref for ref in parse(html).refs)  # every ref is a file of the report
    md = report.read_text()
    prose = re.sub(r"(`+) .*? \1|(`+)[^`]*?\2", "", md)  # outside code spans (shown verbatim) ...
    assert not re.search(r"(?<!\\)[<]|(?<!\\)\]\(http", prose)  # ... no tag and no link to elsewhere
    assert escape_markdown(HOSTILE) in md
    # the Markdown tables keep their columns: no row has more unescaped pipes than its header
    for block in md.split("\n\n"):
        rows = [r for r in block.splitlines() if r.startswith("|")]
        if rows:
            widths = {len(re.findall(r"(?<!\\)\|", r)) for r in rows}
            assert len(widths) == 1, block


def test_the_search_table_counts_points_and_iterations(report: Path) -> None:
    runs = load_runs([report.parent.parent])
    searching = [r for r in runs if r.config.symmetry == "search"]
    assert len(searching) == 1
    s = search_summary(searching[0])
    assert sum(k for _, k in s.held) == len(searching[0].metrics) and s.points == len({m["point"] for m in
                                                                                      searching[0].metrics})
    md = report.read_text()
    assert "## Symmetry search" in md
    row = next(ln for ln in md.splitlines() if ln.startswith("| LocomotionFlat | sard |") and "× " in ln)
    assert f"| {s.points} |" in row and f"`{s.final.name}`" in row


def test_code_spans_and_cells_escape_both_ways() -> None:
    blocks = [Paragraph(("a", Code("``x|y``"))), Table(("h",), ((Code("a|b"),),))]
    md = to_markdown(blocks)
    assert "```" in md and "a\\|b" in md
    text = "".join(parse(to_html(blocks, "t")).text)
    assert "``x|y``" in text and "a|b" in text
