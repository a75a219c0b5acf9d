"""Fixtures shared by the test files: headless Chromium (tests/browser.py).

``chromium`` installs Debian's ``chromium`` with apt-get when it is absent (root or
passwordless sudo) and FAILS with the reason when it cannot: the rendering of the report and of
the documentation is part of what the project promises, so those tests are never skipped.
``browser`` is one Chromium for the session, driven over its DevTools pipe at a 1400 px wide
viewport.
"""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).parent))
from browser import Browser, ensure_chromium  # noqa: E402

#: The viewport width of the layout checks [CSS px]: a laptop's browser window.
VIEWPORT = 1400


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
