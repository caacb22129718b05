# SPDX-License-Identifier: GPL-2.0-only
"""Standalone C++ unit tests of the header-only maths (kernel, CSPM correction, symmetric
tensors, elastic material, second-order gradient): compile each tests/cpp/test_*.cpp against
lammps_plugin/src with g++ and run it; no LAMMPS needed. Validation row A (kernel normalisation, CSPM patch test,
Shepard sum, correction-matrix symmetry) lives there."""

import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SOURCES = sorted((ROOT / "tests" / "cpp").glob("test_*.cpp"))
INCLUDE = ROOT / "lammps_plugin" / "src"
TIMEOUT = 300  # s, compile and run each


@pytest.fixture(scope="module")
def cxx():
    compiler = shutil.which("g++")
    if compiler is None:
        pytest.skip("g++ not found")
    return compiler


def test_sources_found():
    assert len(SOURCES) >= 2, SOURCES


@pytest.mark.parametrize("source", SOURCES, ids=lambda p: p.stem)
def test_cpp_units(cxx, tmp_path, source):
    exe = tmp_path / source.stem
    cmd = [cxx, "-std=c++17", "-O2", "-Wall", "-Wextra", "-I", str(INCLUDE), str(source), "-o", str(exe)]
    build = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=TIMEOUT)
    assert build.returncode == 0, f"compile failed: {' '.join(cmd)}\n{build.stdout}{build.stderr}"
    assert "warning" not in build.stderr, f"compiler warnings:\n{build.stderr}"

    run = subprocess.run([str(exe)], cwd=tmp_path, capture_output=True, text=True, timeout=TIMEOUT,
                         stdin=subprocess.DEVNULL)
    out = run.stdout + run.stderr
    lines = run.stdout.strip().splitlines()
    assert run.returncode == 0, f"{source.name} exited {run.returncode}:\n{out}"
    assert lines and lines[-1].endswith(" 0 failed"), f"unexpected summary line:\n{out}"
    passed = int(lines[-1].split()[0])
    assert passed > 0, out
