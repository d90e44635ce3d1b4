"""Ctrl-C in Python: the run stops at the end of a step with its checkpoint, raises
KeyboardInterrupt, and ``sphfsi.resume`` ends it with the bytes of a run never stopped."""

import subprocess
import sys

import sphfsi
from conftest import CASES, assert_same_outputs

CASE = CASES / "dam_break_floating_box.toml"
SETS = {"time.end": 0.6, "time.output_interval": 0.05, "time.checkpoint_interval": 0.05}

# The child presses Ctrl-C on itself (a real SIGINT to its process) at the first step past
# t = 0.1 s, after its first checkpoint: the interruption lands mid-run however fast the
# machine is. The hook only reads the time, so the run's bytes are a plain run's.
#
# Python leaves SIGINT ignored when it starts with it ignored (a job a shell starts in the
# background, as a CI runner may): the child installs the handler an interactive Python has.
SCRIPT = """
import os, signal, sys, sphfsi
signal.signal(signal.SIGINT, signal.default_int_handler)
case = sphfsi.Case.load(sys.argv[1], set={sets!r})
pressed = []
def press(sim):
    if sim.time > 0.1 and not pressed:
        pressed.append(sim.time)
        os.kill(os.getpid(), signal.SIGINT)
try:
    sphfsi.run(case, out=sys.argv[2], threads=1, progress=False, on_step=press)
except KeyboardInterrupt:
    print("KeyboardInterrupt")
    sys.exit(42)
print("completed")
"""


def test_ctrl_c_checkpoints_raises_and_resume_gives_the_uninterrupted_bytes(tmp_path):
    reference = sphfsi.run(sphfsi.Case.load(CASE, set=SETS), out=tmp_path / "reference", progress=False)
    out = tmp_path / "stopped"
    child = subprocess.Popen(
        [sys.executable, "-c", SCRIPT.format(sets=SETS), str(CASE), str(out)],
        stdout=subprocess.PIPE,
        text=True,
    )
    stdout, _ = child.communicate(timeout=120)
    assert child.returncode == 42, stdout
    assert "KeyboardInterrupt" in stdout
    summary = sphfsi.open(out).summary
    assert summary["status"] == "interrupted", summary
    assert summary["end_time"] < SETS["time.end"]
    resumed = sphfsi.resume(out, progress=False)
    assert resumed.summary["status"] == "completed"
    assert_same_outputs(reference.dir, resumed.dir, skip=lambda f: f.startswith("checkpoints/"))
