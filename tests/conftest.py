"""Fixtures shared by the test files.

- Nothing is written into the folder the tests run in: a command's default output folder is
  ``out/<command>`` of the working folder, made before the command reads its inputs; a test that
  runs a command (in-process or as a subprocess) gives it ``--out`` in ``tmp_path`` or runs it
  there (``cwd=tmp_path``, ``monkeypatch.chdir``).
- Headless Chromium (tests/browser.py): ``chromium`` installs Debian's ``chromium`` with apt-get
  when it is absent (root or passwordless sudo) and FAILS with the reason when it cannot: the
  rendering of the report and of the documentation is part of what the project promises, so
  those tests are never skipped. ``browser`` is one Chromium for the session, driven over its
  DevTools pipe at a 1400 px wide viewport.
"""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).parent))
from browser import Browser, ensure_chromium  # noqa: E402

#: The viewport width of the layout checks [CSS px]: a laptop's browser window.
VIEWPORT = 1400


def _tree(folder: Path) -> set[str]:
    return {p.relative_to(folder).as_posix() for p in folder.rglob("*")} if folder.is_dir() \
        else set()


@pytest.fixture(scope="function", autouse=True)
def _nothing_written_to_the_working_folder():
    out = Path.cwd() / "out"
    before, existed = _tree(out), out.exists()
    yield
    new = sorted(_tree(out) - before)
    made = not existed and out.exists()
    assert not (new or made), (f"the tests wrote into {out} (give the command --out in "
                               f"tmp_path, or run it there): {new[:10] or [str(out)]}")


@pytest.fixture(scope="session")
def chromium():
    """Path of a headless-capable Chromium, installed with apt-get when absent."""
    path, why = ensure_chromium()
    if path is None:
        pytest.fail(why)
    return path


@pytest.fixture(scope="session")
def browser(chromium):
    """One headless Chromium for the session at a :data:`VIEWPORT` px wide window."""
    b = Browser(chromium, width=VIEWPORT, height=900)
    yield b
    b.close()
