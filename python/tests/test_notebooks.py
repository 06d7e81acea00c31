"""The example notebooks run end to end (cut short: DROPLAB_QUICK=1), and are kept in the
repository without outputs."""
import os

import nbclient
import nbformat
import pytest
from conftest import ROOT

NOTEBOOKS = ["contact_angle_study.ipynb", "teaching.ipynb"]


@pytest.mark.parametrize("name", NOTEBOOKS)
def test_the_notebook_runs_end_to_end(name, monkeypatch):
    path = os.path.join(ROOT, "examples", name)
    nb = nbformat.read(path, as_version=4)
    assert all(not c.get("outputs") and not c.get("execution_count")
               for c in nb.cells if c.cell_type == "code"), f"{name}: outputs not stripped"
    monkeypatch.setenv("DROPLAB_QUICK", "1")
    client = nbclient.NotebookClient(nb, timeout=300, kernel_name="python3",
                                     resources={"metadata": {"path": ROOT}})
    client.execute()
    shown = [o for c in nb.cells if c.cell_type == "code" for o in c.outputs]
    assert any("image/png" in o.get("data", {}) for o in shown), f"{name}: no picture"
