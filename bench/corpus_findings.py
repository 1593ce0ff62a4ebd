"""Count `jacob check` findings per rule and severity over a corpus (default: example-robot-data).

Usage: python bench/corpus_findings.py [FILE_OR_DIR ...] [-- extra jacob check args]
Runs one ``jacob check -F json --exit-zero`` over the targets and prints one line per (rule,
severity) and the totals; never fails. Used to measure rule noise
before and after a change (issue 11, "Noise on the corpus").
"""

from __future__ import annotations

import collections
import importlib.metadata
import json
import subprocess
import sys
from pathlib import Path


def erd_robots() -> Path:
    """example-robot-data's robots directory (installed as a test dependency)."""
    dist = importlib.metadata.distribution("example-robot-data")
    for file in dist.files or ():
        parts = file.parts
        if "robots" in parts and parts[parts.index("robots") - 1] == "example-robot-data":
            return Path(str(dist.locate_file(Path(*parts[: parts.index("robots") + 1]))))
    raise SystemExit("example-robot-data is not installed")


def main(argv: list[str]) -> None:
    extra = argv[argv.index("--") + 1 :] if "--" in argv else []
    targets = argv[: argv.index("--")] if "--" in argv else argv
    if not targets:  # every .urdf of example-robot-data, as issue 11 counted them
        targets = [str(path) for path in sorted(erd_robots().rglob("*.urdf"))]
    jacob = str(Path(sys.executable).with_name("jacob"))
    run = subprocess.run(
        [jacob, "check", "-F", "json", "--exit-zero", *extra, "--", *targets],
        capture_output=True,
        text=True,
        check=False,
    )
    report = json.loads(run.stdout)
    counts: collections.Counter[tuple[str, str, str]] = collections.Counter()
    for result in report["result"]["files"]:
        for finding in result["findings"]:
            counts[(finding["id"], finding["name"], finding["severity"])] += 1
    print(f"{len(report['result']['files'])} files")
    for (rule_id, name, severity), count in sorted(counts.items()):
        print(f"{rule_id} {name:36} {severity:8} {count}")
    totals: collections.Counter[str] = collections.Counter()
    for (_, _, severity), count in counts.items():
        totals[severity] += count
    print("totals:", dict(sorted(totals.items())))


if __name__ == "__main__":
    main(sys.argv[1:])
