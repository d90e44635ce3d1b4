//! The exit codes each command documents in its `--help`, in one place: what the commands
//! return and what their help says cannot then drift apart.

pub const RUN: &str = "Exit codes:
  0    the run completed (or the check passed)
  2    bad input: the case file does not parse, has an unknown key, or an impossible value;
       an output folder holding something else (see --force); a checkpoint that cannot be
       resumed (none, damaged, another version's)
  3    the simulation diverged (NaN, or a particle left the domain faster than sound); frames written so far are kept
  4    the output could not be written (a full disk, a folder the run may not write to); the
       message names the file; every frame listed so far is complete
  130  interrupted by Ctrl-C (SIGINT), 143 by SIGTERM (a cluster's time limit): the step ends,
       a checkpoint and the summary are written (`sphfsi resume` continues); signals within a
       second of the first count as the same one; one more after that exits at once with
       128 + its number, keeping what is written";

pub const VALIDATE: &str = "Exit codes:
  0    every compared quantity met its target
  1    some quantity missed its target (see the table), or the output could not be written
  2    bad input: an unknown validation case, or a case file that does not load
  3    a validation run diverged";

pub const RENDER: &str = "Exit codes:
  0    the pictures are written
  2    bad input: no run's output folder (no fluid.pvd), a field the run did not write, a
       bad --size, --range, --every or --fps, or a target folder that cannot be written";

pub const PLOT: &str = "Exit codes:
  0    the plot is written
  2    bad input: no run's output folder (no case.toml), an unknown column, body, wall or
       probe, --probe without --at or --point, an --at outside the probe's times, columns
       of different units, a bad --size, or a target that cannot be written";

pub const SWEEP: &str = "Exit codes:
  0    every run is done (or the plan was printed)
  1    some run failed, diverged or is not finished (see summary.csv)
  2    the sweep itself is bad: the file, a key or value to vary, a run whose case would be
       invalid, --shard, or the output folder (nothing was run)
  130  interrupted by Ctrl-C (SIGINT), 143 by SIGTERM: the signal is passed on to the runs
       going, which stop with a checkpoint; finished runs are kept and skipped by the next
       sweep, which resumes the interrupted ones";
