"""Runs from Python: the CLI's files byte for byte, read back by ``sphfsi.open`` as the
arrays the files hold."""

import csv
import re
import struct
import subprocess
from pathlib import Path

import numpy as np
import pytest

import sphfsi
from conftest import CASES, assert_same_outputs

MAIN = CASES / "dam_break_floating_box.toml"
SHORT = {"time.end": 0.2, "time.output_interval": 0.05}


@pytest.fixture(scope="module")
def python_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("py") / "run"
    return sphfsi.run(sphfsi.Case.load(MAIN, set=SHORT), out=out, threads=2, progress=False)


def test_a_run_from_python_writes_the_bytes_of_the_cli(python_run, cli, tmp_path):
    out = tmp_path / "cli"
    sets = [a for k, v in SHORT.items() for a in ("--set", f"{k}={v}")]
    subprocess.run([cli, "run", MAIN, "--out", out, "--quiet", "--threads", "1", *sets], check=True)
    assert_same_outputs(python_run.dir, out)
    assert python_run.summary["status"] == "completed"
    assert python_run.summary["frames"] == 5


def read_vtu(path: Path) -> dict:
    """A fluid frame's arrays, read straight from its XML header and raw appended block."""
    data = path.read_bytes()
    start = data.index(b"<AppendedData encoding=\"raw\">")
    head = data[:start].decode()
    block = data.index(b"_", start) + 1
    n = int(re.search(r'NumberOfPoints="(\d+)"', head).group(1))
    arrays = {}
    points = head[head.index("<Points>") : head.index("</Points>")]
    point_data = head[head.index("<PointData") : head.index("</PointData>")]
    for tag in re.findall(r"<DataArray [^>]*>", points + point_data):
        name = re.search(r'Name="([^"]*)"', tag)
        name = name.group(1) if name else "positions"
        kind = re.search(r'type="(\w+)"', tag).group(1)
        comps = int((re.search(r'NumberOfComponents="(\d+)"', tag) or [0, 1])[1])
        offset = int(re.search(r'offset="(\d+)"', tag).group(1))
        (size,) = struct.unpack_from("<Q", data, block + offset)
        dtype = {"Float32": "<f4", "Int32": "<i4"}[kind]
        values = np.frombuffer(data, dtype=dtype, count=size // 4, offset=block + offset + 8)
        arrays[name] = values.reshape(n, comps) if comps > 1 else values
    return arrays


def test_open_gives_the_arrays_the_vtu_files_hold(python_run):
    frames = python_run.frames
    assert len(frames) == 5
    assert np.allclose(frames.times, [0.0, 0.05, 0.1, 0.15, 0.2])
    for frame in (frames[0], frames[-1]):
        raw = read_vtu(frame.path)
        assert np.array_equal(frame.positions, raw.pop("positions")[:, :2].astype(np.float64))
        assert sorted(frame.fields) == sorted(raw)
        for name, values in raw.items():
            mine = frame.fields[name]
            want = values[:, :2] if values.ndim == 2 else values
            assert np.array_equal(mine, want.astype(np.float64)), name


def test_open_gives_the_numbers_the_csv_files_hold(python_run):
    for name in ("timeseries", "bodies"):
        with open(python_run.dir / f"{name}.csv", newline="") as f:
            rows = list(csv.DictReader(f))
        table = python_run.table(name)
        assert list(table) == list(rows[0])
        for column, values in table.items():
            for row, v in zip(rows, values):
                if values.dtype.kind == "f":
                    assert v == float(row[column]) or (np.isnan(v) and row[column] in ("", "nan", "NaN"))
                else:
                    assert v == row[column]
    box = python_run.body("box")
    assert np.all(box["body"] == "box") and np.all(np.diff(box["time"]) > 0)
    assert python_run.summary["fluid_particles"] == len(python_run.frames[0])


def test_render_gives_a_png_jupyter_shows(python_run):
    png = python_run.render(field="pressure", frame=-1, size=(320, 180))
    assert png[:8] == b"\x89PNG\r\n\x1a\n"
    assert png._repr_png_() == bytes(png)
    assert struct.unpack(">II", png[16:24]) == (320, 180)
    with pytest.raises(sphfsi.RunError):
        python_run.render(field="no_such_field")


def test_a_folder_without_a_run_is_refused(tmp_path):
    with pytest.raises(FileNotFoundError):
        sphfsi.open(tmp_path)


def test_tables_come_as_dataframes_when_asked(python_run):
    pd = pytest.importorskip("pandas")
    frame = sphfsi.open(python_run.dir, pandas=True).bodies
    assert isinstance(frame, pd.DataFrame)
    assert list(frame.columns) == list(python_run.bodies)
    assert np.array_equal(frame["y"].to_numpy(), python_run.bodies["y"])
