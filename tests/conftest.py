# SPDX-License-Identifier: GPL-2.0-only
"""Shared fixtures: is the icecspm plugin loadable by the venv's lmp?"""

from __future__ import annotations

import functools
import subprocess

import pytest


def pytest_configure(config):
    config.addinivalue_line("markers", "lammps: needs lmp with the icecspm plugin loaded")
    config.addinivalue_line("markers", "slow: a validation run at quick resolution (minutes)")


@functools.lru_cache(maxsize=1)
def _plugin_status() -> str:
    """'' if lmp loads both styles, else the reason."""
    try:
        from icecspm import env

        lmp = str(env.lmp_executable())
    except Exception as exc:  # noqa: BLE001 - report any environment problem as a skip reason
        return f"no lmp: {exc}"
    try:
        out = subprocess.run([lmp, "-log", "none"], input="plugin list\n", text=True,
                             capture_output=True, timeout=120).stdout
    except Exception as exc:  # noqa: BLE001
        return f"lmp does not start: {exc}"
    if "pair style plugin cspm/solid" in out and "fix style plugin cspm/solid" in out:
        return ""
    return "icecspm plugin styles not loaded by lmp"


@pytest.fixture(scope="session")
def plugin():
    reason = _plugin_status()
    if reason:
        pytest.skip(reason)
    return True


@pytest.fixture(scope="session")
def lmp_exe():
    from icecspm import env

    try:
        return env.lmp_executable()
    except Exception as exc:  # noqa: BLE001
        pytest.skip(f"no lmp executable: {exc}")
