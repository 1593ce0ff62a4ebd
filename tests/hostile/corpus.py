"""The hostile-input corpus: every case is a small file tree generated in Python.

Each :class:`Case` describes the files to write (the big ones are generated here, at test
time, never committed), how to call ``jacob`` on them (``inspect`` unless the case names
another command) and what must come out. Two
placeholders are substituted when a case is written: ``@SECRET@`` (absolute path of a canary
file outside the corpus) and ``@SECRET_REL@`` (the same file, relative to the case directory).
``tests/test_hostile_corpus.py`` runs every case through the installed ``jacob`` executable.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Mapping
from dataclasses import dataclass, field

Content = bytes | str | Callable[[], bytes]
"""A file's content; a callable generates a big file only when the case is written."""


@dataclass(frozen=True)
class Case:
    """One hostile input and the outcome ``jacob inspect`` must give.

    Attributes:
        name: Case id (also the directory name).
        files: Relative path -> content; ``entry`` is the file handed to jacob.
        entry: The input file.
        args: Extra arguments after ``inspect <entry>`` (global ones included).
        env: Extra environment variables.
        exit_code: The documented exit code.
        message: Lower-case text the one-line error (or, on success, stderr) must contain.
        line_of: The error must name the line of the first occurrence of this text in the entry
            file (``file:LINE:``); None when the error has no line (empty file, xacro).
        names: For valid robots: names that must appear literally in the table output and
            exactly in the JSON document.
        names_file: Whether the error names the file (a time budget that runs out while the
            command line is parsed cannot).
        log_opens: Log every file the run opens or lists (the ``--untrusted`` test).
        command: The command and its own options, before the entry (``jacob check`` runs
            on the entry with ``args`` only).
        error_file: The file the error must name when it is not the entry (a compare input).
        checkable: Whether ``jacob check`` on the entry meets the problem (not when it is in
            a command's own input or option).
    """

    name: str
    files: Mapping[str, Content]
    entry: str = "robot.urdf"
    args: tuple[str, ...] = ()
    env: Mapping[str, str] = field(default_factory=dict)
    exit_code: int = 2
    message: str = ""
    line_of: str | None = None
    names: tuple[str, ...] = ()
    names_file: bool = True
    log_opens: bool = False
    command: tuple[str, ...] = ("inspect",)
    error_file: str | None = None
    checkable: bool = True

    @property
    def valid(self) -> bool:
        """Whether the case is a valid robot that inspect must show."""
        return self.exit_code == 0


# ----- building blocks ----------------------------------------------------------------------

INERTIAL = (
    '<inertial><mass value="1"/>'
    '<inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>'
)


def link(name: str, body: str = INERTIAL) -> str:
    """A ``<link>`` on its own line."""
    return f'  <link name="{name}">{body}</link>\n'


def joint(
    name: str,
    parent: str,
    child: str,
    kind: str = "revolute",
    *,
    origin: str = 'xyz="0 0 0.1" rpy="0 0 0"',
    axis: str = "0 0 1",
    limit: str = 'lower="-1" upper="1" effort="10" velocity="1"',
    extra: str = "",
) -> str:
    """A ``<joint>`` on its own line (``limit``/``axis`` dropped for fixed joints)."""
    parts = [f'<parent link="{parent}"/>', f'<child link="{child}"/>', f"<origin {origin}/>"]
    if kind != "fixed":
        parts += [f'<axis xyz="{axis}"/>', f"<limit {limit}/>"]
    return f'  <joint name="{name}" type="{kind}">{"".join(parts)}{extra}</joint>\n'


def robot(body: str, name: str = "hostile", prolog: str = "") -> str:
    """A URDF document around ``body``."""
    return f'<?xml version="1.0"?>\n{prolog}<robot name="{name}">\n{body}</robot>\n'


def arm(joint_kwargs: Mapping[str, str] | None = None, link_body: str = INERTIAL) -> str:
    """base -> j1 -> l1 -> j2 -> l2; ``joint_kwargs`` replace parts of j2 (the bad joint)."""
    return robot(
        link("base")
        + joint("j1", "base", "l1")
        + link("l1")
        + joint("j2", "l1", "l2", **dict(joint_kwargs or {}))
        + link("l2", link_body)
    )


def urdf(name: str, text: Content, **kwargs: object) -> Case:
    """A one-file URDF case."""
    return Case(name=name, files={"robot.urdf": text}, **kwargs)  # type: ignore[arg-type]


def xacro(
    name: str, text: str, extra: Mapping[str, Content] | None = None, **kwargs: object
) -> Case:
    """A xacro case (entry ``robot.urdf.xacro``, plus ``extra`` files)."""
    files: dict[str, Content] = {"robot.urdf.xacro": text, **dict(extra or {})}
    return Case(name=name, files=files, entry="robot.urdf.xacro", **kwargs)  # type: ignore[arg-type]


XACRO_HEAD = '<?xml version="1.0"?>\n<robot name="x" xmlns:xacro="http://www.ros.org/wiki/xacro">\n'
XACRO_LINK = '  <link name="base"/>\n'


def chain(count: int, kind: str = "revolute") -> Callable[[], bytes]:
    """A serial chain of ``count`` joints of type ``kind``."""
    moving = '<axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/>'

    def build() -> bytes:
        parts = ['<robot name="chain">\n<link name="l0"/>\n']
        for i in range(1, count + 1):
            parts.append(
                f'<link name="l{i}"/><joint name="j{i}" type="{kind}"><parent link="l{i - 1}"/>'
                f'<child link="l{i}"/><origin xyz="0 0 0.01"/>'
                f"{'' if kind == 'fixed' else moving}</joint>\n"
            )
        parts.append("</robot>\n")
        return "".join(parts).encode()

    return build


def star(count: int, kind: str = "fixed") -> Callable[[], bytes]:
    """``count`` joints of type ``kind`` from one base link."""
    moving = '<axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/>'

    def build() -> bytes:
        parts = ['<robot name="star">\n<link name="base"/>\n']
        for i in range(count):
            parts.append(
                f'<link name="s{i}"/><joint name="f{i}" type="{kind}"><parent link="base"/>'
                f'<child link="s{i}"/>{"" if kind == "fixed" else moving}</joint>\n'
            )
        parts.append("</robot>\n")
        return "".join(parts).encode()

    return build


def nested(depth: int) -> Callable[[], bytes]:
    """``depth`` nested elements inside a link."""
    return lambda: (
        '<robot name="deep"><link name="a">' + "<x>" * depth + "</x>" * depth + "</link></robot>"
    ).encode()


def many_attributes(count: int) -> Callable[[], bytes]:
    """One ``<link>`` with ``count`` attributes."""
    return lambda: (
        '<robot name="attrs"><link name="a" '
        + " ".join(f'a{i}="{i}"' for i in range(count))
        + "/></robot>"
    ).encode()


def huge_attribute(size: int) -> Callable[[], bytes]:
    """A link name ``size`` characters long."""
    return lambda: ('<robot name="big"><link name="' + "a" * size + '"/></robot>').encode()


def oversized(size: int) -> Callable[[], bytes]:
    """A valid robot padded with a comment to ``size`` bytes."""
    return lambda: (robot(link("a")) + "<!--" + " " * size + "-->").encode()


# ----- the cases ----------------------------------------------------------------------------

BAD_NUMBERS = {"nan": "nan", "inf": "inf", "huge": "1e999", "empty": "", "text": "abc"}
"""Bad values substituted into every numeric attribute (``1e999`` overflows to inf)."""


def _number_cases() -> Iterator[Case]:
    ok_origin = 'xyz="0 0 0.1" rpy="0 0 0"'
    ok_limit = {"lower": "-1", "upper": "1", "effort": "10", "velocity": "1"}
    kinds = list(BAD_NUMBERS.items())
    for index, (label, value) in enumerate(kinds):
        yield urdf(
            f"origin-xyz-{label}",
            arm({"origin": f'xyz="0 {value} 0.1" rpy="0 0 0"'}),
            message="j2",
            line_of='<joint name="j2"',
        )
        rpy_label, rpy_value = kinds[(index + 1) % len(kinds)]
        yield urdf(
            f"origin-rpy-{label}",
            arm({"origin": f'xyz="0 0 0.1" rpy="{value} 0 0"'}),
            message="j2",
            line_of='<joint name="j2"',
        )
        yield urdf(
            f"axis-{rpy_label}",
            arm({"axis": f"0 {rpy_value} 1", "origin": ok_origin}),
            message="j2",
            line_of='<joint name="j2"',
        )
    for key in ok_limit:
        for label, value in kinds[:2] if key in ("lower", "upper") else kinds[1:4:2]:
            limit = " ".join(f'{k}="{value if k == key else v}"' for k, v in ok_limit.items())
            yield urdf(
                f"limit-{key}-{label}",
                arm({"limit": limit}),
                message="j2",
                line_of='<joint name="j2"',
            )
    for label, value in kinds:
        yield urdf(
            f"mass-{label}",
            arm(
                link_body=f'<inertial><mass value="{value}"/>'
                '<inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>'
            ),
            message="l2",
            line_of='<link name="l2"',
        )
    for label, value in (("nan", "nan"), ("huge", "1e999"), ("text", "1 2")):
        yield urdf(
            f"inertia-{label}",
            arm(
                link_body='<inertial><mass value="1"/>'
                f'<inertia ixx="{value}" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>'
            ),
            message="l2",
            line_of='<link name="l2"',
        )


def _structure_cases() -> Iterator[Case]:
    yield urdf("empty", b"", message="empty")
    yield urdf("whitespace-only", b" \n\t\r\n  ", message="empty")
    yield urdf("binary", bytes(range(256)) * 4, message="binary", line_of="")
    yield urdf("png-header", b"\x89PNG\r\n\x1a\n" + bytes(64), message="binary")
    yield urdf("utf16", robot(link("a")).encode("utf-16"), message="utf-16", line_of="")
    yield urdf(
        "latin1-bytes", robot(link("caf\xe9")).encode("latin-1"), message="utf-8", line_of="<link"
    )
    yield urdf(
        "mismatched-tags",
        robot('  <link name="a"></joint>\n'),
        message="malformed",
        line_of="</joint>",
    )
    yield urdf("truncated", robot(link("a") + link("b"))[:-25], message="malformed")
    yield urdf(
        "trailing-garbage", robot(link("a")) + "<oops/>\n", message="malformed", line_of="<oops/>"
    )
    yield urdf("nul-in-name", robot('  <link name="a\x00b"/>\n'), message="nul", line_of="<link")
    yield urdf(
        "nul-char-reference",
        robot('  <link name="a&#0;b"/>\n'),
        message="malformed",
        line_of="<link",
    )
    yield urdf(
        "control-char-in-name",
        robot('  <link name="a\x01b"/>\n'),
        message="malformed",
        line_of="<link",
    )
    yield urdf(
        "esc-char-reference",
        robot('  <link name="a&#27;[31mred"/>\n'),
        message="malformed",
        line_of="<link",
    )
    yield urdf(
        "wrong-root",
        '<?xml version="1.0"?>\n<robots name="r"><link name="a"/></robots>',
        message="root element",
        line_of="<robots",
    )
    yield urdf(
        "missing-robot-name", "<robot>\n" + link("a") + "</robot>", message="name", line_of="<robot"
    )
    yield urdf(
        "empty-robot-name",
        '<robot name="  ">\n' + link("a") + "</robot>",
        message="name",
        line_of="<robot",
    )
    yield urdf("no-links", '<robot name="r">\n</robot>\n', message="no", line_of="<robot")
    yield urdf(
        "duplicate-links",
        robot(link("a") + link("a", "")),
        message="j102",
        line_of='<link name="a"></link>',
    )
    yield urdf(
        "duplicate-joints",
        robot(link("a") + link("b") + link("c") + joint("j", "a", "b") + joint("j", "b", "c")),
        message="j103",
        line_of='<parent link="b"/>',
    )
    yield urdf(
        "missing-parent-link",
        robot(link("b") + joint("j", "ghost", "b")),
        message="parent link 'ghost' is not declared [j104 missing-link]",
        line_of="<joint",
    )
    yield urdf(
        "missing-child-link",
        robot(link("a") + joint("j", "a", "ghost")),
        message="ghost",
        line_of="<joint",
    )
    yield urdf(
        "joint-without-parent",
        robot(link("a") + link("b") + '  <joint name="j" type="fixed"><child link="b"/></joint>\n'),
        message="parent",
        line_of="<joint",
    )
    yield urdf(
        "two-parents",
        robot(link("a") + link("b") + link("c") + joint("j1", "a", "c") + joint("j2", "b", "c")),
        message="link 'c' is the child of several joints: 'j1', 'j2' [j105 multiple-parents]",
        line_of='<joint name="j2"',
    )
    yield urdf(
        "cycle-below-root",
        robot(
            link("r")
            + link("a")
            + link("b")
            + joint("j0", "r", "a")
            + joint("j1", "a", "b")
            + joint("j2", "b", "a")
        ),
        message="j10",
    )
    yield urdf(
        "cycle-without-root",
        robot(link("a") + link("b") + joint("j1", "a", "b") + joint("j2", "b", "a")),
        message="j10",
    )
    yield urdf("several-roots", robot(link("a") + link("b")), message="j107")
    yield urdf("zero-axis", arm({"axis": "0 0 0"}), message="j111", line_of='<joint name="j2"')
    yield urdf(
        "lower-above-upper",
        arm({"limit": 'lower="1" upper="-1" effort="10" velocity="1"'}),
        message="j114",
        line_of='<joint name="j2"',
    )
    yield urdf(
        "unknown-joint-type", arm({"kind": "sliding"}), message="j109", line_of='<joint name="j2"'
    )
    yield urdf(
        "wrong-case-joint-type",
        arm({"kind": "Revolute"}),
        message="j109",
        line_of='<joint name="j2"',
    )


def _mimic(target: str) -> str:
    return f'<mimic joint="{target}" multiplier="1" offset="0"/>'


def _mimic_cases() -> Iterator[Case]:
    """Mimic defects do not refuse the file: those joints become independent, with a warning
    naming the reason; a mimic of a mimic is honoured (composed onto its chain's end)."""
    base = link("base") + link("l1") + link("l2") + link("l3")
    yield urdf(
        "mimic-missing-target",
        robot(
            base
            + joint("j1", "base", "l1")
            + joint("j2", "l1", "l2", extra=_mimic("nope"))
            + joint("j3", "l2", "l3")
        ),
        exit_code=0,
        message="which is not a joint of this file",
    )
    yield urdf(
        "mimic-self",
        robot(
            base
            + joint("j1", "base", "l1")
            + joint("j2", "l1", "l2", extra=_mimic("j2"))
            + joint("j3", "l2", "l3")
        ),
        exit_code=0,
        message="it mimics itself",
    )
    yield urdf(
        "mimic-fixed-target",
        robot(
            base
            + joint("j1", "base", "l1", "fixed")
            + joint("j2", "l1", "l2", extra=_mimic("j1"))
            + joint("j3", "l2", "l3")
        ),
        exit_code=0,
        message="a fixed joint",
    )
    yield urdf(
        "mimic-cycle",
        robot(
            base
            + joint("j1", "base", "l1")
            + joint("j2", "l1", "l2", extra=_mimic("j3"))
            + joint("j3", "l2", "l3", extra=_mimic("j2"))
        ),
        exit_code=0,
        message="mimic cycle j2 -> j3 -> j2",
    )
    yield urdf(
        "mimic-of-mimic",
        robot(
            base
            + joint("j1", "base", "l1")
            + joint("j2", "l1", "l2", extra=_mimic("j1"))
            + joint("j3", "l2", "l3", extra=_mimic("j2"))
        ),
        exit_code=0,
        names=("j3",),
    )


def _entity_cases() -> Iterator[Case]:
    def doctype(entities: str) -> str:
        return f"<!DOCTYPE robot [\n{entities}\n]>\n"

    doctype_message = "doctype"
    yield urdf(
        "entity-file-text",
        robot(
            link("a") + "  <!-- x -->&xxe;\n",
            prolog=doctype('<!ENTITY xxe SYSTEM "file://@SECRET@">'),
        ),
        message=doctype_message,
        line_of="<!DOCTYPE",
    )
    yield urdf(
        "entity-relative-path",
        robot(link("a") + "  &xxe;\n", prolog=doctype('<!ENTITY xxe SYSTEM "@SECRET_REL@">')),
        message=doctype_message,
        line_of="<!DOCTYPE",
    )
    yield urdf(
        "entity-network",
        robot(
            link("a") + "  &xxe;\n",
            prolog=doctype('<!ENTITY xxe SYSTEM "http://127.0.0.1:9/secret">'),
        ),
        message=doctype_message,
        line_of="<!DOCTYPE",
    )
    yield urdf(
        "entity-parameter",
        robot(link("a"), prolog=doctype('<!ENTITY % p SYSTEM "file://@SECRET@">\n%p;')),
        message=doctype_message,
        line_of="<!DOCTYPE",
    )
    yield urdf(
        "entity-in-attribute",
        robot('  <link name="&xxe;"/>\n', prolog=doctype('<!ENTITY xxe SYSTEM "file://@SECRET@">')),
        message=doctype_message,
        line_of="<!DOCTYPE",
    )
    laughs = ['<!ENTITY lol0 "lol">'] + [
        f'<!ENTITY lol{i} "{("&lol" + str(i - 1) + ";") * 10}">' for i in range(1, 10)
    ]
    yield urdf(
        "billion-laughs",
        robot('  <link name="&lol9;"/>\n', prolog=doctype("\n".join(laughs))),
        message=doctype_message,
        line_of="<!DOCTYPE",
    )
    yield urdf(
        "quadratic-blowup",
        lambda: robot(
            '  <link name="' + "&a;" * 50_000 + '"/>\n',
            prolog=doctype('<!ENTITY a "' + "x" * 50_000 + '">'),
        ).encode(),
        message=doctype_message,
        line_of="<!DOCTYPE",
    )
    yield urdf(
        "doctype-after-comment",
        "<!-- hi -->\n" + robot(link("a"), prolog=doctype('<!ENTITY a "b">')),
        message=doctype_message,
        line_of="<!DOCTYPE",
    )
    yield urdf(
        "xinclude",
        robot(
            link("a") + '  <xi:include xmlns:xi="http://www.w3.org/2001/XInclude" '
            'href="file://@SECRET@" parse="text"/>\n'
        ),
        message="xinclude",
        line_of="<xi:include",
    )
    yield urdf(
        "default-namespace",
        robot('  <link xmlns="http://example.com/evil" name="a"/>\n'),
        message="namespace",
        line_of="<link",
    )


def _size_cases() -> Iterator[Case]:
    yield urdf("nesting-100k", nested(100_000), message="max_element_depth", line_of="<x>")
    yield urdf("chain-50k", chain(50_000), message="max_links")
    yield urdf("star-50k", star(50_000), message="max_links")
    yield urdf("chain-5k", chain(5_000), message="max_tree_depth")
    yield urdf("attributes-200k", many_attributes(200_000), message="max_attributes_per_element")
    yield urdf("attribute-20mb", huge_attribute(20 * 1024 * 1024), message="max_attribute_length")
    yield urdf("file-33mb", oversized(33 * 1024 * 1024), message="max_bytes")
    yield urdf("chain-1000-dof", chain(1_000), message="max_degrees_of_freedom")
    yield Case(
        name="chain-1000-fixed",
        files={"robot.urdf": chain(1_000, "fixed")},
        args=("--tree",),
        exit_code=0,
        names=("chain",),
    )
    yield urdf("star-201-dof", star(201, "revolute"), message="max_degrees_of_freedom")
    yield Case(name="chain-200-dof", files={"robot.urdf": chain(200)}, exit_code=0, names=("l200",))
    yield Case(
        name="star-9000-fixed", files={"robot.urdf": star(9_000)}, exit_code=0, names=("star",)
    )
    yield urdf(
        "time-budget",
        star(9_000),
        args=("--time-limit", "0.05"),
        message="time_limit",
        names_file=False,
    )
    yield urdf("memory-budget", chain(190), args=("--memory-limit", "400"), message="memory_limit")


def _mesh(uri: str) -> str:
    return f'<visual><geometry><mesh filename="{uri}"/></geometry></visual>{INERTIAL}'


def _mesh_cases() -> Iterator[Case]:
    meshes = {
        "mesh-absolute": "@SECRET@",
        "mesh-file-url": "file://@SECRET@",
        "mesh-http": "http://127.0.0.1:9/arm.stl",
        "mesh-missing": "meshes/missing.stl",
        "mesh-unknown-package": "package://no_such_pkg/meshes/a.stl",
        "mesh-package-escape": "package://hostile/../../../../../etc/passwd",
    }
    for name, uri in meshes.items():
        yield Case(
            name=name,
            files={"robot.urdf": robot(link("base", _mesh(uri)))},
            exit_code=0,
            names=("base",),
        )


def _xacro_cases() -> Iterator[Case]:
    def body(text: str) -> str:
        return XACRO_HEAD + XACRO_LINK + text + "\n</robot>\n"

    yield xacro(
        "xacro-eval-code",
        body("  <link name=\"${__import__('os').system('touch pwned')}\"/>"),
        message="xacro",
    )
    yield xacro(
        "xacro-eval-dollar",
        body("  <link name=\"$(eval __import__('os').system('touch pwned'))\"/>"),
        message="xacro",
    )
    yield xacro(
        "xacro-sandbox-escape",
        body(
            '  <link name="${[c for c in ().__class__.__base__.__subclasses__() '
            "if c.__name__ == 'catch_warnings'][0]()._module.__builtins__['open']"
            "('@SECRET@').read()}\"/>"
        ),
        message="xacro",
    )
    yield xacro(
        "xacro-eval-open",
        body("  <link name=\"$(eval open('@SECRET@').read())\"/>"),
        message="xacro",
    )
    yield xacro(
        "xacro-include-outside", body('  <xacro:include filename="@SECRET@"/>'), message="@SECRET@"
    )
    yield xacro(
        "xacro-include-relative-outside",
        body('  <xacro:include filename="@SECRET_REL@"/>'),
        message="outside",
    )
    yield xacro(
        "xacro-load-yaml-outside",
        body("  <link name=\"${xacro.load_yaml('@SECRET@')}\"/>"),
        message="outside",
    )
    yield xacro(
        "xacro-env-secret",
        body('  <link name="$(env JACOB_TEST_SECRET)"/>'),
        message="jacob_test_secret",
    )
    yield xacro(
        "xacro-optenv-secret",
        XACRO_HEAD + '  <link name="s$(optenv JACOB_TEST_SECRET none)"/>\n</robot>\n',
        exit_code=0,
        names=("snone",),
    )
    yield xacro(
        "xacro-power-bomb",
        body('  <link name="${9**9**9}"/>'),
        # The CPU limit, or on a busy machine the wall clock, whichever the child hits first.
        message="(limit: xacro_",
    )
    yield xacro(
        "xacro-doubling-macro",
        body(
            '  <xacro:macro name="d" params="n">\n'
            '    <xacro:d n="${n}"/><xacro:d n="${n}"/>\n'
            "  </xacro:macro>\n"
            '  <xacro:d n="1"/>'
        ),
        message="limit",
    )
    yield xacro("xacro-missing-arg", body('  <link name="$(arg nope)"/>'), message="nope")
    yield xacro(
        "xacro-include-recursion",
        body('  <xacro:include filename="robot.urdf.xacro"/>'),
        message="include",
    )
    yield xacro("xacro-untrusted", body(""), args=("--untrusted",), message="untrusted")
    yield xacro("xacro-untrusted-env", body(""), env={"JACOB_UNTRUSTED": "1"}, message="untrusted")
    yield xacro(
        "xacro-forced-on-urdf-untrusted",
        body(""),
        args=("--xacro", "--untrusted"),
        message="untrusted",
    )
    yield Case(
        name="xacro-by-flag-untrusted",
        files={"robot.urdf": body("")},
        args=("--xacro", "--untrusted"),
        message="untrusted",
    )


def _valid_name_cases() -> Iterator[Case]:
    yield urdf(
        "name-c1-controls",
        robot(link("a\x7fb\x85c\x9b2J")),
        message="control characters",
        line_of="<link",
    )
    names = {
        "name-rich-close": "[/]",
        "name-rich-link": "[link=https://x]click[/link]",
        "name-rich-bold": "[bold]loud[/bold]",
        "name-html-entities": "&lt;b&gt;&amp;&quot;x&apos;",
        "name-non-ascii": "グリッパー_ü_😀",
        "name-bidi-override": "abc\u202edcba",
    }
    literal = {
        "name-html-entities": "<b>&\"x'",
    }
    for case, written in names.items():
        shown = literal.get(case, written)
        yield Case(
            name=case,
            files={
                "robot.urdf": robot(
                    link("base") + joint("j", "base", written) + link(written), name=written
                )
            },
            exit_code=0,
            names=(shown,),
        )


OVERFLOW_COMMANDS = {
    "svd": ("svd",),
    "svd-weighted": ("svd", "--weights", "1e300,1e300,1e300,1,1,1", "--q", "0,0"),
    "fd-check": ("fd-check",),
    "fd-check-cross-parser": ("fd-check", "--cross-parser"),
    "ik-step": ("ik-step", "--twist", "0,0,0.1,0,0,0"),
    "torque": ("torque", "--wrench", "0,0,1,0,0,0"),
    "torque-gravity": ("torque", "--gravity"),
    "inspect-frame": ("inspect", "-f", "l2", "--q", "0.5,0.5"),
    "compare": ("compare", "--jacobian", "@CASE@/jacobian.json"),
    "report": ("report", "-o", "@CASE@/report.html"),
}
"""Commands that compute kinematics; each runs on the overflowing models below."""


def _overflow_models() -> dict[str, str]:
    overflowing = {"origin": 'xyz="1e308 1e308 0" rpy="0 0 0"'}
    dbl_max = {"origin": 'xyz="1.7976931348623157e308 0 0" rpy="0 0 0"', "axis": "0 1 0"}
    heavy = (
        '<inertial><origin xyz="1e300 0 0"/><mass value="1e300"/>'
        '<inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>'
    )
    return {
        "origins-1e308": robot(
            link("base")
            + joint("j1", "base", "l1", **overflowing)
            + link("l1")
            + joint("j2", "l1", "l2", **overflowing)
            + link("l2")
        ),
        "origin-dbl-max": robot(
            link("base")
            + joint("j1", "base", "l1", **dbl_max)
            + link("l1")
            + joint("j2", "l1", "l2", **dbl_max)
            + link("l2")
        ),
        "heavy-lever": arm(link_body=heavy),
        "fixed-tip-1e300": robot(
            link("base")
            + joint("j1", "base", "l1")
            + link("l1")
            + joint("j2", "l1", "l2")
            + link("l2")
            + joint("tip", "l2", "l3", "fixed", origin='xyz="1e300 0 0" rpy="0 0 0"')
            + link("l3")
        ),
    }


OVERFLOWS = {
    "origins-1e308": tuple(OVERFLOW_COMMANDS),
    "origin-dbl-max": ("svd", "fd-check", "ik-step", "torque", "compare", "report"),
    "heavy-lever": ("torque-gravity",),
    "fixed-tip-1e300": ("svd-weighted",),
}
"""Which commands each overflowing model must refuse (exit 2, naming the file)."""


def _overflow_cases() -> Iterator[Case]:
    """Finite numbers that overflow once composed: exit 2 naming the file, never LAPACK's
    "SVD did not converge" (exit 3) or a NaN result with exit 0."""
    models = _overflow_models()
    rows = ", ".join(["[0, 0]"] * 6)
    jacobian = f'{{"frame": "l2", "samples": [{{"q": [0, 0], "jacobian": [{rows}]}}]}}'
    for model, commands in OVERFLOWS.items():
        for label in commands:
            yield Case(
                name=f"overflow-{model}-{label}",
                files={"robot.urdf": models[model], "jacobian.json": jacobian},
                command=OVERFLOW_COMMANDS[label],
                message="is not finite",
            )


def _npz(**arrays: object) -> Callable[[], bytes]:
    """An ``.npz`` archive of ``arrays`` (built when the case is written)."""

    def build() -> bytes:
        import io

        import numpy as np

        stream = io.BytesIO()
        np.savez(stream, **{k: np.asarray(v) for k, v in arrays.items()})
        return stream.getvalue()

    return build


def _zip_bomb(inflated: int) -> Callable[[], bytes]:
    """A valid-looking ``.npz`` whose one member inflates to ``inflated`` bytes of zeros."""

    def build() -> bytes:
        import io
        import zipfile

        import numpy as np

        stream = io.BytesIO()
        count = inflated // (6 * 2 * 8)
        archive = zipfile.ZipFile(stream, "w", compression=zipfile.ZIP_DEFLATED)
        with archive, archive.open("jacobian.npy", "w", force_zip64=True) as member:
            header = np.lib.format.header_data_from_array_1_0(np.zeros((1, 6, 2)))
            header["shape"] = (count, 6, 2)
            np.lib.format.write_array_header_1_0(member, header)
            chunk = bytes(1 << 20)
            for _ in range(count * 96 // len(chunk) + 1):
                member.write(chunk)
        return stream.getvalue()

    return build


def _compare_case(name: str, file: str, content: Content, message: str) -> Case:
    return Case(
        name=name,
        files={"robot.urdf": arm(), file: content},
        command=("compare", "-f", "l2", "--jacobian", f"@CASE@/{file}"),
        message=message,
        error_file=file,
        checkable=False,
    )


def _load_overflow_cases() -> Iterator[Case]:
    """Loads that overflow through a finite Jacobian: exit 2, never a NaN torque with exit 0."""
    for label, options in {
        "payload": ("--payload", "1e308"),
        "payload-capacity": ("--payload", "1e308", "--capacity"),
        "payload-com": ("--payload", "10", "--payload-com", "1e308,0,0"),
    }.items():
        yield Case(
            name=f"overflow-torque-{label}",
            files={"robot.urdf": arm()},
            command=("torque", "-f", "l2", *options),
            message="joint torque of frame 'l2' at q = [0, 0] is not finite",
            checkable=False,
        )


def _user_value_cases() -> Iterator[Case]:
    """Values a user types or a file holds: a number is a decimal number, a Jacobian holds
    real numbers, an archive is read within a size cap (compare exits 2 naming the file)."""
    rows = ", ".join(["[0, 0]"] * 5)
    yield _compare_case(
        "compare-json-booleans",
        "mine.json",
        f'{{"samples": [{{"q": [0, 0], "jacobian": [[true, false], {rows}]}}]}}',
        "not a matrix of numbers",
    )
    yield _compare_case(
        "compare-json-strings",
        "mine.json",
        f'{{"samples": [{{"q": [0, 0], "jacobian": [["1_0", "0"], {rows}]}}]}}',
        "not a matrix of numbers",
    )
    yield _compare_case(
        "compare-csv-underscore", "mine.csv", "q,0,0\nJ,1_0,0\n", "'1_0' is not a decimal number"
    )
    yield _compare_case("compare-npz-not-zip", "mine.npz", b"PK" + bytes(200), "not a zip")
    yield _compare_case(
        "compare-npz-complex",
        "mine.npz",
        _npz(q=[[0.0, 0.0]], jacobian=[[[1j, 0]] * 6]),
        "complex numbers",
    )
    yield _compare_case(
        "compare-npz-structured",
        "mine.npz",
        lambda: _npz(q=[[0.0, 0.0]], jacobian=_records())(),
        "records",
    )
    yield _compare_case(
        "compare-npz-booleans", "mine.npz", _npz(jacobian=[[[True, False]] * 6]), "booleans"
    )
    yield _compare_case(
        "compare-npz-bomb", "mine.npz", _zip_bomb(256 * 1024**2), "bytes once inflated"
    )
    for label, value in {"underscore": "1_0", "boolean": "true", "overflow": "1e400"}.items():
        yield urdf(
            f"cli-q-{label}",
            arm(),
            args=("-f", "l2", "--q", f"{value},0"),
            message=f"'{value}' is not",
            checkable=False,
        )
        yield urdf(
            f"cli-joint-{label}",
            arm(),
            args=("-f", "l2", "--joint", f"j1={value}"),
            message=f"'{value}' is not",
            checkable=False,
        )


def _records() -> object:
    import numpy as np

    return np.zeros((1, 6, 2), dtype=[("a", "f8"), ("b", "f8")])


def _element_cases() -> Iterator[Case]:
    """Elements every parser drops: a nested robot is refused (J145), a second mass warned
    (J144, exit 0), ``<mimic/>`` without a joint is an independent joint, like J116's others."""
    yield urdf(
        "nested-robot",
        robot(link("base") + '  <robot name="inner">\n' + link("lost") + "  </robot>\n"),
        message="j145",
        line_of='<robot name="inner">',
    )
    yield urdf(
        "duplicate-mass",
        arm(link_body=INERTIAL.replace("<inertia ", '<mass value="2"/><inertia ')),
        exit_code=0,
        names=("l2",),
    )
    yield urdf(
        "mimic-no-joint-attribute",
        robot(
            link("base")
            + link("l1")
            + link("l2")
            + joint("j1", "base", "l1")
            + joint("j2", "l1", "l2", extra="<mimic/>")
        ),
        exit_code=0,
        message="its <mimic> names no joint",
    )


def all_cases() -> list[Case]:
    """Every case of the corpus, names unique."""
    cases = [
        *_structure_cases(),
        *_number_cases(),
        *_mimic_cases(),
        *_entity_cases(),
        *_size_cases(),
        *_mesh_cases(),
        *_xacro_cases(),
        *_valid_name_cases(),
        *_overflow_cases(),
        *_load_overflow_cases(),
        *_user_value_cases(),
        *_element_cases(),
    ]
    assert len({c.name for c in cases}) == len(cases), "duplicate case names"
    return cases
