"""Resource caps applied to untrusted robot descriptions before any native parser sees them.

Every cap has a name (the field name); hitting one raises
:class:`jacobcli.errors.ResourceLimitError` with ``limit`` set to that name.
"""

from __future__ import annotations

from dataclasses import dataclass, fields

MIB = 1024 * 1024


@dataclass(frozen=True)
class InputLimits:
    """Caps on the size and shape of one URDF document.

    Attributes:
        max_bytes: Size of the raw file in bytes.
        max_element_depth: XML element nesting depth (``<robot>`` is depth 1). libxml2 refuses
            more than 256 levels on its own, so larger values act as 256.
        max_elements: Total number of XML elements.
        max_attributes_per_element: Attributes on any single element.
        max_attribute_length: Characters in any single attribute value.
        max_links: ``<link>`` elements directly under ``<robot>``.
        max_joints: ``<joint>`` elements directly under ``<robot>``.
        max_tree_depth: Joints on the longest root-to-leaf path of the kinematic tree (kept far
            below the few thousand levels at which Pinocchio's recursive parser overflows).
        max_degrees_of_freedom: Velocity dimension ``nv`` of the built model. Pinocchio's
            ``Data`` grows with the cube of nv (about 0.6 GB at nv = 200, 1.8 GB at 300 and
            8 GB at 500), so the cap is checked before any ``Data`` is allocated.
    """

    max_bytes: int = 32 * MIB
    max_element_depth: int = 64
    max_elements: int = 500_000
    max_attributes_per_element: int = 64
    max_attribute_length: int = 1 * MIB
    max_links: int = 10_000
    max_joints: int = 10_000
    max_tree_depth: int = 1_000
    max_degrees_of_freedom: int = 200

    def __post_init__(self) -> None:
        for field in fields(self):
            value = getattr(self, field.name)
            if isinstance(value, bool) or not isinstance(value, int) or value < 1:
                raise ValueError(f"{field.name} must be a positive integer, got {value!r}")


DEFAULT_LIMITS = InputLimits()
