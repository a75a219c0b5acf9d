"""Markdown to HTML for the report: the subset its documents use (headings, paragraphs, lists,
tables, emphasis, code, links), escaped, with headings shifted into the report's levels."""

from __future__ import annotations

import html
import re

__all__ = ["markdown_to_html"]

def _esc(x) -> str:
    return html.escape(str(x), quote=True)


def _inline_md(text: str) -> str:
    text = _esc(re.sub(r"<!--.*?-->", "", text))
    text = re.sub(r"`([^`]+)`", r"<code>\1</code>", text)
    text = re.sub(r"\*\*([^*]+)\*\*", r"<b>\1</b>", text)
    text = re.sub(r"(?<![\w*])\*([^*\s][^*]*)\*(?![\w*])", r"<i>\1</i>", text)
    return text.replace("\\|", "|")  # an escaped pipe (Markdown's, in and outside tables)


def markdown_to_html(md: str) -> str:
    """A small Markdown subset as HTML: headings, paragraphs, lists, pipe tables, code blocks.

    Parameters
    ----------
    md : str
        Markdown text (such as ``docs/validation.md``). Headings are shifted down two levels
        so they nest under the report's sections.

    Returns
    -------
    str
        HTML; all text is escaped, nothing is executed or fetched; HTML comments are left out
        and each table sits in a box that scrolls it sideways when it is wider than the page.
    """
    out, para, lines = [], [], md.splitlines()

    def flush():
        if para:
            out.append(f"<p>{_inline_md(' '.join(para))}</p>")
            para.clear()

    i = 0
    while i < len(lines):
        line = lines[i].rstrip()
        s = line.strip()
        if s.startswith("```"):
            flush()
            j = i + 1
            while j < len(lines) and not lines[j].strip().startswith("```"):
                j += 1
            out.append(f"<pre>{_esc(chr(10).join(lines[i + 1:j]))}</pre>")
            i = j + 1
            continue
        if s.startswith("<!--"):
            # an HTML comment (the generated blocks' BEGIN/END markers) is for the document's
            # editors, not its readers: left out, to its closing -->
            flush()
            j = i
            while j < len(lines) and "-->" not in lines[j]:
                j += 1
            i = j + 1
            continue
        m = re.match(r"^(#{1,6})\s+(.*)$", s)
        if m:
            flush()
            level = min(len(m.group(1)) + 2, 6)
            out.append(f"<h{level}>{_inline_md(m.group(2))}</h{level}>")
        elif s.startswith("|"):
            flush()
            block = []
            while i < len(lines) and lines[i].strip().startswith("|"):
                row = re.split(r"(?<!\\)\|", lines[i].strip().strip("|"))
                block.append([c.strip().replace("\\|", "|") for c in row])
                i += 1
            body = [r for r in block if not all(re.fullmatch(r":?-{2,}:?", c or "--")
                                                for c in r)]
            if body:
                head = "".join(f"<th class='l'>{_inline_md(c)}</th>" for c in body[0])
                rows = "".join("<tr>" + "".join(f"<td class='l'>{_inline_md(c)}</td>"
                                                for c in r) + "</tr>" for r in body[1:])
                out.append(f"<div class='wide'><table><thead><tr>{head}</tr></thead>"
                           f"<tbody>{rows}</tbody></table></div>")
            continue
        elif re.match(r"^([*+-]|\d+\.)\s+", s):
            flush()
            ordered = bool(re.match(r"^\d+\.", s))
            items = []
            while i < len(lines) and lines[i].strip():
                t = lines[i].strip()
                mm = re.match(r"^([*+-]|\d+\.)\s+(.*)$", t)
                if mm:
                    items.append(mm.group(2))
                elif items:
                    items[-1] += " " + t
                i += 1
            tag = "ol" if ordered else "ul"
            out.append(f"<{tag}>" + "".join(f"<li>{_inline_md(t)}</li>" for t in items)
                       + f"</{tag}>")
            continue
        elif not s:
            flush()
        else:
            para.append(s)
        i += 1
    flush()
    return "\n".join(out)
