# SPDX-License-Identifier: GPL-2.0-only
"""Standalone C++ unit tests of the header-only maths (kernel, CSPM correction, symmetric
tensors, elastic material): compile tests/cpp/test_maths.cpp against lammps_plugin/src with
g++ and run it; no LAMMPS needed. Validation row A (kernel normalisation, CSPM patch test,
Shepard sum, correction-matrix symmetry) lives there."""

import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SOURCE = ROOT / "tests" / "cpp" / "test_maths.cpp"
INCLUDE = ROOT / "lammps_plugin" / "src"
TIMEOUT = 300  # s, compile and run each


@pytest.fixture(scope="module")
def cxx():
    compiler = shutil.which("g++")
    if compiler is None:
        pytest.skip("g++ not found")
    return compiler


def test_cpp_maths(cxx, tmp_path):
    exe = tmp_path / "test_maths"
    cmd = [cxx, "-std=c++17", "-O2", "-Wall", "-Wextra", "-I", str(INCLUDE), str(SOURCE), "-o", str(exe)]
    build = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=TIMEOUT)
    assert build.returncode == 0, f"compile failed: {' '.join(cmd)}\n{build.stdout}{build.stderr}"
    assert "warning" not in build.stderr, f"compiler warnings:\n{build.stderr}"

    run = subprocess.run([str(exe)], cwd=tmp_path, capture_output=True, text=True, timeout=TIMEOUT,
                         stdin=subprocess.DEVNULL)
    out = run.stdout + run.stderr
    lines = run.stdout.strip().splitlines()
    assert run.returncode == 0, f"test_maths exited {run.returncode}:\n{out}"
    assert lines and lines[-1].endswith(" 0 failed"), f"unexpected summary line:\n{out}"
    passed = int(lines[-1].split()[0])
    assert passed > 0, out
