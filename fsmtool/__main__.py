"""Entry point for ``python -m fsmtool``."""

from fsmtool.cli.main import main

raise SystemExit(main())
