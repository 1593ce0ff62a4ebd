"""jacob's benchmark suite: ``make bench`` (or ``.venv/bin/python bench/run.py [--quick]``).

Every target is measured next to its anchor in the same run (``python -c pass``, ``python -c
"import pinocchio"``, Pinocchio's Jacobian call, a naive Python finite-difference loop), rounds
interleaved so machine load affects both alike; each section is imported only when it runs.
Prints tables of medians, ratios and peak RSS (``/usr/bin/time -f %M``, else ``os.wait4``); it
never fails on a slow machine (the ``ok`` column says what missed its target).
"""

from __future__ import annotations

import argparse
import os
import sys
import time

from common import print_table

SECTIONS = ("startup", "kernel", "api", "batch", "corpus", "gate", "scale")


def _arguments(argv: list[str] | None) -> argparse.Namespace:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="1 repetition, few configurations")
    parser.add_argument("--repetitions", type=int, help="rounds per measurement (default 7)")
    parser.add_argument("--only", choices=SECTIONS, action="append", help="sections to run")
    parser.add_argument(
        "--scale-files", type=int, help="files of the generated repository (default 1000)"
    )
    parser.add_argument(
        "--unset-openblas-hints",
        action="store_true",
        help="run the child processes without OPENBLAS_CORETYPE and OPENBLAS_L2_SIZE",
    )
    return parser.parse_args(argv)


def main(argv: list[str] | None = None) -> int:
    """Run the selected sections and print their tables."""
    args = _arguments(argv)
    repetitions = args.repetitions or (1 if args.quick else 7)
    sections = args.only or list(SECTIONS)
    env = None
    if args.unset_openblas_hints:
        env = {
            k: v
            for k, v in os.environ.items()
            if k not in ("OPENBLAS_CORETYPE", "OPENBLAS_L2_SIZE")
        }
    hints = {k: os.environ[k] for k in ("OPENBLAS_CORETYPE", "OPENBLAS_L2_SIZE") if k in os.environ}
    print(
        f"jacob bench: {repetitions} repetitions, {os.cpu_count()} CPUs, load average "
        f"{os.getloadavg()[0]:.1f}, OpenBLAS hints {hints or 'none'}"
        + (" (unset for the children)" if env is not None else "")
    )
    started = time.perf_counter()
    if "startup" in sections:
        import startup

        tiago = 3 if args.quick else 1000
        print_table("Start-up and whole commands", startup.run(repetitions, tiago, env))
    if "kernel" in sections:
        import kernel

        calls = 2 if args.quick else 200
        print_table("Finite-difference check, per configuration", kernel.run(repetitions, calls))
    if "api" in sections:
        import api

        count = 20 if args.quick else 2000
        print_table("Python API Jacobians, per configuration", api.run(repetitions, count))
    if "batch" in sections:
        import batch

        counts = (3, 6) if args.quick else (1000, 10000)
        print_table("Batch --q-file", batch.run(repetitions, counts))
    if "corpus" in sections:
        import corpus

        limit = 1 if args.quick else None
        print_table(
            "jacob check over example-robot-data",
            corpus.run(repetitions if args.quick else min(repetitions, 3), limit),
        )
    if "gate" in sections:
        import gate

        print_table("jacob check on one file", gate.run(min(repetitions, 5), args.quick))
    if "scale" in sections:
        import scale

        count = args.scale_files or (8 if args.quick else 1000)
        print_table("A generated repository", scale.run(1, count))
    took = time.perf_counter() - started
    print(f"\nload average at the end {os.getloadavg()[0]:.1f}; the bench took {took:.0f} s")
    return 0


if __name__ == "__main__":
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    sys.exit(main())
