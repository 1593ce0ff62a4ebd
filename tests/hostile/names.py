r"""The hostile-names corpus: file names and robot, link and joint names no output may mangle.

Each file of the tree is a small arm whose names come from :data:`ELEMENT_NAMES` and whose file
name is one of :data:`FILE_NAMES`: bytes that are not UTF-8, newlines, carriage returns, tabs,
escape sequences, C1 controls, bidi overrides and marks, noncharacters, byte order marks, tag
characters, line separators, URI delimiters, XML metacharacters, backslashes, astral characters.
All arms but the last two have a zero-length axis, so those files have findings that quote
their names (J111 names the joint, J101 the names that hold control characters); the last two
load (their names go through Pinocchio) and pass. The tree is written by :func:`write_tree` at
test time; ``tests/test_output_text.py`` runs it through every ``jacob check`` format.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import NamedTuple

FILE_NAMES = (
    b"caf\xc3\xa9.urdf",  # NFC e-acute: an RFC 3986 URI must percent-encode its UTF-8 bytes
    b"bad\xff\xfe.urdf",  # not UTF-8 (Python sees lone surrogates)
    b"new\nline.urdf",
    b"carriage\rreturn.urdf",
    b"tab\tname.urdf",
    b"esc\x1b[31mred\x1b[0m.urdf",
    b"del\x7f.urdf",
    b"nel\xc2\x85c1.urdf",  # U+0085, a C1 control that splits lines for some readers
    b"bidi\xe2\x80\xaeldru.urdf",  # U+202E RIGHT-TO-LEFT OVERRIDE
    b"alm\xd8\x9c.urdf",  # U+061C ARABIC LETTER MARK
    b"nonchar\xef\xbf\xbe.urdf",  # U+FFFE
    b"bom\xef\xbb\xbf.urdf",  # U+FEFF
    b"sep\xe2\x80\xa8line.urdf",  # U+2028 LINE SEPARATOR
    b"tag\xf3\xa0\x80\x81.urdf",  # U+E0001 LANGUAGE TAG
    b"uri sp%25#?[]@!$&'()*+,;=.urdf",  # every URI delimiter
    b"xml\"<&>'.urdf",
    b"back\\slash.urdf",
    b"robot\xf0\x9f\xa4\x96.urdf",  # an astral character that is printable: kept as it is
)
"""The corpus's file names, as the bytes the file system holds."""

ELEMENT_NAMES = (
    ("r&#10;obot", "j&#10;two", "l&#13;ink"),  # newline and carriage return (character references)
    ("r\u202eobot", "j\u202etwo", "l\u202eink"),  # bidi override
    ("r\u061cobot", "j\u061ctwo", "l\u200bink"),  # arabic letter mark, zero-width space
    ("r\ufeffobot", "j\u2028two", "l\u2029ink"),  # BOM, line and paragraph separators
    ("r&#9;obot", "j&#9;two", "l\u0085ink"),  # tab, NEL
    ("r&quot;&lt;&amp;&gt;'obot", "j&lt;/two&gt;", "l]]&gt;ink"),  # XML and CDATA metacharacters
    ("r%0Aobot::", "j::error::two", "l,title=ink"),  # GitHub workflow-command syntax
    ("r|obot", "j|two*_`", "l[x](y)ink"),  # Markdown table and inline syntax
    ("r\U0001f916obot", "j\U000e0001two", "l\u2066ink\u2069"),  # astral, tag, bidi isolate
)
"""(robot, joint, link) names, as written inside a URDF attribute (XML-escaped)."""

_ARM = """<?xml version="1.0"?>
<robot name="{robot}">
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.15"/>
      <mass value="1.0"/>
      <inertia ixx="0.0076" ixy="0" ixz="0" iyy="0.0076" iyz="0" izz="0.0008"/>
    </inertial>
  </link>
  <joint name="joint1" type="revolute">
    <parent link="base_link"/>
    <child link="{link}"/>
    <origin xyz="0 0 0.1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0" upper="2.0" effort="40" velocity="2.0"/>
  </joint>
  <link name="{link}">
    <inertial>
      <origin xyz="0 0 0.15"/>
      <mass value="1.0"/>
      <inertia ixx="0.0076" ixy="0" ixz="0" iyy="0.0076" iyz="0" izz="0.0008"/>
    </inertial>
  </link>
  <joint name="{joint}" type="revolute">
    <parent link="{link}"/>
    <child link="tip"/>
    <origin xyz="0 0 0.3"/>
    <axis xyz="{axis}"/>
    <limit lower="-2.0" upper="2.0" effort="40" velocity="2.0"/>
  </joint>
  <link name="tip">
    <inertial>
      <origin xyz="0 0 0.15"/>
      <mass value="1.0"/>
      <inertia ixx="0.0076" ixy="0" ixz="0" iyy="0.0076" iyz="0" izz="0.0008"/>
    </inertial>
  </link>
</robot>
"""


class HostileTree(NamedTuple):
    """The written tree: its directory (relative to the working directory) and its files."""

    directory: str
    files: tuple[bytes, ...]
    """Each file's path relative to the working directory, as bytes."""


def write_tree(root: Path, directory: str = "hostile") -> HostileTree:
    """Write the corpus below ``root / directory`` (the last two arms valid, the rest broken)."""
    base = root / directory
    base.mkdir(parents=True)
    files = []
    for index, name in enumerate(FILE_NAMES):
        robot, joint, link = ELEMENT_NAMES[index % len(ELEMENT_NAMES)]
        valid = index >= len(FILE_NAMES) - 2
        text = _ARM.format(robot=robot, joint=joint, link=link, axis="0 1 0" if valid else "0 0 0")
        relative = os.fsencode(directory) + b"/" + name
        with open(os.fsencode(root) + b"/" + relative, "wb") as stream:
            stream.write(text.encode("utf-8"))
        files.append(relative)
    return HostileTree(directory, tuple(files))
