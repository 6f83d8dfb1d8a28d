"""Sphinx configuration for symclosure's documentation."""

project = "symclosure"
author = "symclosure developers"
copyright = "2026, symclosure developers"
extensions = ["sphinx.ext.autodoc", "sphinx.ext.napoleon", "sphinx.ext.mathjax", "sphinx.ext.doctest", "myst_nb"]
napoleon_numpy_docstring = True
napoleon_google_docstring = False
autodoc_member_order = "bysource"
exclude_patterns = ["_build", "**.ipynb_checkpoints"]
# The tutorial notebook is stored without outputs; the build executes it to show them (so does
# tests/test_notebook.py), and an error in it fails the build.
nb_execution_mode = "auto"
nb_execution_timeout = 300
nb_execution_raise_on_error = True
html_theme = "alabaster"
nitpicky = False
# numpydoc type names such as "matrix" are prose, not cross-references to one of several attributes
suppress_warnings = ["ref.python"]
# "Attributes" sections as fields of the class, so that autodoc's members do not describe them twice
napoleon_use_ivar = True
