"""The documentation site: it builds with ``mkdocs build --strict``, offline, and it covers jacob.

Coverage is read from the program, not from the site's generator: the click command tree as the
CLI builds it (``build_app()``, then the root group's ``list_commands`` / ``get_command``), the
rule registry, the configuration keys, the report formats, the exit codes and every
``JACOB_*`` variable the source reads. Options must be explained in the hand-written text of
their command's page (or of the common options page, for the options commands share): the
generated reference tables alone do not count, so adding an option without docs fails here.
"""

from __future__ import annotations

import html
import math
import os
import re
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest
from conftest import hang_guard

from jacobcli.checks import settings_toml
from jacobcli.checks.registry import all_rules
from jacobcli.cli import budget
from jacobcli.errors import ExitCode
from jacobcli.output.reporters import FORMATS

REPO = Path(__file__).resolve().parents[1]
DOCS = REPO / "docs"
SHARED_PANELS = ("Input", "Output", "Frame", "Configuration")
"""Help panels of the options every command shares, explained on ``docs/commands/index.md``."""
CLOSED_PORT = "http://127.0.0.1:9"


def _named(text: str, name: str) -> bool:
    """``name`` occurs in ``text`` as a whole option or word (``--q`` is not ``--q-file``)."""
    return re.search(rf"(?<![\w-]){re.escape(name)}(?![\w-])", text) is not None


def _command_tree() -> tuple[Any, Any, dict[str, Any]]:
    import typer

    from jacobcli.cli.app import build_app

    group: Any = typer.main.get_command(build_app())
    context = group.context_class(group, info_name="jacob", **group.context_settings)
    commands = {name: group.get_command(context, name) for name in group.list_commands(context)}
    return group, context, commands


def _spellings(param: Any, context: Any) -> list[str]:
    """What ``--help`` calls the parameter: every ``--long`` spelling, or the argument's name."""
    if param.param_type_name == "argument":  # "FILE <str>", or "[FILE]" with older Typer
        return [param.get_help_record(context)[0].split()[0].strip("[].")]
    return [name for name in [*param.opts, *param.secondary_opts] if name.startswith("--")]


@pytest.fixture(scope="module")
def site(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The site built once, strictly, with every proxy pointing at a closed port."""
    output = tmp_path_factory.mktemp("site")
    environment = {
        **os.environ,
        "NO_MKDOCS_2_WARNING": "1",
        **{
            name: CLOSED_PORT for name in ("http_proxy", "https_proxy", "HTTP_PROXY", "HTTPS_PROXY")
        },
        "no_proxy": "",
        "NO_PROXY": "",
    }
    done = subprocess.run(
        [sys.executable, "-m", "mkdocs", "build", "--strict", "--site-dir", str(output)],
        cwd=REPO,
        env=environment,
        stdin=subprocess.DEVNULL,
        capture_output=True,
        text=True,
        timeout=hang_guard(600),
        check=False,
    )
    assert done.returncode == 0, done.stderr[-5000:]
    return output


def _page(site: Path, path: str) -> str:
    return (site / path / "index.html").read_text(encoding="utf-8")


def test_site_is_self_contained(site: Path) -> None:
    pages = sorted(site.rglob("*.html"))
    assert len(pages) > len(all_rules()) + 20
    remote = re.compile(r"<(?:script|link|img)\b[^>]*\b(?:src|href)=\"(?:https?:)?//", re.I)
    for page in pages:
        text = page.read_text(encoding="utf-8")
        assert not remote.search(text), f"{page.relative_to(site)} loads a remote resource"
        assert "fonts.googleapis" not in text


def test_every_command_and_option_is_documented(site: Path) -> None:
    _, root, commands = _command_tree()
    assert len(commands) >= 10
    common = (DOCS / "commands" / "index.md").read_text(encoding="utf-8")
    missing = []
    for name, command in commands.items():
        source = DOCS / "commands" / f"{name}.md"
        assert source.is_file(), (
            f"jacob {name} has no page: add docs/commands/{name}.md (explanations, then "
            f"'## Reference' with <!-- jacob:options {name} -->) and list it under Commands in "
            "mkdocs.yml's nav"
        )
        text = source.read_text(encoding="utf-8")
        built = _page(site, f"commands/{name}")
        assert f"jacob {name}" in built
        context = command.context_class(command, info_name=name, parent=root)
        help_option = command.get_help_option(context)
        for param in [*command.params, help_option]:
            if getattr(param, "hidden", False):  # a deprecated spelling: not in --help either
                assert _named(common, _spellings(param, context)[0]), (name, param.name)
                continue
            shared = param is help_option or param.param_type_name == "argument"
            shared = shared or getattr(param, "rich_help_panel", None) in SHARED_PANELS
            for spelling in _spellings(param, context):
                assert spelling in built, f"jacob {name} {spelling}: not in the built page"
                page_text, common_text, word = text, common, spelling
                if param.param_type_name == "argument":  # FILE or file: Typer's choice
                    page_text, common_text, word = text.lower(), common.lower(), word.lower()
                if not (_named(page_text, word) or (shared and _named(common_text, word))):
                    missing.append(_where_to_document(name, spelling, shared))
    assert not missing, "options no hand-written text explains:\n" + "\n".join(missing)


def _where_to_document(command: str, spelling: str, shared: bool) -> str:
    """The line of the failure message for one undocumented option: what, and where to add it."""
    where = f"docs/commands/{command}.md"
    if shared:
        where += " (or, as it is shared, the 'Common options' tables of docs/commands/index.md)"
    return (
        f"  jacob {command} {spelling}: explain it in the text of {where}, naming it as "
        f"`{spelling}` (the generated Reference table alone does not count)"
    )


def test_global_options_are_documented(site: Path) -> None:
    group, _, _ = _command_tree()
    common = (DOCS / "commands" / "index.md").read_text(encoding="utf-8")
    built = _page(site, "commands")
    spellings = [name for param in group.params for name in param.opts if name.startswith("--")]
    spellings += [budget.TIME_OPTION, budget.MEMORY_OPTION, "--debug", "--help"]
    for spelling in spellings:
        assert _named(common, spelling), (
            f"jacob {spelling} is not explained: add it to 'Global options' in "
            "docs/commands/index.md"
        )
        assert spelling in built, spelling


def test_every_rule_has_a_page_with_its_samples(site: Path) -> None:
    index = _page(site, "rules")
    samples = REPO / "sample_urdfs" / "rules"
    for rule in all_rules():
        page = _page(site, f"rules/{rule.id}")
        assert rule.id in page and rule.name in page, rule.id
        assert f'href="{rule.id}/"' in index, f"rules index does not link {rule.id}"
        for sample in samples.glob(f"{rule.id}_*_*.*"):
            assert sample.name in page, f"{rule.id}: sample {sample.name} not embedded"
        for name in rule.options:
            assert f"<code>{name}</code>" in page, f"{rule.id}: option {name} not listed"


def test_rules_index_lists_the_registry(site: Path) -> None:
    """The rules index has one row per rule: id, name, severity, stage and summary, in order."""
    index = _page(site, "rules")
    rows = []
    for row in re.findall(r"<tr>(.*?)</tr>", index, re.S):
        cells = [_text(cell).strip() for cell in re.findall(r"<td>(.*?)</td>", row, re.S)]
        if cells:
            rows.append(cells)
    expected = [
        [r.id, r.name, r.severity.value, r.stage.value, r.summary.replace("``", "")]
        for r in all_rules()
    ]
    assert rows == expected


def test_rule_docstrings_become_markdown() -> None:
    sys.path.insert(0, str(DOCS / "hooks"))
    try:
        from rule_pages import docstring_markdown
    finally:
        sys.path.remove(str(DOCS / "hooks"))
    doc = 'Summary.\n\nWhy: because.\n\nFailing::\n\n    <joint name="a"/>\n\nPassing::\n\n    x\n'
    assert docstring_markdown(doc).splitlines() == [
        "Summary.",
        "",
        "**Why:** because.",
        "",
        "**Failing:**",
        "",
        "```xml",
        '<joint name="a"/>',
        "```",
        "",
        "**Passing:**",
        "",
        "```text",
        "x",
        "```",
    ]


def test_configuration_keys_formats_exit_codes_and_environment_are_documented() -> None:
    configuration = (DOCS / "configuration.md").read_text(encoding="utf-8")
    for key in sorted(settings_toml._TOP_KEYS | settings_toml._ROBOT_KEYS):
        assert f"`{key}`" in configuration, (
            f"configuration key {key} is not documented: add `{key}` to docs/configuration.md"
        )
    formats = (DOCS / "formats.md").read_text(encoding="utf-8")
    for name in FORMATS:
        assert f"\n### {name}\n" in formats, (
            f"check format {name} has no section: add '### {name}' to docs/formats.md"
        )
    exit_codes = (DOCS / "exit-codes.md").read_text(encoding="utf-8")
    for code in ExitCode:
        assert f"\n| {int(code)} |" in exit_codes, (
            f"exit code {int(code)} is not documented: add a row to docs/exit-codes.md"
        )
    every_page = "\n".join(path.read_text(encoding="utf-8") for path in DOCS.rglob("*.md"))
    source = "\n".join(path.read_text(encoding="utf-8") for path in REPO.glob("jacobcli/**/*.py"))
    variables = set(re.findall(r"\bJACOB_[A-Z][A-Z_]*[A-Z]\b", source))
    assert {"JACOB_UNTRUSTED", "JACOB_DEBUG", budget.TIME_ENV} <= variables
    for variable in sorted(variables):
        assert _named(every_page, variable), (
            f"{variable} is not documented: name it where its option is explained in docs/ "
            "(docs/commands/index.md for a global one)"
        )


def test_pre_commit_hooks_are_documented() -> None:
    hooks = (REPO / ".pre-commit-hooks.yaml").read_text(encoding="utf-8")
    ci = (DOCS / "ci.md").read_text(encoding="utf-8")
    ids = re.findall(r"^- id: (\S+)", hooks, re.M)
    assert ids
    for hook in ids:
        assert f"id: {hook}" in ci, f"pre-commit hook {hook} is not documented in docs/ci.md"


def _readme_setup_commands(text: str) -> list[str]:
    section = text.split("## Set-up", 1)[1].split("\n## ", 1)[0]
    return re.findall(r"```[a-z]*\n(.*?)\n```", section, re.S)


def _text(page_html: str) -> str:
    """The text of a built page (tags dropped, entities decoded): what a reader sees."""
    return html.unescape(re.sub(r"<[^>]+>", "", page_html))


def test_readme_is_the_landing_page(site: Path) -> None:
    """README.md: at most 10 KB, its outputs the site's, its set-up what CI runs, its links live."""
    readme_path = REPO / "README.md"
    assert readme_path.stat().st_size <= 10 * 1024, "README.md is a landing page: at most 10 KB"
    readme = readme_path.read_text(encoding="utf-8")
    home = _text((site / "index.html").read_text(encoding="utf-8"))
    outputs = re.findall(r"```console\n(\$ jacob .*?)\n```", readme, re.S)
    assert len(outputs) >= 3
    for output in outputs:
        assert output in home, (
            f"README.md shows an output the site's home page does not:\n{output}\n"
            "(refresh it: .venv/bin/python docs/hooks/examples.py --write README.md)"
        )
    for target in re.findall(r"\]\((docs/[^)#]+)(?:#[^)]*)?\)", readme):
        assert (REPO / target).is_file(), f"README.md links {target}, which does not exist"
    commands = _readme_setup_commands(readme)
    assert commands == ["make install && .venv/bin/jacob check sample_urdfs/arm7.urdf", "make test"]
    assert _readme_setup_commands((DOCS / "index.md").read_text(encoding="utf-8")) == commands


def test_ci_runs_the_readme_set_up() -> None:
    """``.ci/run`` runs the README's make targets; its jacob command runs (exit 0) on the site."""
    commands = _readme_setup_commands((REPO / "README.md").read_text(encoding="utf-8"))
    ci_lines = {
        line.split("#", 1)[0].strip() for line in (REPO / ".ci" / "run").read_text().splitlines()
    }
    steps = [step.strip() for command in commands for step in command.split("&&")]
    for step in steps:
        if step.startswith("make "):
            assert step in ci_lines, f".ci/run does not run the README's set-up step {step!r}"
        else:
            jacob = step.removeprefix(".venv/bin/")
            assert jacob.startswith("jacob "), step
            home = (DOCS / "index.md").read_text(encoding="utf-8")
            assert f"```jacob-run\n{jacob}\n```" in home, (
                f"the README's set-up command {jacob!r} must be a jacob-run example (exit 0) "
                "on docs/index.md, so the site build proves it passes"
            )


def _one_liner(page: Path) -> str:
    match = re.search(
        r'^python -c "(import jacobcli; .*)"$', page.read_text(encoding="utf-8"), re.M
    )
    assert match, f"{page.name} has no python -c one-liner"
    return match.group(1)


def test_landing_one_liner() -> None:
    code = _one_liner(DOCS / "index.md")
    assert code == _one_liner(REPO / "README.md")
    done = subprocess.run(
        [sys.executable, "-c", code],
        cwd=REPO,
        stdin=subprocess.DEVNULL,
        capture_output=True,
        text=True,
        timeout=hang_guard(120),
        check=False,
    )
    assert done.returncode == 0, done.stderr
    printed = [float(x) for x in re.findall(r"-?\d+(?:\.\d*)?(?:e[-+]?\d+)?", done.stdout)]
    q1, q2, l1, l2 = 0.3, 0.2, 1.0, 0.5
    s1, c1, s12, c12 = math.sin(q1), math.cos(q1), math.sin(q1 + q2), math.cos(q1 + q2)
    expected: list[list[float]] = [
        [-l1 * s1 - l2 * s12, -l2 * s12],
        [l1 * c1 + l2 * c12, l2 * c12],
        [0, 0],
        [0, 0],
        [0, 0],
        [1, 1],
    ]
    assert printed == pytest.approx([x for row in expected for x in row], abs=1e-6)
