# SPDX-License-Identifier: GPL-2.0-only
"""PLACEHOLDER command-line interface (the real one replaces this file)."""

import argparse
import sys


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="icecspm", description="icecspm (placeholder CLI)")
    parser.add_argument("command", nargs="?", help="run | validate | report | bench")
    args, _rest = parser.parse_known_args(argv)
    parser.print_help()
    if args.command:
        print(f"icecspm: '{args.command}' is not implemented yet", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
