"""Package resolution for `$(find pkg)` without ROS: explicit map, ament index, ROS_PACKAGE_PATH, workspace."""

from __future__ import annotations

import os
TYPE_CHECKING = False   # typing is not imported at run time: start-up cost
if TYPE_CHECKING:
    from typing import Mapping

RESOURCE_INDEX = os.path.join("share", "ament_index", "resource_index", "packages")
_NAME_START = frozenset("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789")
_NAME_CHARS = "".join(sorted(_NAME_START)) + "_-"
_SKIP_MARKERS = ("CATKIN_IGNORE", "COLCON_IGNORE", "AMENT_IGNORE")
MAX_SCAN_DEPTH = 8


def valid_package_name(name: str) -> bool:
    """Two or more ASCII letters, digits, '_' or '-', not starting with '_' or '-' (ament's rule)."""
    # strip() takes away every character of the set from both ends: nothing is left of a name
    # made of them alone (one C call, where a loop over the characters costs one step each)
    return len(name) >= 2 and name[0] in _NAME_START and not name.strip(_NAME_CHARS)


class PackageNotFound(LookupError):
    """No source knows the package; `searched` says where we looked, in order."""

    def __init__(self, name: str, searched: list[str]) -> None:
        self.name = name
        self.searched = searched
        super().__init__(f"package '{name}' not found")


class InvalidPackageName(ValueError):
    pass


class PackageResolver:
    """Finds package folders the way ROS users expect, in a fixed order.

    1. explicit `NAME=DIR` mappings (`--package`, API `packages=`);
    2. the ament index in `AMENT_PREFIX_PATH` (answering `<prefix>/share/<pkg>`, as ROS 2 does);
    3. `ROS_PACKAGE_PATH` (folders scanned for `package.xml`, first match wins, as ROS 1 does);
    4. the workspace around the input file: its enclosing package and that package's siblings.
    """

    def __init__(self, explicit: Mapping[str, str] | None = None,
                 environ: Mapping[str, str] | None = None,
                 input_file: str | None = None,
                 use_environment: bool = True) -> None:
        self.explicit = {k: os.fspath(v) for k, v in (explicit or {}).items()}
        self.environ = os.environ if environ is None else environ
        self.input_file = input_file
        self.use_environment = use_environment
        self._scans: dict[str, dict[str, str]] = {}
        self.resolved: dict[str, str] = {}   # every answer given, for caches and reports

    def find(self, name: str) -> str:
        if name in self.resolved:
            return self.resolved[name]
        path = self._find(name)
        self.resolved[name] = path
        return path

    def _find(self, name: str) -> str:
        searched: list[str] = []
        if name in self.explicit:
            return self.explicit[name]
        if not valid_package_name(name):
            raise InvalidPackageName(f"'{name}' is not a valid package name")
        searched.append("--package mappings" + (f" ({', '.join(sorted(self.explicit))})"
                                                 if self.explicit else " (none given)"))
        if self.use_environment:
            found = self._ament(name, searched)
            if found:
                return found
            found = self._ros_package_path(name, searched)
            if found:
                return found
        found = self._workspace(name, searched)
        if found:
            return found
        raise PackageNotFound(name, searched)

    def _ament(self, name: str, searched: list[str]) -> str | None:
        value = self.environ.get("AMENT_PREFIX_PATH", "")
        prefixes = [p for p in value.split(os.pathsep) if p]
        if not prefixes:
            searched.append("AMENT_PREFIX_PATH (not set)")
            return None
        for prefix in prefixes:
            if os.path.isfile(os.path.join(prefix, RESOURCE_INDEX, name)):
                return os.path.join(prefix, "share", name)
        searched.append(f"the ament index in AMENT_PREFIX_PATH ({', '.join(prefixes)})")
        return None

    def _ros_package_path(self, name: str, searched: list[str]) -> str | None:
        value = self.environ.get("ROS_PACKAGE_PATH", "")
        roots = [p for p in value.split(os.pathsep) if p]
        if not roots:
            searched.append("ROS_PACKAGE_PATH (not set)")
            return None
        for root in roots:
            found = self._scan(root).get(name)
            if found:
                return found
        searched.append(f"ROS_PACKAGE_PATH ({', '.join(roots)})")
        return None

    def _workspace(self, name: str, searched: list[str]) -> str | None:
        if not self.input_file:
            return None
        package = enclosing_package(os.path.dirname(os.path.abspath(self.input_file)))
        if package is None:
            searched.append("the workspace around the input file (no package.xml above it)")
            return None
        if package_name(package) == name:
            return package
        workspace = os.path.dirname(package)
        found = self._scan(workspace).get(name)
        if found:
            return found
        searched.append(f"the workspace around the input file ({workspace})")
        return None

    def _scan(self, root: str) -> dict[str, str]:
        if root not in self._scans:
            self._scans[root] = scan_packages(root)
        return self._scans[root]


def enclosing_package(folder: str) -> str | None:
    """The nearest folder at or above `folder` that holds a package.xml."""
    while True:
        if os.path.isfile(os.path.join(folder, "package.xml")):
            return folder
        parent = os.path.dirname(folder)
        if parent == folder:
            return None
        folder = parent


def scan_packages(root: str, depth: int = MAX_SCAN_DEPTH) -> dict[str, str]:
    """Package name -> folder for every package.xml below `root` (packages do not nest)."""
    found: dict[str, str] = {}
    if depth < 0 or not os.path.isdir(root):
        return found
    try:
        entries = sorted(os.listdir(root))
    except OSError:
        return found
    if any(marker in entries for marker in _SKIP_MARKERS):
        return found
    if "package.xml" in entries:
        name = package_name(root)
        if name:
            found[name] = root
        return found
    for entry in entries:
        if entry.startswith("."):
            continue
        path = os.path.join(root, entry)
        if os.path.isdir(path):
            for key, value in scan_packages(path, depth - 1).items():
                found.setdefault(key, value)
    return found


class _NameRead(Exception):
    """The top-level <name> has ended: the rest of package.xml is not needed."""


def package_name(folder: str) -> str | None:
    """The <name> declared in folder/package.xml (the folder name when it cannot be read).

    Reading stops where the top-level <name> ends (near the top, in practice), so scanning a
    workspace does not parse every manifest whole; what follows it is not looked at.
    """
    import pyexpat as expat   # only when a workspace is scanned (xml.parsers.expat re-exports it)
    path = os.path.join(folder, "package.xml")
    parser = expat.ParserCreate()
    depth = 0
    in_name = False
    pieces: list[str] = []

    def start(tag: str, attrs: dict) -> None:
        nonlocal depth, in_name
        depth += 1
        in_name = tag == "name" and depth == 2

    def end(tag: str) -> None:
        nonlocal depth, in_name
        if in_name:
            raise _NameRead()
        depth -= 1

    def text(data: str) -> None:
        if in_name:
            pieces.append(data)

    parser.StartElementHandler = start
    parser.EndElementHandler = end
    parser.CharacterDataHandler = text
    try:
        with open(path, "rb") as handle:
            parser.ParseFile(handle)
    except _NameRead:
        pass
    except (OSError, expat.ExpatError):
        return os.path.basename(folder)
    name = "".join(pieces).strip()
    return name or os.path.basename(folder)
