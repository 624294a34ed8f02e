"""``python -m skcopula``: the command line."""

from .experiments.cli import main

if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(main())
