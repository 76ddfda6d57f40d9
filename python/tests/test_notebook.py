"""docs/notebooks/tour.ipynb runs from top to bottom (nbclient, the ipykernel of this
interpreter), and its committed copy carries the outputs a viewer shows."""
import os

import nbformat
import pytest

NOTEBOOK = os.path.join(os.path.dirname(__file__), "..", "..", "docs", "notebooks", "tour.ipynb")


def test_committed_notebook_has_its_outputs():
    nb = nbformat.read(NOTEBOOK, as_version=4)
    code = [c for c in nb.cells if c.cell_type == "code"]
    assert code and all(c.outputs for c in code[1:]), "regenerate with python/make_tour.py"
    images = [o for c in code for o in c.outputs if "image/png" in o.get("data", {})]
    assert len(images) >= 7
    assert os.path.getsize(NOTEBOOK) < 400 * 1024


def test_notebook_executes(tmp_path, monkeypatch):
    nbclient = pytest.importorskip("nbclient")
    import softgfx
    # The kernel (Debian's kernelspec "python3": /usr/bin/python3) runs in tmp_path and imports
    # this very module, by an absolute path; PYDEVD_...: no debugger warning about frozen modules.
    here = os.path.dirname(os.path.dirname(os.path.abspath(softgfx.__file__)))
    monkeypatch.setenv("PYTHONPATH", here + os.pathsep + os.environ.get("PYTHONPATH", ""))
    monkeypatch.setenv("PYDEVD_DISABLE_FILE_VALIDATION", "1")
    nb = nbformat.read(NOTEBOOK, as_version=4)
    for cell in nb.cells:
        if cell.cell_type == "code":
            cell.outputs = []
    client = nbclient.NotebookClient(nb, timeout=120, kernel_name="python3",
                                     resources={"metadata": {"path": str(tmp_path)}})
    client.execute()
    errors = [o for c in nb.cells if c.cell_type == "code" for o in c.outputs if o.output_type == "error"]
    assert not errors
    images = [o for c in nb.cells if c.cell_type == "code" for o in c.outputs if "image/png" in o.get("data", {})]
    assert len(images) >= 7
