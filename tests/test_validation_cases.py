# SPDX-License-Identifier: GPL-2.0-only
"""Every validation case at quick resolution: all rows must pass their targets.

These run LAMMPS with the plugin (marker ``lammps``); the longer ones are also ``slow``.
Paper resolution runs only from the CLI (``icecspm validate NAME --resolution paper``).
"""

from __future__ import annotations

import pytest

from icecspm.report import text_table
from icecspm.validate import VALIDATIONS

pytestmark = pytest.mark.lammps


def _check(name, tmp_path):
    rows = VALIDATIONS[name](resolution="quick", out=tmp_path, nprocs=1, progress=None)
    assert rows
    failed = [r for r in rows if not r.passed]
    assert not failed, "\n" + text_table(rows)


def test_patch_test(plugin, tmp_path):
    _check("patch-test", tmp_path)


def test_parallel_restart(plugin, tmp_path):
    _check("parallel-restart", tmp_path)


@pytest.mark.slow
def test_bar_wave(plugin, tmp_path):
    _check("bar-wave", tmp_path)


@pytest.mark.slow
def test_oscillating_plate(plugin, tmp_path):
    _check("oscillating-plate", tmp_path)


@pytest.mark.slow
def test_rings(plugin, tmp_path):
    _check("rings", tmp_path)
