"""Rendering ``jacob diff``: rich tables, JSON, and concise/GitHub lines via check findings."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING, Any, TextIO

from rich.console import Console
from rich.table import Table

from jacobcli.commands.diff import DiffResult, FrameChange, GateViolation
from jacobcli.output.jsonable import to_jsonable
from jacobcli.output.tables import number
from jacobcli.output.text import plain, safe

if TYPE_CHECKING:
    from jacobcli.checks.model import Finding

UNITS = {"position": "m", "rotation": "rad", "jacobian": ""}


def _value(value: Any) -> str:
    if isinstance(value, float):
        return number(value)
    if isinstance(value, tuple) and hasattr(value, "_fields"):  # a record such as a mimic
        return (
            "("
            + ", ".join(f"{k}={_value(v)}" for k, v in zip(value._fields, value, strict=True))
            + ")"
        )
    if isinstance(value, tuple):
        return "(" + ", ".join(_value(v) for v in value) + ")"
    return str(value)


def diff_json(result: DiffResult, violations: Sequence[GateViolation]) -> dict[str, Any]:
    """The ``result`` block of the JSON envelope for ``jacob diff``."""
    s = result.structure
    return to_jsonable(
        {
            "old": result.old_label,
            "new": result.new_label,
            "identical": result.identical,
            "structure": {
                "added_joints": s.added_joints,
                "removed_joints": s.removed_joints,
                "renamed_joints": [{"old": r.old, "new": r.new} for r in s.renamed_joints],
                "added_links": s.added_links,
                "removed_links": s.removed_links,
                "renamed_links": [{"old": r.old, "new": r.new} for r in s.renamed_links],
                "changes": [
                    {
                        "element": c.element,
                        "name": c.name,
                        "field": c.field,
                        "old": c.old,
                        "new": c.new,
                        "line": c.line,
                    }
                    for c in s.changes
                ],
            },
            "configurations": result.samples,
            "columns": result.labels,
            "frames": result.frames,
            "frames_only_old": result.frames_only_old,
            "frames_only_new": result.frames_only_new,
            "gate_violations": violations,
        }
    )


def _structure_lines(
    result: DiffResult, esc: Callable[[object], str] = safe
) -> list[tuple[str, int | None]]:
    """(text, line in the new file) per structural change; ``esc`` escapes names."""
    s = result.structure
    lines: list[tuple[str, int | None]] = [(f"joint added: {esc(n)}", None) for n in s.added_joints]
    lines += [(f"joint removed: {esc(n)}", None) for n in s.removed_joints]
    lines += [
        (f"joint removed + added: likely renamed {esc(r.old)} -> {esc(r.new)}", r.line)
        for r in s.renamed_joints
    ]
    lines += [(f"link added: {esc(n)}", None) for n in s.added_links]
    lines += [(f"link removed: {esc(n)}", None) for n in s.removed_links]
    lines += [
        (f"link removed + added: likely renamed {esc(r.old)} -> {esc(r.new)}", r.line)
        for r in s.renamed_links
    ]
    lines += [
        (
            f"{c.element} {esc(c.name)}: {c.field} {esc(_value(c.old))} -> {esc(_value(c.new))}",
            c.line,
        )
        for c in s.changes
    ]
    return lines


def _frames_table(frames: Sequence[FrameChange], reference: str) -> Table:
    table = Table(title=f"Frames that moved (Jacobian in {reference})", header_style="bold")
    for column in (
        "frame",
        "max Δposition (m)",
        "max Δrotation (rad)",
        "max ΔJ",
        "max Δσ",
        "manipulability min old -> new",
        "worst at",
    ):
        table.add_column(column, justify="left" if column in ("frame", "worst at") else "right")
    for f in frames:
        name = (
            safe(f.frame) if f.frame == f.old_frame else f"{safe(f.old_frame)} -> {safe(f.frame)}"
        )
        table.add_row(
            name,
            number(f.max_position, 4),
            number(f.max_rotation, 4),
            number(f.max_jacobian, 4),
            number(f.max_singular_value, 4),
            f"{number(f.manipulability_old[0], 4)} -> {number(f.manipulability_new[0], 4)}",
            safe(f.worst),
        )
    return table


def headline(result: DiffResult) -> str:
    """One sentence: the largest move, e.g. for a CI log."""
    if result.identical:
        return "no kinematic or structural change"
    moved = result.largest("max_position")
    turned = result.largest("max_rotation")
    parts = []
    if moved is not None and moved.changed:
        parts.append(
            f"moves {moved.frame} by {number(moved.max_position * 100, 3)} cm at {moved.worst}"
        )
    if turned is not None and turned.max_rotation > 1e-12:
        parts.append(f"turns {turned.frame} by {number(turned.max_rotation, 3)} rad")
    if not parts:
        return "structural changes only: no frame moved"
    return "this change " + " and ".join(parts)


def render_diff(console: Console, result: DiffResult, violations: Sequence[GateViolation]) -> None:
    """Print the structural changes, the frames that moved and the gate verdicts."""
    console.print(f"[bold]diff[/bold] {safe(result.old_label)} -> {safe(result.new_label)}")
    lines = _structure_lines(result)
    console.print("[bold]Structure[/bold]: " + ("no change" if not lines else ""))
    for line, _ in lines:
        console.print(f"  - {line}")
    for name in result.frames_only_old:
        console.print(f"  - frame only in old: {safe(name)}")
    for name in result.frames_only_new:
        console.print(f"  - frame only in new: {safe(name)}")
    moved = sorted((f for f in result.frames if f.changed), key=lambda f: -f.max_position)
    console.print(
        f"[bold]Kinematics[/bold] at {result.samples} configurations (neutral + seed "
        f"{result.seed}): {len(moved)} of {len(result.frames)} shared frames changed"
    )
    if moved:
        console.print(_frames_table(moved, result.reference.value))
    console.print(safe(headline(result)))
    for v in violations:
        console.print(f"[red]FAIL[/red] {safe(violation_text(v))}")


def violation_text(v: GateViolation) -> str:
    """``frame tcp: position change 0.042 m exceeds 0.01 m (at random[3])``."""
    unit = UNITS[v.quantity]
    suffix = f" {unit}" if unit else ""
    return (
        f"frame {v.frame}: {v.quantity} change {number(v.value, 4)}{suffix} exceeds "
        f"{number(v.limit, 4)}{suffix} (at {v.configuration})"
    )


def diff_findings(result: DiffResult, violations: Sequence[GateViolation]) -> list[Finding]:
    """The diff as check findings: structure as info, gate violations as errors (new file)."""
    from jacobcli.checks.model import Finding, Location, Severity

    findings = [
        Finding(
            "D001", "description-changed", Severity.INFO, text, Location(result.new_label, line)
        )
        for text, line in _structure_lines(result, plain)
    ]
    findings += [
        Finding(
            "D101",
            "kinematic-change",
            Severity.ERROR,
            violation_text(v),
            Location(result.new_label, element="frame", name=v.frame),
        )
        for v in violations
    ]
    return findings


def write_findings(
    stream: TextIO, fmt: str, result: DiffResult, violations: Sequence[GateViolation]
) -> None:
    """``concise`` (``path: D101 [error] message``) or ``github`` (workflow annotations)."""
    if fmt == "github":
        from jacobcli.output.report_github import annotation as line_of
    else:
        from jacobcli.output.report_concise import finding_line as line_of
    for finding in diff_findings(result, violations):
        stream.write(line_of(finding) + "\n")
    stream.write(" ".join(headline(result).split()) + "\n")
