"""Each function of the package on the repository's fixtures, against the CLI's --json output."""

import pathlib
import shutil

import numpy as np
import pytest

import wingrock
from conftest import FIXTURES, cli_json, same, small_delta

# The fixtures `predict` and `simulate` read (derivative sets and the literature polynomial).
ROLL_FIXTURES = [
    "delta80_derivatives.toml",
    "delta80_derivatives_si.toml",
    "delta80_threshold_cycle.toml",
    "delta80_offset.toml",
    "flying_wing_3dof.toml",
    "flying_wing_3dof_paper.toml",
    "nayfeh1989_delta80_alpha25.toml",
]


@pytest.mark.parametrize("name", ROLL_FIXTURES)
def test_predict_is_the_cli_json(name):
    path = FIXTURES / name
    result = wingrock.predict(path)
    assert isinstance(result, list) and result, "one dict per alpha"
    same(result, cli_json("predict", path))


def test_predict_with_uncertainty_is_the_cli_json():
    # the [uncertainty] band is a JSON-only field: the package must have it too
    path = FIXTURES / "delta80_table_sweep_uncertainty.toml"
    result = wingrock.sweep(path)
    assert "uncertainty" in result[-1]
    same(result, cli_json("sweep", path))


@pytest.mark.parametrize("name", ["delta80_derivatives.toml", "flying_wing_3dof.toml"])
def test_simulate_is_the_cli_json(name):
    path = FIXTURES / name
    same(wingrock.simulate(path), cli_json("simulate", path))


def test_simulate_options_are_the_cli_flags():
    path = FIXTURES / "delta80_derivatives.toml"
    py = wingrock.simulate(path, alpha_deg=30.0, phi0_deg=10.0, cycles=5, max_steps=100000)
    same(py, cli_json("simulate", path, "--alpha-deg", 30, "--phi0-deg", 10, "--cycles", 5, "--max-steps", 100000))
    assert py[0]["settled"] is False and py[0]["stop"] == "max_cycles", "5 cycles cannot settle"


def test_sweep_is_the_cli_json():
    path = FIXTURES / "delta80_table_sweep.toml"
    result = wingrock.sweep(path)
    assert len(result) == 26, "alpha 15..40 step 1"
    same(result, cli_json("sweep", path))


def small_geometry_case(tmp_path: pathlib.Path) -> pathlib.Path:
    """The 80-deg delta geometry on a coarse lattice (fast), as a file."""
    text = (FIXTURES / "delta80_geometry.toml").read_text()
    text = text.replace("n_span = 40", "n_span = 6").replace("n_chord = 24", "n_chord = 4")
    path = tmp_path / "delta80_small.toml"
    path.write_text(text)
    return path


def test_derivatives_is_the_cli_json(tmp_path):
    path = small_geometry_case(tmp_path)
    same(wingrock.derivatives(path), cli_json("derivatives", path))
    same(
        wingrock.derivatives(path, alpha_deg=[12.0, 24.0], beta_deg=2.0, potential=True),
        cli_json("derivatives", path, "--alpha-deg", 12, "--alpha-deg", 24, "--beta-deg", 2, "--potential"),
    )


def test_derivatives_of_an_avl_file_is_the_cli_json():
    avl = FIXTURES / "avl" / "simple_wing.avl"
    same(wingrock.derivatives(avl=avl, alpha_deg=4.0), cli_json("derivatives", "--avl", avl, "--alpha-deg", 4))


def test_aero_is_the_cli_json(tmp_path):
    path = small_geometry_case(tmp_path)
    py = wingrock.aero(path, alpha_deg=20.0, beta_deg=3.0, pbar=0.01)
    assert set(py) == {"CL", "CD", "CY", "Cl", "Cm", "Cn", "alpha_deg", "beta_deg", "pbar", "rbar"}
    same(py, cli_json("aero", path, "--alpha-deg", 20, "--beta-deg", 3, "--pbar", 0.01))


def tiny_unsteady_case(tmp_path: pathlib.Path) -> pathlib.Path:
    """The 80-deg delta's unsteady case on a 4 x 4 lattice for 1 c_r/V (well under a second)."""
    text = (FIXTURES / "delta80_unsteady.toml").read_text()
    text = text.replace("n_span = 8 ", "n_span = 4 ").replace("n_chord = 8", "n_chord = 4")
    text = text.replace("duration = 10.0", "duration = 1.0").replace("time_step = 0.0625", "time_step = 0.125")
    path = tmp_path / "tiny_unsteady.toml"
    path.write_text(text)
    return path


def test_unsteady_is_the_cli_json_with_numpy_histories(tmp_path):
    path = tiny_unsteady_case(tmp_path)
    with pytest.warns(wingrock.CaseNote, match=r"\[mass\] is not used"):
        py = wingrock.unsteady(path, motion="impulsive")  # [mass] is for free roll only
    same(py, cli_json("unsteady", path, "--motion", "impulsive"))
    assert py["lattice"] == [4, 8], "4 chordwise x 4 per semispan"
    for key in ["time", "phi_deg", "p", "CL", "CN", "Cl", "Cm", "Cn"]:
        assert isinstance(py[key], np.ndarray) and py[key].dtype == np.float64, key
        assert py[key].shape == py["time"].shape, key
    assert py["time"][-1] == pytest.approx(1.0), "ran to the duration (to round-off of the step sum)"


def test_relative_avl_path_resolves_against_the_case_file(tmp_path, monkeypatch):
    case_dir = tmp_path / "cases"
    case_dir.mkdir()
    shutil.copy(FIXTURES / "avl" / "trapezoid.avl", case_dir)
    shutil.copy(FIXTURES / "avl" / "trapezoid_case.toml", case_dir)
    path = case_dir / "trapezoid_case.toml"
    expected = cli_json("derivatives", path, "--potential", cwd=tmp_path)
    monkeypatch.chdir(tmp_path)  # not the case's directory: the path decides
    same(wingrock.derivatives(path, potential=True), expected)
    # TOML text and dicts resolve against the current directory
    text = path.read_text()
    with pytest.raises(wingrock.CaseError) as e:
        wingrock.derivatives(text, potential=True)
    assert "trapezoid.avl" in str(e.value)
    monkeypatch.chdir(case_dir)
    same(wingrock.derivatives(text, potential=True), expected)


def test_columns_of_a_sweep():
    result = wingrock.sweep(FIXTURES / "delta80_table_sweep.toml")
    cols = wingrock.columns(result)
    alpha = cols["alpha_deg"]
    assert alpha.dtype == np.float64 and alpha.tolist() == [r["alpha_deg"] for r in result]
    amp = cols["amplitude_deg"]
    assert amp.dtype == np.float64
    for a, r in zip(amp.tolist(), result):
        assert (np.isnan(a) and r["amplitude_deg"] is None) or a == r["amplitude_deg"]
    assert cols["status"].dtype == object
    assert cols["linear.Cl_beta"].dtype == np.float64, "nested keys are flattened with dots"
    assert "roots" not in cols, "list-valued keys are left out"
    assert cols["iterations"].dtype == np.float64


def test_docstrings_and_stubs_are_installed():
    for name in ["predict", "simulate", "derivatives", "aero", "sweep", "unsteady", "columns"]:
        doc = getattr(wingrock, name).__doc__
        assert doc and len(doc) > 80, name
    assert "predict --json" in wingrock.predict.__doc__
    package = pathlib.Path(wingrock.__file__).parent
    assert (package / "py.typed").is_file()
    stubs = (package / "__init__.pyi").read_text()
    for name in ["def predict", "def sweep", "def unsteady", "class CaseError"]:
        assert name in stubs, name


SMALL_IDENTIFY = small_delta([20.0, 30.0])


def test_identify_is_the_cli_json_and_reads_its_cache(tmp_path):
    path = tmp_path / "small_identify.toml"
    path.write_text(SMALL_IDENTIFY)
    out = tmp_path / "identified"
    py = wingrock.identify(path, reduced_frequency=0.1, out=out)
    js = cli_json("identify", path, "--reduced-frequency", "0.1")
    same(py, js)
    assert [r["alpha_deg"] for r in py] == [20.0, 30.0]
    for r in py:
        assert r["Cl_beta"] < 0.0, "a restoring roll stiffness"
        assert set(r["lag_vortex"]) == {"fit", "amplitude_deg", "period_s", "stable", "note"}
    assert (out / "identified.json").is_file() and (out / "identified.toml").is_file()
    # the rerun reads the cache and answers the same, bit for bit
    same(wingrock.identify(str(path), reduced_frequency=0.1, out=out), js)
    # one angle by keyword; the cache serves it too
    one = wingrock.identify(path, alpha_deg=30.0, reduced_frequency=0.1, out=out)
    same(one, js[1:])
    # identify needs the case file (its cache key and relative paths are the file's)
    with pytest.raises(wingrock.CaseError, match="path of a case file"):
        wingrock.identify(SMALL_IDENTIFY)
    with pytest.raises(wingrock.CaseError, match="reduced-frequency|reduced_frequency"):
        wingrock.identify(path, reduced_frequency=-1.0)


def test_identify_at_iterate_is_the_cli_json(tmp_path):
    path = tmp_path / "small_identify.toml"
    path.write_text(SMALL_IDENTIFY)
    # the small lattice's fixed design has no cycle to start from: start at 20 deg
    py = wingrock.identify(path, alpha_deg=20.0, reduced_frequency=0.1, at_iterate=20.0)
    js = cli_json("identify", path, "--alpha-deg", "20", "--reduced-frequency", "0.1", "--at-iterate=20")
    same(py, js)
    it = py[0]["average_conditions"]
    assert it["start_amplitude_deg"] == 20.0
    assert it["end"]["reason"] in {"converged", "no_cycle", "no_restoring_stiffness",
                                   "amplitude_beyond_limit", "max_iterations", "error", "not_run"}
    # False is no iteration, as without the keyword
    assert "average_conditions" not in wingrock.identify(path, alpha_deg=20.0, reduced_frequency=0.1,
                                                         at_iterate=False)[0]
    with pytest.raises(TypeError, match="at_iterate"):
        wingrock.identify(path, alpha_deg=20.0, at_iterate="yes")
    with pytest.raises(wingrock.CaseError, match="at-iterate"):
        wingrock.identify(path, alpha_deg=20.0, at_iterate=80.0)
    # the spread: the CLI's --spread, checked before any forced roll, and only with at_iterate
    with pytest.raises(wingrock.CaseError, match="spread = 0.7"):
        wingrock.identify(path, alpha_deg=20.0, at_iterate=20.0, spread=0.7)
    with pytest.raises(TypeError, match="spread"):
        wingrock.identify(path, alpha_deg=20.0, spread=0.05)
    with pytest.raises(wingrock.CaseError, match="1.05 times"):
        wingrock.identify(path, alpha_deg=20.0, at_iterate=89.0, spread=0.05)
