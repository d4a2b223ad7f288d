"""Unit tests for xacrokit.packages: `$(find pkg)` resolution without ROS."""

from __future__ import annotations

import os
import re
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from xacrokit.packages import (InvalidPackageName, PackageNotFound, PackageResolver,
                               enclosing_package, package_name, scan_packages, valid_package_name)


def make_package(folder: Path, name: str | None = None) -> Path:
    """A folder with a package.xml declaring `name` (the folder's name by default)."""
    folder.mkdir(parents=True, exist_ok=True)
    declared = name if name is not None else folder.name
    (folder / "package.xml").write_text(
        f'<?xml version="1.0"?>\n<package format="3">\n  <name>{declared}</name>\n'
        f"  <version>1.0.0</version>\n</package>\n")
    return folder


def make_ament_prefix(prefix: Path, *names: str) -> Path:
    """An install prefix whose ament index lists `names`."""
    index = prefix / "share" / "ament_index" / "resource_index" / "packages"
    index.mkdir(parents=True, exist_ok=True)
    for name in names:
        (index / name).write_text("")
        (prefix / "share" / name).mkdir(parents=True, exist_ok=True)
    return prefix


def resolver(environ: dict[str, str] | None = None, **kwargs: object) -> PackageResolver:
    """A resolver that never sees the real environment."""
    return PackageResolver(environ=environ or {}, **kwargs)   # type: ignore[arg-type]


# -- each source ------------------------------------------------------------------------------

def test_explicit_mapping(tmp_path: Path) -> None:
    """An explicit NAME=DIR mapping answers DIR as given (paths are converted to text)."""
    r = resolver(explicit={"robot": tmp_path / "robot"})
    assert r.find("robot") == os.fspath(tmp_path / "robot")


def test_ament_index_answers_prefix_share_name(tmp_path: Path) -> None:
    """A package in the ament index resolves to <prefix>/share/<pkg>."""
    prefix = make_ament_prefix(tmp_path / "install", "robot_description")
    r = resolver({"AMENT_PREFIX_PATH": str(prefix)})
    assert r.find("robot_description") == os.path.join(str(prefix), "share", "robot_description")


def test_ament_index_first_prefix_wins(tmp_path: Path) -> None:
    """With several prefixes, the first one that indexes the package wins."""
    first = make_ament_prefix(tmp_path / "first", "other")
    second = make_ament_prefix(tmp_path / "second", "robot")
    third = make_ament_prefix(tmp_path / "third", "robot")
    r = resolver({"AMENT_PREFIX_PATH": os.pathsep.join([str(first), str(second), str(third)])})
    assert r.find("robot") == os.path.join(str(second), "share", "robot")


def test_ament_index_needs_the_marker_file(tmp_path: Path) -> None:
    """A share/<pkg> folder without an index entry is not a package."""
    prefix = make_ament_prefix(tmp_path / "install")
    (prefix / "share" / "robot").mkdir()
    with pytest.raises(PackageNotFound):
        resolver({"AMENT_PREFIX_PATH": str(prefix)}).find("robot")


def test_ros_package_path_uses_declared_name(tmp_path: Path) -> None:
    """ROS 1 semantics: the package's name is the <name> in package.xml, not the folder's."""
    make_package(tmp_path / "src" / "folder_name", "real_name")
    r = resolver({"ROS_PACKAGE_PATH": str(tmp_path / "src")})
    assert r.find("real_name") == str(tmp_path / "src" / "folder_name")
    with pytest.raises(PackageNotFound):
        r.find("folder_name")


def test_ros_package_path_finds_nested_folders(tmp_path: Path) -> None:
    """Packages are found at any depth below a ROS_PACKAGE_PATH folder."""
    make_package(tmp_path / "src" / "group" / "sub" / "deep_pkg")
    r = resolver({"ROS_PACKAGE_PATH": str(tmp_path / "src")})
    assert r.find("deep_pkg") == str(tmp_path / "src" / "group" / "sub" / "deep_pkg")


def test_ros_package_path_first_root_wins(tmp_path: Path) -> None:
    """With the same package in two roots, the first root in the path wins."""
    make_package(tmp_path / "a" / "pkg")
    make_package(tmp_path / "b" / "pkg")
    r = resolver({"ROS_PACKAGE_PATH": os.pathsep.join([str(tmp_path / "b"), str(tmp_path / "a")])})
    assert r.find("pkg") == str(tmp_path / "b" / "pkg")


def test_ros_package_path_root_may_be_a_package(tmp_path: Path) -> None:
    """A ROS_PACKAGE_PATH entry that is itself a package is found."""
    make_package(tmp_path / "single")
    r = resolver({"ROS_PACKAGE_PATH": str(tmp_path / "single")})
    assert r.find("single") == str(tmp_path / "single")


def test_packages_do_not_nest(tmp_path: Path) -> None:
    """A package.xml below another package is not scanned (the outer one is a leaf)."""
    outer = make_package(tmp_path / "src" / "outer")
    make_package(outer / "inner")
    found = scan_packages(str(tmp_path / "src"))
    assert found == {"outer": str(outer)}


@pytest.mark.parametrize("marker", ["CATKIN_IGNORE", "COLCON_IGNORE", "AMENT_IGNORE"])
def test_ignore_markers_hide_a_subtree(tmp_path: Path, marker: str) -> None:
    """A folder with an ignore marker is skipped with everything below it."""
    make_package(tmp_path / "src" / "visible")
    ignored = tmp_path / "src" / "ignored"
    make_package(ignored / "hidden_pkg")
    (ignored / marker).write_text("")
    found = scan_packages(str(tmp_path / "src"))
    assert set(found) == {"visible"}


def test_ignore_marker_next_to_package_xml(tmp_path: Path) -> None:
    """CATKIN_IGNORE in a package's own folder hides that package."""
    pkg = make_package(tmp_path / "src" / "pkg")
    (pkg / "CATKIN_IGNORE").write_text("")
    assert scan_packages(str(tmp_path / "src")) == {}


def test_hidden_folders_are_skipped(tmp_path: Path) -> None:
    """Folders starting with '.' (.git, .cache, ...) are not scanned."""
    make_package(tmp_path / "src" / ".git" / "pkg")
    assert scan_packages(str(tmp_path / "src")) == {}


def test_scan_depth_is_bounded(tmp_path: Path) -> None:
    """Scanning enters at most `depth` levels below the root (pkg is 4 levels down here)."""
    make_package(tmp_path / "a" / "b" / "c" / "pkg")
    assert scan_packages(str(tmp_path), depth=3) == {}
    assert scan_packages(str(tmp_path), depth=4) == {"pkg": str(tmp_path / "a" / "b" / "c" / "pkg")}


def test_scan_of_missing_folder_is_empty(tmp_path: Path) -> None:
    """A folder that does not exist holds no packages."""
    assert scan_packages(str(tmp_path / "missing")) == {}


def test_workspace_enclosing_package(tmp_path: Path) -> None:
    """The package that contains the input file is found by its declared name."""
    pkg = make_package(tmp_path / "ws" / "src" / "my_robot_dir", "my_robot")
    (pkg / "urdf").mkdir()
    input_file = pkg / "urdf" / "robot.urdf.xacro"
    r = resolver(input_file=str(input_file))
    assert r.find("my_robot") == str(pkg)


def test_workspace_sibling_packages(tmp_path: Path) -> None:
    """Sibling packages of the enclosing package are found (also nested in groups)."""
    src = tmp_path / "ws" / "src"
    pkg = make_package(src / "robot")
    sibling = make_package(src / "meshes_pkg")
    grouped = make_package(src / "group" / "grouped_pkg")
    input_file = pkg / "robot.xacro"
    r = resolver(input_file=str(input_file))
    assert r.find("meshes_pkg") == str(sibling)
    assert r.find("grouped_pkg") == str(grouped)


def test_workspace_not_used_for_unrelated_folders(tmp_path: Path) -> None:
    """Packages that are not siblings of the enclosing package are not found."""
    make_package(tmp_path / "elsewhere" / "far_pkg")
    pkg = make_package(tmp_path / "ws" / "src" / "robot")
    with pytest.raises(PackageNotFound):
        resolver(input_file=str(pkg / "robot.xacro")).find("far_pkg")


# -- the order of the sources -------------------------------------------------------------------

@pytest.fixture
def everywhere(tmp_path: Path) -> dict[str, object]:
    """The package 'robot' known to every source, each at a different place."""
    prefix = make_ament_prefix(tmp_path / "install", "robot")
    rpp_pkg = make_package(tmp_path / "rpp" / "robot")
    ws_pkg = make_package(tmp_path / "ws" / "src" / "robot")
    return {
        "explicit": {"robot": str(tmp_path / "explicit")},
        "environ": {"AMENT_PREFIX_PATH": str(prefix), "ROS_PACKAGE_PATH": str(tmp_path / "rpp")},
        "input_file": str(ws_pkg / "robot.xacro"),
        "ament": os.path.join(str(prefix), "share", "robot"),
        "rpp": str(rpp_pkg),
        "ws": str(ws_pkg),
    }


def test_explicit_beats_everything(everywhere: dict) -> None:
    """Explicit mappings come first."""
    r = PackageResolver(everywhere["explicit"], everywhere["environ"], everywhere["input_file"])
    assert r.find("robot") == everywhere["explicit"]["robot"]


def test_ament_beats_ros_package_path_and_workspace(everywhere: dict) -> None:
    """Without an explicit mapping, the ament index wins."""
    r = PackageResolver({}, everywhere["environ"], everywhere["input_file"])
    assert r.find("robot") == everywhere["ament"]


def test_ros_package_path_beats_workspace(everywhere: dict) -> None:
    """Without ament, ROS_PACKAGE_PATH wins over the workspace."""
    environ = {"ROS_PACKAGE_PATH": everywhere["environ"]["ROS_PACKAGE_PATH"]}
    r = PackageResolver({}, environ, everywhere["input_file"])
    assert r.find("robot") == everywhere["rpp"]


def test_workspace_is_last(everywhere: dict) -> None:
    """Without environment sources, the workspace answers."""
    r = PackageResolver({}, {}, everywhere["input_file"])
    assert r.find("robot") == everywhere["ws"]


def test_use_environment_false_ignores_ament_and_rpp(everywhere: dict) -> None:
    """use_environment=False skips AMENT_PREFIX_PATH and ROS_PACKAGE_PATH."""
    r = PackageResolver({}, everywhere["environ"], everywhere["input_file"], use_environment=False)
    assert r.find("robot") == everywhere["ws"]


def test_answers_are_cached(tmp_path: Path) -> None:
    """Once found, a package keeps its answer for the whole run, and is recorded."""
    pkg = make_package(tmp_path / "src" / "pkg")
    r = resolver({"ROS_PACKAGE_PATH": str(tmp_path / "src")})
    assert r.find("pkg") == str(pkg)
    (pkg / "package.xml").unlink()
    assert r.find("pkg") == str(pkg)
    assert r.resolved == {"pkg": str(pkg)}


# -- misses -----------------------------------------------------------------------------------

def test_not_found_lists_every_source_searched(tmp_path: Path) -> None:
    """A miss names each source that was looked at, in order."""
    prefix = make_ament_prefix(tmp_path / "install", "other")
    ws_pkg = make_package(tmp_path / "ws" / "src" / "robot")
    r = PackageResolver({"known": "/x"}, {"AMENT_PREFIX_PATH": str(prefix),
                                          "ROS_PACKAGE_PATH": str(tmp_path / "rpp")},
                        str(ws_pkg / "robot.xacro"))
    with pytest.raises(PackageNotFound) as info:
        r.find("missing_pkg")
    err = info.value
    assert err.name == "missing_pkg"
    assert str(err) == "package 'missing_pkg' not found"
    assert len(err.searched) == 4
    assert err.searched[0] == "--package mappings (known)"
    assert "AMENT_PREFIX_PATH" in err.searched[1] and str(prefix) in err.searched[1]
    assert "ROS_PACKAGE_PATH" in err.searched[2] and str(tmp_path / "rpp") in err.searched[2]
    assert "workspace" in err.searched[3] and str(tmp_path / "ws" / "src") in err.searched[3]


def test_not_found_says_what_was_not_set() -> None:
    """Unset variables and a missing input file are reported as such."""
    with pytest.raises(PackageNotFound) as info:
        resolver().find("missing_pkg")
    assert info.value.searched == ["--package mappings (none given)", "AMENT_PREFIX_PATH (not set)",
                                   "ROS_PACKAGE_PATH (not set)"]


def test_not_found_without_enclosing_package(tmp_path: Path) -> None:
    """An input file outside any package says so."""
    (tmp_path / "loose").mkdir()
    with pytest.raises(PackageNotFound) as info:
        resolver(input_file=str(tmp_path / "loose" / "robot.xacro")).find("missing_pkg")
    assert "no package.xml above it" in info.value.searched[-1]


@pytest.mark.parametrize("name", ["a", "-pkg", "_pkg", "my pkg", "pkg/sub", "../pkg", "pkg.name",
                                  "pkg\n", "p\u00e9kg", "pkg\u0660"])
def test_invalid_names_are_reported(name: str) -> None:
    """A name that cannot be a ROS package name is reported as invalid (when not found)."""
    with pytest.raises(InvalidPackageName, match="is not a valid package name"):
        resolver().find(name)


@pytest.mark.parametrize("name", ["ab", "my_pkg", "my-pkg", "Pkg2", "9lives"])
def test_valid_names_are_not_found_but_not_invalid(name: str) -> None:
    """Valid names that nobody knows are simply not found."""
    with pytest.raises(PackageNotFound):
        resolver().find(name)


@pytest.mark.parametrize("name", ["a", "../packages/good"])
def test_invalid_names_refused_before_ament_lookup(tmp_path: Path, name: str) -> None:
    """The reference (ament_index_python) validates the name before looking it up."""
    prefix = make_ament_prefix(tmp_path / "install", "a", "good")
    with pytest.raises(InvalidPackageName):
        resolver({"AMENT_PREFIX_PATH": str(prefix)}).find(name)


@settings(max_examples=500, deadline=None)
@given(st.text(alphabet="ab9Z_-. /\u00e9\n", max_size=6))
def test_a_valid_name_is_ascii_letters_digits_underscores_and_dashes(name: str) -> None:
    """ament's rule: two or more of them, the first a letter or a digit."""
    expected = re.fullmatch(r"[A-Za-z0-9][A-Za-z0-9_-]+", name) is not None
    assert valid_package_name(name) is expected


# -- helpers ---------------------------------------------------------------------------------

def test_package_name_reads_top_level_name_only(tmp_path: Path) -> None:
    """Only <package><name> counts, not a <name> nested deeper; whitespace is stripped."""
    folder = tmp_path / "pkg"
    folder.mkdir()
    (folder / "package.xml").write_text(
        "<package><export><name>wrong</name></export>\n  <name>\n   right \n  </name></package>")
    assert package_name(str(folder)) == "right"


def test_package_name_is_read_from_the_top_only(tmp_path: Path) -> None:
    """Reading stops where the top-level <name> ends: what follows is not looked at (a
    manifest broken further down still names its package)."""
    folder = tmp_path / "pkg"
    folder.mkdir()
    (folder / "package.xml").write_text("<package>\n  <name>early</name>\n  <version>1</oops>\n")
    assert package_name(str(folder)) == "early"


@pytest.mark.parametrize("content", ["<package><name></name></package>", "not xml <<", None,
                                     "<package><version>1</oops><name>late</name></package>"])
def test_package_name_falls_back_to_folder_name(tmp_path: Path, content: str | None) -> None:
    """An empty name, a malformed or missing package.xml give the folder's name."""
    folder = tmp_path / "fallback_pkg"
    folder.mkdir()
    if content is not None:
        (folder / "package.xml").write_text(content)
    assert package_name(str(folder)) == "fallback_pkg"


def test_enclosing_package(tmp_path: Path) -> None:
    """The nearest folder at or above the given one with a package.xml."""
    outer = make_package(tmp_path / "outer")
    inner = make_package(outer / "inner")
    (inner / "urdf" / "parts").mkdir(parents=True)
    assert enclosing_package(str(inner / "urdf" / "parts")) == str(inner)
    assert enclosing_package(str(inner)) == str(inner)
    (outer / "other").mkdir()
    assert enclosing_package(str(outer / "other")) == str(outer)
