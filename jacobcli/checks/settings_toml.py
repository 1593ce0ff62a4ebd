"""Finding and reading the configuration file: ``jacob.toml`` or ``[tool.jacob]``.

Every key is validated; an error is a :class:`~jacobcli.errors.SettingsError` naming the file
and the key path (``tool.jacob.robots[0].root-joint: ...``). Relative paths (robots,
packages, ``exclude`` patterns with a ``/``) are made absolute against the file's directory.
"""

from __future__ import annotations

import os
import sys
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any

from jacobcli import bounds
from jacobcli.checks.model import Severity
from jacobcli.checks.settings_model import RobotEntry, Settings
from jacobcli.checks.settings_values import (
    bounded,
    parse_report_format,
    parse_severity,
    parse_size,
    string,
    string_list,
)
from jacobcli.errors import SettingsError

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover - Python 3.10
    import tomli as tomllib

_ROOT_JOINTS = ("fixed", "free-flyer", "planar")
_TOP_KEYS = {
    "robots",
    "select",
    "ignore",
    "extend-select",
    "extend-ignore",
    "severity",
    "per-file-ignores",
    "fail-on",
    "samples",
    "seed",
    "atol",
    "rtol",
    "eps",
    "jobs",
    "file-timeout",
    "file-memory",
    "output-format",
    "rules",
    "exclude",
}
_ROBOT_KEYS = {"path", "frames", "xacro-args", "packages", "root-joint", "mimic"}


def find_config(start: Path, stop: Callable[[Path], bool] | None = None) -> Path | None:
    """The nearest ``jacob.toml``, or ``pyproject.toml`` with ``[tool.jacob]``, at or above.

    ``stop(directory)`` is asked before each directory is looked in: True ends the walk there
    (``--untrusted`` looks nowhere outside the input's tree).
    """
    directory = start if start.is_dir() else start.parent
    for candidate in [directory.resolve(), *directory.resolve().parents]:
        if stop is not None and stop(candidate):
            return None
        jacob = candidate / "jacob.toml"
        if jacob.is_file():
            return jacob
        pyproject = candidate / "pyproject.toml"
        if (
            pyproject.is_file()
            and "jacob" in _read_text(pyproject)  # [tool.jacob], or tool.jacob / jacob = {..}
            and "jacob" in _parse(pyproject).get("tool", {})
        ):
            return pyproject
    return None


def load_config(path: Path) -> Settings:
    """Read and validate one configuration file."""
    document = _parse(path)
    if path.name == "pyproject.toml":
        table = document.get("tool", {}).get("jacob", {})
        prefix = "tool.jacob."
    else:
        table, prefix = document, ""
    return _from_table(table, path, prefix)


def anchored_patterns(patterns: tuple[str, ...], directory: Path) -> tuple[str, ...]:
    """Exclude patterns with a ``/`` made absolute against ``directory``; names unchanged."""
    return tuple(
        str(directory / pattern) if "/" in pattern and not os.path.isabs(pattern) else pattern
        for pattern in patterns
    )


def _read_text(path: Path) -> str:
    try:
        return path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as error:
        raise SettingsError(f"cannot read the configuration: {error}", file=str(path)) from None


def _parse(path: Path) -> dict[str, Any]:
    try:
        return tomllib.loads(_read_text(path))
    except tomllib.TOMLDecodeError as error:
        raise SettingsError(f"invalid TOML: {error}", file=str(path)) from None
    except RecursionError:
        raise SettingsError(
            "invalid TOML: arrays or tables nested too deeply to read", file=str(path)
        ) from None


def _normalised(table: Mapping[str, Any]) -> dict[str, Any]:
    return {str(key).replace("_", "-"): value for key, value in table.items()}


def _from_table(raw: Any, path: Path, prefix: str) -> Settings:
    if not isinstance(raw, Mapping):
        raise SettingsError(f"{prefix.rstrip('.') or 'the file'} must be a table", file=str(path))
    table = _normalised(raw)
    unknown = sorted(set(table) - _TOP_KEYS)
    if unknown:
        raise SettingsError(
            f"unknown key '{prefix}{unknown[0]}' (known: {', '.join(sorted(_TOP_KEYS))})",
            file=str(path),
        )
    root = path.parent.resolve()
    values: dict[str, Any] = {"source": str(path)}
    converters: dict[str, tuple[str, Any]] = {
        "select": ("select", string_list),
        "ignore": ("ignore", string_list),
        "extend-select": ("extend_select", string_list),
        "extend-ignore": ("extend_ignore", string_list),
        "severity": ("severity", _severity_table),
        "per-file-ignores": ("per_file_ignores", _per_file_ignores),
        "fail-on": ("fail_on", parse_severity),
        "samples": ("samples", bounded(bounds.SAMPLES, text=False)),
        "seed": ("seed", bounded(bounds.SEED, text=False)),
        "atol": ("atol", bounded(bounds.NON_NEGATIVE, text=False)),
        "rtol": ("rtol", bounded(bounds.NON_NEGATIVE, text=False)),
        "eps": ("eps", bounded(bounds.STEP, text=False)),
        "jobs": ("jobs", bounded(bounds.JOBS, text=False)),
        "file-timeout": ("file_timeout", bounded(bounds.SECONDS, text=False)),
        "file-memory": ("file_memory", parse_size),
        "output-format": ("output_format", parse_report_format),
        "rules": ("rules", _rule_tables),
        "exclude": ("exclude", lambda value: anchored_patterns(_patterns(value), root)),
        "robots": ("robots", lambda value: _robots(value, root)),
    }
    for key, value in table.items():
        name, convert = converters[key]
        try:
            values[name] = convert(value)
        except _KeyedError as error:
            raise SettingsError(f"{prefix}{key}{error.key}: {error}", file=str(path)) from None
        except (ValueError, TypeError) as error:
            raise SettingsError(f"{prefix}{key}: {error}", file=str(path)) from None
    return Settings(**values)


class _KeyedError(ValueError):
    """A value error deeper in a table; ``key`` is the path below the top-level key."""

    def __init__(self, key: str, message: str) -> None:
        super().__init__(message)
        self.key = key


def _patterns(value: Any) -> tuple[str, ...]:
    """A list of globs; unlike rule lists, an item is never split at spaces or commas."""
    if not isinstance(value, list) or not all(isinstance(item, str) and item for item in value):
        raise ValueError(f'expected a list of globs like ["legacy/*", "*_old.urdf"], got {value!r}')
    return tuple(item.rstrip("/") or "/" for item in value)


def _severity_table(value: Any) -> dict[str, Severity]:
    if not isinstance(value, Mapping):
        raise ValueError('expected a table like { J112 = "error" }')
    result = {}
    for key, level in value.items():
        try:
            result[str(key)] = parse_severity(string(level))
        except ValueError as error:
            raise _KeyedError(f".{key}", str(error)) from None
    return result


def _per_file_ignores(value: Any) -> tuple[tuple[str, tuple[str, ...]], ...]:
    if not isinstance(value, Mapping):
        raise ValueError('expected a table like { "legacy/*.urdf" = ["J112"] }')
    pairs = []
    for pattern, keys in value.items():
        try:
            pairs.append((str(pattern), string_list(keys)))
        except ValueError as error:
            raise _KeyedError(f'."{pattern}"', str(error)) from None
    return tuple(pairs)


def _rule_tables(value: Any) -> dict[str, dict[str, Any]]:
    if not isinstance(value, Mapping) or not all(isinstance(v, Mapping) for v in value.values()):
        raise ValueError("expected tables of rule options, like [tool.jacob.rules.J201]")
    return {str(key): dict(options) for key, options in value.items()}


def _robots(value: Any, root: Path) -> tuple[RobotEntry, ...]:
    if not isinstance(value, list):
        raise ValueError("expected an array of tables ([[tool.jacob.robots]])")
    return tuple(_robot(item, root, index) for index, item in enumerate(value))


def _robot(raw: Any, root: Path, index: int) -> RobotEntry:
    where = f"[{index}]"
    if not isinstance(raw, Mapping):
        raise _KeyedError(where, "expected a table")
    item = _normalised(raw)
    unknown = sorted(set(item) - _ROBOT_KEYS)
    if unknown:
        raise _KeyedError(
            f"{where}.{unknown[0]}", f"unknown key (known: {', '.join(sorted(_ROBOT_KEYS))})"
        )
    if "path" not in item:
        raise _KeyedError(where, "a robot needs a path")

    def field(key: str, convert: Any, default: Any) -> Any:
        try:
            return convert(item[key]) if key in item else default
        except (ValueError, TypeError) as error:
            raise _KeyedError(f"{where}.{key}", str(error)) from None

    path = field("path", string, None)
    frames = field("frames", string_list, ())
    xacro_args = field("xacro-args", lambda v: {str(k): str(x) for k, x in _mapping(v).items()}, {})
    packages = field("packages", lambda v: _packages(v, root), ())
    root_joint = field("root-joint", _root_joint, None)
    mimic = field("mimic", _true_or_false, None)
    absolute = path if os.path.isabs(path) else str(root / path)
    return RobotEntry(absolute, frames, xacro_args, packages, root_joint, mimic)


def _root_joint(value: Any) -> str:
    if value not in _ROOT_JOINTS:
        raise ValueError(f"expected {', '.join(_ROOT_JOINTS)}, got {value!r}")
    return str(value)


def _true_or_false(value: Any) -> bool:
    if not isinstance(value, bool):
        raise ValueError(f"expected true or false, got {value!r}")
    return value


def _mapping(value: Any) -> Mapping[str, Any]:
    if not isinstance(value, Mapping):
        raise ValueError(f"expected a table, got {value!r}")
    return value


def _packages(value: Any, root: Path) -> tuple[str, ...]:
    items = [f"{k}={v}" for k, v in value.items()] if isinstance(value, Mapping) else value
    if not isinstance(items, list) or not all(isinstance(i, str) and "=" in i for i in items):
        raise ValueError('packages must be a table { name = "dir" } or a list of "NAME=DIR"')
    resolved = []
    for item in items:
        name, _, directory = item.partition("=")
        absolute = directory if os.path.isabs(directory) else str(root / directory)
        resolved.append(f"{name.strip()}={absolute}")
    return tuple(resolved)
