"""xacrokit: a fast, safe, drop-in XACRO processor, byte-identical to ros/xacro 2.1.1."""

__version__ = "0.1.0"

__all__ = ["Diagnostic", "Options", "Result", "XacroError", "expand_file", "expand_string",
           "process_file", "process_string", "__version__"]

_EXPORTS = {"Options": "api", "Result": "api", "expand_file": "api", "expand_string": "api",
            "process_file": "api", "process_string": "api", "Diagnostic": "errors",
            "XacroError": "errors"}


def __getattr__(name: str) -> object:
    # The API is imported on first use, so `xacro` (and a cache hit) starts without the expander.
    module = _EXPORTS.get(name)
    if module is None:
        raise AttributeError(f"module 'xacrokit' has no attribute '{name}'")
    # __import__, not importlib.import_module: the importlib package imports `warnings`
    import sys
    __import__(f"xacrokit.{module}")
    return getattr(sys.modules[f"xacrokit.{module}"], name)


def __dir__() -> list[str]:
    return sorted(__all__)
