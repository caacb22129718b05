# SPDX-License-Identifier: GPL-2.0-only
"""The environment layer: the plugin is built, installed, found and loaded by `lmp`, by the
Python module and under `mpiexec -n 2`, and check_plugin() reports problems clearly."""

import os
import subprocess
import sys
import textwrap
from importlib import metadata

import pytest

import icecspm
import icecspm.env as env
from icecspm.errors import IcecspmError

TIMEOUT = 180  # s, per subprocess


def _child_env():
    """Environment for child processes: our plugin must come from the entry point alone."""
    e = dict(os.environ)
    e.pop("LAMMPS_PLUGIN_PATH", None)
    e.setdefault("OMP_NUM_THREADS", "1")
    return e


def _run(cmd, cwd, **kw):
    p = subprocess.run(
        [str(c) for c in cmd],
        cwd=cwd,
        env=_child_env(),
        capture_output=True,
        text=True,
        timeout=TIMEOUT,
        stdin=subprocess.DEVNULL,
        **kw,
    )
    out = p.stdout + p.stderr
    assert p.returncode == 0, f"{cmd} exited {p.returncode}:\n{out}"
    return out


def _plugin_list_lines(out):
    return {line.split(":", 1)[1].strip() for line in out.splitlines() if " style plugin " in line}


LIST_DECK = "plugin list\n"


# --------------------------------------------------------------------------- files / metadata
def test_plugin_so_exists():
    p = env.plugin_path()
    assert p.name == "icecspmplugin.so"
    with open(p, "rb") as f:
        assert f.read(4) == b"\x7fELF"


def test_build_info_matches_pinned_lammps():
    info = env.build_info()
    assert info.LAMMPS_DIST_VERSION == metadata.version("lammps") == "2025.7.22.4.0"
    assert info.LAMMPS_VERSION == "22 Jul 2025"
    assert info.LAMMPS_VERSION_NUM == 20250722


def test_entry_point_registered_and_safe():
    eps = [ep for ep in metadata.entry_points(group="lammps.plugins") if ep.name == "icecspm"]
    assert len(eps) == 1
    assert eps[0].value == "icecspm._plugin_dir:get_plugin_dir"
    d = eps[0].load()()
    assert isinstance(d, str)
    assert os.path.isfile(os.path.join(d, "icecspmplugin.so"))


def test_import_is_light(tmp_path):
    code = (
        "import sys, icecspm, icecspm._plugin_dir as p; p.get_plugin_dir(); "
        "heavy = [m for m in ('lammps', 'numpy', 'scipy', 'ctypes', 'icecspm.env') "
        "if m in sys.modules]; print('HEAVY', heavy)"
    )
    out = _run([sys.executable, "-c", code], tmp_path)
    assert "HEAVY []" in out


def test_executables():
    assert env.lmp_executable().exists()
    assert env.mpiexec_executable().exists()
    assert env.lmp_executable().parent == env.venv_bin()


def test_preload_mpi_idempotent():
    a = env.preload_mpi()
    b = env.preload_mpi()
    assert a == b and a.name == "libmpi.so.12"


# --------------------------------------------------------------------------- lmp
def test_lmp_autoloads_plugin(tmp_path):
    (tmp_path / "in.list").write_text(LIST_DECK)
    out = _run([env.lmp_executable(), "-in", "in.list", "-log", "none"], tmp_path)
    assert f"Loaded 1 plugins from {env.plugin_dir()}" in out, out
    listed = _plugin_list_lines(out)
    for cat, name in env.EXPECTED_STYLES:
        assert f"{cat} style plugin {name}" in listed, out


# --------------------------------------------------------------------------- Python
def test_new_lammps_check_plugin_passes():
    lmp = env.new_lammps()
    try:
        env.check_plugin(lmp)
        for cat, name in env.EXPECTED_STYLES:
            assert lmp.has_style(cat, name)
    finally:
        lmp.close()


def test_check_plugin_names_missing_style(monkeypatch):
    monkeypatch.setattr(env, "EXPECTED_STYLES", env.EXPECTED_STYLES + [("pair", "cspm/bogus")])
    lmp = env.new_lammps(check=False)
    try:
        with pytest.raises(IcecspmError, match=r"pair style cspm/bogus"):
            env.check_plugin(lmp)
    finally:
        lmp.close()


def test_new_lammps_raises_for_missing_style(monkeypatch):
    monkeypatch.setattr(env, "EXPECTED_STYLES", [("fix", "cspm/bogus")])
    with pytest.raises(icecspm.IcecspmError, match=r"fix style cspm/bogus"):
        env.new_lammps()


def test_check_plugin_version_mismatch(monkeypatch):
    info = env.build_info()
    monkeypatch.setattr(info, "LAMMPS_VERSION_NUM", 20200101)
    lmp = env.new_lammps(check=False)
    try:
        with pytest.raises(IcecspmError, match=r"version mismatch"):
            env.check_plugin(lmp)
    finally:
        lmp.close()


# --------------------------------------------------------------------------- MPI
def test_mpiexec_lmp_two_ranks(tmp_path):
    deck = LIST_DECK + textwrap.dedent(
        """\
        units si
        atom_style sph
        region box block 0 1 0 1 0 1
        create_box 1 box
        """
    )
    (tmp_path / "in.mpi").write_text(deck)
    out = _run(
        [env.mpiexec_executable(), "-n", "2", env.lmp_executable(), "-in", "in.mpi", "-log", "none"],
        tmp_path,
    )
    assert "2 MPI processor grid" in out, out
    listed = _plugin_list_lines(out)
    for cat, name in env.EXPECTED_STYLES:
        assert f"{cat} style plugin {name}" in listed, out


def test_mpiexec_python_two_ranks(tmp_path):
    code = textwrap.dedent(
        """\
        import icecspm.env as env
        lmp = env.new_lammps()
        r, n = lmp.extract_setting("world_rank"), lmp.extract_setting("world_size")
        print(f"icecspm-rank {r}/{n} ok", flush=True)
        lmp.close()
        """
    )
    (tmp_path / "run.py").write_text(code)
    out = _run([env.mpiexec_executable(), "-n", "2", sys.executable, "run.py"], tmp_path)
    assert "icecspm-rank 0/2 ok" in out and "icecspm-rank 1/2 ok" in out, out
