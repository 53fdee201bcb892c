"""``python -m floatdock`` runs the command line interface."""

from floatdock.cli import main

raise SystemExit(main())
