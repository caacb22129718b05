# SPDX-License-Identifier: GPL-2.0-only
"""Reductions of run output: time histories, oscillation periods, fragments."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .errors import IcecspmError

__all__ = ["read_history", "read_history_columns", "zero_crossings", "period_from_crossings",
           "count_fragments", "interp_at"]


def read_history(path) -> np.ndarray:
    """Rows of a ``fix ave/time ... file`` output (first column = step), float64 (n, m)."""
    path = Path(path)
    if not path.is_file():
        raise IcecspmError(f"history file not found: {path}")
    try:
        data = np.loadtxt(path, comments="#", ndmin=2)
    except ValueError as exc:
        raise IcecspmError(f"{path}: not a table of numbers ({str(exc).splitlines()[0]})") from None
    if data.size == 0:
        raise IcecspmError(f"{path}: no data rows")
    return data


def read_history_columns(path) -> dict[str, np.ndarray]:
    """A ``fix ave/time ... file`` output as {column name: values}, names from its header.

    The header's last comment line names the columns (``# TimeStep v_t c_f[1] ...``); the
    first column is returned as ``"TimeStep"``.  Only the scalar/vector mode (one row per
    output step) is supported, not ``mode vector`` blocks.
    """
    path = Path(path)
    data = read_history(path)
    names = None
    with open(path) as fh:
        for line in fh:
            if not line.startswith("#"):
                break
            names = line[1:].split()
    if not names or len(names) != data.shape[1]:
        raise IcecspmError(f"{path}: header names {names} do not match {data.shape[1]} columns "
                           "(is it a fix ave/time file in scalar mode?)")
    if len(set(names)) != len(names):
        raise IcecspmError(f"{path}: duplicate column names in the header: {names}")
    return {nm: data[:, k] for k, nm in enumerate(names)}


def zero_crossings(t, y) -> np.ndarray:
    """Times where y changes sign (linear interpolation); exact zeros at t[0] are ignored."""
    t = np.asarray(t, float)
    y = np.asarray(y, float)
    s = np.sign(y)
    out = []
    for k in range(len(y) - 1):
        if s[k] == 0.0:
            if k > 0 and s[k - 1] != 0.0 and s[k - 1] != s[k + 1] and s[k + 1] != 0.0:
                out.append(t[k])
            continue
        if s[k] * s[k + 1] < 0.0:
            out.append(t[k] - y[k] * (t[k + 1] - t[k]) / (y[k + 1] - y[k]))
    return np.asarray(out)


def period_from_crossings(crossings) -> float:
    """Period from successive zero crossings t_k = t_0 + k T/2 (least-squares slope)."""
    c = np.asarray(crossings, float)
    if len(c) < 2:
        raise IcecspmError(f"need >= 2 zero crossings to measure a period, got {len(c)}")
    k = np.arange(len(c))
    slope = np.polyfit(k, c, 1)[0]
    return 2.0 * slope


def interp_at(t, y, t0: float) -> float:
    t = np.asarray(t, float)
    if t0 < t[0] or t0 > t[-1]:
        raise IcecspmError(f"time {t0} outside the history [{t[0]}, {t[-1]}]")
    return float(np.interp(t0, t, np.asarray(y, float)))


def count_fragments(positions, link: float) -> tuple[int, np.ndarray]:
    """Connected components of particles linked when closer than ``link``.

    Returns (number of fragments, label per particle).
    """
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components
    from scipy.spatial import cKDTree

    p = np.asarray(positions, float)
    if p.ndim != 2 or len(p) == 0:
        raise IcecspmError("count_fragments: positions must be a non-empty (N, d) array")
    pairs = cKDTree(p).query_pairs(link, output_type="ndarray")
    n = len(p)
    g = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(n, n))
    ncomp, labels = connected_components(g, directed=False)
    return int(ncomp), labels
