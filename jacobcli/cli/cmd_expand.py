"""``jacob expand``: print the URDF jacob checks (the xacro expansion), for debugging xacro."""

from __future__ import annotations

from jacobcli.cli.options import CommonArgs, shared_options


@shared_options(frame=False, configuration=False)
def expand_command(common: CommonArgs) -> int:
    """Print the URDF text jacob checks: a xacro file expanded as ``check`` expands it.

    The same input options as every command apply (``--xacro-arg``, ``--xacro-env``,
    ``--package``, ``--package-path``, ``--untrusted``). What loading learnt (packages found
    twice, environment variables xacro read, structural problems) goes to stderr as warnings;
    the text is printed even when the robot it describes is invalid.
    """
    import sys

    from jacobcli.cli import runtime
    from jacobcli.errors import UsageError
    from jacobcli.loading.loader import LOAD_NOTE_RULES, load_description

    if common.json:
        raise UsageError("expand prints the URDF itself; --format json is not supported")
    description = load_description(common.load_options(), raise_on_error=False)
    notes = []
    for problem in description.problems:
        if problem.rule_id in LOAD_NOTE_RULES or problem.severity == "error":
            file, line = description.locate(problem.line)
            where = f"{file}:{line}: " if line else ""
            notes.append(f"{where}{problem.message} [{problem.rule_id} {problem.rule_name}]")
    runtime.warn(common, notes, file=description.display_name)
    text = description.urdf_text
    sys.stdout.write(text if text.endswith("\n") else text + "\n")
    sys.stdout.flush()
    return 0
