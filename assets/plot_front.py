"""The dam break's surge front at 20 000 particles: sphfsi and salva2d against Martin &
Moyce (1952), and sphfsi with its clock started 0.175 in T late (the experiment's release
delay, as Lethe's dam-break example corrects for it).

    python3 assets/plot_front.py [assets/dam_break_front_20k.csv] [assets/dam_break_front.png]

Reads the long-format CSV (series,T,Z; `#` lines say how each series was run) and the
experiment's table in assets/reference/.
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

DELAY_T = 0.175  # Lethe's published correction, not fitted here
src = sys.argv[1] if len(sys.argv) > 1 else "assets/dam_break_front_20k.csv"
dst = sys.argv[2] if len(sys.argv) > 2 else "assets/dam_break_front.png"
with open(src) as f:
    rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
with open("assets/reference/martin_moyce1952_front_n2_2_table2.csv") as f:
    table = [line.split(",") for line in f if line[:1].isdigit()]
series = {}
for r in rows:
    series.setdefault(r["series"], []).append((float(r["T"]), float(r["Z"])))

fig, ax = plt.subplots(figsize=(6.4, 4.2), dpi=120)
ax.plot([float(t[0]) for t in table], [float(t[1]) for t in table], "ks",
        label="Martin & Moyce (1952), n² = 2")
t, z = zip(*series["sphfsi"])
ax.plot(t, z, "-", color="tab:orange", label="sphfsi (WCSPH)")
ax.plot([x + DELAY_T for x in t], z, "--", color="tab:orange",
        label=f"sphfsi, clock started {DELAY_T} in T late")
t, z = zip(*series["salva2d"])
ax.plot(t, z, "-", color="tab:blue", label="salva2d 0.11 (DFSPH)")
ax.set_xlabel("T = t sqrt(2g/a)")
ax.set_ylabel("Z = front / a")
ax.set_xlim(0, 3.4)
ax.set_ylim(1, 4.2)
ax.grid(alpha=0.3)
ax.legend(fontsize=8)
ax.set_title("Dam break front, 20 000 particles, 1 m × 2 m column")
fig.tight_layout()
fig.savefig(dst)
print(f"wrote {dst}")
