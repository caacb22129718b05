# SPDX-License-Identifier: GPL-2.0-only
"""Exceptions raised by icecspm."""


class IcecspmError(RuntimeError):
    """A clear, user-facing icecspm error (bad environment, missing plugin style, bad input)."""
