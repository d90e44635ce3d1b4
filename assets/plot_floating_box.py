"""Draws assets/dam_break_floating_box_trajectory.png from a run folder of the main job.

    cargo run --release -- run cases/dam_break_floating_box.toml
    python3 assets/plot_floating_box.py out/dam_break_floating_box  # needs matplotlib
"""
import csv
import json
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

run = Path(sys.argv[1] if len(sys.argv) > 1 else "out/dam_break_floating_box")
rows = [r for r in csv.DictReader(open(run / "bodies.csv")) if r["body"] == "box"]
col = lambda k: [float(r[k]) for r in rows]
t, x, y, a = col("time"), col("x"), col("y"), col("angle")
fx, fy = col("fluid_fx"), col("fluid_fy")
summary = json.load(open(run / "summary.json"))
weight = 500.0 * 0.4 * 0.4 * 9.81  # the case's box: 0.4 m square, 500 kg/m³

fig, ax = plt.subplots(1, 3, figsize=(15, 4))
n, dx = summary["fluid_particles"], summary["dx"]
fig.suptitle(f"dam_break_floating_box, {n} fluid particles (dx = {dx:.4g} m), box 0.4 m, 500 kg/m³")
ax[0].plot(x, y)
ax[0].set(title=f"box centre, 0–{t[-1]:.1f} s", xlabel="x (m)", ylabel="y (m)", xlim=(0, 4))
ax[1].plot(t, x, label="x")
ax[1].plot(t, y, label="y")
ax[1].plot(t, a, label="angle (rad)")
ax[1].set(title="trajectory", xlabel="t (s)")
ax[1].legend()
ax[2].plot(t, fx, label="fluid fx")
ax[2].plot(t, fy, label="fluid fy")
ax[2].axhline(weight, color="k", ls=":", label="weight")
ax[2].set(title="fluid force on the box", xlabel="t (s)", ylabel="N/m")
ax[2].legend()
for a_ in ax:
    a_.grid(True)
fig.tight_layout()
out = Path(__file__).with_name("dam_break_floating_box_trajectory.png")
fig.savefig(out, dpi=75)
print(f"wrote {out}")
