"""Sphinx configuration of the tractor-ride documentation (``make docs``; docs/README.md)."""

from __future__ import annotations

import os
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
sys.path.insert(0, str(HERE))  # _gallery.py: the order and output folder of the how-tos

import tractor_ride  # noqa: E402  (the installed package with its built core)

os.environ.setdefault("MPLBACKEND", "Agg")

project = "tractor-ride"
author = "the tractor-ride developers"
copyright = "the tractor-ride developers"
release = tractor_ride.__version__
version = release

extensions = [
    "sphinx.ext.autodoc",
    "sphinx.ext.autosummary",
    "sphinx.ext.mathjax",
    "sphinx.ext.intersphinx",
    "numpydoc",
    "myst_parser",
    "sphinx_gallery.gen_gallery",
]

source_suffix = {".rst": "restructuredtext", ".md": "markdown"}
root_doc = "index"
exclude_patterns = ["_build", "README.md", "Thumbs.db", ".DS_Store",
                    "howto/*.ipynb", "howto/*.py", "howto/*.zip", "howto/*.json"]
templates_path = ["_templates"]

# --- API reference -------------------------------------------------------------------------
autosummary_generate = True
autosummary_imported_members = True
autodoc_default_options = {"show-inheritance": True}
autodoc_typehints = "none"          # the numpydoc sections carry the types and the units
autodoc_member_order = "bysource"
numpydoc_show_class_members = False  # the class template lists the members instead
numpydoc_class_members_toctree = False
numpydoc_xref_param_type = False
add_module_names = False

intersphinx_mapping = {}  # no network at build time: cross-references stay within the site

# --- Markdown (docs/model.md, docs/validation.md, the guides) -----------------------------
myst_enable_extensions = ["dollarmath"]
myst_heading_anchors = 3

# --- how-to gallery: examples/ executed at every build -------------------------------------
sphinx_gallery_conf = {
    "examples_dirs": ["../examples"],
    "gallery_dirs": ["howto"],
    "filename_pattern": r".*\.py$",              # run every example, not only plot_*.py
    "ignore_pattern": r"(__init__|conftest)\.py$",
    "within_subsection_order": "_gallery.HowToOrder",
    "reset_argv": "_gallery.output_folder",      # each script writes to docs/_build/examples/
    "download_all_examples": False,
    "remove_config_comments": True,
    "abort_on_example_error": False,
    "only_warn_on_example_error": False,
    "capture_repr": (),
    "matplotlib_animations": False,
    "image_scrapers": ("matplotlib",),
    "show_memory": False,
    "write_computation_times": False,
    "show_signature": False,
}

# --- HTML ------------------------------------------------------------------------------------
html_theme = "pydata_sphinx_theme"
html_title = f"tractor-ride {release}"
html_theme_options = {
    "navigation_with_keys": False,
    "show_toc_level": 2,
    "header_links_before_dropdown": 6,
    "secondary_sidebar_items": ["page-toc"],
    "footer_start": ["copyright"],
    "footer_end": ["sphinx-version"],
}
html_sidebars = {"**": ["sidebar-nav-bs"], "index": [], "getting_started": []}
html_show_sourcelink = False
html_static_path = ["_static"]
html_css_files = ["tractor_ride.css"]  # a wider column on wide screens; tables scroll in it


# --- constants ----------------------------------------------------------------------------
# A module-level constant without a ``#:`` comment would show the docstring of its type
# ("Built-in immutable sequence..."). Drop that, and list what the constant holds instead.
def _constant_docs(app, what, name, obj, options, lines):
    if what != "data":
        return
    import inspect

    own = inspect.getdoc(type(obj)) or ""
    if lines and "\n".join(lines).strip() == own.strip():
        del lines[:]
    if isinstance(obj, (int, float)) and not isinstance(obj, bool):
        lines += ["", f"Value: ``{obj!r}``."]
    elif isinstance(obj, (tuple, list)) and all(isinstance(v, str) for v in obj):
        lines += ["", f"Holds {len(obj)} entries: " + ", ".join(f"``{v}``" for v in obj) + "."]
    elif hasattr(obj, "keys") and all(isinstance(k, str) for k in obj.keys()):
        keys = list(obj.keys())
        lines += ["", f"A mapping of {len(keys)} keys: " + ", ".join(f"``{k}``" for k in keys)
                  + "."]
    elif len(repr(obj)) <= 400:
        lines += ["", f"Value: ``{obj!r}``."]


def setup(app):
    app.connect("autodoc-process-docstring", _constant_docs, priority=100)
