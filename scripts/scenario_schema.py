#!/usr/bin/env python3
"""Write the scenario schema's table (every field, default, unit, allowed
values, meaning) to docs/scenarios.md, from the schema itself.

  python scripts/scenario_schema.py [--check]

With --check, exit 1 if docs/scenarios.md differs from what the schema gives.
"""

import argparse
import os
import sys
from pathlib import Path

os.environ.setdefault("DRAKE_ALLOW_NETWORK", "meshcat")

from diagrams.scenario import schema_markdown  # noqa: E402

PAGE = Path(__file__).resolve().parents[1] / "docs" / "scenarios.md"


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true",
                        help="compare docs/scenarios.md with the schema instead of writing it")
    args = parser.parse_args(argv)
    text = schema_markdown()
    if args.check:
        if not PAGE.is_file() or PAGE.read_text() != text:
            print(f"{PAGE} is out of date: run scripts/scenario_schema.py", file=sys.stderr)
            return 1
        return 0
    PAGE.write_text(text)
    print(f"wrote {PAGE}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
