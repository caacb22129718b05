# SPDX-License-Identifier: GPL-2.0-only
"""Command line: ``icecspm validate ...`` and ``icecspm run CASE ...``.

Exit status: 0 success; 1 a validation row failed or a LAMMPS run failed; 2 bad usage or bad
parameter (one-line message, no traceback); 130 interrupted (Ctrl-C).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from .errors import IcecspmError

__all__ = ["main", "build_parser"]

VALIDATION_NAMES = ("patch-test", "bar-wave", "oscillating-plate", "rings", "parallel-restart")


def _np(text: str) -> int:
    try:
        n = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"--np expects a positive integer, got {text!r}") from None
    if n < 1:
        raise argparse.ArgumentTypeError(f"--np expects a positive integer, got {n}")
    return n


def build_parser() -> argparse.ArgumentParser:
    from .cases import CASES, RESOLUTIONS

    p = argparse.ArgumentParser(
        prog="icecspm",
        description="CSPM solid-SPH ice plugin for LAMMPS: run cases and validation.",
    )
    sub = p.add_subparsers(dest="command", required=True, metavar="COMMAND")

    v = sub.add_parser(
        "validate",
        help="run validation cases and compare with their references",
        description="Run validation cases, print a pass/fail table and write a JSON record "
        "{'rows': [...]} plus a Markdown table; exit status 1 if any row fails.",
    )
    v.add_argument("names", nargs="*", metavar="NAME",
                   help="validation cases to run (default: all): " + ", ".join(VALIDATION_NAMES))
    v.add_argument("--resolution", choices=RESOLUTIONS, default="quick",
                   help="quick (test-suite size, default) or paper (the paper's resolution; "
                   "slow)")
    v.add_argument("--json", metavar="FILE", type=Path, default=None,
                   help="write the JSON record here (default: OUT/validation.json)")
    v.add_argument("--out", metavar="DIR", type=Path, default=Path("runs/validate"),
                   help="directory for run directories, figures and the record "
                   "(default: runs/validate)")
    v.add_argument("--np", type=_np, default=1, metavar="N",
                   help="MPI ranks per LAMMPS run (default 1; parallel-restart always uses "
                   "1, 2 and 4)")
    v.add_argument("--quiet", action="store_true", help="no progress lines on stderr")

    r = sub.add_parser(
        "run",
        help="render and run one case",
        description="Render a case into a run directory (case.json, in.lmp, data.lmp) and run "
        "it with LAMMPS; the log and dumps stay in the directory.",
    )
    r.add_argument("case", metavar="CASE", help="case name: " + ", ".join(CASES))
    r.add_argument("--resolution", choices=RESOLUTIONS, default="quick",
                   help="quick (default) or paper resolution defaults")
    r.add_argument("--out", metavar="DIR", type=Path, default=None,
                   help="run directory (default: runs/CASE)")
    r.add_argument("--np", type=_np, default=1, metavar="N", help="MPI ranks (default 1)")
    r.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE",
                   help="override a case parameter (repeatable); unknown keys and values "
                   "out of range are rejected. Parameters and sources: see case.json")
    r.add_argument("--render-only", action="store_true",
                   help="write the run directory but do not run LAMMPS")
    r.add_argument("--quiet", action="store_true", help="no progress lines on stderr")
    return p


def _cmd_validate(args) -> int:
    from . import report
    from .validate import VALIDATIONS

    names = args.names or list(VALIDATION_NAMES)
    unknown = [n for n in names if n not in VALIDATIONS]
    if unknown:
        raise IcecspmError(f"unknown validation case(s) {', '.join(unknown)}; accepted: "
                           + ", ".join(VALIDATION_NAMES))
    progress = None if args.quiet else sys.stderr
    rows: list[report.Row] = []
    for name in names:
        try:
            rows += VALIDATIONS[name](resolution=args.resolution, out=args.out, nprocs=args.np,
                                      progress=progress)
        except IcecspmError as exc:
            print(f"icecspm: {name}: {exc}", file=sys.stderr)
            rows.append(report.Row(name, "case completed", None, None, str(exc), 0.0,
                                   args.resolution, kind="max"))
    json_path = args.json or (args.out / "validation.json")
    report.write_json(rows, json_path)
    (args.out).mkdir(parents=True, exist_ok=True)
    (args.out / "validation.md").write_text(report.markdown_table(rows))
    print(report.text_table(rows), end="")
    ok = report.all_passed(rows)
    print(f"{sum(r.passed for r in rows)}/{len(rows)} rows passed; record: {json_path}")
    return 0 if ok else 1


def _cmd_run(args) -> int:
    from .cases import make_case
    from .run import run_case

    case = make_case(args.case, args.resolution, args.overrides)
    out = args.out or Path("runs") / args.case
    if args.render_only:
        deck = case.render_deck(out)
        print(f"rendered {deck}")
        return 0
    res = run_case(case, out, nprocs=args.np, progress=None if args.quiet else sys.stderr)
    print(f"{args.case}: {res.last_step} steps in {res.wall_seconds:.1f} s; run directory {out}")
    return 0


def main(argv=None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        if args.command == "validate":
            return _cmd_validate(args)
        return _cmd_run(args)
    except IcecspmError as exc:
        msg = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        print(f"icecspm: error: {msg}", file=sys.stderr)
        # parameter/usage problems are 2; a failed LAMMPS run is 1
        return 1 if "LAMMPS failed" in msg or "LAMMPS run" in msg else 2
    except KeyboardInterrupt:
        print("icecspm: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
