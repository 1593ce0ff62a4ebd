"""Allow ``python -m jacobcli``."""

from jacobcli.cli.main import main, own_process

if __name__ == "__main__":
    own_process()
    raise SystemExit(main())
