"""sphfsi for Python: build, run, steer and read 2D SPH fluid-structure cases.

The solver is the Rust library itself (the extension ``sphfsi._native``); nothing here
calls the command-line program. docs/python.md in the repository is the whole API.

>>> import sphfsi
>>> case = sphfsi.Case.load("cases/dam_break_floating_box.toml", set={"time.end": 0.5})
>>> run = sphfsi.run(case, out="out/box")
>>> t, y = run.body("box")["time"], run.body("box")["y"]
"""

from ._native import Body, Case, CaseError, Particles, RunError, Simulation, __version__
from ._results import PNG, Frame, Frames, Run, open
from ._runs import resume, run, sweep

__all__ = [
    "Body",
    "Case",
    "CaseError",
    "Frame",
    "Frames",
    "PNG",
    "Particles",
    "Run",
    "RunError",
    "Simulation",
    "__version__",
    "open",
    "resume",
    "run",
    "sweep",
]
