"""Unit tests for xacrokit.cache: request keys, records, and entries re-checked on every lookup."""

from __future__ import annotations

import marshal
import os
from pathlib import Path
from typing import Any

import pytest

from xacrokit.api import expand_file
from xacrokit.cache import FORMAT, Cache, Record, digest, request_key

KEY = "ab" + "0" * 30


def no_packages(name: str) -> str:
    raise LookupError(name)


@pytest.fixture
def cache(tmp_path: Path) -> Cache:
    return Cache(str(tmp_path / "cache"))


@pytest.fixture
def inputs(tmp_path: Path) -> dict[str, Path]:
    folder = tmp_path / "in"
    folder.mkdir()
    robot, part = folder / "robot.xacro", folder / "part.xacro"
    robot.write_text("<robot/>")
    part.write_text("<part/>")
    return {"robot": robot, "part": part, "folder": folder}


def record_of(*paths: Path) -> Record:
    record = Record()
    for path in paths:
        record.read(str(path), path.read_bytes())
    return record


def write_entry(cache: Cache, key: str, entry: Any) -> None:
    path = Path(cache.path(key))
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(marshal.dumps(entry))


def good_entry(inputs: dict[str, Path], **changes: Any) -> dict[str, Any]:
    entry = {"format": FORMAT, "files": dict(record_of(inputs["robot"]).files), "globs": {},
             "env": {}, "packages": {}, "output": "out", "messages": ""}
    entry.update(changes)
    return entry


# -- request_key ---------------------------------------------------------------------------------

def test_request_key_is_stable() -> None:
    key = request_key("1.0", ["robot.xacro", "a:=1"])
    assert key == request_key("1.0", ["robot.xacro", "a:=1"])
    assert len(key) == 32 and int(key, 16) >= 0


@pytest.mark.parametrize("version, argv", [
    ("1.1", ["robot.xacro", "a:=1"]),         # another tool version
    ("1.0", ["robot.xacro", "a:=2"]),         # another mapping
    ("1.0", ["a:=1", "robot.xacro"]),         # another order
    ("1.0", ["robot.xacro"]),                 # fewer arguments
    ("1.0", ["robot.xacro", "a:=1", "-o", "x"]),
    ("1.0", ["robot.xacroa:=1"]),             # argument boundaries count
])
def test_request_key_changes_with_request(version: str, argv: list[str]) -> None:
    assert request_key(version, argv) != request_key("1.0", ["robot.xacro", "a:=1"])


def test_request_key_depends_on_working_directory(tmp_path: Path,
                                                  monkeypatch: pytest.MonkeyPatch) -> None:
    (tmp_path / "one").mkdir()
    (tmp_path / "two").mkdir()
    monkeypatch.chdir(tmp_path / "one")
    first = request_key("1.0", ["robot.xacro"])
    assert request_key("1.0", ["robot.xacro"]) == first
    monkeypatch.chdir(tmp_path / "two")
    assert request_key("1.0", ["robot.xacro"]) != first


def test_request_key_accepts_undecodable_arguments() -> None:
    """Command-line bytes that are not UTF-8 arrive as surrogate escapes; they still key."""
    assert request_key("1.0", ["r\udcff.xacro"]) != request_key("1.0", ["r\udcfe.xacro"])


# -- Record -------------------------------------------------------------------------------------------

def test_record_read_keeps_the_first_digest() -> None:
    """A file read twice in one run is recorded as first read."""
    record = Record()
    record.read("a", b"one")
    record.read("a", b"two")
    assert record.files == {"a": digest(b"one")}
    assert record.globs == {} and record.packages == {}


def test_digest_is_content_hash() -> None:
    assert digest(b"x") == digest(b"x") != digest(b"y")
    assert len(digest(b"x")) == 40


# -- store and lookup -------------------------------------------------------------------------------

def test_store_then_lookup_round_trip(cache: Cache, inputs: dict[str, Path]) -> None:
    record = record_of(inputs["robot"], inputs["part"])
    record.globs[str(inputs["folder"] / "*.xacro")] = sorted(
        [str(inputs["part"]), str(inputs["robot"])])
    record.packages["pkg"] = str(inputs["folder"])
    assert cache.store(KEY, record, {"HOME_X": "/h", "UNSET_X": None}, "<out/>", "warning: w\n")
    entry = cache.lookup(KEY, {"HOME_X": "/h"}, {"pkg": str(inputs["folder"])}.__getitem__)
    assert entry is not None
    assert entry["output"] == "<out/>"
    assert entry["messages"] == "warning: w\n"
    assert entry["files"] == record.files
    assert entry["env"] == {"HOME_X": "/h", "UNSET_X": None}


def test_entry_path_layout(cache: Cache) -> None:
    assert cache.path(KEY) == os.path.join(cache.folder, "ab", KEY + ".entry")


def test_store_leaves_no_temporary_file(cache: Cache, inputs: dict[str, Path]) -> None:
    assert cache.store(KEY, record_of(inputs["robot"]), {}, "o", "")
    assert os.listdir(os.path.dirname(cache.path(KEY))) == [KEY + ".entry"]


def test_store_replaces_an_entry(cache: Cache, inputs: dict[str, Path]) -> None:
    cache.store(KEY, record_of(inputs["robot"]), {}, "old", "")
    cache.store(KEY, record_of(inputs["robot"]), {}, "new", "")
    assert cache.lookup(KEY, {}, no_packages)["output"] == "new"


def test_lookup_of_absent_entry(cache: Cache) -> None:
    assert cache.lookup(KEY, {}, no_packages) is None


def test_unwritable_folder_store_returns_false(tmp_path: Path, inputs: dict[str, Path]) -> None:
    """The cache folder is a file here: nothing can be written, and the run goes on."""
    blocker = tmp_path / "blocker"
    blocker.write_text("not a folder")
    cache = Cache(str(blocker))
    assert cache.store(KEY, record_of(inputs["robot"]), {}, "o", "") is False
    assert blocker.read_text() == "not a folder"


def test_store_into_unwritable_entry_place_returns_false(cache: Cache,
                                                         inputs: dict[str, Path]) -> None:
    """The entry's subfolder name is taken by a file: False, and no temporary file is left."""
    os.makedirs(cache.folder)
    Path(cache.folder, KEY[:2]).write_text("x")
    assert cache.store(KEY, record_of(inputs["robot"]), {}, "o", "") is False
    assert os.listdir(cache.folder) == [KEY[:2]]


# -- lookup re-checks every input -----------------------------------------------------------------

def test_changed_file_invalidates(cache: Cache, inputs: dict[str, Path]) -> None:
    cache.store(KEY, record_of(inputs["robot"], inputs["part"]), {}, "o", "")
    inputs["part"].write_text("<part changed='1'/>")
    assert cache.lookup(KEY, {}, no_packages) is None


def test_same_content_rewritten_stays_valid(cache: Cache, inputs: dict[str, Path]) -> None:
    """Content hashes, not times, decide."""
    cache.store(KEY, record_of(inputs["robot"]), {}, "o", "")
    inputs["robot"].write_text("<robot/>")
    os.utime(inputs["robot"], (1, 1))
    assert cache.lookup(KEY, {}, no_packages) is not None


def test_missing_file_invalidates(cache: Cache, inputs: dict[str, Path]) -> None:
    cache.store(KEY, record_of(inputs["robot"], inputs["part"]), {}, "o", "")
    inputs["part"].unlink()
    assert cache.lookup(KEY, {}, no_packages) is None


@pytest.mark.parametrize("recorded, now, valid", [
    ({"A": "1"}, {"A": "1"}, True),
    ({"A": "1"}, {"A": "2"}, False),
    ({"A": "1"}, {}, False),
    ({"A": None}, {}, True),            # read as unset, still unset
    ({"A": None}, {"A": ""}, False),    # now set (even to empty)
    ({}, {"A": "anything"}, True),      # variables never read do not matter
])
def test_environment_is_rechecked(cache: Cache, inputs: dict[str, Path], recorded: dict,
                                  now: dict, valid: bool) -> None:
    cache.store(KEY, record_of(inputs["robot"]), recorded, "o", "")
    assert (cache.lookup(KEY, now, no_packages) is not None) is valid


def test_glob_result_change_invalidates(cache: Cache, inputs: dict[str, Path]) -> None:
    pattern = str(inputs["folder"] / "*.xacro")
    record = record_of(inputs["robot"])
    record.globs[pattern] = sorted([str(inputs["part"]), str(inputs["robot"])])
    cache.store(KEY, record, {}, "o", "")
    assert cache.lookup(KEY, {}, no_packages) is not None
    (inputs["folder"] / "new.xacro").write_text("<n/>")
    assert cache.lookup(KEY, {}, no_packages) is None


def test_glob_match_removed_invalidates(cache: Cache, inputs: dict[str, Path]) -> None:
    pattern = str(inputs["folder"] / "p*.xacro")
    record = record_of(inputs["robot"])
    record.globs[pattern] = [str(inputs["part"])]
    cache.store(KEY, record, {}, "o", "")
    inputs["part"].rename(inputs["folder"] / "q.xacro")
    assert cache.lookup(KEY, {}, no_packages) is None


def test_package_resolving_elsewhere_invalidates(cache: Cache, inputs: dict[str, Path],
                                                 tmp_path: Path) -> None:
    record = record_of(inputs["robot"])
    record.packages["pkg"] = "/old/place"
    cache.store(KEY, record, {}, "o", "")
    assert cache.lookup(KEY, {}, {"pkg": "/old/place"}.__getitem__) is not None
    assert cache.lookup(KEY, {}, {"pkg": "/new/place"}.__getitem__) is None


def test_package_not_resolving_invalidates(cache: Cache, inputs: dict[str, Path]) -> None:
    record = record_of(inputs["robot"])
    record.packages["pkg"] = "/old/place"
    cache.store(KEY, record, {}, "o", "")
    assert cache.lookup(KEY, {}, no_packages) is None


# -- corrupt and wrong-shape entries ----------------------------------------------------------------

@pytest.mark.parametrize("data", [b"", b"garbage \x00\xff", marshal.dumps([1, 2])[:-1]])
def test_corrupt_entry_is_absent(cache: Cache, data: bytes) -> None:
    path = Path(cache.path(KEY))
    path.parent.mkdir(parents=True)
    path.write_bytes(data)
    assert cache.lookup(KEY, {}, no_packages) is None


@pytest.mark.parametrize("change", [
    {"format": FORMAT + 1},
    {"files": {}},                         # an entry must depend on at least one file
    {"files": ["robot.xacro"]},
    {"globs": []},
    {"env": None},
    {"packages": "pkg"},
    {"output": b"bytes"},
    {"messages": None},
    {"globs": {"*.x": "not a list"}},
    {"env": {"A": 5}},
    {"files": {"/nonexistent/file": 7}},
])
def test_wrong_shape_entry_is_absent(cache: Cache, inputs: dict[str, Path],
                                     change: dict[str, Any]) -> None:
    write_entry(cache, KEY, good_entry(inputs, **change))
    assert cache.lookup(KEY, {}, no_packages) is None


def test_good_entry_written_by_hand_is_found(cache: Cache, inputs: dict[str, Path]) -> None:
    """The control case for the wrong-shape tests above."""
    write_entry(cache, KEY, good_entry(inputs))
    assert cache.lookup(KEY, {}, no_packages)["output"] == "out"


@pytest.mark.parametrize("entry", [[1, 2], "text", None, {"format": FORMAT}])
def test_entry_that_is_not_a_full_dict_is_absent(cache: Cache, entry: Any) -> None:
    write_entry(cache, KEY, entry)
    assert cache.lookup(KEY, {}, no_packages) is None


def test_entry_with_integer_file_key_is_absent(cache: Cache, inputs: dict[str, Path]) -> None:
    read_end, write_end = os.pipe()
    os.write(write_end, b"data")
    os.close(write_end)
    try:
        write_entry(cache, KEY, good_entry(inputs, files={read_end: digest(b"data")}))
        assert cache.lookup(KEY, {}, no_packages) is None
    finally:
        try:
            os.close(read_end)
        except OSError:
            pass


# -- end to end with a recorded expansion ----------------------------------------------------------

def test_recorded_expansion_is_valid_until_an_include_changes(cache: Cache, tmp_path: Path) -> None:
    robot = tmp_path / "r.xacro"
    part = tmp_path / "part.xacro"
    part.write_text('<robot xmlns:xacro="http://www.ros.org/wiki/xacro"><link name="p"/></robot>')
    robot.write_text('<robot xmlns:xacro="http://www.ros.org/wiki/xacro">'
                     '<xacro:include filename="part.xacro"/></robot>')
    record = Record()
    result = expand_file(str(robot), record=record)
    assert set(record.files) == {str(robot), os.path.join(str(tmp_path), "part.xacro")}
    assert cache.store(KEY, record, result.context.env_read, result.text, "")
    assert cache.lookup(KEY, {}, no_packages)["output"] == result.text
    part.write_text('<robot xmlns:xacro="http://www.ros.org/wiki/xacro"><link name="q"/></robot>')
    assert cache.lookup(KEY, {}, no_packages) is None
