# SPDX-License-Identifier: GPL-2.0-only
"""Entry point ``lammps.plugins`` -> ``icecspm._plugin_dir:get_plugin_dir``.

``lammps/executable.py`` (run by ``import lammps`` and by the ``lmp`` console script) calls
``get_plugin_dir()`` for every installed plugin package WITHOUT any try/except, so an error here
would break LAMMPS for everyone in this environment.  Hence: standard library only, no I/O
beyond stat(), and never raise.
"""

import os
import sys

PLUGIN_FILE = "icecspmplugin.so"
#: Environment variable that overrides the directory (e.g. a CMake build dir during C++ work).
ENV_OVERRIDE = "ICECSPM_PLUGIN_DIR"


def _candidates():
    override = os.environ.get(ENV_OVERRIDE)
    if override:
        yield override
    # Package search path: in a normal install this is site-packages/icecspm; in a
    # scikit-build-core editable install it also lists the source dir (python/icecspm) next to
    # the install dir that holds the compiled plugin.
    pkg = sys.modules.get(__name__.rpartition(".")[0] or "icecspm")
    for p in list(getattr(pkg, "__path__", None) or ()):
        yield os.path.join(str(p), "plugins")
    yield os.path.join(os.path.dirname(os.path.abspath(__file__)), "plugins")


def get_plugin_dir() -> str:
    """Directory holding ``icecspmplugin.so`` (the first candidate if none has it)."""
    try:
        first = None
        for d in _candidates():
            if first is None:
                first = d
            if os.path.isfile(os.path.join(d, PLUGIN_FILE)):
                return d
        return first or ""
    except Exception:  # pragma: no cover - must never raise
        return ""
