"""The preview state behind `xacrokit view`: re-expansion when any file it read changes, errors that
keep the last good model, and the `xacrokit check` findings (or why there are none)."""

from __future__ import annotations

import os
import sys
import threading
import types
from pathlib import Path

import pytest

from xacrokit.view_session import Preview, Source, mesh_folders, run_checks


def bump_mtime(path: Path) -> None:
    """Make sure the next change is seen even on file systems with coarse timestamps."""
    st = path.stat()
    os.utime(path, ns=(st.st_atime_ns, st.st_mtime_ns + 2_000_000_000))


def edit(path: Path, old: str, new: str) -> None:
    text = path.read_text()
    assert old in text
    path.write_text(text.replace(old, new, 1))
    bump_mtime(path)


@pytest.fixture
def preview(gurdy: Path) -> Preview:
    preview = Preview(Source(str(gurdy)))
    assert preview.refresh()
    return preview


MESHES = ("gurdy_foot.stl", "gurdy_head.stl", "gurdy_lowerleg.stl", "gurdy_upperleg.stl")


def test_watches_the_input_every_file_it_read_and_its_meshes(preview: Preview, gurdy: Path) -> None:
    watched = set(preview.state()["watching"])
    robot = gurdy.parent
    assert watched == {str(robot / name) for name in ("gurdy.urdf.xacro", "gurdy_materials.xacro",
                                                     "gurdy.gazebo.xacro")} | {
        str(robot.parent / "meshes" / name) for name in MESHES}


def test_a_replaced_mesh_reloads_the_model(preview: Preview, gurdy: Path) -> None:
    """A mesh is watched by its fingerprint: replacing it (even with the same bytes) reloads,
    so the page fetches the meshes again; the sources still reload only when they change."""
    mesh = gurdy.parent.parent / "meshes" / "gurdy_head.stl"
    mesh.write_bytes(mesh.read_bytes())
    bump_mtime(mesh)
    assert preview.poll() is True
    assert preview.state()["version"] == 2
    assert preview.poll() is False
    mesh.unlink()   # removed: reloads too (the page shows it missing)
    assert preview.poll() is True
    assert preview.state()["version"] == 3


def test_mesh_files_resolve_as_the_page_asks_for_them(tmp_path: Path) -> None:
    from xacrokit.view_session import MAX_WATCHED_MESHES, mesh_files
    urdf = ('<robot name="r"><link name="a"><visual><geometry>'
            '<mesh filename="package://pkg/meshes/a.stl" scale="1 1 1"/></geometry></visual>'
            '<collision><geometry><mesh filename="package://pkg/meshes/a.stl"/></geometry></collision></link>'
            '<link name="b"><visual><geometry><mesh filename="file:///abs/b.dae"/></geometry></visual></link>'
            '<link name="c"><visual><geometry><mesh filename="m/c&amp;d.obj"/></geometry></visual></link>'
            '<link name="d"><visual><geometry><mesh filename="package://unknown/x.stl"/>'
            '<mesh filename="http://example.com/x.stl"/></geometry></visual></link></robot>')
    found = mesh_files(urdf, {"pkg": "/p"}, str(tmp_path / "robot.urdf"))
    assert found == ["/p/meshes/a.stl", "/abs/b.dae", str(tmp_path / "m" / "c&d.obj")]
    many = "".join(f'<mesh filename="m{i}.stl"/>' for i in range(MAX_WATCHED_MESHES + 5))
    assert len(mesh_files(many, {}, str(tmp_path / "r.urdf"))) == MAX_WATCHED_MESHES


def test_no_change_no_reload(preview: Preview, gurdy: Path) -> None:
    assert preview.poll() is False
    bump_mtime(gurdy)   # touched, same content
    assert preview.poll() is False
    assert preview.state()["version"] == 1


def test_a_change_in_an_included_file_reloads(preview: Preview, gurdy: Path) -> None:
    edit(gurdy.parent / "gurdy_materials.xacro", 'rgba="0.8 0 0 1"', 'rgba="0.9 0.1 0.1 1"')
    assert preview.poll() is True
    state = preview.state(model_seen=1)
    assert state["version"] == 2 and state["model"]["version"] == 2
    assert 'rgba="0.9 0.1 0.1 1"' in state["model"]["urdf"]


def test_an_error_keeps_the_last_good_model_and_a_fix_clears_it(preview: Preview, gurdy: Path) -> None:
    materials = gurdy.parent / "gurdy_materials.xacro"
    edit(materials, '<material name="red">', '<material name="${undefined_colour}">')
    assert preview.poll() is True
    state = preview.state(model_seen=1)
    assert state["model"]["version"] == 1 and "urdf" not in state["model"]
    error = state["error"]
    assert error["file"].endswith("gurdy_materials.xacro") and error["line"] == 10
    assert error["headline"].startswith(f"{error['file']}:10:")
    assert any("undefined_colour" in line for line in error["excerpt"])
    assert any("included from" in line for line in error["stack"])
    edit(materials, '<material name="${undefined_colour}">', '<material name="red">')
    assert preview.poll() is True
    state = preview.state(model_seen=1)
    assert state["error"] is None and state["model"]["version"] == 3


def test_a_new_include_is_watched(preview: Preview, gurdy: Path) -> None:
    extra = gurdy.parent / "extra.xacro"
    extra.write_text('<robot xmlns:xacro="http://www.ros.org/wiki/xacro"><link name="extra_link"/></robot>\n')
    edit(gurdy, '<xacro:include filename="gurdy_materials.xacro"/>',
         '<xacro:include filename="gurdy_materials.xacro"/><xacro:include filename="extra.xacro"/>')
    assert preview.poll() is True
    assert str(extra) in preview.state()["watching"]
    edit(extra, "extra_link", "renamed_link")
    assert preview.poll() is True
    assert "renamed_link" in preview.model().urdf


def test_a_deleted_file_is_an_error_until_it_is_back(preview: Preview, gurdy: Path) -> None:
    materials = gurdy.parent / "gurdy_materials.xacro"
    text = materials.read_text()
    materials.unlink()
    assert preview.poll() is True
    assert "gurdy_materials.xacro" in preview.state()["error"]["text"]
    materials.write_text(text)
    assert preview.poll() is True
    assert preview.state()["error"] is None


def test_a_missing_input_file_is_watched_until_it_appears(tmp_path: Path) -> None:
    top = tmp_path / "later.urdf"
    preview = Preview(Source(str(top)))
    assert preview.refresh() is False
    assert preview.state()["model"] is None and preview.state()["error"]["message"]
    top.write_text('<robot name="later"><link name="a"/></robot>\n')
    assert preview.poll() is True
    assert preview.model().name == "later"


def test_watch_thread_picks_up_changes_and_stops(preview: Preview, gurdy: Path) -> None:
    stop = threading.Event()
    thread = threading.Thread(target=preview.watch, args=(stop, 0.05), daemon=True)
    thread.start()
    try:
        edit(gurdy, 'name="m" value="0.01"', 'name="m" value="0.03"')
        state = preview.wait(1, 30, model_seen=1)
        assert state["version"] == 2 and 'value="0.03"' in state["model"]["urdf"]
    finally:
        stop.set()
        thread.join(10)
    assert not thread.is_alive()


def test_wait_returns_when_closed(preview: Preview) -> None:
    closer = threading.Timer(0.1, preview.close)
    closer.start()
    state = preview.wait(1, 60)
    closer.join()
    assert state["version"] == 1


def test_warnings_are_passed_on(tmp_path: Path) -> None:
    top = tmp_path / "w.urdf.xacro"
    top.write_text('<robot name="w" xmlns:xacro="http://www.ros.org/wiki/xacro">'
                   '<xacro:include filename="missing_optional.xacro"/></robot>\n')
    preview = Preview(Source(str(top)))
    ok = preview.refresh()
    state = preview.state()
    # Either the include is an error or a warning; both must reach the page with the file's name.
    shown = state["error"]["text"] if not ok else "\n".join(state["model"]["warnings"])
    assert "missing_optional.xacro" in shown


def test_package_folders(gurdy: Path) -> None:
    preview = Preview(Source(str(gurdy)))
    preview.refresh()
    assert preview.folder("gurdy_description") == str(gurdy.parents[1])
    assert preview.folder("other") is None
    from xacrokit.packages import PackageResolver
    folders, unresolved = mesh_folders('<mesh filename="package://no_such_pkg/x.stl"/>',
                                       PackageResolver({}, {}, None), str(gurdy))
    assert folders == {"gurdy_description": str(gurdy.parents[1])}
    assert list(unresolved) == ["no_such_pkg"]


# -- the findings of `xacrokit check` ------------------------------------------------------------

class FakeFinding:
    def __init__(self, message: str) -> None:
        self.message = message

    def to_dict(self) -> dict:
        return {"severity": "warning", "message": self.message, "location": Path("robot.xacro"),
                "stack": ("in macro 'leg'",), "path": None}


def fake_check(monkeypatch: pytest.MonkeyPatch, check) -> list:
    calls: list = []
    module = types.ModuleType("xacrokit.check")

    def check_result(result, *, skip_meshes=False, resolver=None):
        calls.append((result, resolver))
        return check(result)

    module.check_result = check_result   # type: ignore[attr-defined]
    monkeypatch.setitem(sys.modules, "xacrokit.check", module)
    return calls


def test_findings_are_listed(monkeypatch: pytest.MonkeyPatch, gurdy: Path) -> None:
    calls = fake_check(monkeypatch, lambda result: [FakeFinding("mass is tiny")])
    preview = Preview(Source(str(gurdy)))
    preview.refresh()
    checks = preview.state()["model"]["checks"]
    assert checks == {"available": True, "findings": [
        {"severity": "warning", "message": "mass is tiny", "location": "robot.xacro",
         "stack": ["in macro 'leg'"], "path": None}]}
    result, resolver = calls[0]
    assert resolver is result.context.resolver


def test_a_failing_checker_does_not_stop_the_preview(monkeypatch: pytest.MonkeyPatch, gurdy: Path) -> None:
    def broken(result):
        raise RuntimeError("checker bug")
    fake_check(monkeypatch, broken)
    preview = Preview(Source(str(gurdy)))
    assert preview.refresh() is True
    checks = preview.state()["model"]["checks"]
    assert checks["available"] is False and "checker bug" in checks["reason"]


def test_without_the_checker(monkeypatch: pytest.MonkeyPatch, gurdy: Path) -> None:
    monkeypatch.setitem(sys.modules, "xacrokit.check", None)   # import fails
    checks = run_checks(object())
    assert checks == {"available": False, "reason": "checks unavailable (xacrokit.check is not installed)"}


def test_the_real_checker_when_installed(gurdy: Path) -> None:
    try:
        import xacrokit.check   # noqa: F401
    except ImportError:
        pytest.skip("xacrokit.check is not there yet")
    preview = Preview(Source(str(gurdy)))
    preview.refresh()
    checks = preview.state()["model"]["checks"]
    assert checks["available"] is True, checks
    assert all({"severity", "message"} <= set(f) for f in checks["findings"])

