#!/usr/bin/env python3
"""The balloon of experiment 2 (ur10_balloon: a compliant hydroelastic sphere
under a 0.25 m face): its force-depth law measured by pressing, and the run
measured with the scenario's own noisy sensor over sensor seeds: how far past
the true surface detection happens, where the estimated surface lies, whether
the force settles at F_d without contact loss; beside the linear box balloon
(ur10_balloon_linear) and the sphere under Hunt-Crossley contact (lagged).

  python scripts/balloon_study.py [--seeds 6] [--doc docs/balloon.md]
                                  [--figures docs/figures]

About two minutes. Prints the tables; with --doc writes the page, with
--figures the force-depth figure (balloon_force_depth.png) and the first
touch's force (balloon_first_touch.png).
"""

import argparse
import os
import sys

os.environ.setdefault("DRAKE_ALLOW_NETWORK", "meshcat")

from campaigns.studies.balloon import study  # noqa: E402


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, like every other input error here
        self.exit(2, f"error: {message}\n")


def main():
    parser = _Parser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=6,
                        help="sensor seeds 0..N-1 of the sphere's runs (1 to 50; default 6)")
    parser.add_argument("--doc", help="write the page here (e.g. docs/balloon.md)")
    parser.add_argument("--figures", help="write the figures here (e.g. docs/figures)")
    args = parser.parse_args()
    if not 1 <= args.seeds <= 50:
        parser.error(f"--seeds: must be in [1, 50] (got {args.seeds})")
    command = "scripts/balloon_study.py" + (f" --seeds {args.seeds}" if args.seeds != 6
                                            else "") + \
        (f" --figures {args.figures}" if args.figures else "") + f" --doc {args.doc}"
    report = study(args.seeds, args.doc, args.figures, command,
                   lambda line: print(line, file=sys.stderr))
    print("\n".join(report))
    return 0


if __name__ == "__main__":
    sys.exit(main())
