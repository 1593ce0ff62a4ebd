"""Fake rules for the ``jacob check`` CLI tests, installed in place of the real registry."""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from typing import Any

import pytest

from jacobcli.checks import registry
from jacobcli.checks.model import CheckContext, Finding, Location, Severity, Stage

NASTY = 'bad\x1b[31m name: 50%, "q" <&>\nsecond line'


def install_fake_rules(monkeypatch: pytest.MonkeyPatch) -> None:
    """Replace the registry with four deterministic fake rules (J009 included)."""
    monkeypatch.setattr(registry, "_RULES", {})
    monkeypatch.setattr(registry, "RULE_MODULES", ())
    for name in [n for n in __import__("os").environ if n.startswith("JACOB_")]:
        monkeypatch.delenv(name)

    @registry.rule("J009", "internal-error", severity=Severity.ERROR, stage=Stage.INPUT)
    def internal(context: CheckContext, options: Mapping[str, Any]) -> Iterator[Finding]:
        """jacob itself failed."""
        return iter(())

    @registry.rule("J001", "fake-load-error", severity=Severity.ERROR, stage=Stage.INPUT)
    def load(context: CheckContext, options: Mapping[str, Any]) -> Iterator[Finding]:
        """The file did not load.

        Reports ``context.load_error``.
        """
        error = context.load_error
        if error is not None:
            rule = registry.get_rule("J001")
            assert rule is not None
            yield rule.finding(error.message, Location(error.file or context.file, error.line))

    @registry.rule("J112", "fake-joint-two", severity=Severity.WARNING, stage=Stage.DESCRIPTION)
    def joint_two(context: CheckContext, options: Mapping[str, Any]) -> Iterator[Finding]:
        """A joint is called joint2 (with a hostile message)."""
        rule = registry.get_rule("J112")
        assert rule is not None and context.description is not None
        for joint in context.description.joints:
            if joint.name == "joint2":
                where = Location(context.description.display_name, joint.line, "joint", joint.name)
                yield rule.finding(f"joint2 is {NASTY}", where, axis=list(joint.axis))

    @registry.rule(
        "J201", "fake-frame-check", severity=Severity.ERROR, stage=Stage.MODEL, options={"seed": 0}
    )
    def frame_check(context: CheckContext, options: Mapping[str, Any]) -> Iterator[Finding]:
        """A frame called link2 is an error; every frame reports its seed as data."""
        rule = registry.get_rule("J201")
        assert rule is not None and context.robot is not None
        for frame in context.frames:
            if frame.name == "link2":
                where = Location(context.robot.description.display_name, None, "link", "link2")
                yield rule.finding(
                    "frame link2 is wrong",
                    where,
                    frame="link2",
                    seed=options.get("seed", 0),
                    error=float("nan"),
                )
