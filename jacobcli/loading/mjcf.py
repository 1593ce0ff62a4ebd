"""MJCF input: a MuJoCo ``<mujoco>`` file built by Pinocchio's MJCF parser.

The document is parsed strictly first (the same caps as URDF; ``<include>`` is refused with
``--untrusted``), then ``pinocchio.buildModelFromMJCF`` builds the model (defaults, angle units,
orientations and geometry-inferred inertias are MuJoCo's, read by Pinocchio). The
:class:`~jacobcli.loading.description.Description` every command and model rule reads is made
from that model, so the two agree by construction: bodies are links (frame names as in the
file), joints keep their names, a body without a joint hangs on a fixed joint
``<body>_fixed``. Effort limits come from a joint's ``actuatorfrcrange``, else from the
``<motor>`` actuators driving it (``|gear| x`` the force or control range). URDF structure
rules do not apply to MJCF (``jacob check`` reports them as not run).
"""

from __future__ import annotations

import re
import warnings
from typing import TYPE_CHECKING, Any

from jacobcli.errors import ModelBuildError, RefusedInputError, UsageError
from jacobcli.loading.description import Description, UrdfJoint, UrdfLink, tree_roots_and_leaves

if TYPE_CHECKING:
    from jacobcli.kinematics.robot import Robot
    from jacobcli.loading.loader import LoadOptions
    from jacobcli.loading.source import SourceBytes

MJCF = "mjcf"
_ROOT_TAG = re.compile(rb"<mujoco[\s>/]")
_NOT_MJCF_OPTIONS = "--override and xacro apply to URDF input only"


def is_mjcf(data: bytes) -> bool:
    """True when the document's root element is ``<mujoco>`` (linear: skips the prolog's
    declaration, comments and processing instructions with ``find``, never a backtracking
    pattern)."""
    position = 0
    while True:
        while position < len(data) and data[position : position + 1].isspace():
            position += 1
        for opening, closing in ((b"<!--", b"-->"), (b"<?", b"?>")):
            if data.startswith(opening, position):
                end = data.find(closing, position + len(opening))
                if end < 0:
                    return False
                position = end + len(closing)
                break
        else:
            return _ROOT_TAG.match(data, position) is not None


def _kind(shortname: str, lower: float, upper: float) -> str:
    import numpy as np

    if shortname == "JointModelFreeFlyer":
        return "floating"
    if shortname.startswith("JointModelSpherical"):
        return "spherical"
    if shortname.startswith("JointModelP"):
        return "prismatic"
    bounded = np.isfinite(lower) and np.isfinite(upper)
    return "revolute" if bounded else "continuous"


def _axis(joint: Any) -> tuple[float, float, float]:
    import numpy as np

    shortname = joint.shortname()
    for suffix, axis in (("X", (1.0, 0.0, 0.0)), ("Y", (0.0, 1.0, 0.0)), ("Z", (0.0, 0.0, 1.0))):
        if shortname.endswith(suffix) and not shortname.endswith("Unaligned"):
            return axis
    try:
        return tuple(float(v) for v in np.asarray(joint.extract().axis).reshape(3))  # type: ignore[return-value]
    except AttributeError:
        return (1.0, 0.0, 0.0)


def _lines(root: Any, tag: str) -> dict[str, int | None]:
    return {str(e.get("name")): e.sourceline for e in root.iter(tag) if e.get("name")}


def _body_masses(model: Any, root: Any) -> dict[str, float | None]:
    """Each body's mass: its ``<inertial>``, or its share of what Pinocchio inferred from geoms."""
    import numpy as np
    import pinocchio as pin

    declared: dict[str, float | None] = {}
    for body in root.iter("body"):
        inertial = body.find("inertial")
        mass = inertial.get("mass") if inertial is not None else None
        has_geom = body.find("geom") is not None
        declared[str(body.get("name", ""))] = (
            float(mass) if mass is not None else (np.nan if has_geom else None)
        )
    bodies_of: dict[int, list[str]] = {}
    for frame in model.frames:
        if frame.type == pin.FrameType.BODY:
            bodies_of.setdefault(int(frame.parentJoint), []).append(str(frame.name))
    masses: dict[str, float | None] = {}
    for joint, bodies in bodies_of.items():
        known = sum(m for b in bodies if (m := declared.get(b)) is not None and np.isfinite(m))
        inferred = [b for b in bodies if (m := declared.get(b)) is not None and not np.isfinite(m)]
        total = float(model.inertias[joint].mass) if joint > 0 else known
        share = max(total - known, 0.0) / len(inferred) if inferred else 0.0
        for body in bodies:
            mass = declared.get(body)
            masses[body] = share if body in inferred else mass
    return masses


def description_from_model(model: Any, root: Any, source: SourceBytes, text: str) -> Description:
    """The description of an MJCF model: its bodies as links, its joints (fixed included)."""
    import numpy as np
    import pinocchio as pin

    frames = list(model.frames)
    body_lines, joint_lines = _lines(root, "body"), _lines(root, "joint")
    masses = _body_masses(model, root)
    links = tuple(
        UrdfLink(name=str(f.name), line=body_lines.get(str(f.name)), mass=masses.get(str(f.name)))
        for f in frames
        if f.type == pin.FrameType.BODY
    )

    def body_before(index: int) -> str:
        while index > 0 and frames[index].type != pin.FrameType.BODY:
            index = int(frames[index].parentFrame)
        return str(frames[index].name) if index > 0 else ""

    children: dict[int, list[int]] = {}
    for index, frame in enumerate(frames):
        if index:
            children.setdefault(int(frame.parentFrame), []).append(index)

    def body_after(index: int) -> str | None:
        """The body a joint frame moves (past the other joints of a multi-joint body)."""
        pending = list(children.get(index, ()))
        while pending:
            following = pending.pop(0)
            if frames[following].type == pin.FrameType.BODY:
                return str(frames[following].name)
            if frames[following].type == pin.FrameType.JOINT:
                pending.extend(children.get(following, ()))
        return None

    joints = []
    for index, frame in enumerate(frames):
        if frame.type not in (pin.FrameType.JOINT, pin.FrameType.FIXED_JOINT):
            continue
        child = body_after(index)
        if child is None:
            continue
        parent = body_before(int(frame.parentFrame))
        if frame.type == pin.FrameType.FIXED_JOINT:
            if not parent:
                continue  # a body welded to the world: a root link
            joints.append(UrdfJoint(str(frame.name), "fixed", parent, child, body_lines.get(child)))
            continue
        j = int(frame.parentJoint)
        jm = model.joints[j]
        lower = float(model.lowerPositionLimit[jm.idx_q])
        upper = float(model.upperPositionLimit[jm.idx_q])
        kind = _kind(jm.shortname(), lower, upper)
        placement = model.jointPlacements[j]
        scalar = jm.nq == 1
        joints.append(
            UrdfJoint(
                name=str(model.names[j]),
                type=kind,
                parent=parent or "world",
                child=child,
                line=joint_lines.get(str(model.names[j]), body_lines.get(child)),
                axis=_axis(jm) if scalar else (1.0, 0.0, 0.0),
                origin_xyz=tuple(float(v) for v in placement.translation),  # type: ignore[arg-type]
                origin_rpy=tuple(float(v) for v in pin.rpy.matrixToRpy(placement.rotation)),  # type: ignore[arg-type]
                lower=lower if scalar and np.isfinite(lower) else None,
                upper=upper if scalar and np.isfinite(upper) else None,
                effort=float(model.effortLimit[jm.idx_v]) if scalar else None,
                velocity=float(model.velocityLimit[jm.idx_v]) if scalar else None,
            )
        )
    roots, leaves = tree_roots_and_leaves(links, tuple(joints))
    return Description(
        display_name=source.display_name,
        sha256=source.sha256,
        urdf_text=text,
        robot_name=str(root.get("model", "")) or str(model.name),
        links=links,
        joints=tuple(joints),
        root_link=roots[0] if roots else "",
        leaf_links=tuple(leaves),
        path=source.path,
        source_format=MJCF,
    )


def _actuated_efforts(model: Any, root: Any) -> None:
    """Effort limits from ``<motor>`` actuators, for joints Pinocchio left unlimited."""
    import numpy as np

    for motor in root.iter("motor"):
        name = motor.get("joint")
        if not name or not model.existJointName(name):
            continue
        joint = model.joints[model.getJointId(name)]
        if joint.nv != 1 or np.isfinite(model.effortLimit[joint.idx_v]):
            continue
        bound = None
        for attribute in ("forcerange", "ctrlrange"):
            values = (motor.get(attribute) or "").split()
            if len(values) == 2:
                bound = max(abs(float(v)) for v in values)
                break
        if bound is not None:
            gear = abs(float((motor.get("gear") or "1").split()[0]))
            model.effortLimit[joint.idx_v] = gear * bound


def build_mjcf_model(path: Any, root_joint: str, file: str, root: Any) -> Any:
    """Pinocchio's model of the MJCF file at ``path`` (``root_joint``: fixed or free-flyer)."""
    import pinocchio as pin

    from jacobcli.loading.pinocchio_build import captured_stderr_fd

    if root_joint not in ("fixed", "free-flyer"):
        raise UsageError(f"MJCF input takes --root-joint fixed or free-flyer, not {root_joint}")
    with captured_stderr_fd() as lines, warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)
        try:
            if root_joint == "fixed":
                model = pin.buildModelFromMJCF(str(path))
            else:
                model = pin.buildModelFromMJCFAndRootJoint(
                    str(path), pin.JointModelFreeFlyer(), "root_joint"
                )
        except (ValueError, RuntimeError, IndexError, KeyError, TypeError) as error:
            failure: Exception | None = error
        else:
            failure = None
    if failure is not None:
        detail = " ".join((str(failure) or next(iter(lines), "")).split())
        detail = detail.rpartition("message:")[2].strip()[:300] or type(failure).__name__
        raise ModelBuildError(f"Pinocchio could not build the MJCF model: {detail}", file=file)
    _actuated_efforts(model, root)
    return model


def load_mjcf_description(options: LoadOptions, source: SourceBytes) -> Description:
    """Strictly parse an MJCF document, build its model once and describe it."""
    from jacobcli.loading.xml_strict import parse_strict

    name = source.display_name
    if options.overrides or options.xacro:
        raise UsageError(f"{name} is MJCF: {_NOT_MJCF_OPTIONS}", file=name)
    if source.path is None:
        raise UsageError(
            "MJCF cannot be read from standard input (its includes and assets are relative to "
            "the file); pass the file path"
        )
    root = parse_strict(source.data, name, options.limits, root_tag="mujoco")
    includes = [e for e in root.iter("include")]
    if includes and options.untrusted:
        raise RefusedInputError(
            "an MJCF <include> reads another file: refused with --untrusted",
            file=name,
            line=includes[0].sourceline,
        )
    model = build_mjcf_model(source.path, options.root_joint, name, root)
    return description_from_model(model, root, source, source.data.decode("utf-8"))


ACTUATOR_TAGS = frozenset(
    {"motor", "position", "velocity", "intvelocity", "damper", "general", "cylinder", "muscle"}
)


def actuated_joints(description: Description) -> frozenset[str]:
    """Joints an ``<actuator>`` element drives (``joint=...``) in an MJCF description."""
    from jacobcli.loading.xml_strict import parse_strict

    root = parse_strict(
        description.urdf_text.encode("utf-8"), description.display_name, root_tag="mujoco"
    )
    return frozenset(
        str(element.get("joint"))
        for block in root.iter("actuator")
        for element in block
        if element.tag in ACTUATOR_TAGS and element.get("joint")
    )


def bodies_with_geometry(description: Description) -> dict[str, bool]:
    """For each ``<body>`` of an MJCF description, whether it has a ``<geom>``."""
    from jacobcli.loading.xml_strict import parse_strict

    root = parse_strict(
        description.urdf_text.encode("utf-8"), description.display_name, root_tag="mujoco"
    )
    return {str(body.get("name", "")): body.find("geom") is not None for body in root.iter("body")}


def robot_from_mjcf(description: Description, options: LoadOptions) -> Robot:
    """The :class:`Robot` of an MJCF description (mimic joints do not exist in MJCF)."""
    from jacobcli.kinematics.robot import Robot
    from jacobcli.loading.xml_strict import parse_strict

    text = description.urdf_text.encode("utf-8")
    root = parse_strict(text, description.display_name, options.limits, root_tag="mujoco")
    model = build_mjcf_model(description.path, options.root_joint, description.display_name, root)
    notes = []
    if root.find("equality") is not None:
        notes.append(
            "MJCF <equality> constraints are not modelled: the joints they couple are "
            "independent here"
        )
    return Robot(
        model=model,
        description=description,
        mimic_requested=options.mimic,
        mimic_applied=False,
        root_joint=options.root_joint,
        warnings=notes,
    )
