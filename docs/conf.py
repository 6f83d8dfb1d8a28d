"""Sphinx configuration for symclosure's documentation."""

project = "symclosure"
author = "symclosure developers"
copyright = "2026, symclosure developers"
extensions = ["sphinx.ext.autodoc", "sphinx.ext.napoleon", "sphinx.ext.mathjax", "sphinx.ext.doctest"]
napoleon_numpy_docstring = True
napoleon_google_docstring = False
autodoc_member_order = "bysource"
exclude_patterns = ["_build"]
html_theme = "alabaster"
nitpicky = False
# numpydoc type names such as "matrix" are prose, not cross-references to one of several attributes
suppress_warnings = ["ref.python"]
# "Attributes" sections as fields of the class, so that autodoc's members do not describe them twice
napoleon_use_ivar = True
