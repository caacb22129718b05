# SPDX-License-Identifier: GPL-2.0-only
"""icecspm: sea-ice breaking with corrected SPH (CSPM) in LAMMPS.

``import icecspm`` is deliberately light: it is imported by the ``lammps.plugins`` entry point
every time anyone runs ``import lammps`` or ``lmp`` in this environment.  Nothing here imports
lammps, numpy or MPI, and no LAMMPS instance is created; the environment helpers live in
:mod:`icecspm.env` and are loaded on first use::

    import icecspm
    lmp = icecspm.new_lammps()        # preloads MPI, loads the plugin, checks the styles
"""

from .errors import IcecspmError

__all__ = [
    "IcecspmError",
    "__version__",
    "check_plugin",
    "lmp_executable",
    "mpiexec_executable",
    "new_lammps",
    "plugin_dir",
    "plugin_path",
    "preload_mpi",
    "venv_bin",
]

_ENV_NAMES = frozenset(
    {
        "check_plugin",
        "lmp_executable",
        "mpiexec_executable",
        "new_lammps",
        "plugin_dir",
        "plugin_path",
        "preload_mpi",
        "venv_bin",
    }
)


def __getattr__(name):  # PEP 562: lazy attributes
    if name in _ENV_NAMES:
        from . import env

        return getattr(env, name)
    if name == "__version__":
        try:
            from importlib.metadata import version

            return version("icecspm")
        except Exception:
            return "0+unknown"
    raise AttributeError(f"module 'icecspm' has no attribute {name!r}")


def __dir__():
    return sorted(set(globals()) | set(__all__))
