"""Reading a run's folder: its summary, CSV tables and fluid frames as NumPy arrays."""

from __future__ import annotations

import csv
import json
import os
from pathlib import Path
from typing import Any, Dict, Iterator, List, Optional, Tuple, Union, overload

import numpy as np

from . import _native

Table = Dict[str, np.ndarray]


class PNG(bytes):
    """A picture's PNG bytes; Jupyter shows it."""

    def _repr_png_(self) -> bytes:
        return bytes(self)

    def save(self, path: Union[str, "os.PathLike[str]"]) -> None:
        """Writes the picture to ``path``."""
        Path(path).write_bytes(self)


def _column(values: List[str]) -> np.ndarray:
    try:
        return np.array([float(v) if v != "" else np.nan for v in values], dtype=np.float64)
    except ValueError:
        return np.array(values, dtype=str)


def read_csv(path: Union[str, "os.PathLike[str]"], pandas: bool = False) -> Union[Table, Any]:
    """A CSV file of a run as {column: array} (float64 where every value is a number, else
    str), in the file's column order; a pandas DataFrame with ``pandas=True``."""
    if pandas:
        import pandas as pd

        return pd.read_csv(path)
    with Path(path).open(newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        return {}
    header, body = rows[0], rows[1:]
    return {name: _column([r[k] if k < len(r) else "" for r in body]) for k, name in enumerate(header)}


class Frame:
    """One fluid frame: its ``time`` (s), ``path`` (the .vtu), ``positions`` (N × 2) and
    ``fields`` (each point array: N, or N × 2 for vectors), read when first asked for.
    The frames hold f32 values (the CSV files are f64); they come as float64."""

    def __init__(self, run: "Run", index: int, time: float, path: str) -> None:
        self.run = run
        self.index = index
        self.time = time
        self.path = Path(path)
        self._arrays: Optional[Table] = None

    def _load(self) -> Table:
        if self._arrays is None:
            self._arrays = _native.read_frame(str(self.path))
        return self._arrays

    @property
    def positions(self) -> np.ndarray:
        """Particle positions (m), N × 2."""
        return self._load()["positions"]

    @property
    def fields(self) -> Table:
        """The point arrays by name (``pressure``, ``density``, ``velocity``...)."""
        return {k: v for k, v in self._load().items() if k != "positions"}

    def __len__(self) -> int:
        return len(self.positions)

    def render(self, field: str = "speed", **options: Any) -> PNG:
        """This frame as a picture (see ``Run.render``)."""
        return self.run.render(field=field, frame=self.index, **options)

    def __repr__(self) -> str:
        return f"Frame({self.index}, t = {self.time} s, {self.path.name})"


class Frames:
    """The run's fluid frames, in the order ``fluid.pvd`` lists them (a sequence)."""

    def __init__(self, run: "Run") -> None:
        self._run = run
        self._list: List[Tuple[float, str]] = _native.list_frames(str(run.dir))

    def __len__(self) -> int:
        return len(self._list)

    @overload
    def __getitem__(self, k: int) -> Frame: ...

    @overload
    def __getitem__(self, k: slice) -> List[Frame]: ...

    def __getitem__(self, k: Union[int, slice]) -> Union[Frame, List[Frame]]:
        if isinstance(k, slice):
            return [self[i] for i in range(*k.indices(len(self)))]
        n = len(self)
        i = k + n if k < 0 else k
        if not 0 <= i < n:
            raise IndexError(f"frame {k} of {n}")
        t, p = self._list[i]
        return Frame(self._run, i, t, p)

    def __iter__(self) -> Iterator[Frame]:
        return (self[i] for i in range(len(self)))

    @property
    def times(self) -> np.ndarray:
        """The frames' times (s)."""
        return np.array([t for t, _ in self._list])

    def __repr__(self) -> str:
        return f"Frames({len(self)})"


class Run:
    """A run's folder, read: ``summary`` (summary.json), the CSV tables (``timeseries``,
    ``bodies``, ``walls``, ``gauges``, and ``probes`` by probe: dicts of arrays, or
    DataFrames when opened with ``pandas=True``), ``frames``, ``case`` and ``render``."""

    def __init__(self, dir: Union[str, "os.PathLike[str]"], pandas: bool = False) -> None:
        self.dir = Path(dir)
        self.pandas = pandas
        if not (self.dir / "case.toml").is_file():
            raise FileNotFoundError(f"{self.dir} holds no run (no case.toml)")

    @property
    def summary(self) -> Dict[str, Any]:
        """How the run ended (summary.json): status, steps, times, warnings..."""
        path = self.dir / "summary.json"
        if not path.is_file():
            raise FileNotFoundError(f"{path}: the run has not ended (or was killed)")
        return json.loads(path.read_text())

    @property
    def case(self) -> "_native.Case":
        """The run's resolved case (its case.toml)."""
        return _native.Case.load(str(self.dir / "case.toml"))

    def table(self, name: str, pandas: Optional[bool] = None) -> Union[Table, Any]:
        """The CSV table ``name`` (``"bodies"`` reads bodies.csv)."""
        path = self.dir / f"{name}.csv"
        if not path.is_file():
            present = sorted(p.stem for p in self.dir.glob("*.csv"))
            raise FileNotFoundError(f"{path}: no such table (the run has: {', '.join(present) or 'none'})")
        return read_csv(path, self.pandas if pandas is None else pandas)

    @property
    def timeseries(self) -> Union[Table, Any]:
        """timeseries.csv: energies, mass, momentum... against time."""
        return self.table("timeseries")

    @property
    def bodies(self) -> Union[Table, Any]:
        """bodies.csv: every body's pose, velocity and loads against time (a ``body``
        column names it; ``body(name)`` picks one)."""
        return self.table("bodies")

    @property
    def walls(self) -> Union[Table, Any]:
        """walls.csv: the walls' loads against time."""
        return self.table("walls")

    @property
    def probes(self) -> Dict[str, Union[Table, Any]]:
        """Each probe line's samples (probes/<name>.csv) by the probe's name: a block of
        rows (time, s, x, y, u, v, pressure, density...) per output time."""
        folder = self.dir / "probes"
        return {
            p.stem: read_csv(p, self.pandas) for p in sorted(folder.glob("*.csv"))
        } if folder.is_dir() else {}

    @property
    def gauges(self) -> Union[Table, Any]:
        """gauges.csv: the wave gauges' elevations against time."""
        return self.table("gauges")

    def body(self, name: str) -> Table:
        """The rows of bodies.csv of body ``name``, as arrays."""
        t = self.table("bodies", pandas=False)
        rows = t["body"] == name
        if not rows.any():
            raise KeyError(f"no body `{name}` in {self.dir / 'bodies.csv'} (it has: {', '.join(sorted(set(t['body'])))})")
        return {k: v[rows] for k, v in t.items()}

    @property
    def frames(self) -> Frames:
        """The fluid frames (fluid.pvd)."""
        return Frames(self)

    def render(
        self,
        field: str = "speed",
        frame: int = -1,
        size: Tuple[int, int] = (960, 540),
        range: Optional[Tuple[float, float]] = None,
        arrows: bool = False,
        streamlines: bool = False,
    ) -> PNG:
        """Frame ``frame`` (default the last) as ``sphfsi render`` draws it, as PNG bytes
        (shown by Jupyter): the field (speed, pressure, density, vx, vy, vorticity...), the
        size in pixels, the colour range (default the frame's extremes)."""
        n = len(self.frames)
        i = frame + n if frame < 0 else frame
        if not 0 <= i < n:
            raise IndexError(f"frame {frame} of {n}")
        return PNG(_native.render_frame(str(self.dir), i, field, tuple(size), range, arrows, streamlines))

    def __repr__(self) -> str:
        return f"Run({str(self.dir)!r})"


def open(dir: Union[str, "os.PathLike[str]"], pandas: bool = False) -> Run:
    """Opens the run in ``dir`` (a folder ``sphfsi run`` or ``sphfsi.run`` wrote, or one
    still running); ``pandas=True`` gives its tables as DataFrames."""
    return Run(dir, pandas=pandas)
