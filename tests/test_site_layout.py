"""tests/site_layout.py, the check ``make docs`` runs on the built site: what it flags."""

from __future__ import annotations

import site_layout

WIDE = "".join(f"<td>{'x' * 40}{i}</td>" for i in range(60))  # a table of about 3000 px
LONG = "y" * 600                                               # a line of about 4000 px


def _page(path, body):
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(f"<!DOCTYPE html><html><body><main style='width:900px'>{body}</main>"
                    f"</body></html>")
    return path


def test_a_page_that_fits_and_scrolls_its_wide_boxes_passes(browser, tmp_path):
    good = _page(tmp_path / "good.html",
                 f"<p>text</p><div style='overflow-x:auto'><table><tr>{WIDE}</tr></table></div>"
                 f"<pre style='overflow-x:auto'>{LONG}</pre>")
    assert site_layout.page_problems(browser, good.as_uri()) == []


def test_page_wide_overflow_an_unscrolled_table_or_code_block_is_flagged(browser, tmp_path):
    """Each way a page can scroll sideways is named: past the window, in a column holding
    more than the table, in a code block that clips."""
    table = _page(tmp_path / "table.html", f"<table><tr>{WIDE}</tr></table>")
    found = site_layout.page_problems(browser, table.as_uri())
    assert any("px wide in a 1400 px window" in f for f in found), found
    assert any("sticks out" in f and "<table" in f for f in found), found
    assert any(f.startswith("table ") and "does not scroll" in f for f in found), found
    # the article's column scrolling the table with its text is the page scrolling sideways
    column = _page(tmp_path / "column.html",
                   f"<div class='article' style='overflow-x:auto'><p>text</p>"
                   f"<div><table><tr>{WIDE}</tr></table></div></div>")
    found = site_layout.page_problems(browser, column.as_uri())
    assert len(found) == 1 and found[0].startswith("scrolls sideways"), found
    assert "<div class='article'>" in found[0]
    code = _page(tmp_path / "code.html", f"<pre style='overflow:hidden'>{LONG}</pre>")
    found = site_layout.page_problems(browser, code.as_uri())
    assert found == [f"code block wider than its box, not scrolling: {LONG[:80]!r}"], found


def test_a_raw_marker_is_flagged(browser, tmp_path):
    page = _page(tmp_path / "marker.html",
                 "<p>&lt;!-- BEGIN GENERATED: ledger --&gt;</p><p>a table</p>")
    found = site_layout.page_problems(browser, page.as_uri())
    assert len(found) == 1 and found[0].startswith("raw marker in the text:"), found
    assert "BEGIN GENERATED" in found[0]
    # a real HTML comment is not seen by the reader
    page = _page(tmp_path / "comment.html", "<!-- BEGIN GENERATED: ledger --><p>a table</p>")
    assert site_layout.page_problems(browser, page.as_uri()) == []


def test_the_script_checks_every_page_and_names_the_bad_ones(chromium, tmp_path, capsys):
    site = tmp_path / "html"
    for name in site_layout.REQUIRED:
        _page(site / name, "<p>fits</p>")
    _page(site / "_static" / "skipped.html", f"<table><tr>{WIDE}</tr></table>")
    _page(site / "api" / "generated" / "f.html", "<p>fits</p>")
    assert len(site_layout.pages(site)) == len(site_layout.REQUIRED) + 1
    assert site_layout.main([str(site)]) == 0
    assert f"{len(site_layout.REQUIRED) + 1} pages at 1400 px" in capsys.readouterr().out
    _page(site / "howto" / "bad.html", f"<p>&lt;!--</p><table><tr>{WIDE}</tr></table>")
    assert site_layout.main([str(site)]) == 1
    err = capsys.readouterr().err
    assert "1 of 9 pages" in err and "\n  howto/bad.html\n" in err and "raw marker" in err
    (site / "model.html").unlink()
    assert site_layout.main([str(site)]) == 2
    assert "no model.html" in capsys.readouterr().err
