"""Input forms (path, text, dict) give one result; errors are exceptions with the key."""

import os
import pathlib
import pickle

import numpy as np
import pytest

import wingrock
from conftest import FIXTURES, same

# The contract case of README "Case files" (fixtures/delta80_derivatives.toml) as a dict.
CONTRACT = {
    "name": "80-deg delta free-to-roll model, derivative set",
    "units": "US",
    "reference": {"area": 0.17633, "span": 0.35265},
    "mass": {"Ixx": 2.7e-4},
    "flight": {"speed": 50.0, "density": 0.002377, "alpha_deg": 30.0},
    "derivatives": {"Cl_beta": -0.10, "Cl_p0": 0.05, "Cl_pbeta": -0.30, "Cl_pp": -1.0},
    "model": {"dof": 1},
}


def test_path_str_pathlike_text_and_dict_give_one_result():
    path = FIXTURES / "delta80_derivatives.toml"
    by_path = wingrock.predict(path)
    assert by_path[0]["status"] == "limit_cycle"
    same(wingrock.predict(str(path)), by_path)
    same(wingrock.predict(path.read_text()), by_path)
    same(wingrock.predict(CONTRACT), by_path)


def test_a_dict_from_tomllib_gives_the_file_result():
    tomllib = pytest.importorskip("tomllib")  # Python >= 3.11
    for name in ["flying_wing_3dof.toml", "delta80_table_sweep.toml"]:
        path = FIXTURES / name
        with open(path, "rb") as f:
            doc = tomllib.load(f)
        run = wingrock.sweep if "sweep" in name else wingrock.predict
        same(run(doc), run(path))


def test_dict_values_numpy_and_tuples():
    case = dict(CONTRACT, flight=dict(CONTRACT["flight"], alpha_deg=np.array([25.0, 30.0])))
    as_list = dict(CONTRACT, flight=dict(CONTRACT["flight"], alpha_deg=(25.0, 30.0)))
    result = wingrock.predict(case)
    assert [r["alpha_deg"] for r in result] == [25.0, 30.0]
    same(result, wingrock.predict(as_list))


def test_unknown_key_is_an_error_with_its_key():
    case = dict(CONTRACT, flight=dict(CONTRACT["flight"], sped=50.0))
    with pytest.raises(wingrock.CaseError) as e:
        wingrock.predict(case)
    assert e.value.key == "flight.sped"
    assert "sped" in str(e.value) and "\n" not in str(e.value)
    assert isinstance(e.value, ValueError) and isinstance(e.value, wingrock.WingrockError)


def test_invalid_value_names_key_value_and_expectation():
    text = (FIXTURES / "delta80_derivatives.toml").read_text().replace("speed = 50.0", "speed = -50.0")
    with pytest.raises(wingrock.CaseError) as e:
        wingrock.predict(text)
    assert e.value.key == "flight.speed"
    assert str(e.value).startswith("<string>: invalid flight.speed = -50")
    assert "expected" in str(e.value)


def test_missing_table_names_it():
    case = {k: v for k, v in CONTRACT.items() if k != "derivatives"}
    with pytest.raises(wingrock.CaseError) as e:
        wingrock.predict(case)
    assert e.value.key is not None and "derivatives" in e.value.key


def test_toml_syntax_error_is_one_line():
    with pytest.raises(wingrock.CaseError) as e:
        wingrock.predict('name = "x"\nunits = "US"\n[flight\nspeed = 1\n')
    assert "\n" not in str(e.value) and "line 3" in str(e.value)


def test_missing_file_is_a_case_error_without_key(tmp_path):
    with pytest.raises(wingrock.CaseError) as e:
        wingrock.predict(tmp_path / "no-such-case.toml")
    assert e.value.key is None and "cannot read case file" in str(e.value)
    with pytest.raises(wingrock.CaseError):
        wingrock.predict("no-such-case.toml")  # a str without '=' or newline is a path


def test_dict_value_python_cannot_write_names_its_key():
    for bad in [None, object(), {1: 2}]:
        case = dict(CONTRACT, mass={"Ixx": bad})
        with pytest.raises(wingrock.CaseError) as e:
            wingrock.predict(case)
        assert e.value.key == "mass.Ixx", bad


def test_keyword_argument_errors_name_the_keyword():
    path = FIXTURES / "delta80_derivatives.toml"
    with pytest.raises(wingrock.CaseError) as e:
        wingrock.simulate(path, phi0_deg=0.0)
    assert e.value.key == "phi0_deg" and str(e.value).startswith("invalid phi0_deg = 0")
    with pytest.raises(wingrock.CaseError) as e:
        wingrock.simulate(path, cycles=0)
    assert e.value.key == "cycles"
    with pytest.raises(wingrock.CaseError) as e:
        wingrock.simulate(path, alpha_deg=95.0)
    assert e.value.key == "alpha_deg"


def test_wrong_argument_types_are_type_errors():
    with pytest.raises(TypeError):
        wingrock.predict(42)
    with pytest.raises(TypeError):
        wingrock.derivatives()  # neither case nor avl=
    with pytest.raises(TypeError):
        wingrock.aero(FIXTURES / "delta80_geometry.toml")  # alpha_deg is required


def test_no_point_computed_raises_and_strict_raises_on_any_failure():
    # Cl_beta >= 0 has no restoring moment: no point can be computed, so there is no result
    bad = dict(CONTRACT, derivatives=dict(CONTRACT["derivatives"], Cl_beta=0.1))
    with pytest.raises(wingrock.WingrockError) as e:
        wingrock.predict(bad)
    assert "Cl_beta" in str(e.value)
    # a run-wide budget of one integrator step: the first alpha gets it, the second is an
    # error row ("budget ... is spent"); strict=True turns that row into the exception
    two = dict(CONTRACT, flight=dict(CONTRACT["flight"], alpha_deg=[25.0, 30.0]))
    rows = wingrock.simulate(two, max_total_steps=1)
    assert rows[0]["status"] != "error" and rows[0]["steps"] == 1 and rows[0]["stop"] == "step_budget"
    assert rows[1]["status"] == "error" and "--max-total-steps" in rows[1]["reason"], "rows are the CLI's"
    with pytest.raises(wingrock.WingrockError) as e:
        wingrock.simulate(two, max_total_steps=1, strict=True)
    assert str(e.value).startswith("1 of 2 points ended in an error")
    assert not isinstance(e.value, wingrock.CaseError), "a failed computation, not bad input"


def test_errors_pickle_with_their_key():
    e = wingrock.CaseError("invalid flight.speed = -1: expected a positive speed", "flight.speed")
    back = pickle.loads(pickle.dumps(e))
    assert type(back) is wingrock.CaseError and back.key == "flight.speed" and str(back) == str(e)


def test_unused_sections_are_warnings():
    text = (FIXTURES / "delta80_derivatives.toml").read_text() + "\n[sweep]\nspeeds = [40.0]\n"
    with pytest.warns(wingrock.CaseNote, match="sweep"):
        wingrock.predict(text)


def test_os_pathlike_that_is_not_pathlib():
    class Where:
        def __fspath__(self):
            return os.fspath(FIXTURES / "delta80_derivatives.toml")

    same(wingrock.predict(Where()), wingrock.predict(FIXTURES / "delta80_derivatives.toml"))
    assert isinstance(FIXTURES, pathlib.Path)
