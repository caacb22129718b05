# SPDX-License-Identifier: GPL-2.0-only
"""Exceptions raised by icecspm."""


class IcecspmError(RuntimeError):
    """A clear, user-facing icecspm error (bad environment, missing plugin style, bad input)."""


class LammpsRunError(IcecspmError):
    """LAMMPS itself failed (its ERROR line, a non-zero exit, or a time-out): the CLI's exit
    status 1, where other IcecspmErrors (bad input, bad usage) are 2."""
