"""The GitHub Action (``action.yml``) run step by step as the runner would, and the problem
matcher for ``--format concise`` against real output.

Each ``run:`` step's script runs in bash the way GitHub runs ``shell: bash``
(``bash --noprofile --norc -eo pipefail FILE``) in the workspace, with ``GITHUB_STEP_SUMMARY``,
``GITHUB_OUTPUT``, ``GITHUB_PATH``, ``GITHUB_WORKSPACE``, ``GITHUB_ACTION_PATH`` and
``RUNNER_TEMP`` set to temporary files and directories, ``${{ }}`` expressions of the step's
``env`` substituted, and ``GITHUB_PATH`` entries prepended to ``PATH`` for the later steps.
The install step gets a stand-in interpreter whose ``-m venv`` makes a virtualenv holding this
test run's ``jacob`` and whose ``pip`` only records what it was asked (the real install of the
checkout is ``make test-lowest``); everything else is the real jacob.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path
from typing import Any, NamedTuple

import pytest
import yaml
from conftest import REPO, SAMPLES

ACTION = yaml.safe_load((REPO / "action.yml").read_text(encoding="utf-8"))
MATCHER = json.loads((REPO / ".github" / "jacob-problem-matcher.json").read_text("utf-8"))
EXPRESSION = re.compile(r"\$\{\{\s*(.*?)\s*\}\}")
JACOB = Path(sys.executable).with_name("jacob")
FAKE_PYTHON = """#!/usr/bin/env bash
# Stands in for python3: "-m venv DIR" makes DIR/bin with this run's jacob and a python
# whose "-m pip ..." is only logged.
if [ "$1" = "-m" ] && [ "$2" = "venv" ]; then
  mkdir -p "$3/bin"
  cp %(venv_python)s "$3/bin/python"
  ln -s %(jacob)s "$3/bin/jacob"
  exit 0
fi
exec %(python)s "$@"
"""
VENV_PYTHON = """#!/usr/bin/env bash
if [ "$1" = "-m" ] && [ "$2" = "pip" ]; then echo "$@" >> %(log)s; exit 0; fi
exec %(python)s "$@"
"""


class StepRun(NamedTuple):
    """What one step did: exit code, output, and the outputs it set."""

    code: int
    stdout: str
    stderr: str
    outputs: dict[str, str]


class Runner:
    """A GitHub runner for this action's composite steps, on this machine."""

    def __init__(self, workspace: Path, temp: Path, inputs: dict[str, str]) -> None:
        self.workspace, self.temp = workspace, temp
        defaults = {name: spec.get("default", "") for name, spec in ACTION["inputs"].items()}
        unknown = set(inputs) - set(defaults)
        assert not unknown, f"no such inputs: {unknown}"
        self.inputs = {**defaults, **inputs}
        self.summary = temp / "step_summary.md"
        self.github_path = temp / "github_path"
        self.summary.write_text("")
        self.github_path.write_text("")
        self.steps: dict[str, dict[str, str]] = {}
        self.log = temp / "pip.log"

    def value(self, expression: str) -> str:
        """The value of a ``${{ }}`` expression (the names this action uses)."""
        scope, _, rest = expression.partition(".")
        if scope == "inputs":
            return self.inputs[rest]
        if expression == "github.action_path":
            return str(REPO)
        if scope == "steps":
            step, _, output = rest.partition(".outputs.")
            return self.steps.get(step, {}).get(output, "")
        raise AssertionError(f"unexpected expression {expression!r}")

    def substitute(self, text: str) -> str:
        return EXPRESSION.sub(lambda m: self.value(m.group(1)), text)

    def condition(self, text: str) -> bool:
        """``if:`` as this action writes it: ``!cancelled() && steps.X.outputs.Y != ''``."""
        inner = EXPRESSION.fullmatch(text.strip())
        body = inner.group(1) if inner else text
        verdict = True
        for term in (t.strip() for t in body.split("&&")):
            if term == "!cancelled()":
                continue
            match = re.fullmatch(r"([\w.-]+) != ''", term)
            assert match, f"unexpected condition {term!r}"
            verdict = verdict and self.value(match.group(1)) != ""
        return verdict

    def environment(self, step: dict[str, Any], output: Path) -> dict[str, str]:
        path_entries = [p for p in self.github_path.read_text().splitlines() if p]
        env = {
            key: value
            for key, value in os.environ.items()
            if not key.startswith(("GITHUB_", "JACOB_", "CI_", "RUNNER_"))
        }
        env.update(
            PATH=os.pathsep.join([*reversed(path_entries), env.get("PATH", "")]),
            GITHUB_ACTIONS="true",
            GITHUB_WORKSPACE=str(self.workspace),
            GITHUB_ACTION_PATH=str(REPO),
            GITHUB_STEP_SUMMARY=str(self.summary),
            GITHUB_OUTPUT=str(output),
            GITHUB_PATH=str(self.github_path),
            RUNNER_TEMP=str(self.temp),
        )
        env.update({k: self.substitute(str(v)) for k, v in step.get("env", {}).items()})
        return env

    def run(self, step: dict[str, Any]) -> StepRun:
        assert step["shell"] == "bash"
        script = self.temp / f"step-{len(self.steps)}.sh"
        script.write_text(step["run"], encoding="utf-8")
        output = self.temp / f"output-{len(self.steps)}"
        output.write_text("")
        done = subprocess.run(
            ["bash", "--noprofile", "--norc", "-eo", "pipefail", str(script)],
            cwd=self.workspace,
            env=self.environment(step, output),
            capture_output=True,
            text=True,
            timeout=600 * float(os.environ.get("JACOB_TEST_TIME_FACTOR", "1")),
        )
        outputs = dict(
            line.split("=", 1) for line in output.read_text().splitlines() if "=" in line
        )
        self.steps[step.get("id", f"step{len(self.steps)}")] = outputs
        return StepRun(done.returncode, done.stdout, done.stderr, outputs)

    def fake_python(self) -> str:
        names = {"log": self.log, "python": sys.executable, "jacob": JACOB}
        venv_python = self.temp / "venv-python"
        venv_python.write_text(VENV_PYTHON % names)
        fake = self.temp / "fake-python3"
        fake.write_text(FAKE_PYTHON % {**names, "venv_python": venv_python})
        for script in (venv_python, fake):
            script.chmod(0o755)
        return str(fake)


def steps() -> list[dict[str, Any]]:
    return ACTION["runs"]["steps"]


def run_action(workspace: Path, temp: Path, **inputs: str) -> tuple[Runner, list[StepRun]]:
    """Run every step as GitHub would: stop at the first failure, except steps whose ``if``
    holds regardless (``!cancelled()``)."""
    runner = Runner(workspace, temp, inputs)
    runner.inputs["python"] = runner.fake_python()
    results: list[StepRun] = []
    failed = False
    for step in steps():
        condition = step.get("if")
        if (failed and "!cancelled()" not in str(condition)) or (
            condition and not runner.condition(str(condition))
        ):
            continue
        if "uses" in step:  # not runnable here: record what it would be given
            with_ = {k: runner.substitute(str(v)) for k, v in step.get("with", {}).items()}
            results.append(StepRun(0, f"USES {step['uses']} {json.dumps(with_)}", "", {}))
            continue
        result = runner.run(step)
        results.append(result)
        failed = failed or result.code != 0
    return runner, results


@pytest.fixture
def workspace(tmp_path: Path) -> Path:
    """A repository with one broken robot (under a non-ASCII name, in a directory with a
    space) and one that passes."""
    root = tmp_path / "workspace"
    (root / ".git").mkdir(parents=True)
    broken = root / "my robots"
    broken.mkdir()
    shutil.copy(SAMPLES / "broken" / "zero_axis.urdf", broken / "a€b.urdf")
    shutil.copy(SAMPLES / "planar_2r.urdf", root / "planar_2r.urdf")
    return root


@pytest.fixture
def temp(tmp_path: Path) -> Path:
    directory = tmp_path / "runner_temp"
    directory.mkdir()
    return directory


def test_action_metadata() -> None:
    assert ACTION["runs"]["using"] == "composite"
    assert {"paths", "args", "sarif"} <= set(ACTION["inputs"])
    for step in steps():
        if "run" in step:  # inputs reach scripts through env only: no ${{ }} inside them
            assert "${{" not in step["run"], step["name"]
    (upload,) = [s for s in steps() if "uses" in s]
    assert upload["uses"].startswith("github/codeql-action/upload-sarif@")


def test_findings_annotate_summarise_and_upload_sarif(workspace: Path, temp: Path) -> None:
    runner, results = run_action(
        workspace, temp, paths='"my robots" planar_2r.urdf', sarif="jacob.sarif"
    )
    install, check, upload = results
    assert install.code == 0, install.stderr
    logged = runner.log.read_text()
    assert "-m pip install" in logged and str(REPO) in logged  # the action's own checkout
    assert check.code == 1, check.stderr
    lines = check.stdout.splitlines()
    assert lines[0] == f"::add-matcher::{REPO}/.github/jacob-problem-matcher.json"
    assert any(
        line.startswith("::error file=my robots/a€b.urdf,line=32,title=J111 zero-axis::")
        for line in lines
    )
    assert "::remove-matcher owner=jacob::" in lines
    assert check.outputs == {"exit-code": "1", "sarif": "jacob.sarif"}
    summary = runner.summary.read_text(encoding="utf-8")
    assert summary.startswith("## ❌ jacob check: Found 1 error")
    assert "#### my robots/a€b.urdf (1 finding)" in summary
    assert "| Files checked | 2 |" in summary
    log = json.loads((workspace / "jacob.sarif").read_text(encoding="utf-8"))
    (result,) = log["runs"][0]["results"]
    location = result["locations"][0]["physicalLocation"]["artifactLocation"]
    assert location == {"uri": "my%20robots/a%E2%82%ACb.urdf", "uriBaseId": "%SRCROOT%"}
    assert upload.stdout.startswith("USES github/codeql-action/upload-sarif@")
    assert '"sarif_file": "jacob.sarif"' in upload.stdout


def test_clean_run_passes_without_sarif(workspace: Path, temp: Path) -> None:
    runner, results = run_action(workspace, temp, paths="planar_2r.urdf")
    assert [r.code for r in results] == [0, 0]  # no SARIF: the upload step does not run
    assert results[1].outputs == {"exit-code": "0"}
    assert runner.summary.read_text(encoding="utf-8").startswith("## ✅ jacob check: All checks")


def test_args_reach_jacob_and_a_usage_error_is_summarised(workspace: Path, temp: Path) -> None:
    runner, results = run_action(
        workspace, temp, paths="planar_2r.urdf", args="--fail-on 'no such level'", sarif="x.sarif"
    )
    check = results[1]
    assert check.code == 2 and "no such level" in check.stderr
    assert check.outputs == {"exit-code": "2"}  # no SARIF written: nothing to upload
    assert len(results) == 2
    assert "did not finish (exit 2)" in runner.summary.read_text(encoding="utf-8")


def test_problem_matcher_matches_real_concise_output(workspace: Path) -> None:
    (matcher,) = MATCHER["problemMatcher"]
    (pattern,) = matcher["pattern"]
    regexp = re.compile(pattern["regexp"])
    (workspace / "bad.urdf").write_text("<robot name='r'><link name='a'></joint></robot>\n")
    done = subprocess.run(
        [str(JACOB), "check", "my robots", "bad.urdf", "--format", "concise", "--no-config"],
        cwd=workspace,
        capture_output=True,
        text=True,
        timeout=600,
    )
    lines = done.stdout.splitlines()
    findings = [line for line in lines if " [error] " in line or " [warning] " in line]
    assert len(findings) == 2, done.stdout
    matches = {m.group(pattern["file"]): m for m in map(regexp.match, findings) if m}
    assert set(matches) == {"my robots/a€b.urdf", "bad.urdf"}
    zero = matches["my robots/a€b.urdf"]
    assert zero.group(pattern["line"]) == "32" and zero.group(pattern["column"]) == "1"
    assert zero.group(pattern["code"]) == "J111"
    assert zero.group(pattern["severity"]) == "error"
    assert zero.group(pattern["message"]).startswith("revolute joint 'joint2'")
    assert not regexp.match(lines[-1])  # the summary line is no problem
    no_line = regexp.match("urdf/x:y.urdf: J126 [warning] two <axis> (duplicate-joint-element)")
    assert no_line and no_line.group(1) == "urdf/x:y.urdf" and no_line.group(2) is None
    assert not regexp.match("a.urdf:3:1: J303 [info] note (ill-conditioned-at-neutral)")
