"""Where ``jacob check`` spends its time: per phase and per rule, over files checked in-process.

Usage: ``.venv/bin/python bench/profile_check.py [--repeat N] [--cprofile OUT] FILE... [--
check args]`` (``FILE`` may be ``@list.txt``, one path a line). Every file is checked by
:func:`jacobcli.checks.engine.check_file` in this process, as a ``jacob check`` worker does after
the fork; the engine's progress messages split each file's time into disjoint steps (classify,
load, model build and frames, each rule), and the loader's own steps (xacro, strict parse,
structure validation, source map, load notes) are timed inside the load step. The imports are
timed first, in the order a worker pays them. Prints CPU seconds (``time.process_time``, what
the machine's load changes least) and wall seconds; never fails.
"""

from __future__ import annotations

import argparse
import collections
import importlib
import sys
import time
from collections.abc import Callable
from typing import Any

CPU = time.process_time
WALL = time.perf_counter


def _timed_imports() -> list[tuple[str, float, float]]:
    """Import what a ``jacob check`` worker has after the fork, one group at a time."""
    groups = (
        ("numpy", ("numpy",)),
        ("pinocchio", ("pinocchio",)),
        ("jacobcli check modules", ("jacobcli.cli.check_run", "jacobcli.checks.registry")),
        ("rule modules (registry.all_rules)", ()),
        ("lxml", ("lxml.etree",)),
    )
    rows = []
    for label, modules in groups:
        cpu, wall = CPU(), WALL()
        for module in modules:
            importlib.import_module(module)
        if not modules:
            from jacobcli.checks.registry import all_rules

            all_rules()
        rows.append((label, CPU() - cpu, WALL() - wall))
    return rows


class _Steps:
    """Accumulates CPU and wall time per step name, steps switched by ``switch``."""

    def __init__(self) -> None:
        self.cpu: dict[str, float] = collections.defaultdict(float)
        self.wall: dict[str, float] = collections.defaultdict(float)
        self.current: str | None = None
        self.since = (CPU(), WALL())

    def switch(self, name: str | None) -> None:
        cpu, wall = CPU(), WALL()
        if self.current is not None:
            self.cpu[self.current] += cpu - self.since[0]
            self.wall[self.current] += wall - self.since[1]
        self.current, self.since = name, (cpu, wall)


def _wrap(module: Any, name: str, steps: _Steps, label: str, within: str) -> None:
    """Time ``module.name`` as sub-step ``label`` while the engine is in step ``within``."""
    original: Callable[..., Any] = getattr(module, name)

    def timed(*args: Any, **kwargs: Any) -> Any:
        if steps.current != within:
            return original(*args, **kwargs)
        steps.switch(label)
        try:
            return original(*args, **kwargs)
        finally:
            steps.switch(within)

    setattr(module, name, timed)


_LOAD = "load: read (rest of the load step)"


def _instrument(steps: _Steps) -> None:
    from jacobcli.checks import stages
    from jacobcli.loading import (
        load_notes,
        pinocchio_build,
        source_map,
        structure,
        xacro_expand,
        xml_strict,
    )

    _wrap(xacro_expand, "expand_xacro", steps, "load: xacro", _LOAD)
    _wrap(xml_strict, "parse_strict", steps, "load: strict parse", _LOAD)
    _wrap(structure, "validate_structure", steps, "load: structure validation", _LOAD)
    _wrap(source_map, "build_source_map", steps, "load: source map", _LOAD)
    _wrap(load_notes, "load_notes", steps, "load: load notes", _LOAD)
    _wrap(pinocchio_build, "build_model", steps, "model: Pinocchio build", "model: Robot, frames")
    _wrap(stages, "classify_source", steps, "classify", "classify")


def _step_of(message: str) -> str:
    if message == "reading and parsing the file":
        return _LOAD
    if message == "building the Pinocchio model":
        return "model: Robot, frames"
    if message.startswith("running rule "):
        return "rule " + message.removeprefix("running rule ")
    return message


def _requests(argv: list[str]) -> tuple[list[Any], Any]:
    from jacobcli.checks.engine import CheckPlan
    from jacobcli.checks.registry import all_rules
    from jacobcli.cli import check_run

    extra = argv[argv.index("--") + 1 :] if "--" in argv else []
    names = argv[: argv.index("--")] if "--" in argv else argv
    files: list[str] = []
    for name in names:
        if name.startswith("@"):
            with open(name[1:], encoding="utf-8") as listing:
                files.extend(line.strip() for line in listing if line.strip())
        else:
            files.append(name)
    package_paths = tuple(
        extra[i + 1] for i, item in enumerate(extra[:-1]) if item == "--package-path"
    )
    args = check_run.CheckArgs(inputs=tuple(files), package_paths=package_paths, no_config=True)
    rules = all_rules()
    configs = check_run.config_lookup(args, rules)
    settings = configs.for_run()
    found = check_run.targets(args, settings, configs)
    requests = [
        check_run.file_request(args, configs.for_file(location), location)
        for location in found.files
    ]
    return requests, CheckPlan(rules=tuple(rules), selection=check_run.selection_of(settings))


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=1, help="check the files N times")
    parser.add_argument("--cprofile", help="also write a cProfile of the checks to this file")
    parser.add_argument("--top", type=int, default=40, help="rows of the table")
    known, rest = parser.parse_known_args(argv)
    import gc

    gc.disable()  # as the CLI does during start-up (jacobcli.cli.collector)
    imports = _timed_imports()
    gc.enable()
    requests, plan = _requests(rest)
    cpu, wall = CPU(), WALL()
    from jacobcli.kinematics.yourdfpy_parser import yourdfpy_urdf

    yourdfpy_urdf()  # preloaded by the parent when J202 runs

    imports.append(("yourdfpy (preloaded when J202 runs)", CPU() - cpu, WALL() - wall))
    from jacobcli.checks.engine import check_file

    steps = _Steps()
    _instrument(steps)
    profiler = None
    if known.cprofile:
        import cProfile

        profiler = cProfile.Profile()
        profiler.enable()
    start_cpu, start_wall = CPU(), WALL()
    for _ in range(known.repeat):
        for request in requests:
            steps.switch("classify")
            check_file(request, plan, progress=lambda message: steps.switch(_step_of(message)))
            steps.switch("result, findings, runs")
        steps.switch(None)
    total_cpu, total_wall = CPU() - start_cpu, WALL() - start_wall
    if profiler is not None:
        profiler.disable()
        profiler.dump_stats(known.cprofile)
    _print(imports, steps, len(requests) * known.repeat, total_cpu, total_wall, known.top)
    return 0


def _print(
    imports: list[tuple[str, float, float]],
    steps: _Steps,
    files: int,
    total_cpu: float,
    total_wall: float,
    top: int,
) -> None:
    import os

    print(f"load average {os.getloadavg()[0]:.1f}; {files} file checks")
    print("\nimports (once per process, before the fork)")
    for label, cpu, wall in imports:
        print(f"  {label:44} cpu {cpu * 1e3:8.1f} ms   wall {wall * 1e3:8.1f} ms")
    print(f"\nper file check: cpu {total_cpu:.2f} s, wall {total_wall:.2f} s in all")
    print(f"  {'step':44} {'cpu s':>8} {'share':>6} {'ms/file':>8} {'wall s':>8}")
    ranked = sorted(steps.cpu.items(), key=lambda item: -item[1])
    for name, cpu in ranked[:top]:
        share = cpu / total_cpu if total_cpu else 0.0
        print(
            f"  {name[:44]:44} {cpu:8.3f} {share:6.1%} {cpu / files * 1e3:8.2f} "
            f"{steps.wall[name]:8.3f}"
        )
    rest = sum(cpu for _, cpu in ranked[top:])
    if rest:
        print(f"  {'(the other steps)':44} {rest:8.3f} {rest / total_cpu:6.1%}")


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
