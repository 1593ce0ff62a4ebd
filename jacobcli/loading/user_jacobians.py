"""Reading and writing Jacobians computed by other tools (``jacob compare``).

Three file forms hold one or many samples, each a configuration and an R x N Jacobian (R = 6:
rows ``[vx, vy, vz, wx, wy, wz]`` unless the file says ``rows: wv``; R = 3: linear rows only):

- JSON (``.json``): ``{"frame", "reference", "rows", "samples": [{"q", "jacobian", "joints",
  "label"}]}``; ``q`` is a ``{joint: value}`` object or a raw list of length nq; ``jacobian`` a
  list of rows (or jacob's own ``{"rows", "cols", "data"}`` matrix, whose ``rows`` labels say
  which twin component each row is: ``vx`` ... ``wz``, any order or subset). ``rows`` at the
  top may be such a list of labels too. A bare list of samples or a single sample object is
  accepted too.
- CSV (``.csv``): one line per record, the first field names it: ``frame,NAME``,
  ``reference,NAME``, ``rows,vw|wv`` (file header, optional), then per sample ``q,v1,...,vnq``
  (starts the sample; ``name=value`` fields are accepted instead of numbers), optional
  ``joints,name1,...`` and ``label,TEXT``, and one ``J,...`` line per Jacobian row. Blank lines and
  ``#`` comments are ignored.
- NumPy (``.npz``): arrays ``q`` (S x nq) and ``jacobian`` (S x R x N), optional ``joints`` (N
  strings), ``frame``, ``reference``, ``rows`` (0-d strings). ``.npy``: one array, R x N or
  S x R x N, Jacobians only (the configurations then come from ``--q``/``--q-file``/...).
"""

from __future__ import annotations

import csv
import io
import json
import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any, NamedTuple

import numpy as np

from jacobcli.errors import InputError, UsageError
from jacobcli.kinematics.reference import ROW_LABELS
from jacobcli.loading.arrays import NUMERIC_KINDS, load_npy, load_npz, numeric
from jacobcli.loading.source import read_capped
from jacobcli.numerics.number_text import parse_decimal

if TYPE_CHECKING:
    from jacobcli.output.files import Written

FORMATS = ("json", "csv", "npz", "npy")
ROW_ORDERS = ("vw", "wv")
MAX_FILE_BYTES = 64 * 1024 * 1024


class UserSample(NamedTuple):
    """One user Jacobian: its configuration as given, the matrix, and the claimed column names.

    Exactly one of ``q_vector`` (raw Pinocchio layout, length nq) and ``q_joints`` (joint name to
    value in rad or m) is set, or neither when the file carries no configuration (``.npy``).
    """

    label: str
    jacobian: np.ndarray
    q_vector: tuple[float, ...] | None = None
    q_joints: Mapping[str, float] | None = None
    joints: tuple[str, ...] | None = None
    rows: tuple[str, ...] | None = None
    """The matrix's own row labels (``vx`` ... ``wz``, one per row), when the file gives them."""


class UserJacobianSet(NamedTuple):
    """The samples of a file and what the file declares (frame, reference, row order)."""

    path: str | None
    samples: tuple[UserSample, ...]
    frame: str | None = None
    reference: str | None = None
    rows: str | None = None


def file_format(path: Path) -> str:
    """The format named by the file's extension (json, csv, npz or npy)."""
    suffix = path.suffix.lower().lstrip(".")
    if suffix not in FORMATS:
        raise UsageError(
            f"cannot tell the format of '{path}': use a .json, .csv, .npz or .npy file",
            file=str(path),
        )
    return suffix


def _only_numbers(value: Any) -> bool:
    """Whether ``value`` is an array or nested lists of numbers (``true``, ``"1"`` are not)."""
    if isinstance(value, np.ndarray):
        return value.dtype.kind in NUMERIC_KINDS
    if isinstance(value, list | tuple):
        return all(_only_numbers(item) for item in value)
    return isinstance(value, int | float) and not isinstance(value, bool)


def _matrix(value: Any, where: str, file: str) -> np.ndarray:
    if not _only_numbers(value):
        raise InputError(
            f"{where}: the Jacobian is not a matrix of numbers (it holds booleans, strings "
            "or null)",
            file=file,
        )
    try:
        array = np.asarray(value, dtype=float)
    except (TypeError, ValueError) as error:
        raise InputError(f"{where}: the Jacobian is not a matrix of numbers", file=file) from error
    if array.ndim == 1 and array.size:
        array = array.reshape(1, -1)
    if array.ndim != 2 or array.size == 0:
        raise InputError(f"{where}: the Jacobian must be a non-empty matrix", file=file)
    if not np.all(np.isfinite(array)):
        raise InputError(f"{where}: the Jacobian contains NaN or infinite values", file=file)
    return array


def _number(value: Any, where: str, file: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise InputError(f"{where}: '{value}' is not a finite number", file=file)
    return float(value)


def _rows(value: Any, file: str) -> str | None:
    if value is None:
        return None
    text = str(value).strip().lower().replace("[", "").replace("]", "").replace(",", "")
    text = text.replace(" ", "").replace("linear-angular", "vw").replace("angular-linear", "wv")
    if text not in ROW_ORDERS:
        raise InputError(f"rows must be 'vw' or 'wv', got '{value}'", file=file)
    return text


def _row_labels(value: Any, where: str, file: str) -> tuple[str, ...] | None:
    """Row labels such as ``["wx", "wy", "wz", "vx", "vy", "vz"]`` (None when not given)."""
    if value is None:
        return None
    if not isinstance(value, Sequence) or isinstance(value, str):
        raise InputError(f"{where}: 'rows' must be a list of row labels", file=file)
    labels = tuple(str(v).strip().lower() for v in value)
    unknown = [label for label in labels if label not in ROW_LABELS]
    if unknown or not labels:
        raise InputError(
            f"{where}: row labels must be among {', '.join(ROW_LABELS)}, got "
            f"{', '.join(repr(v) for v in (unknown or ['nothing']))}",
            file=file,
        )
    if len(set(labels)) != len(labels):
        raise InputError(f"{where}: a row label is listed twice", file=file)
    return labels


def _names(value: Any, where: str, file: str) -> tuple[str, ...] | None:
    if value is None:
        return None
    if not isinstance(value, Sequence) or isinstance(value, str):
        raise InputError(f"{where}: 'joints' must be a list of names", file=file)
    return tuple(str(v) for v in value)


def _json_sample(
    item: Any, index: int, file: str, rows: tuple[str, ...] | None = None
) -> UserSample:
    where = f"sample {index}"
    if not isinstance(item, Mapping) or "jacobian" not in item:
        raise InputError(f"{where}: expected an object with 'q' and 'jacobian'", file=file)
    raw = item["jacobian"]
    joints = _names(item.get("joints"), where, file)
    if isinstance(raw, Mapping):  # jacob's own labelled matrix
        joints = joints or _names(raw.get("cols"), where, file)
        rows = _row_labels(raw.get("rows"), where, file) or rows
        raw = raw.get("data")
    q = item.get("q")
    q_vector = q_joints = None
    if isinstance(q, Mapping):
        q_joints = {str(k): _number(v, f"{where} q[{k}]", file) for k, v in q.items()}
    elif isinstance(q, Sequence) and not isinstance(q, str):
        q_vector = tuple(_number(v, f"{where} q", file) for v in q)
    elif q is not None:
        raise InputError(f"{where}: 'q' must be an object or a list", file=file)
    matrix = _matrix(raw, where, file)
    if rows is not None and len(rows) != matrix.shape[0]:
        raise InputError(
            f"{where}: {len(rows)} row labels for a matrix of {matrix.shape[0]} rows", file=file
        )
    return UserSample(
        label=str(item.get("label", f"sample[{index}]")),
        jacobian=matrix,
        q_vector=q_vector,
        q_joints=q_joints,
        joints=joints,
        rows=rows,
    )


def _read_json(text: str, file: str) -> UserJacobianSet:
    try:
        content = json.loads(text)
    except ValueError as error:
        raise InputError(f"not valid JSON: {error}", file=file) from error
    except RecursionError as error:
        raise InputError("JSON nested too deeply", file=file) from error
    header: Mapping[str, Any] = {}
    if isinstance(content, Mapping) and "samples" in content:
        header, items = content, content["samples"]
    elif isinstance(content, Mapping):
        header, items = content, [content]
    else:
        items = content
    if not isinstance(items, list) or not items:
        raise InputError("no samples: expected a non-empty 'samples' list", file=file)
    rows = header.get("rows")
    labels = None
    if isinstance(rows, Sequence) and not isinstance(rows, str):
        labels, rows = _row_labels(rows, "'rows'", file), None
    return UserJacobianSet(
        path=file,
        samples=tuple(_json_sample(item, i, file, labels) for i, item in enumerate(items)),
        frame=str(header["frame"]) if header.get("frame") is not None else None,
        reference=str(header["reference"]) if header.get("reference") is not None else None,
        rows=_rows(rows, file),
    )


def _csv_q(fields: list[str], line: int, file: str) -> tuple[Any, Any]:
    if fields and all("=" in f for f in fields):
        values = {}
        for f in fields:
            name, _, value = f.partition("=")
            values[name.strip()] = _csv_float(value, line, file)
        return None, values
    return tuple(_csv_float(f, line, file) for f in fields), None


def _csv_float(text: str, line: int, file: str) -> float:
    try:
        return parse_decimal(text)
    except ValueError as error:
        raise InputError(str(error), file=file, line=line) from error


def _read_csv(text: str, file: str) -> UserJacobianSet:
    header: dict[str, str] = {}
    samples: list[dict[str, Any]] = []
    try:
        records = list(csv.reader(io.StringIO(text)))
    except csv.Error as error:
        raise InputError(f"not valid CSV: {error}", file=file) from error
    for number, record in enumerate(records, start=1):
        fields = [f.strip() for f in record]
        if not fields or not any(fields) or fields[0].startswith("#"):
            continue
        key, values = fields[0].lower(), [f for f in fields[1:] if f != ""]
        if key in ("frame", "reference", "rows") and not samples:
            header[key] = values[0] if values else ""
        elif key == "q":
            q_vector, q_joints = _csv_q(values, number, file)
            samples.append({"q_vector": q_vector, "q_joints": q_joints, "rows": [], "line": number})
        elif not samples:
            raise InputError(f"'{fields[0]}' before the first 'q' line", file=file, line=number)
        elif key == "joints":
            samples[-1]["joints"] = tuple(values)
        elif key == "label":
            samples[-1]["label"] = ",".join(values)
        elif key == "j":
            samples[-1]["rows"].append([_csv_float(v, number, file) for v in values])
        else:
            raise InputError(
                f"unknown record '{fields[0]}' (frame, reference, rows, q, joints, label, J)",
                file=file,
                line=number,
            )
    if not samples:
        raise InputError("no samples: expected 'q,...' lines followed by 'J,...' rows", file=file)
    built = []
    for i, s in enumerate(samples):
        if len({len(r) for r in s["rows"]}) > 1:
            raise InputError("Jacobian rows differ in length", file=file, line=s["line"])
        built.append(
            UserSample(
                label=s.get("label", f"sample[{i}]"),
                jacobian=_matrix(s["rows"], f"sample {i}", file),
                q_vector=s["q_vector"],
                q_joints=s["q_joints"],
                joints=s.get("joints"),
            )
        )
    return UserJacobianSet(
        path=file,
        samples=tuple(built),
        frame=header.get("frame") or None,
        reference=header.get("reference") or None,
        rows=_rows(header.get("rows") or None, file),
    )


def _scalar_text(archive: Mapping[str, np.ndarray], key: str) -> str | None:
    if key not in archive:
        return None
    value = np.asarray(archive[key])
    if value.dtype.kind not in "US" or value.size != 1:
        raise ValueError(f"'{key}' must be one string, got a {value.shape} {value.dtype} array")
    return str(value.reshape(-1)[0])


def _read_npz(path: Path, file: str) -> UserJacobianSet:
    try:
        archive = load_npz(path, MAX_FILE_BYTES)
        if "jacobian" not in archive:
            raise InputError("the .npz needs an array named 'jacobian' (S x R x N)", file=file)
        jac = numeric(archive["jacobian"], "jacobian")
        q = numeric(archive["q"], "q") if "q" in archive else None
        names = archive.get("joints")
        joints = tuple(str(j) for j in names.reshape(-1)) if names is not None else None
        frame = _scalar_text(archive, "frame")
        reference = _scalar_text(archive, "reference")
        rows = _rows(_scalar_text(archive, "rows"), file)
    except (ValueError, OSError) as error:
        raise InputError(f"cannot read .npz: {error}", file=file) from error
    stack = jac[None] if jac.ndim == 2 else jac
    if stack.ndim != 3:
        raise InputError(f"'jacobian' must be S x R x N, got shape {jac.shape}", file=file)
    qs = None if q is None else np.atleast_2d(q)
    if qs is not None and qs.shape[0] != stack.shape[0]:
        raise InputError(
            f"'q' has {qs.shape[0]} rows but 'jacobian' {stack.shape[0]} samples", file=file
        )
    samples = tuple(
        UserSample(
            label=f"sample[{i}]",
            jacobian=_matrix(stack[i], f"sample {i}", file),
            q_vector=tuple(float(v) for v in qs[i]) if qs is not None else None,
            joints=joints,
        )
        for i in range(stack.shape[0])
    )
    return UserJacobianSet(file, samples, frame=frame, reference=reference, rows=rows)


def _read_npy(path: Path, file: str) -> UserJacobianSet:
    try:
        array = numeric(load_npy(read_capped(path, MAX_FILE_BYTES, "the file")), "the array")
    except (ValueError, OSError) as error:
        raise InputError(f"cannot read .npy: {error}", file=file) from error
    stack = array[None] if array.ndim == 2 else array
    if stack.ndim != 3:
        raise InputError(f"the .npy must be R x N or S x R x N, got {array.shape}", file=file)
    samples = tuple(
        UserSample(label=f"sample[{i}]", jacobian=_matrix(m, f"sample {i}", file))
        for i, m in enumerate(stack)
    )
    return UserJacobianSet(file, samples)


def load_user_jacobians(path: str | Path) -> UserJacobianSet:
    """Read a JSON, CSV, .npz or .npy file of user Jacobians (format from the extension)."""
    path = Path(path)
    file = str(path)
    kind = file_format(path)
    if not path.is_file():
        raise InputError("no such file", file=file)
    if path.stat().st_size > MAX_FILE_BYTES:
        raise InputError(f"file larger than {MAX_FILE_BYTES} bytes", file=file)
    if kind == "npz":
        return _read_npz(path, file)
    if kind == "npy":
        return _read_npy(path, file)
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as error:
        raise InputError(f"cannot read: {error}", file=file) from error
    return _read_json(text, file) if kind == "json" else _read_csv(text, file)


def _json_text(jacobians: UserJacobianSet) -> str:
    """One header line per key, one line per sample and per Jacobian row (readable, diffable)."""
    header = {
        "frame": jacobians.frame,
        "reference": jacobians.reference,
        "rows": jacobians.rows or "vw",
    }
    lines = ["{"] + [f"  {json.dumps(k)}: {json.dumps(v)}," for k, v in header.items()]
    lines.append('  "samples": [')
    for i, s in enumerate(jacobians.samples):
        q = dict(s.q_joints) if s.q_joints is not None else list(s.q_vector or ())
        rows = ",\n".join(f"      {json.dumps(row)}" for row in s.jacobian.tolist())
        lines.append(
            f"    {{{json.dumps('label')}: {json.dumps(s.label)},\n"
            f'     "q": {json.dumps(q)},\n'
            f'     "joints": {json.dumps(list(s.joints) if s.joints is not None else None)},\n'
            f'     "jacobian": [\n{rows}\n     ]}}'
            + ("," if i < len(jacobians.samples) - 1 else "")
        )
    lines += ["  ]", "}"]
    return "\n".join(lines) + "\n"


def _csv_text(jacobians: UserJacobianSet) -> str:
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    for key in ("frame", "reference", "rows"):
        value = getattr(jacobians, key) or ("vw" if key == "rows" else None)
        if value is not None:
            writer.writerow([key, value])
    for s in jacobians.samples:
        if s.q_joints is not None:
            writer.writerow(["q", *(f"{k}={v!r}" for k, v in s.q_joints.items())])
        else:
            writer.writerow(["q", *(repr(float(v)) for v in s.q_vector or ())])
        writer.writerow(["label", s.label])
        if s.joints is not None:
            writer.writerow(["joints", *s.joints])
        for row in s.jacobian:
            writer.writerow(["J", *(repr(float(v)) for v in row)])
        writer.writerow([])
    return out.getvalue()


def write_user_jacobians(
    path: str | Path, jacobians: UserJacobianSet, inputs: Sequence[str | Path] = ()
) -> Written:
    """Write ``jacobians`` in the format named by ``path``'s extension (see the module doc).

    ``.npz`` and ``.npy`` store q in Pinocchio's raw layout, so samples must carry ``q_vector``
    there (``.npy`` stores the Jacobians only). The file is written atomically, never over one
    of ``inputs`` (:func:`jacobcli.output.files.write_file`).
    """
    from jacobcli.output.files import write_file

    kind = file_format(Path(path))
    if kind == "json":
        return write_file(path, _json_text(jacobians), inputs, what="the export")
    if kind == "csv":
        return write_file(path, _csv_text(jacobians), inputs, what="the export")
    if kind == "npy":
        stacked = np.stack([s.jacobian for s in jacobians.samples])
        return write_file(
            path,
            lambda stream: np.save(stream, stacked, allow_pickle=False),
            inputs,
            what="the export",
        )
    arrays: dict[str, Any] = {
        "q": np.array([s.q_vector for s in jacobians.samples], dtype=float),
        "jacobian": np.stack([s.jacobian for s in jacobians.samples]),
        "rows": np.array(jacobians.rows or "vw"),
    }
    joints = jacobians.samples[0].joints if jacobians.samples else None
    if joints is not None:
        arrays["joints"] = np.array(joints)
    for key in ("frame", "reference"):
        if getattr(jacobians, key) is not None:
            arrays[key] = np.array(getattr(jacobians, key))
    return write_file(path, lambda stream: np.savez(stream, **arrays), inputs, what="the export")
