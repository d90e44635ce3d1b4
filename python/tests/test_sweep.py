"""Sweeps from Python: the runs as processes of ``python -m sphfsi``, the table back."""

import numpy as np

import sphfsi
from conftest import CASES


def test_a_sweep_over_the_spacing_runs_each_value_and_gives_the_table(tmp_path):
    case = sphfsi.Case.load(CASES / "hydrostatic.toml", set={"time.end": 0.05, "time.output_interval": 0.05})
    table = sphfsi.sweep(case, vary={"discretization.dx": [0.04, 0.05]}, out=tmp_path / "s", jobs=2, progress=False)
    assert list(table["status"]) == ["done", "done"], table
    particles = table["particles"]
    assert particles[0] > particles[1]
    for dx in (0.04, 0.05):
        runs = sorted((tmp_path / "s").glob(f"*{dx}*"))
        assert runs, list((tmp_path / "s").iterdir())
    # Again: nothing is run twice, the table is the same.
    again = sphfsi.sweep(case, vary={"discretization.dx": [0.04, 0.05]}, out=tmp_path / "s", jobs=2, progress=False)
    assert np.array_equal(again["particles"], particles)


def test_a_bad_sweep_key_is_a_case_error(tmp_path):
    case = sphfsi.Case.load(CASES / "hydrostatic.toml")
    try:
        sphfsi.sweep(case, vary={"discretization.dxx": [0.04]}, out=tmp_path / "bad", progress=False)
    except sphfsi.CaseError as e:
        assert "dxx" in str(e)
    else:
        raise AssertionError("no CaseError")
