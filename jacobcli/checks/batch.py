"""Checking many files, each in a forked child with a time and a memory budget.

A native crash (a SIGSEGV in Pinocchio), a time-out or an exhausted memory budget becomes an
``internal-error`` finding for that file naming what happened and what was running; the other
files are still checked. For several files, children are forked from the parent after its
imports (numpy, Pinocchio, yourdfpy's parser) are done, so each file costs only its checks; a single
file's child imports only what its stages reach, so a file refused by the strict parser or
the structure rules costs no Pinocchio or yourdfpy import. Results come back
over a pipe and are reported in input order whatever ``jobs`` is.
"""

from __future__ import annotations

import faulthandler
import multiprocessing
import os
import resource
import signal
import sys
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from multiprocessing.connection import Connection, wait
from typing import Any, NamedTuple

from jacobcli.checks.engine import CheckPlan, FileRequest, check_file, internal_finding
from jacobcli.checks.model import Finding
from jacobcli.checks.report import FileResult
from jacobcli.children import signals_held

GIB = 1024**3
DEFAULT_FILE_TIMEOUT = 120.0
DEFAULT_FILE_MEMORY = 4 * GIB
Done = Callable[[int, int, str], None]
"""Progress callback: (files done, total, path just finished)."""


class Budget(NamedTuple):
    """Per-file wall-clock seconds and address-space bytes (None: unlimited)."""

    seconds: float | None = DEFAULT_FILE_TIMEOUT
    memory: int | None = DEFAULT_FILE_MEMORY


def preload(plan: CheckPlan, requests: Sequence[FileRequest] = ()) -> None:
    """Import what the checks of ``plan`` (and each request's own selection) need, once, in
    the parent, before forking."""
    import numpy  # noqa: F401
    import pinocchio  # noqa: F401

    from jacobcli.checks import registry
    from jacobcli.checks.frame_kinematics import SECOND_PARSER_RULE
    from jacobcli.kinematics import robot  # noqa: F401
    from jacobcli.loading import pinocchio_build  # noqa: F401

    registry.all_rules()
    selections = [plan.selection, *(r.selection for r in requests if r.selection is not None)]
    if any(
        rule.id == SECOND_PARSER_RULE
        for selection in selections
        for rule in selection.selected(plan.rules)
    ):
        from jacobcli.kinematics.yourdfpy_parser import yourdfpy_urdf

        yourdfpy_urdf()  # yourdfpy's parser, without trimesh's meshes (~50 ms)


def check_files(
    requests: Sequence[FileRequest],
    plan: CheckPlan,
    *,
    jobs: int = 1,
    budget: Budget | None = None,
    isolate: bool = True,
    done: Done | None = None,
) -> list[FileResult]:
    """Check ``requests`` (``jobs`` at a time, each isolated unless ``isolate`` is False)."""
    budget = budget or Budget()
    notify = done or (lambda finished, total, path: None)
    if not isolate:
        results = []
        for index, request in enumerate(requests):
            results.append(check_file(request, plan))
            notify(index + 1, len(requests), request.load_options.location)
        return results
    if len(requests) > 1:
        preload(
            plan, requests
        )  # once for every child; a single file's child imports only what it reaches
    return _Pool(plan, budget, max(1, jobs), notify).run(requests)


@dataclass
class _Child:
    index: int
    request: FileRequest
    process: Any
    connection: Connection
    deadline: float | None
    doing: str = "starting"
    result: FileResult | None = None
    failure: str | None = None


class _Pool:
    def __init__(self, plan: CheckPlan, budget: Budget, jobs: int, notify: Done) -> None:
        self.plan = plan
        self.budget = budget
        self.jobs = jobs
        self.notify = notify
        self.context = multiprocessing.get_context("fork")

    def run(self, requests: Sequence[FileRequest]) -> list[FileResult]:
        results: list[FileResult | None] = [None] * len(requests)
        pending = list(enumerate(requests))
        running: list[_Child] = []
        finished = 0
        try:
            while pending or running:
                while pending and len(running) < self.jobs:
                    index, request = pending.pop(0)
                    running.append(self._start(index, request))
                for child in self._wait(running):
                    running.remove(child)
                    results[child.index] = self._collect(child)
                    finished += 1
                    self.notify(finished, len(requests), child.request.load_options.location)
        finally:  # a signal (Terminated, KeyboardInterrupt) or a bug: no child outlives the run
            for child in running:
                child.process.kill()
                child.process.join()
                child.connection.close()
        return [result for result in results if result is not None]

    def _start(self, index: int, request: FileRequest) -> _Child:
        sys.stdout.flush()  # the child flushes inherited buffers on exit: empty them first
        sys.stderr.flush()
        receiver, sender = self.context.Pipe(duplex=False)
        process = self.context.Process(
            target=_child_main,
            args=(request, self.plan, self.budget, sender, os.getpid()),
            daemon=True,
        )
        try:
            with signals_held():  # a Ctrl-C during the fork is raised here, not swallowed
                process.start()
        except BaseException:
            if process.pid is not None:
                process.kill()
                process.join()
            raise
        finally:
            sender.close()
        deadline = time.monotonic() + self.budget.seconds if self.budget.seconds else None
        return _Child(index, request, process, receiver, deadline)

    def _wait(self, running: list[_Child]) -> list[_Child]:
        """Read messages until at least one child is finished; return the finished ones."""
        deadlines = [c.deadline for c in running if c.deadline is not None]
        timeout = max(0.0, min(deadlines) - time.monotonic()) if deadlines else None
        ready = wait([c.connection for c in running], timeout)
        finished = []
        for child in running:
            if child.connection in ready and self._receive(child):
                finished.append(child)
            elif child.deadline is not None and time.monotonic() >= child.deadline:
                child.failure = (
                    f"the per-file time budget ({self.budget.seconds:g} s, --file-timeout) "
                    f"ran out while {child.doing}"
                )
                child.process.kill()
                finished.append(child)
        return finished

    @staticmethod
    def _receive(child: _Child) -> bool:
        """Read one message; True when the child is done (a result, or it died)."""
        try:
            kind, payload = child.connection.recv()
        except (EOFError, OSError):
            return True
        if kind == "doing":
            child.doing = payload
            return False
        child.result = payload
        return True

    def _collect(self, child: _Child) -> FileResult:
        child.process.join()
        child.connection.close()
        if child.result is not None:
            return child.result
        location = child.request.load_options.location
        message = child.failure or _death_message(child.process.exitcode, child.doing)
        what = "timeout" if child.failure else "crash"
        finding = internal_finding(
            self.plan.internal_rule(),
            location,
            message,
            failure=what,
            while_running=child.doing,
            exit_code=child.process.exitcode,
        )
        return _failed(child.request, finding)


def _failed(request: FileRequest, finding: Finding) -> FileResult:
    """The result of a file whose child died or ran out of a budget (its own fail-on kept)."""
    location = request.load_options.location
    return FileResult(
        path="<stdin>" if location == "-" else location,
        findings=(finding,),
        fail_on=request.fail_on,
        config=request.config,
    )


def _death_message(exitcode: int | None, doing: str) -> str:
    if exitcode is not None and exitcode < 0:
        try:
            name = signal.Signals(-exitcode).name
        except ValueError:
            name = f"signal {-exitcode}"
        if name == "SIGKILL":
            return (
                f"the checking process was killed (SIGKILL, often the system running out of "
                f"memory) while {doing}"
            )
        return (
            f"the checking process crashed ({name}) while {doing}: a native crash, most likely "
            f"in Pinocchio"
        )
    return f"the checking process exited with status {exitcode} while {doing}"


def _child_main(
    request: FileRequest, plan: CheckPlan, budget: Budget, connection: Connection, parent: int
) -> None:
    """Run in the forked child: die with ``parent``, limit resources, check, send the result."""
    from jacobcli.children import in_child

    in_child(parent)
    os.environ["OPENBLAS_NUM_THREADS"] = "1"
    faulthandler.disable()  # a crash is reported as a finding, not a traceback on stderr
    resource.setrlimit(resource.RLIMIT_CORE, (0, 0))
    if budget.memory:
        soft, hard = resource.getrlimit(resource.RLIMIT_AS)  # never raise an existing limit
        limit = budget.memory if soft == resource.RLIM_INFINITY else min(budget.memory, soft)
        resource.setrlimit(resource.RLIMIT_AS, (limit, hard))
    doing = ["starting"]

    def tell(what: str) -> None:
        doing[0] = what
        connection.send(("doing", what))

    try:
        result = check_file(request, plan, progress=tell)
    except MemoryError:
        result = _budget_result(request, plan, budget, doing[0])
    try:
        connection.send(("result", result))
    except MemoryError:
        connection.send(("result", _budget_result(request, plan, budget, doing[0])))
    connection.close()


def _budget_result(request: FileRequest, plan: CheckPlan, budget: Budget, doing: str) -> FileResult:
    location = request.load_options.location
    memory = budget.memory or 0
    mib = 1024 * 1024
    size = (
        f"{memory / GIB:g} GiB"
        if memory >= GIB
        else (f"{memory / mib:.3g} MiB" if memory >= mib else f"{memory} bytes")
    )
    finding = internal_finding(
        plan.internal_rule(),
        location,
        f"the per-file memory budget ({size}, --file-memory) ran out while {doing}",
        failure="memory",
        while_running=doing,
    )
    return _failed(request, finding)
