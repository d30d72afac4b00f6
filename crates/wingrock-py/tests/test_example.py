"""docs/python_example.py runs (its plot cell needs matplotlib and is skipped unless run as a
script), and its numbers are the sweep's."""

import runpy

import numpy as np

import wingrock
from conftest import FIXTURES, REPO


def test_the_example_runs_without_plotting(capsys):
    g = runpy.run_path(str(REPO / "docs" / "python_example.py"), run_name="wingrock_example")
    direct = wingrock.sweep(FIXTURES / "delta80_table_sweep.toml")
    assert g["alpha"].tolist() == [r["alpha_deg"] for r in direct]
    amp = g["amplitude"]
    assert np.isnan(amp[0]), "no cycle at 15 deg: below the onset at 20 deg (fixtures/README.md)"
    assert np.nanmax(amp) == max(r["amplitude_deg"] for r in direct if r["amplitude_deg"] is not None)
    assert g["done_total"][-1][0] == g["done_total"][-1][1]
    assert "wing rock from alpha" in capsys.readouterr().out
    assert callable(g["plot"])
