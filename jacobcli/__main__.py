"""Allow ``python -m jacobcli``."""

from jacobcli.cli.main import main

if __name__ == "__main__":
    raise SystemExit(main())
