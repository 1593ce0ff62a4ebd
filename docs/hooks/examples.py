"""Examples that run: a ```` ```jacob-run ```` fence is replaced by the command and its output.

A fence holds one ``jacob ...`` command line; its info string may say ``exit=N`` (default 0).
The command runs from the repository root with ``python -m jacobcli``, no colour and a fixed
terminal width; an exit code other than the one written stops the build, so an example whose
output changed shape or meaning cannot stay on the site unnoticed. Every example on the site
is started once, two at a time, before the pages are rendered.

``python docs/hooks/examples.py --write README.md`` refreshes the outputs of a Markdown file
that is not on the site (the README, the repository's landing page): each
```` ```console ```` block whose first line is ``$ jacob ...`` gets that command's current
output.
"""

from __future__ import annotations

import os
import re
import shlex
import subprocess
import sys
from concurrent.futures import Future, ThreadPoolExecutor
from pathlib import Path
from typing import NamedTuple

FENCE = re.compile(
    r"^(?P<indent>[ \t]*)```jacob-run(?P<info>[^\n]*)\n(?P<command>.*?)\n(?P=indent)```[ \t]*$",
    re.M | re.S,
)
COLUMNS = "150"
TIMEOUT_SECONDS = 600


class Example(NamedTuple):
    """A command line to run and the exit code the page says it has."""

    command: str
    exit_code: int


class Outcome(NamedTuple):
    """What the command printed (stdout then stderr, as a terminal shows them) and returned."""

    text: str
    exit_code: int


def examples(markdown: str) -> list[Example]:
    """The examples of one page, in order."""
    return [_example(match) for match in FENCE.finditer(markdown)]


def _example(match: re.Match[str]) -> Example:
    command = " ".join(line.strip().rstrip("\\").strip() for line in match["command"].splitlines())
    info = dict(item.split("=", 1) for item in match["info"].split() if "=" in item)
    if not command.startswith("jacob "):
        raise ValueError(f"a jacob-run example must start with 'jacob ': {command!r}")
    return Example(command, int(info.get("exit", "0")))


def _environment() -> dict[str, str]:
    environment = {
        key: value
        for key, value in os.environ.items()
        if not key.startswith("JACOB_") and key not in ("FORCE_COLOR", "CLICOLOR_FORCE")
    }
    environment.update(NO_COLOR="1", COLUMNS=COLUMNS, LINES="50", TERM="dumb")
    return environment


def run(example: Example, root: Path) -> Outcome:
    """Run one example from ``root`` (the repository) and capture what it prints."""
    arguments = [sys.executable, "-m", "jacobcli", *shlex.split(example.command)[1:]]
    done = subprocess.run(
        arguments,
        cwd=root,
        env=_environment(),
        stdin=subprocess.DEVNULL,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
        timeout=TIMEOUT_SECONDS,
        check=False,
    )
    text = "\n".join(line.rstrip() for line in done.stdout.splitlines()).strip("\n")
    return Outcome(text, done.returncode)


_CONSOLE = re.compile(r"^```console\n\$ (?P<command>jacob [^\n]*)\n.*?^```$", re.M | re.S)


def refresh(markdown: str, root: Path) -> str:
    """``markdown`` with every ``$ jacob ...`` console block holding the command's output now."""

    def replace(match: re.Match[str]) -> str:
        outcome = run(Example(match["command"], 0), root)
        status = "" if outcome.exit_code == 0 else f"\n(exit status {outcome.exit_code})"
        return f"```console\n$ {match['command']}\n{outcome.text}{status}\n```"

    return _CONSOLE.sub(replace, markdown)


class Runner:
    """Starts every example of the site at once (two processes at a time), hands out results."""

    def __init__(self, root: Path) -> None:
        self._root = root
        self._pool = ThreadPoolExecutor(max_workers=2)
        self._futures: dict[Example, Future[Outcome]] = {}

    def start(self, markdown: str) -> None:
        """Queue the examples of one page."""
        for example in examples(markdown):
            if example not in self._futures:
                self._futures[example] = self._pool.submit(run, example, self._root)

    def render(self, markdown: str, page: str) -> str:
        """The page with each example replaced by its command line and output."""

        def replace(match: re.Match[str]) -> str:
            example = _example(match)
            self.start(match.group(0))
            outcome = self._futures[example].result()
            if outcome.exit_code != example.exit_code:
                raise RuntimeError(
                    f"{page}: `{example.command}` exited {outcome.exit_code}, "
                    f"the page says {example.exit_code}:\n{outcome.text}"
                )
            indent = match["indent"]
            status = "" if example.exit_code == 0 else f"\n(exit status {example.exit_code})"
            body = f"$ {example.command}\n{outcome.text}{status}".replace("```", "` ` `")
            block = f"```console\n{body}\n```"
            return "\n".join(indent + line if line else line for line in block.splitlines())

        return FENCE.sub(replace, markdown)

    def close(self) -> None:
        """Stop the worker threads (running commands finish first)."""
        self._pool.shutdown(wait=True, cancel_futures=True)


def main(argv: list[str]) -> int:
    """``--write FILE``: refresh the console blocks of FILE in place (see the module doc)."""
    if len(argv) != 2 or argv[0] != "--write":
        sys.stderr.write("usage: python docs/hooks/examples.py --write FILE.md\n")
        return 2
    path = Path(argv[1])
    root = Path(__file__).resolve().parents[2]
    path.write_text(refresh(path.read_text(encoding="utf-8"), root), encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
