"""Ctrl-C in Python: the run stops at the end of a step with its checkpoint, raises
KeyboardInterrupt, and ``sphfsi.resume`` ends it with the bytes of a run never stopped."""

import signal
import subprocess
import sys
import time

import sphfsi
from conftest import CASES, assert_same_outputs

CASE = CASES / "dam_break_floating_box.toml"
SETS = {"time.end": 0.6, "time.output_interval": 0.05, "time.checkpoint_interval": 0.05}

SCRIPT = """
import sys, sphfsi
case = sphfsi.Case.load(sys.argv[1], set={sets!r})
try:
    sphfsi.run(case, out=sys.argv[2], threads=1, progress=False)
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
    deadline = time.time() + 120
    while not any((out / "checkpoints").glob("*")) and child.poll() is None:
        assert time.time() < deadline, "no checkpoint within 2 minutes"
        time.sleep(0.05)
    child.send_signal(signal.SIGINT)
    stdout, _ = child.communicate(timeout=120)
    assert child.returncode == 42, stdout
    assert "KeyboardInterrupt" in stdout
    summary = sphfsi.open(out).summary
    assert summary["status"] == "interrupted", summary
    assert summary["end_time"] < SETS["time.end"]
    resumed = sphfsi.resume(out, progress=False)
    assert resumed.summary["status"] == "completed"
    assert_same_outputs(reference.dir, resumed.dir, skip=lambda f: f.startswith("checkpoints/"))
