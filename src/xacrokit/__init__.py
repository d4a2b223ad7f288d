"""xacrokit: a fast, safe, drop-in XACRO processor, byte-identical to ros/xacro 2.1.1."""

from .api import Options, Result, expand_file, expand_string, process_file, process_string
from .errors import Diagnostic, XacroError

__version__ = "0.1.0"

__all__ = ["Diagnostic", "Options", "Result", "XacroError", "expand_file", "expand_string",
           "process_file", "process_string", "__version__"]
