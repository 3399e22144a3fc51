#!/usr/bin/env python3
"""The paper's reported values beside fresh measurements, as a Markdown table.

  python scripts/paper_table.py [--figures DIR] [--doc PAGE]

Runs paper_sim1 and paper_sim2 in three estimator modes (about a minute)
and prints the tables; with --figures, also writes sim 1's figures (the
default, cumulative mode) to DIR; with --doc, writes the page docs/paper_simulations.md is
(`make docs` writes both into docs/).
"""

import argparse
import os
import sys

os.environ.setdefault("DRAKE_ALLOW_NETWORK", "meshcat")

from campaigns.studies.paper_simulations import study  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--figures", help="write sim 1's figures here")
    parser.add_argument("--doc", help="write the page here (e.g. docs/paper_simulations.md)")
    args = parser.parse_args()
    command = "scripts/paper_table.py" + (f" --figures {args.figures}" if args.figures
                                          else "") + f" --doc {args.doc}"
    lines = study(args.figures, args.doc, command,
                  lambda line: print(line, file=sys.stderr))
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    sys.exit(main())
