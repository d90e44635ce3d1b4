"""The scaling curve of the README: ns per fluid particle-step against the number of fluid
particles, on 1 and 2 threads, before and after the latest round of work.

    python3 assets/plot_scaling.py [assets/benchmark_dam_break.csv] [assets/scaling.png]

The CSV holds the best of several interleaved runs of the benchmark (see its header
lines, which say how they were run, and name the two commits on a "# labels:" line).
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

src = sys.argv[1] if len(sys.argv) > 1 else "assets/benchmark_dam_break.csv"
dst = sys.argv[2] if len(sys.argv) > 2 else "assets/scaling.png"
with open(src) as f:
    lines = f.read().splitlines()
rows = list(csv.DictReader(line for line in lines if not line.startswith("#")))
# "# labels: <before>; <after>" names the two runs (commits) the CSV compares.
labels = next((line.split(":", 1)[1] for line in lines if line.startswith("# labels:")),
              "before; after")
before, after = (x.strip() for x in (labels.split(";") + ["after"])[:2])

fig, ax = plt.subplots(figsize=(6.4, 4.0), dpi=120)
for threads, colour in (("1", "tab:blue"), ("2", "tab:orange")):
    pts = sorted((int(r["particles"]), float(r["ns_before"]), float(r["ns_after"]))
                 for r in rows if r["threads"] == threads)
    n = [p[0] for p in pts]
    ax.plot(n, [p[1] for p in pts], "o--", color=colour, alpha=0.5,
            label=f"{threads} thread{'s' if threads == '2' else ''}, {before}")
    ax.plot(n, [p[2] for p in pts], "o-", color=colour,
            label=f"{threads} thread{'s' if threads == '2' else ''}, {after}")
# The throughput target: 6 M particle-steps/s on 2 threads.
ax.axhline(1e9 / 6e6, color="grey", lw=0.8, ls=":")
ax.text(2e3, 1e9 / 6e6 * 1.05, "target: 6 M particle-steps/s (2 threads)", fontsize=8, color="grey")
ax.set_xscale("log")
ax.set_ylim(0, None)
ax.set_xlabel("fluid particles")
ax.set_ylabel("ns per fluid particle-step")
ax.set_title("Dam break, cargo bench (best of three)")
ax.legend(fontsize=8)
ax.grid(True, which="both", alpha=0.3)
fig.tight_layout()
fig.savefig(dst)
print(f"wrote {dst}")
