"""``python -m sphfsi run CASE --out DIR ...`` and ``python -m sphfsi resume DIR ...``:
one run, with the CLI's exit codes (0 done, 1 stopped by a callback, 2 bad input, 3
diverged or unhealthy, 4 output not written, 128 + the signal when a signal stopped it).
A sweep started from Python runs each of its runs so."""

from __future__ import annotations

import argparse
import signal
import sys
from typing import List, Optional

from . import _native
from ._native import Case, CaseError, RunError

CODES = {"diverged": 3, "unhealthy": 3, "failed": 4, "refused": 2, "stopped": 1}


def main(argv: Optional[List[str]] = None) -> int:
    p = argparse.ArgumentParser(prog="python -m sphfsi")
    sub = p.add_subparsers(dest="command", required=True)
    r = sub.add_parser("run", help="run a case")
    r.add_argument("case")
    r.add_argument("--out")
    s = sub.add_parser("resume", help="continue a run from its checkpoint")
    s.add_argument("dir")
    for q in (r, s):
        q.add_argument("--threads", type=int)
        q.add_argument("--quiet", action="store_true")
        q.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    a = p.parse_args(argv)
    stopped_by = [signal.SIGINT]

    def on_term(signum: int, frame: object) -> None:
        # The run stops as on Ctrl-C, its summary naming SIGTERM.
        stopped_by[0] = signum
        _native.note_signal(signum)
        raise KeyboardInterrupt

    signal.signal(signal.SIGTERM, on_term)
    try:
        if a.command == "run":
            case = Case.load(a.case, set=a.set)
            out = a.out or f"out/{case.name}"
            _native.run(case, out, threads=a.threads, progress=not a.quiet)
        else:
            _native.resume(a.dir, set=a.set, threads=a.threads, progress=not a.quiet)
        return 0
    except CaseError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    except RunError as e:
        print(f"error: {e}", file=sys.stderr)
        return CODES.get(getattr(e, "status", ""), 1)
    except KeyboardInterrupt:
        name = "SIGTERM" if stopped_by[0] == signal.SIGTERM else "SIGINT"
        print(f"error: interrupted by {name}", file=sys.stderr)
        return 128 + int(stopped_by[0])


if __name__ == "__main__":
    sys.exit(main())
