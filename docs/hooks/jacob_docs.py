"""mkdocs hook: the parts of jacob's documentation that are read from the program itself.

- ``<!-- jacob:options NAME -->``: the usage, options, choices, defaults and help of
  ``jacob NAME``, from the click command the CLI builds (:mod:`cli_reference`);
  ``<!-- jacob:global-options -->`` the root command's, ``<!-- jacob:commands -->`` the list.
- ``<!-- jacob:rules -->``: the table of every rule; one page per rule is generated from the
  registry (:mod:`rule_pages`) and added to the navigation under "Rules".
- ``<!-- jacob:schemas -->``: every JSON Schema shipped in ``jacobcli/schema/``.
- ```` ```jacob-run ```` fences: commands run at build time, output captured (:mod:`examples`).

Nothing is fetched: the build works offline once the ``docs`` extra is installed.
"""

from __future__ import annotations

import json
import re
import sys
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent))

import cli_reference
import examples
import rule_pages
from mkdocs.exceptions import PluginError
from mkdocs.structure.files import File, Files

ROOT = Path(__file__).resolve().parents[2]
SCHEMAS = ROOT / "jacobcli" / "schema"
_MARKER = re.compile(r"<!-- jacob:(?P<what>[a-z-]+)(?: (?P<argument>[^ ]+))? -->")
_runner: examples.Runner | None = None


def on_config(config: Any) -> Any:
    """Add the generated rule pages to the "Rules" section of the navigation."""
    for item in config["nav"] or []:
        if isinstance(item, dict) and "Rules" in item:
            item["Rules"] = [*item["Rules"], *rule_pages.nav_entries()]
            return config
    raise PluginError("mkdocs.yml: the nav has no 'Rules' section for the rule pages")


def on_files(files: Files, config: Any) -> Files:
    """Generate the rule pages; start every runnable example of the site."""
    global _runner
    for rule in rule_pages.rules():
        files.append(
            File.generated(config, rule_pages.page_path(rule), content=rule_pages.page(rule, ROOT))
        )
    _runner = examples.Runner(ROOT)
    for file in files.documentation_pages():
        if file.abs_src_path:
            _runner.start(Path(file.abs_src_path).read_text(encoding="utf-8"))
    return files


def on_page_markdown(markdown: str, page: Any, config: Any, files: Files) -> str:
    """Expand the markers and run the examples of one page."""

    def expand(match: re.Match[str]) -> str:
        what, argument = match["what"], match["argument"]
        try:
            if what == "options" and argument:
                return cli_reference.command_reference(argument)
            if what == "global-options":
                return cli_reference.global_reference()
            if what == "commands":
                return cli_reference.commands_table(argument or "")
            if what == "rules":
                return rule_pages.index_table()
            if what == "schemas":
                return schemas()
        except KeyError as error:
            raise PluginError(f"{page.file.src_uri}: {error.args[0]}") from None
        raise PluginError(f"{page.file.src_uri}: unknown marker {match.group(0)}")

    markdown = _MARKER.sub(expand, markdown)
    assert _runner is not None
    try:
        return _runner.render(markdown, page.file.src_uri)
    except (RuntimeError, ValueError) as error:
        raise PluginError(str(error)) from None


def on_post_build(config: Any) -> None:
    """Stop the example runner."""
    if _runner is not None:
        _runner.close()


def schemas() -> str:
    """Each shipped JSON Schema: its file, title, ``$id`` and whole text (collapsed)."""
    parts = []
    for path in sorted(SCHEMAS.glob("*.json")):
        text = path.read_text(encoding="utf-8")
        schema = json.loads(text)
        body = "\n".join("    " + line for line in text.rstrip().splitlines())
        parts += [
            f"### `{path.name}`",
            "",
            f"- title: {cli_reference.cell(str(schema.get('title', '')))}",
            f"- `$id`: `{schema.get('$id', '')}`",
            f"- `$schema`: `{schema.get('$schema', '')}`",
            f"- shipped as `jacobcli/schema/{path.name}` (package data)",
            "",
            f'??? note "{path.name}"',
            "",
            "    ```json",
            body,
            "    ```",
            "",
        ]
    return "\n".join(parts)
