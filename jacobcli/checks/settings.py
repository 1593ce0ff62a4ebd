"""``jacob check`` configuration: discovery, validation and precedence.

The configuration is ``[tool.jacob]`` in a ``pyproject.toml`` or the top level of a
``jacob.toml`` (which wins in the same directory), found by walking up from the first checked
file (or the working directory). Keys are kebab-case (``fail-on``); ``fail_on`` is accepted
too. Precedence: command line > environment (``JACOB_*``) > file > defaults.
"""

from __future__ import annotations

import os
import sys
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field, fields, replace
from pathlib import Path
from typing import Any

from jacobcli.checks.model import Severity
from jacobcli.errors import SettingsError

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover - Python 3.10
    import tomli as tomllib

CONFIG_NAMES = ("jacob.toml", "pyproject.toml")
GIB = 1024**3
_SIZE_UNITS = {"": 1, "K": 1024, "M": 1024**2, "G": GIB, "T": 1024**4}
_ROOT_JOINTS = ("fixed", "free-flyer", "planar")
_TOP_KEYS = {
    "robots",
    "select",
    "ignore",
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
}
_ROBOT_KEYS = {"path", "frames", "xacro-args", "packages", "root-joint", "mimic"}


@dataclass(frozen=True)
class RobotEntry:
    """A robot listed in the configuration; ``path`` may be a glob (absolute once loaded)."""

    path: str
    frames: tuple[str, ...] = ()
    xacro_args: Mapping[str, str] = field(default_factory=dict)
    packages: tuple[str, ...] = ()
    """``NAME=DIR`` items, DIR made absolute against the configuration's directory."""
    root_joint: str | None = None
    mimic: bool | None = None

    def matches(self, file: Path) -> bool:
        """True when ``file`` is this entry's path or matches its glob."""
        import fnmatch

        target = str(file.resolve())
        if any(ch in self.path for ch in "*?["):
            return fnmatch.fnmatchcase(target, self.path)
        return target == str(Path(self.path).resolve())


@dataclass(frozen=True)
class Settings:
    """Every setting of a run; None means "not given" until :func:`resolve` fills defaults."""

    select: tuple[str, ...] | None = None
    ignore: tuple[str, ...] | None = None
    severity: Mapping[str, Severity] | None = None
    per_file_ignores: tuple[tuple[str, tuple[str, ...]], ...] | None = None
    fail_on: Severity | None = None
    samples: int | None = None
    seed: int | None = None
    atol: float | None = None
    rtol: float | None = None
    eps: float | None = None
    jobs: int | None = None
    file_timeout: float | None = None
    file_memory: int | None = None
    output_format: str | None = None
    rules: Mapping[str, Mapping[str, Any]] | None = None
    robots: tuple[RobotEntry, ...] = ()
    source: str | None = None
    """The configuration file these settings came from (None: none found)."""

    def rule_settings(self) -> dict[str, Any]:
        """What rules see as ``context.settings`` (only the keys that were set)."""
        values = {
            "samples": self.samples,
            "seed": self.seed,
            "atol": self.atol,
            "rtol": self.rtol,
            "eps": self.eps,
            "rules": dict(self.rules or {}),
        }
        return {key: value for key, value in values.items() if value is not None}

    def used(self) -> dict[str, Any]:
        """The settings as reported in the JSON output."""
        return {
            "config": self.source,
            "select": list(self.select or ()),
            "ignore": list(self.ignore or ()),
            "severity": {k: v.value for k, v in (self.severity or {}).items()},
            "per_file_ignores": {p: list(k) for p, k in self.per_file_ignores or ()},
            "fail_on": (self.fail_on or Severity.ERROR).value,
            "jobs": self.jobs,
            "file_timeout": self.file_timeout,
            "file_memory": self.file_memory,
            **self.rule_settings(),
        }


def find_config(start: Path) -> Path | None:
    """The nearest ``jacob.toml``, or ``pyproject.toml`` with ``[tool.jacob]``, at or above."""
    directory = start if start.is_dir() else start.parent
    for candidate in [directory.resolve(), *directory.resolve().parents]:
        jacob = candidate / "jacob.toml"
        if jacob.is_file():
            return jacob
        pyproject = candidate / "pyproject.toml"
        if (
            pyproject.is_file()
            and "tool.jacob" in _read_text(pyproject)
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


def environment_settings(environ: Mapping[str, str]) -> Settings:
    """Settings from ``JACOB_SELECT``, ``JACOB_IGNORE``, ``JACOB_FAIL_ON``, ``JACOB_SAMPLES``,
    ``JACOB_SEED``, ``JACOB_JOBS``, ``JACOB_FILE_TIMEOUT``, ``JACOB_FILE_MEMORY``,
    ``JACOB_FORMAT``."""

    def get(name: str) -> str | None:
        value = environ.get(f"JACOB_{name}", "").strip()
        return value or None

    where = "environment variable JACOB_"
    values: dict[str, Any] = {}
    for name, key in (("SELECT", "select"), ("IGNORE", "ignore")):
        text = get(name)
        if text is not None:
            values[key] = split_list(text)
    converters: dict[str, tuple[str, Callable[[str], Any]]] = {
        "FAIL_ON": ("fail_on", parse_severity),
        "SAMPLES": ("samples", _non_negative_int),
        "SEED": ("seed", _int),
        "JOBS": ("jobs", _positive_int),
        "FILE_TIMEOUT": ("file_timeout", _seconds),
        "FILE_MEMORY": ("file_memory", parse_size),
        "FORMAT": ("output_format", str),
    }
    for name, (key, convert) in converters.items():
        text = get(name)
        if text is not None:
            try:
                values[key] = convert(text)
            except ValueError as error:
                raise SettingsError(f"{where}{name}: {error}") from None
    return Settings(**values)


def resolve(*layers: Settings) -> Settings:
    """Merge settings, earlier layers winning (command line, environment, file)."""
    merged: dict[str, Any] = {}
    for spec in fields(Settings):
        for layer in layers:
            value = getattr(layer, spec.name)
            if value is not None and value != ():
                merged[spec.name] = value
                break
    return replace(Settings(), **merged)


def split_list(text: str | Sequence[str]) -> tuple[str, ...]:
    """``"J1,J201 J3"`` or ``["J1,J2", "J3"]`` -> ``("J1", "J201", "J3")``."""
    items = [text] if isinstance(text, str) else list(text)
    return tuple(part for item in items for part in item.replace(",", " ").split())


def parse_severity(text: str) -> Severity:
    """``error``, ``warning`` or ``info``."""
    try:
        return Severity(str(text).strip().lower())
    except ValueError:
        raise ValueError(f"expected error, warning or info, got '{text}'") from None


def parse_size(text: str | int) -> int:
    """Bytes from ``4294967296``, ``4G``, ``4GiB``, ``512M``, ``512MB``."""
    if isinstance(text, int) and not isinstance(text, bool):
        value = text
    else:
        raw = str(text).strip().upper().removesuffix("IB").removesuffix("B")
        unit = raw[-1:] if raw[-1:] in _SIZE_UNITS and raw[-1:] else ""
        number = raw[: len(raw) - len(unit)].strip()
        try:
            value = int(float(number) * _SIZE_UNITS[unit])
        except ValueError:
            raise ValueError(f"expected a size like 4G or 512M, got '{text}'") from None
    if value <= 0:
        raise ValueError(f"a size must be positive, got '{text}'")
    return value


def _int(text: Any) -> int:
    if isinstance(text, bool):
        raise ValueError(f"expected an integer, got {text!r}")
    try:
        return int(text)
    except (TypeError, ValueError):
        raise ValueError(f"expected an integer, got {text!r}") from None


def _non_negative_int(text: Any) -> int:
    value = _int(text)
    if value < 0:
        raise ValueError(f"must be 0 or more, got {value}")
    return value


def _positive_int(text: Any) -> int:
    value = _int(text)
    if value < 1:
        raise ValueError(f"must be 1 or more, got {value}")
    return value


def _seconds(text: Any) -> float:
    try:
        value = float(text)
    except (TypeError, ValueError):
        raise ValueError(f"expected seconds, got {text!r}") from None
    if not value > 0:
        raise ValueError(f"must be positive, got {text!r}")
    return value


def _tolerance(value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float) or not value >= 0:
        raise ValueError(f"expected a non-negative number, got {value!r}")
    return float(value)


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
        "select": ("select", _string_list),
        "ignore": ("ignore", _string_list),
        "severity": ("severity", _severity_table),
        "per-file-ignores": ("per_file_ignores", _per_file_ignores),
        "fail-on": ("fail_on", parse_severity),
        "samples": ("samples", _non_negative_int),
        "seed": ("seed", _int),
        "atol": ("atol", _tolerance),
        "rtol": ("rtol", _tolerance),
        "eps": ("eps", _tolerance),
        "jobs": ("jobs", _positive_int),
        "file-timeout": ("file_timeout", _seconds),
        "file-memory": ("file_memory", parse_size),
        "output-format": ("output_format", _string),
        "rules": ("rules", _rule_tables),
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


def _string(value: Any) -> str:
    if not isinstance(value, str):
        raise ValueError(f"expected a string, got {value!r}")
    return value


def _string_list(value: Any) -> tuple[str, ...]:
    if isinstance(value, str):
        return split_list(value)
    if not isinstance(value, list) or not all(isinstance(item, str) for item in value):
        raise ValueError(f"expected a list of strings, got {value!r}")
    return split_list(value)


def _severity_table(value: Any) -> dict[str, Severity]:
    if not isinstance(value, Mapping):
        raise ValueError('expected a table like { J112 = "error" }')
    result = {}
    for key, level in value.items():
        try:
            result[str(key)] = parse_severity(_string(level))
        except ValueError as error:
            raise _KeyedError(f".{key}", str(error)) from None
    return result


def _per_file_ignores(value: Any) -> tuple[tuple[str, tuple[str, ...]], ...]:
    if not isinstance(value, Mapping):
        raise ValueError('expected a table like { "legacy/*.urdf" = ["J112"] }')
    pairs = []
    for pattern, keys in value.items():
        try:
            pairs.append((str(pattern), _string_list(keys)))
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
    try:
        path = _string(item["path"])
        frames = _string_list(item.get("frames", []))
        xacro_args = {str(k): str(v) for k, v in _mapping(item.get("xacro-args", {})).items()}
        packages = _packages(item.get("packages", {}), root)
        root_joint = item.get("root-joint")
        if root_joint is not None and root_joint not in _ROOT_JOINTS:
            raise ValueError(f"root-joint must be one of {', '.join(_ROOT_JOINTS)}")
        mimic = item.get("mimic")
        if mimic is not None and not isinstance(mimic, bool):
            raise ValueError("mimic must be true or false")
    except ValueError as error:
        raise _KeyedError(where, str(error)) from None
    absolute = path if os.path.isabs(path) else str(root / path)
    return RobotEntry(absolute, frames, xacro_args, packages, root_joint, mimic)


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


def validate_rule_keys(layer: Settings, rules: Sequence[Any], origin: str) -> Settings:
    """``layer`` with its rule selectors normalised; unknown ones raise :class:`SettingsError`.

    ``origin`` says where the layer came from ("the command line", "the environment"); a file
    layer names its file instead.
    """
    from jacobcli.checks.selection import SelectorError, check_selector

    def fix(keys: Sequence[str] | None, key: str) -> tuple[str, ...] | None:
        if keys is None:
            return None
        try:
            return tuple(check_selector(k, rules) for k in keys)
        except SelectorError as error:
            raise _layer_error(layer, key, str(error), origin) from None

    severity = None
    if layer.severity is not None:
        severity = {(fix([k], "severity") or (k,))[0]: v for k, v in layer.severity.items()}
    per_file = None
    if layer.per_file_ignores is not None:
        per_file = tuple(
            (pattern, fix(keys, "per-file-ignores") or ())
            for pattern, keys in layer.per_file_ignores
        )
    for key in layer.rules or {}:
        fix([key], "rules")
    return replace(
        layer,
        select=fix(layer.select, "select"),
        ignore=fix(layer.ignore, "ignore"),
        severity=severity,
        per_file_ignores=per_file,
    )


def _layer_error(layer: Settings, key: str, message: str, origin: str) -> SettingsError:
    if layer.source is not None:
        prefix = "tool.jacob." if layer.source.endswith("pyproject.toml") else ""
        return SettingsError(f"{prefix}{key}: {message}", file=layer.source)
    return SettingsError(f"{key} ({origin}): {message}")
