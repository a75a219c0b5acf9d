"""The built documentation site as a reader sees it: every page in headless Chromium.

Usage::

    python tests/site_layout.py docs/_build/html [--width 1400]

(``make docs`` runs it after sphinx-build.) Opens every HTML page of the site (the start page,
getting started, model, validation, changelog, every how-to guide, every API page, the index)
in one headless Chromium at a 1400 px wide window, measures each with
:data:`browser.LAYOUT_PROBE` and exits 1 listing each page where

* the page scrolls sideways (its width beyond the window, or an element sticking out of it),
  or a box holding more than one table or code block does (the article's column: the text
  would scroll with the table),
* a table is wider than its box and that box does not scroll it,
* a code block or printed output is wider than its box and does not scroll,
* the reader sees a raw ``<!-- ... -->`` or ``BEGIN/END GENERATED`` marker.

A table or code block wider than the column is fine when it scrolls inside its own box (a box
that holds nothing else, such as the theme's ``div.pst-scrollable-table-container``).
Exits 0 with one line (pages checked) when every page passes, 2 when the folder is not a
built site or Chromium is not available.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from browser import Browser, ensure_chromium  # noqa: E402

#: Pages every build of the site has (relative to the HTML folder).
REQUIRED = ["index.html", "getting_started.html", "model.html", "validation.html",
            "changelog.html", "howto/index.html", "api/index.html"]

#: Folders of the build that hold no pages of their own.
SKIP = {"_static", "_sources", "_images", "_downloads", "_sphinx_design_static"}

#: JavaScript: what scrolls sideways in a box that is not a table's or a code block's own
#: (``column``: the article column scrolling sideways is the page scrolling sideways), and the
#: code blocks (``pre``) wider than their box that neither they nor their own box scroll
#: (``pre``). A box is a table's or code block's own when it holds nothing else (one child down
#: to the ``table`` or ``pre``).
OWN_BOXES = r"""
(() => {
  const text = e => (e.innerText || "").replace(/\s+/g, " ").trim().slice(0, 80);
  const sideways = e => /(auto|scroll)/.test(getComputedStyle(e).overflowX);
  const own = e => { for (let x = e; x; x = x.children.length === 1 ? x.children[0] : null)
      if (x.tagName === "TABLE" || x.tagName === "PRE") return true;
    return false; };
  const out = {column: [], pre: []};
  for (const e of document.body.querySelectorAll("*"))
    if (sideways(e) && e.clientWidth > 0 && e.scrollWidth > e.clientWidth + 1 && !own(e))
      out.column.push({tag: e.tagName.toLowerCase(), cls: String(e.className).slice(0, 60),
                       width: e.scrollWidth, box: e.clientWidth, text: text(e)});
  for (const p of document.body.querySelectorAll("pre")) {
    if (p.scrollWidth <= p.clientWidth + 1) continue;
    let ok = false;
    for (let x = p; x && x !== document.body; x = x.parentElement) {
      if (sideways(x)) { ok = true; break; }
      if (x.parentElement.children.length !== 1) break; }
    if (!ok) out.pre.push(text(p));
  }
  return out; })()
"""


def pages(folder: Path) -> list[Path]:
    """Every HTML page of the built site under ``folder``, sorted."""
    return sorted(p for p in folder.rglob("*.html")
                  if not SKIP.intersection(p.relative_to(folder).parts[:-1]))


def page_problems(browser: Browser, url: str) -> list[str]:
    """What is wrong with the page at ``url`` in ``browser`` (empty when nothing is)."""
    lay = browser.layout(url)
    found = []
    if lay["width"] > lay["viewport"]:
        found.append(f"the page is {lay['width']} px wide in a {lay['viewport']} px window")
    for e in lay["sticking_out"][:5]:
        found.append(f"sticks out to {e['right']} px: <{e['tag']} class='{e['cls']}'> "
                     f"{e['text']!r}")
    for t in lay["wide_tables"]:
        if not t["scrolls"]:
            found.append(f"table {t['width']} px wide in a {t['box']} px box that does not "
                         f"scroll: {t['text']!r}")
    boxes = browser.evaluate(OWN_BOXES)
    for e in boxes["column"][:5]:
        found.append(f"scrolls sideways, {e['width']} px in {e['box']} px: <{e['tag']} "
                     f"class='{e['cls']}'> {e['text']!r}")
    for text in boxes["pre"]:
        found.append(f"code block wider than its box, not scrolling: {text!r}")
    for m in list(dict.fromkeys(lay["markers"]))[:5]:  # (one line per place)
        found.append(f"raw marker in the text: {m!r}")
    return found


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("html", type=Path, help="the built site (docs/_build/html)")
    ap.add_argument("--width", type=int, default=1400, help="window width [CSS px]")
    args = ap.parse_args(argv)
    folder = args.html.resolve()
    missing = [name for name in REQUIRED if not (folder / name).is_file()]
    if missing:
        print(f"site_layout: {args.html} is not a built site: no {', '.join(missing)}",
              file=sys.stderr)
        return 2
    exe, why = ensure_chromium()
    if exe is None:
        print(f"site_layout: {why}", file=sys.stderr)
        return 2
    todo = pages(folder)
    bad = {}
    with Browser(exe, width=args.width, height=900) as b:
        for page in todo:
            found = page_problems(b, page.as_uri())
            if found:
                bad[page.relative_to(folder).as_posix()] = found
    if bad:
        print(f"site_layout: {len(bad)} of {len(todo)} pages do not fit a {args.width} px "
              f"window or show raw markers:", file=sys.stderr)
        for name, found in bad.items():
            print(f"  {name}", file=sys.stderr)
            for line in found:
                print(f"    {line}", file=sys.stderr)
        return 1
    print(f"site_layout: {len(todo)} pages at {args.width} px: no sideways scrolling, every "
          f"wide table and code block scrolls in its box, no raw markers")
    return 0


if __name__ == "__main__":
    sys.exit(main())
