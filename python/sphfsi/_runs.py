"""Runs, resumed runs and sweeps: the library's, writing what the CLI writes."""

from __future__ import annotations

import os
from typing import Any, Callable, Mapping, Optional, Sequence, Union

from . import _native
from ._native import Case, Simulation
from ._results import Run, Table, open, read_csv

PathLike = Union[str, "os.PathLike[str]"]
Overrides = Optional[Union[Mapping[str, Any], Sequence[str]]]


def _case(case: Union[Case, PathLike]) -> Case:
    return case if isinstance(case, Case) else Case.load(os.fspath(case))


def run(
    case: Union[Case, PathLike],
    out: Optional[PathLike] = None,
    *,
    threads: Optional[int] = None,
    progress: bool = True,
    force: bool = False,
    on_step: Optional[Callable[[Simulation], Any]] = None,
    every: int = 1,
) -> Run:
    """Runs ``case`` (a Case or a case file) into ``out`` (default ``out/<case name>``),
    writing the files ``sphfsi run`` writes, byte for byte; returns the run, opened.

    ``threads``: worker threads (default: all cores; results do not depend on it).
    ``progress``: the progress bar on stderr. ``force``: write into a folder that holds
    another case's results. ``on_step(sim)`` is called at the start and after every
    ``every``-th step with the run's simulation, lent for the call: read its state, and
    put loads on its bodies with ``sim.bodies[name].apply_force(fx, fy, torque)``. An
    exception it raises stops the run (with a checkpoint) and is raised again here.

    Ctrl-C stops the run at the end of a step, writes its checkpoint and summary, and
    raises KeyboardInterrupt; ``sphfsi.resume(out)`` goes on. A run that diverges raises
    RunError; a bad case raises CaseError.
    """
    c = _case(case)
    folder = _native.run(
        c,
        None if out is None else os.fspath(out),
        threads=threads,
        progress=progress,
        force=force,
        on_step=on_step,
        every=every,
    )
    return open(folder)


def resume(
    dir: PathLike,
    *,
    set: Overrides = None,
    threads: Optional[int] = None,
    progress: bool = True,
    on_step: Optional[Callable[[Simulation], Any]] = None,
    every: int = 1,
) -> Run:
    """Continues the run in ``dir`` from its newest valid checkpoint, as ``sphfsi resume``
    does: the output is that of a run never stopped. ``set`` may change only
    ``time.end``, ``time.max_steps`` and ``time.checkpoint_interval``."""
    folder = _native.resume(
        os.fspath(dir),
        set=set,
        threads=threads,
        progress=progress,
        on_step=on_step,
        every=every,
    )
    return open(folder)


def sweep(
    base: Union[Case, PathLike],
    vary: Optional[Mapping[str, Sequence[Any]]] = None,
    *,
    set: Overrides = None,
    zip: bool = False,
    out: Optional[PathLike] = None,
    jobs: Optional[int] = None,
    threads: Optional[int] = None,
    progress: bool = True,
    pandas: bool = False,
) -> Union[Table, Any]:
    """Runs a sweep and returns its summary table (``summary.csv``) as a dict of arrays,
    or a pandas DataFrame with ``pandas=True``.

    ``base`` is a Case or a case file with ``vary={"discretization.dx": [0.02, 0.01]}``
    (every combination, or value by value with ``zip=True``), or a sweep file (TOML, with
    its metrics) without ``vary``. ``set`` applies to every run. The runs go ``jobs`` at a
    time, each in a process of its own (``python -m sphfsi run``), ``threads`` threads
    each, into ``out`` (default ``out/sweeps/<name>``); a run already done is not run
    again, and one a signal stopped resumes from its checkpoint.
    """
    b = base if isinstance(base, Case) else os.fspath(base)
    path = _native.sweep(
        b,
        vary=None if vary is None else dict(vary),
        set=set,
        zip=zip,
        out=None if out is None else os.fspath(out),
        jobs=jobs,
        threads=threads,
        progress=progress,
    )
    return read_csv(path, pandas=pandas)
