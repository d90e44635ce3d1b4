"""Cases from Python: loaded, overridden, checked and refused as the CLI does."""

import re
import subprocess

import pytest

import sphfsi
from conftest import CASES


def test_load_set_get_and_to_toml_round_trip():
    case = sphfsi.Case.load(CASES / "dam_break_floating_box.toml", set={"time.end": 0.5})
    assert case.name == "dam_break_floating_box"
    assert case.get("time.end") == 0.5
    case.set("discretization.dx", 0.02)
    case.set("scheme.shifting.model", "sun")
    assert case.get("discretization.dx") == 0.02
    again = sphfsi.Case.from_toml(case.to_toml())
    assert again.to_toml() == case.to_toml()
    assert again.to_dict()["scheme"]["shifting"]["model"] == "sun"


def test_check_gives_the_facts_of_the_cli(cli):
    path = CASES / "hydrostatic.toml"
    facts = sphfsi.Case.load(path).check()
    out = subprocess.run([cli, "check", path], capture_output=True, text=True, check=True).stdout
    n = int(re.search(r"^fluid\s+(\d+) particles", out, re.M).group(1))
    nb = int(re.search(r"^boundary\s+(\d+) particles", out, re.M).group(1))
    assert facts["fluid_particles"] == n
    assert facts["boundary_particles"] == nb
    assert facts["walls"] == ["tank"] and facts["bodies"] == []
    assert facts["first_dt"] > 0 and facts["estimated_steps"] > 0


def write(tmp_path, text):
    p = tmp_path / "case.toml"
    p.write_text(text)
    return p


def hydrostatic_with(old, new):
    lines = (CASES / "hydrostatic.toml").read_text().splitlines()
    k = next(i for i, l in enumerate(lines) if l.startswith(old))
    lines[k] = new
    return "\n".join(lines) + "\n", k + 1


def test_an_unknown_key_is_a_case_error_naming_the_key_and_line(tmp_path):
    text, line = hydrostatic_with("density", "densty = 1000.0")
    with pytest.raises(sphfsi.CaseError) as e:
        sphfsi.Case.load(write(tmp_path, text))
    assert e.value.key == "fluid.densty"
    assert e.value.line == line
    assert "densty" in str(e.value)


def test_a_wrong_type_is_a_case_error_naming_the_key_and_line(tmp_path):
    text, line = hydrostatic_with("density", 'density = "water"')
    with pytest.raises(sphfsi.CaseError) as e:
        sphfsi.Case.load(write(tmp_path, text))
    assert e.value.key == "fluid.density"
    assert e.value.line == line


def test_an_impossible_value_set_from_python_names_the_key():
    case = sphfsi.Case.load(CASES / "hydrostatic.toml")
    with pytest.raises(sphfsi.CaseError) as e:
        case.set("discretization.dx", -1.0)
    assert e.value.key == "discretization.dx"
    assert case.get("discretization.dx") == 0.02  # unchanged


def test_a_missing_file_is_a_case_error(tmp_path):
    with pytest.raises(sphfsi.CaseError) as e:
        sphfsi.Case.load(tmp_path / "nowhere.toml")
    assert "nowhere.toml" in str(e.value) and e.value.key is None


def test_a_missing_motion_file_names_its_key():
    case = sphfsi.Case.load(CASES / "wavemaker_file.toml")
    with pytest.raises(sphfsi.CaseError) as e:
        case.set("bodies.piston.motion.path", "no_such_signal.csv")
    assert e.value.key.startswith("bodies.piston.motion")
    assert "no_such_signal.csv" in str(e.value)


def test_a_value_python_cannot_express_in_toml_is_a_type_error():
    case = sphfsi.Case.load(CASES / "hydrostatic.toml")
    with pytest.raises(TypeError):
        case.set("time.end", object())
