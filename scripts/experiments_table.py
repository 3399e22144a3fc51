#!/usr/bin/env python3
"""The paper's two experiments, simulated on the UR10 station: truth beside
estimate, detection, force, verdict; the lateral force (and the plate's over
time); a frame of the replay. The balloon's own study: scripts/balloon_study.py.

  python scripts/experiments_table.py [--doc docs/experiments.md] [--figures docs/figures]

About a minute. Prints the tables; with --doc writes the page, with --figures
the plate's figures, its lateral force and a frame of its replay (needs
headless Chromium).
"""

import argparse
import os
import sys

os.environ.setdefault("DRAKE_ALLOW_NETWORK", "meshcat")

from campaigns.studies.experiments import study  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--doc", help="write the page here (e.g. docs/experiments.md)")
    parser.add_argument("--figures", help="write the plate's figures and replay frame here")
    args = parser.parse_args()
    command = "scripts/experiments_table.py" + (
        f" --figures {args.figures}" if args.figures else "") + f" --doc {args.doc}"
    lines = study(args.doc, args.figures, command, lambda line: print(line, file=sys.stderr))
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    sys.exit(main())
