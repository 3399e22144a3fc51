#!/usr/bin/env python3
"""Choose the estimators' settings by a grid search on tuning environments
apart from the comparison's scenarios (campaigns/tuning.py), and write them
beside the campaigns' base scenarios (campaigns/peer_tuning.yaml).

  python scripts/tune_peers.py [--estimators E ...] [--out PATH]

Records each tuning environment once in closed loop, replays every grid
point of each estimator on the records, and writes the chosen settings, their
per-axis errors, the defaults' and the grids to --out (default
campaigns/peer_tuning.yaml). About ten minutes on one core.
"""

import argparse
import os
import sys
from pathlib import Path

os.environ.setdefault("DRAKE_ALLOW_NETWORK", "meshcat")
for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

from campaigns import tuning  # noqa: E402


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, like every other input error here
        self.exit(2, f"error: {message}\n")


def main(argv=None):
    parser = _Parser(description=__doc__.splitlines()[0])
    parser.add_argument("--estimators", nargs="+", default=list(tuning.GRIDS),
                        help=f"default all: {' '.join(tuning.GRIDS)}")
    parser.add_argument("--out", default=str(tuning.TUNING_PATH),
                        help="the YAML to write (default campaigns/peer_tuning.yaml)")
    parser.add_argument("--no-progress", action="store_true", help="no per-point lines")
    args = parser.parse_args(argv)
    unknown = [e for e in args.estimators if e not in tuning.GRIDS]
    if unknown:
        parser.error(f"--estimators: unknown value '{unknown[0]}' "
                     f"(allowed: {', '.join(tuning.GRIDS)})")
    out = Path(args.out)
    if not out.parent.is_dir():
        parser.error(f"--out: no such directory {str(out.parent)!r}")
    command = " ".join(["python scripts/tune_peers.py"] + (argv if argv is not None
                                                            else sys.argv[1:]))
    result = tuning.write_tuning(out, estimators=args.estimators, command=command,
                                 progress=None if args.no_progress else sys.stderr)
    for name, entry in result.items():
        print(f"{name}: {entry['setting'] or 'the defaults'} score {entry['score']:.4f} "
              f"(defaults {entry['default_score']:.4f}; {entry['points']} points, "
              f"{entry['wall_time_s']:.0f} s)")
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
