"""Shared by every test: nothing is written into the folder the tests run in.

A command's default output folder is ``out/<command>`` of the working folder, made before the
command reads its inputs; a test that runs a command (in-process or as a subprocess) gives it
``--out`` in ``tmp_path`` or runs it there (``cwd=tmp_path``, ``monkeypatch.chdir``).
"""

from __future__ import annotations

from pathlib import Path

import pytest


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
