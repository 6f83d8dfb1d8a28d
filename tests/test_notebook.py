"""The tutorial notebook (issue 14, item 8) is stored without outputs, runs top to bottom, and shows results."""

import nbformat
import pytest

from tests.conftest import ROOT

NOTEBOOK = ROOT / "docs" / "tutorial_notebook.ipynb"


def test_the_notebook_is_stored_without_outputs():
    nb = nbformat.read(NOTEBOOK, as_version=4)
    nbformat.validate(nb)
    code = [c for c in nb.cells if c.cell_type == "code"]
    assert code and all(c.outputs == [] and c.execution_count is None for c in code)


@pytest.fixture(scope="module")
def executed():
    from nbclient import NotebookClient

    nb = nbformat.read(NOTEBOOK, as_version=4)
    NotebookClient(nb, timeout=300, kernel_name="python3",
                   resources={"metadata": {"path": str(NOTEBOOK.parent)}}).execute()
    return nb


def _outputs(nb, mime):
    return [o["data"][mime] for c in nb.cells if c.cell_type == "code" for o in c.outputs
            if o.get("output_type") in ("execute_result", "display_data") and mime in o.get("data", {})]


@pytest.mark.slow
def test_the_notebook_runs_and_displays_verdicts_certificates_and_a_picture(executed):
    errors = [o for c in executed.cells if c.cell_type == "code" for o in c.outputs if o.get("output_type") == "error"]
    assert not errors, errors
    html = "\n".join(_outputs(executed, "text/html"))
    assert "form-closed</strong> (order 1)" in html  # Fig. 3c built in Python
    assert "undetermined</strong> (order 1)" in html and "free cone C: line (1, 1, 1)" in html  # Fig. 3d centred
    assert "not-form-closed</strong>" in html  # off centre
    assert "form-closed</strong> (order 2, exact)" in html and "λ = [5, 5, 8]" in html
    assert _outputs(executed, "image/png"), "the picture cell shows no image"
    printed = "".join(o.get("text", "") for c in executed.cells if c.cell_type == "code" for o in c.outputs
                      if o.get("output_type") == "stream")
    assert "floats are not exact" in printed and "rationalize=10: 4 float entries replaced" in printed
