# SPDX-License-Identifier: GPL-2.0-only
"""Running a LAMMPS deck: serial ``lmp`` or ``mpiexec -n N lmp``, with progress and errors.

The run directory holds case.json, the deck (in.lmp), the data file, log.lammps and the
dumps.  Output is streamed to ``log.lammps`` (LAMMPS writes it) and parsed line by line from
the screen output for progress (simulated time, steps/s, ETA).  A failed run raises
:class:`IcecspmError` carrying LAMMPS' ``ERROR:`` line; Ctrl-C terminates LAMMPS (its whole
process group) and re-raises KeyboardInterrupt.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, TextIO

from . import env
from .errors import IcecspmError, LammpsRunError

__all__ = ["RunResult", "ThermoParser", "run_deck", "run_case", "format_progress"]


@dataclass
class RunResult:
    run_dir: Path
    deck: Path
    log: Path
    returncode: int
    wall_seconds: float
    nprocs: int
    last_step: int | None = None
    warnings: list[str] = field(default_factory=list)


class ThermoParser:
    """Incremental parser of LAMMPS screen output: thermo header/rows and ERROR lines."""

    def __init__(self):
        self.columns: list[str] | None = None
        self.step: int | None = None
        self.time: float | None = None
        self.error: str | None = None
        self.warnings: list[str] = []
        self.last_command: str | None = None
        self._want_last_command = False

    def feed(self, line: str) -> bool:
        """Consume one line; True if it was a thermo data row."""
        s = line.strip()
        if self._want_last_command and s.startswith("Last command:"):
            self.last_command = s
            self._want_last_command = False
            return False
        if s.startswith("ERROR"):
            if self.error is None:
                self.error = s
            self._want_last_command = True
            return False
        if s.startswith("WARNING"):
            self.warnings.append(s)
            return False
        words = s.split()
        if not words:
            return False
        if words[0] == "Step":
            self.columns = words
            return False
        if self.columns is not None and len(words) == len(self.columns):
            try:
                values = [float(w) for w in words]
            except ValueError:
                self.columns = None if words[0] == "Loop" else self.columns
                return False
            self.step = int(values[0])
            if "Time" in self.columns:
                self.time = values[self.columns.index("Time")]
            return True
        if words[0] == "Loop":
            self.columns = None
        return False


def format_progress(step: int, total: int | None, sim_time: float | None, rate: float,
                    elapsed: float) -> str:
    parts = [f"step {step}" + (f"/{total}" if total else "")]
    if sim_time is not None:
        parts.append(f"t = {sim_time:.6g} s")
    parts.append(f"{rate:.1f} steps/s")
    if total and rate > 0 and step <= total:
        parts.append(f"ETA {max(0.0, (total - step) / rate):.0f} s")
    parts.append(f"elapsed {elapsed:.0f} s")
    return ", ".join(parts)


def _command(deck: Path, nprocs: int, log_name: str) -> list[str]:
    lmp = str(env.lmp_executable())
    cmd = [lmp, "-in", deck.name, "-log", log_name]
    if nprocs > 1:
        cmd = [str(env.mpiexec_executable()), "-n", str(nprocs)] + cmd
    return cmd


def _terminate(proc: subprocess.Popen, grace: float = 5.0) -> None:
    """Stop the LAMMPS process group we started (SIGINT, then SIGTERM, then SIGKILL)."""
    for sig in (signal.SIGINT, signal.SIGTERM, signal.SIGKILL):
        if proc.poll() is not None:
            return
        try:
            os.killpg(proc.pid, sig)
        except ProcessLookupError:
            return
        try:
            proc.wait(timeout=grace)
        except subprocess.TimeoutExpired:
            continue


def run_deck(
    deck,
    nprocs: int = 1,
    total_steps: int | None = None,
    progress: TextIO | None = None,
    progress_interval: float = 2.0,
    log_name: str = "log.lammps",
    on_line: Callable[[str], None] | None = None,
    timeout: float | None = None,
) -> RunResult:
    """Run ``deck`` in its own directory; raise IcecspmError on failure.

    ``progress``: a stream (e.g. sys.stderr) for progress lines, or None for silence.
    """
    deck = Path(deck).resolve()
    if not deck.is_file():
        raise IcecspmError(f"deck not found: {deck}")
    if nprocs < 1:
        raise IcecspmError(f"number of MPI ranks must be >= 1, got {nprocs}")
    run_dir = deck.parent
    cmd = _command(deck, nprocs, log_name)
    child_env = dict(os.environ)
    child_env.setdefault("OMP_NUM_THREADS", "1")
    parser = ThermoParser()
    t0 = time.monotonic()
    last_report = t0
    first_step: tuple[int, float] | None = None
    with open(run_dir / "screen.txt", "w") as screen:
        proc = subprocess.Popen(
            cmd, cwd=run_dir, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
            stdin=subprocess.DEVNULL, text=True, bufsize=1, env=child_env,
            start_new_session=True,
        )
        try:
            assert proc.stdout is not None
            for line in proc.stdout:
                screen.write(line)
                if on_line is not None:
                    on_line(line)
                if parser.feed(line):
                    now = time.monotonic()
                    if first_step is None:
                        first_step = (parser.step, now)
                    if progress is not None and now - last_report >= progress_interval:
                        done = parser.step - first_step[0]
                        rate = done / max(now - first_step[1], 1e-9)
                        progress.write(format_progress(parser.step, total_steps, parser.time,
                                                       rate, now - t0) + "\n")
                        progress.flush()
                        last_report = now
                if timeout is not None and time.monotonic() - t0 > timeout:
                    _terminate(proc)
                    raise LammpsRunError(f"LAMMPS run exceeded {timeout} s and was stopped "
                                       f"({run_dir})")
            rc = proc.wait()
        except KeyboardInterrupt:
            _terminate(proc)
            if progress is not None:
                progress.write(f"interrupted: LAMMPS stopped ({run_dir})\n")
            raise
        except BaseException:
            _terminate(proc)
            raise
    wall = time.monotonic() - t0
    if rc != 0 or parser.error is not None:
        msg = parser.error or f"LAMMPS exited with status {rc} and no ERROR line"
        extra = f" [{parser.last_command}]" if parser.last_command else ""
        raise LammpsRunError(f"LAMMPS failed in {run_dir}: {msg}{extra}")
    if progress is not None:
        progress.write(f"done: {parser.step} steps in {wall:.1f} s ({run_dir})\n")
    return RunResult(run_dir=run_dir, deck=deck, log=run_dir / log_name, returncode=rc,
                     wall_seconds=wall, nprocs=nprocs, last_step=parser.step,
                     warnings=parser.warnings)


def run_case(case, run_dir, nprocs: int = 1, progress: TextIO | None = sys.stderr,
             **kw) -> RunResult:
    """Render ``case`` into ``run_dir`` and run it."""
    deck = case.render_deck(run_dir)
    return run_deck(deck, nprocs=nprocs, total_steps=case.total_steps, progress=progress, **kw)
