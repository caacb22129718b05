# SPDX-License-Identifier: GPL-2.0-only
"""The committed example inputs (inputs/<case>/, inputs/toml/) are what the package renders,
load back into the default cases, and run by hand with ``lmp -in in.lmp``."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import pytest

from icecspm.casefile import case_from_json, load_case_file
from icecspm.cases import CASES, make_case
from icecspm.examples import DECK_FILES, render_examples

INPUTS = Path(__file__).resolve().parents[1] / "inputs"
STALE = "inputs/ is stale: run `make inputs` (python -m icecspm.examples inputs) and commit it"


@pytest.mark.parametrize("name", sorted(CASES))
def test_committed_inputs_are_current(name, tmp_path):
    assert (INPUTS / name).is_dir(), f"no inputs/{name}/: {STALE}"
    render_examples(tmp_path, [name])
    for f in DECK_FILES:
        assert (INPUTS / name / f).read_text() == (tmp_path / name / f).read_text(), \
            f"inputs/{name}/{f}: {STALE}"
    toml = f"toml/{name}.toml"
    assert (INPUTS / toml).read_text() == (tmp_path / toml).read_text(), f"inputs/{toml}: {STALE}"


@pytest.mark.parametrize("name", sorted(CASES))
def test_example_files_rebuild_the_default_case(name):
    ref = make_case(name, "quick")
    assert load_case_file(INPUTS / "toml" / f"{name}.toml") == ref
    assert case_from_json(INPUTS / name / "case.json") == ref


def test_example_deck_runs_by_hand(plugin, lmp_exe, tmp_path):
    """The one-step patch test straight from a copy of inputs/patch-test: lmp -in in.lmp."""
    d = tmp_path / "patch-test"
    shutil.copytree(INPUTS / "patch-test", d)
    r = subprocess.run([str(lmp_exe), "-in", "in.lmp"], cwd=d, capture_output=True, text=True,
                       timeout=300)
    assert r.returncode == 0, r.stdout[-3000:]
    assert "ERROR" not in r.stdout
    assert (d / "dump.patch").is_file() and (d / "log.lammps").is_file()
