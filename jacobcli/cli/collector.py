"""Cyclic garbage collection paused while jacob starts up.

Start-up (importing Typer, numpy, Pinocchio and jacob's own modules, then loading the robot)
creates a few hundred thousand objects that live until the process exits, and almost no
garbage cycles; with collection on, the collector scans those survivors over and over (about
20 ms of a 230 ms ``jacob fd-check``, ``make bench``). :func:`pause` is called first thing in
the console script and :func:`resume` once the robot is loaded: it moves every object alive
then into the permanent generation (``gc.freeze``), which later collections skip, and turns
collection back on for the computation. Processes that never reach :func:`resume` (``--help``,
a refused file) exit within milliseconds anyway.
"""

from __future__ import annotations

import gc

_paused = False


def pause() -> None:
    """Turn cyclic collection off (only if it is on: a caller's own choice stays)."""
    global _paused
    if gc.isenabled():
        gc.disable()
        _paused = True


def resume() -> None:
    """Freeze what start-up created and turn collection back on, if :func:`pause` turned it off."""
    global _paused
    if _paused:
        gc.freeze()
        gc.enable()
        _paused = False
