"""`python -m xacrokit`: the xacrokit command."""

import sys

from .cli import command, main

command(main, sys.argv[1:])
