"""The paper audit (issue 16): every checkable claim of Krut et al. (2010), with a status computed by the tool.

The claims are data (``symclosure/paper/claims.toml``): for each, the quote,
where it is, what symclosure computes and the command that reproduces it, and
the name of the check (:data:`symclosure.paper.checks.CHECKS`) that computes its
status when the audit runs: agrees, disagrees (an erratum) or cannot be
checked here (with the reason). :func:`~symclosure.paper.audit.run_audit` runs
them; :mod:`~symclosure.paper.render` writes the report (``symclosure
audit-paper``) and ``docs/paper_audit.rst``.

Importing this package loads only the standard library; the checks import
what they need when they run.
"""

__all__: list[str] = []
