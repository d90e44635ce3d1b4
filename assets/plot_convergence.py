"""Draws assets/readme/main_job_convergence.png from the main job's convergence sweep.

    cargo run --release -- sweep cases/sweeps/main_job_convergence.toml
    python3 assets/plot_convergence.py out/sweeps/main_job_convergence  # needs matplotlib
"""
import csv
import json
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

sweep = Path(sys.argv[1] if len(sys.argv) > 1 else "out/sweeps/main_job_convergence")
out = Path(sys.argv[2] if len(sys.argv) > 2 else "assets/readme/main_job_convergence.png")
fig, ax = plt.subplots(1, 3, figsize=(15, 4))
for run in sorted(p for p in sweep.iterdir() if (p / "bodies.csv").is_file()):
    rows = [r for r in csv.DictReader(open(run / "bodies.csv")) if r["body"] == "box"]
    col = lambda k: [float(r[k]) for r in rows]
    s = json.load(open(run / "summary.json"))
    label = f"dx = {s['dx']:.4g} m ({s['fluid_particles']} particles)"
    t = col("time")
    ax[0].plot(t, col("x"), label=label)
    ax[1].plot(t, col("y"), label=label)
    ax[2].plot(t, col("mean_fx"), label=label)
ax[0].set(title="box x", xlabel="t (s)", ylabel="x (m)")
ax[1].set(title="box y", xlabel="t (s)", ylabel="y (m)")
ax[2].set(title="fluid force on the box, averaged over each output", xlabel="t (s)",
          ylabel="mean_fx (N/m)")
ax[0].legend(fontsize=8)
fig.suptitle("The main job to its first wall impact at four resolutions (cases/sweeps/main_job_convergence.toml)")
fig.tight_layout()
fig.savefig(out, dpi=80)
print(out)
