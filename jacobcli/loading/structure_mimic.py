"""Mimic checks: missing target (J116), self (J117), non-1-DoF target (J118), cycles (J119) and
chains (J120)."""

from __future__ import annotations

from collections.abc import Mapping

from jacobcli.loading.structure_joints import ONE_DOF_TYPES
from jacobcli.loading.structure_pass import ValidationPass, show_cycle
from jacobcli.severity import Severity


def check_mimics(state: ValidationPass) -> None:
    """Check every ``<mimic>`` collected by the joint checks against the declared joints."""
    targets: dict[str, str] = {}
    for name, target, element in state.mimics:
        if not target:
            message = f"<mimic> of joint '{name}' names no joint"
            state.add("J116", Severity.ERROR, element, message, name)
        elif target == name:
            state.add("J117", Severity.ERROR, element, f"joint '{name}' mimics itself", name)
        elif target not in state.joints:
            message = f"joint '{name}' mimics undeclared joint '{target}'"
            state.add("J116", Severity.ERROR, element, message, name)
        else:
            kind = state.joints[target].get("type")
            if kind not in ONE_DOF_TYPES:
                message = (
                    f"joint '{name}' mimics joint '{target}' of type {kind!r} "
                    "(must be revolute, continuous or prismatic)"
                )
                state.add("J118", Severity.ERROR, element, message, name)
            targets[name] = target
    in_cycle: set[str] = set()
    for cycle in functional_cycles(targets):
        in_cycle.update(cycle)
        element = state.joints[cycle[0]].find("mimic")
        state.add("J119", Severity.ERROR, element, "mimic cycle: " + show_cycle(cycle), cycle[0])
    for name, target in targets.items():
        if target in targets and name not in in_cycle:
            message = f"joint '{name}' mimics joint '{target}', which is itself a mimic"
            state.add("J120", Severity.WARNING, state.joints[name].find("mimic"), message, name)


def functional_cycles(successor: Mapping[str, str]) -> list[list[str]]:
    """Cycles of a graph where each node has at most one successor (iterative)."""
    state: dict[str, int] = {}  # 1: on the current walk, 2: finished
    cycles = []
    for start in successor:
        walk: list[str] = []
        node: str | None = start
        while node is not None and node not in state:
            state[node] = 1
            walk.append(node)
            node = successor.get(node)
        if node is not None and state[node] == 1:
            cycles.append(walk[walk.index(node) :])
        for visited in walk:
            state[visited] = 2
    return cycles
