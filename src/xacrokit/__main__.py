"""`python -m xacrokit`: the xacrokit command."""

from .cli import main

raise SystemExit(main())
