"""The `xacrokit view` server without a browser: loopback only, no path outside the model's package
folders, the page's assets only, and the /api endpoints."""

from __future__ import annotations

import os
import socket
import threading
from pathlib import Path

import pytest

import xacrokit
from view_support import Client
from xacrokit.view_server import (NotLoopback, ViewHandler, ViewServer, inside, is_loopback_client,
                                  loopback_host, url_parts)
from xacrokit.view_session import Preview, Source

MESH = "meshes/gurdy_foot.stl"


@pytest.fixture
def client(gurdy: Path, start_viewer) -> Client:
    return Client(start_viewer(Source(str(gurdy))))


# -- loopback only ------------------------------------------------------------------------------

@pytest.mark.parametrize("host, address", [("127.0.0.1", "127.0.0.1"), ("127.4.5.6", "127.4.5.6"),
                                           ("localhost", "127.0.0.1"), ("LocalHost", "127.0.0.1"),
                                           ("::1", "::1"), ("[::1]", "::1")])
def test_loopback_hosts_are_accepted(host: str, address: str) -> None:
    assert loopback_host(host) == address


@pytest.mark.parametrize("host", ["0.0.0.0", "::", "192.168.1.20", "10.0.0.1", "8.8.8.8",
                                  "example.com", "", "127.0.0.1.example.com", "::ffff:10.0.0.1"])
def test_other_hosts_are_refused(host: str) -> None:
    with pytest.raises(NotLoopback):
        loopback_host(host)


def test_server_refuses_to_bind_a_non_loopback_address(gurdy: Path, fake_assets: Path) -> None:
    preview = Preview(Source(str(gurdy)))
    for host in ("0.0.0.0", "", "192.168.1.20"):
        with pytest.raises(NotLoopback):
            ViewServer(host, 0, preview, str(fake_assets))


def test_server_listens_on_loopback_only(client: Client) -> None:
    address = client.viewer.server.socket.getsockname()
    assert address[0] == "127.0.0.1" and address[1] == client.port
    assert client.viewer.url == f"http://127.0.0.1:{client.port}/"


def test_ipv6_loopback(gurdy: Path, start_viewer) -> None:
    if not socket.has_ipv6:
        pytest.skip("no IPv6")
    try:
        viewer = start_viewer(Source(str(gurdy)), host="::1")
    except OSError as exc:
        pytest.skip(f"cannot bind ::1 here: {exc}")
    assert viewer.server.socket.getsockname()[0] == "::1"
    assert viewer.url == f"http://[::1]:{viewer.server.port}/"
    status, _, body = Client(viewer).get("/", {"Host": f"[::1]:{viewer.server.port}"})
    assert status == 200 and b"test page" in body


@pytest.mark.parametrize("address, loopback", [("127.0.0.1", True), ("127.9.9.9", True), ("::1", True),
                                               ("::ffff:127.0.0.1", True), ("10.1.2.3", False),
                                               ("192.168.0.7", False), ("::ffff:10.0.0.1", False),
                                               ("not an address", False)])
def test_loopback_clients(address: str, loopback: bool) -> None:
    assert is_loopback_client(address) is loopback


def test_a_request_from_another_address_is_refused(client: Client) -> None:
    """Handled as if it came from 10.1.2.3 (a real one cannot reach a loopback socket)."""
    ours, theirs = socket.socketpair()
    with ours, theirs:
        theirs.sendall(f"GET / HTTP/1.1\r\nHost: 127.0.0.1:{client.port}\r\nConnection: close\r\n\r\n".encode())
        handler = threading.Thread(target=ViewHandler, args=(ours, ("10.1.2.3", 40000), client.viewer.server))
        handler.start()
        handler.join(10)
        ours.shutdown(socket.SHUT_WR)
        reply = theirs.recv(65536)
    assert reply.startswith(b"HTTP/1.1 403")
    assert b"only loopback clients" in reply


@pytest.mark.parametrize("host", ["evil.example:{port}", "127.0.0.1", "127.0.0.1:1", "localhost.evil:{port}", ""])
def test_a_foreign_host_header_is_refused(client: Client, host: str) -> None:
    """A page on another site that rebinds its name to 127.0.0.1 sends its own Host header."""
    status, _, body = client.get("/", {"Host": host.format(port=client.port)})
    assert status == 403
    assert b"unexpected Host header" in body


@pytest.mark.parametrize("host", ["127.0.0.1:{port}", "localhost:{port}", "LOCALHOST:{port}"])
def test_loopback_host_headers_are_accepted(client: Client, host: str) -> None:
    status, _, _ = client.get("/", {"Host": host.format(port=client.port)})
    assert status == 200


# -- files: only from the model's package folders -------------------------------------------------

def test_mesh_of_a_referenced_package_is_served(client: Client, gurdy: Path) -> None:
    status, headers, body = client.get(f"/pkg/gurdy_description/{MESH}")
    assert status == 200
    assert body == (gurdy.parents[1] / MESH).read_bytes()
    assert headers["content-type"] == "model/stl"
    assert "sandbox" in headers["content-security-policy"]
    assert headers["x-content-type-options"] == "nosniff"


def test_head_sends_no_body(client: Client) -> None:
    status, headers, body = client.get(f"/pkg/gurdy_description/{MESH}", method="HEAD")
    assert status == 200 and body == b"" and int(headers["content-length"]) > 0


@pytest.mark.parametrize("path", [
    "/pkg/gurdy_description/../package.xml",
    "/pkg/gurdy_description/meshes/../../gurdy/package.xml",
    "/pkg/gurdy_description/%2e%2e/%2e%2e/secret.txt",
    "/pkg/gurdy_description/%2E%2E/secret.txt",
    "/pkg/gurdy_description/meshes%2f..%2f..%2fsecret.txt",
    "/pkg/gurdy_description/..%5c..%5csecret.txt",
    "/pkg/gurdy_description/meshes\\..\\..\\secret.txt",
    "/pkg/gurdy_description/./package.xml",
    "/pkg/gurdy_description//etc/passwd",
    "/pkg//etc/passwd",
    "/pkg/gurdy_description/%00.stl",
    "/pkg/gurdy_description/%ff.stl",
    "/pkg/..%2f..%2fsecret.txt",
    "/rel/../../secret.txt",
    "/rel/%2e%2e/%2e%2e/%2e%2e/secret.txt",
    "/file/../secret.txt",
    "/file//etc/passwd",
])
def test_traversal_is_refused(client: Client, path: str) -> None:
    status, _, body = client.get(path)
    assert status == 403, body
    assert b"path refused" in body


def test_absolute_paths_outside_the_packages_are_not_served(client: Client, gurdy: Path) -> None:
    secret = gurdy.parents[2] / "secret.txt"
    secret.write_text("do not serve\n")
    for path in (f"/file{secret}", "/file/etc/passwd", f"/pkg/gurdy_description/{secret}".replace("//", "/")):
        status, _, body = client.get(path)
        assert status == 404, path
        assert b"do not serve" not in body and b"root:" not in body


def test_file_urls_inside_a_package_are_served(client: Client, gurdy: Path) -> None:
    mesh = gurdy.parents[1] / MESH
    status, _, body = client.get(f"/file{mesh}")
    assert status == 200 and body == mesh.read_bytes()


def test_relative_paths_are_taken_from_the_input_folder(client: Client, gurdy: Path) -> None:
    status, _, body = client.get("/rel/gurdy_materials.xacro")
    assert status == 200 and body == (gurdy.parent / "gurdy_materials.xacro").read_bytes()


def test_symlinks_out_of_the_package_are_not_followed(client: Client, gurdy: Path) -> None:
    package = gurdy.parents[1]
    secret = package.parent / "secret.txt"
    secret.write_text("do not serve\n")
    (package / "meshes" / "escape.stl").symlink_to(secret)
    (package / "meshes" / "up").symlink_to(package.parent, target_is_directory=True)
    (package / "meshes" / "inner.stl").symlink_to(package / MESH)
    for path in ("/pkg/gurdy_description/meshes/escape.stl", "/pkg/gurdy_description/meshes/up/secret.txt",
                 f"/file{package}/meshes/escape.stl", "/rel/../meshes/escape.stl"):
        status, _, body = client.get(path)
        assert status in (403, 404), path
        assert b"do not serve" not in body
    status, _, body = client.get("/pkg/gurdy_description/meshes/inner.stl")
    assert status == 200 and body == (package / MESH).read_bytes()


def test_a_symlinked_package_folder_is_served_from_its_target(tmp_path: Path, gurdy: Path, start_viewer) -> None:
    link = tmp_path / "linked_gurdy"
    link.symlink_to(gurdy.parents[1], target_is_directory=True)
    client = Client(start_viewer(Source(str(gurdy), packages={"gurdy_description": str(link)})))
    status, _, body = client.get(f"/pkg/gurdy_description/{MESH}")
    assert status == 200 and body == (gurdy.parents[1] / MESH).read_bytes()


def test_packages_the_model_does_not_reference_are_not_served(tmp_path: Path, gurdy: Path, start_viewer) -> None:
    other = gurdy.parents[2] / "other_pkg"
    other.mkdir()
    (other / "package.xml").write_text("<package><name>other_pkg</name></package>\n")
    (other / "data.txt").write_text("not referenced\n")
    client = Client(start_viewer(Source(str(gurdy))))
    status, _, body = client.get("/pkg/other_pkg/data.txt")
    assert status == 404 and b"not referenced" not in body
    status, _, _ = client.get(f"/file{other}/data.txt")
    assert status == 404


def test_folders_and_missing_files_are_not_served(client: Client) -> None:
    for path in ("/pkg/gurdy_description/meshes", "/pkg/gurdy_description", "/pkg/gurdy_description/nope.stl",
                 "/pkg/unknown_pkg/x.stl"):
        status, _, _ = client.get(path)
        assert status == 404, path


def test_find_packages_are_served(tmp_path: Path, start_viewer) -> None:
    """$(find pkg) folders count as resolved package folders, for file://$(find pkg)/... meshes."""
    meshes = tmp_path / "ws" / "parts"
    meshes.mkdir(parents=True)
    (meshes / "package.xml").write_text("<package><name>parts</name></package>\n")
    (meshes / "box.stl").write_bytes(b"solid x\nendsolid x\n")
    top = tmp_path / "ws" / "robot.urdf.xacro"
    top.write_text('<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro"><link name="a"><visual>'
                   '<geometry><mesh filename="file://$(find parts)/box.stl"/></geometry></visual></link></robot>\n')
    client = Client(start_viewer(Source(str(top), packages={"parts": str(meshes)})))
    state = client.json("/api/state")
    assert state["model"]["packages"] == ["parts"]
    status, _, body = client.get(f"/file{meshes}/box.stl")
    assert status == 200 and body.startswith(b"solid x")


def test_a_robot_outside_any_package_needs_its_folder_named(tmp_path: Path, start_viewer) -> None:
    """Relative mesh paths of a loose URDF are served only from a folder given with --package."""
    folder = tmp_path / "loose"
    (folder / "meshes").mkdir(parents=True)
    (folder / "meshes" / "m.stl").write_bytes(b"solid m\nendsolid m\n")
    top = folder / "robot.urdf"
    top.write_text('<robot name="r"><link name="a"><visual><geometry><mesh filename="meshes/m.stl"/>'
                   '</geometry></visual></link></robot>\n')
    assert Client(start_viewer(Source(str(top)))).get("/rel/meshes/m.stl")[0] == 404
    client = Client(start_viewer(Source(str(top), packages={"loose": str(folder)})))
    status, _, body = client.get("/rel/meshes/m.stl")
    assert status == 200 and body.startswith(b"solid m")
    assert client.json("/api/state")["model"]["packages"] == ["loose"]


def test_unresolved_packages_are_reported(tmp_path: Path, start_viewer) -> None:
    top = tmp_path / "robot.urdf"
    top.write_text('<robot name="r"><link name="a"><visual><geometry><mesh filename="package://nowhere_pkg/m.stl"/>'
                   '</geometry></visual></link></robot>\n')
    client = Client(start_viewer(Source(str(top))))
    state = client.json("/api/state")
    assert "nowhere_pkg" in state["model"]["unresolved"]
    assert "not found" in state["model"]["unresolved"]["nowhere_pkg"]
    assert client.get("/pkg/nowhere_pkg/m.stl")[0] == 404


def test_url_parts() -> None:
    assert url_parts("a/b%20c/d.stl") == ["a", "b c", "d.stl"]
    for bad in ("a/../b", "a/%2E%2e/b", "a//b", "/a", "a/", "a%2fb", "a%5cb", "a\\b", "a%00", "."):
        assert url_parts(bad) is None, bad


def test_inside(tmp_path: Path) -> None:
    (tmp_path / "pkg").mkdir()
    (tmp_path / "pkg" / "a.stl").write_text("x")
    (tmp_path / "pkg-other").mkdir()
    (tmp_path / "pkg-other" / "b.stl").write_text("x")
    assert inside(str(tmp_path / "pkg"), str(tmp_path / "pkg" / "a.stl")) == str(tmp_path / "pkg" / "a.stl")
    # A sibling whose name starts with the package's is not inside it.
    assert inside(str(tmp_path / "pkg"), str(tmp_path / "pkg-other" / "b.stl")) is None
    assert inside(str(tmp_path / "pkg"), str(tmp_path / "pkg")) is None


# -- the page and its API -----------------------------------------------------------------------

def test_page_and_assets(client: Client) -> None:
    status, headers, body = client.get("/")
    assert status == 200 and b"test page" in body
    assert headers["content-type"].startswith("text/html")
    assert "default-src 'self'" in headers["content-security-policy"]
    assert "frame-ancestors 'none'" in headers["content-security-policy"]
    status, headers, body = client.get("/assets/viewer.js")
    assert status == 200 and headers["content-type"].startswith("text/javascript")


@pytest.mark.parametrize("path", ["/assets/../view.py", "/assets/%2e%2e/view.py", "/assets/nope.js",
                                  "/assets/", "/assets/sub/viewer.js", "/view.py", "/api/nothing",
                                  "http://127.0.0.1/", "//etc/passwd"])
def test_nothing_else_is_served(client: Client, path: str) -> None:
    status, _, body = client.get(path)
    assert status in (400, 403, 404), path
    assert b"import " not in body


def test_only_get_and_head(client: Client) -> None:
    for method in ("POST", "PUT", "DELETE"):
        status, _, _ = client.get("/api/state", method=method)
        assert status == 501, method


def test_state_has_the_model(client: Client, gurdy: Path) -> None:
    state = client.json("/api/state")
    assert state["version"] == 1 and state["error"] is None
    model = state["model"]
    assert model["version"] == 1 and model["name"] == "gurdy"
    assert model["urdf"] == xacrokit.expand_file(str(gurdy)).text
    assert model["packages"] == ["gurdy_description"]
    assert sorted(Path(p).name for p in model["deps"]) == ["gurdy.gazebo.xacro", "gurdy_materials.xacro"]
    assert sorted(Path(p).name for p in state["watching"]) == [   # the sources and the meshes
        "gurdy.gazebo.xacro", "gurdy.urdf.xacro", "gurdy_foot.stl", "gurdy_head.stl",
        "gurdy_lowerleg.stl", "gurdy_materials.xacro", "gurdy_upperleg.stl"]
    assert "checks" in model


def test_state_leaves_out_a_model_the_page_has(client: Client) -> None:
    assert "urdf" not in client.json("/api/state?model=1")["model"]
    assert "urdf" in client.json("/api/state?model=0")["model"]


def test_urdf_endpoint(client: Client, gurdy: Path) -> None:
    status, headers, body = client.get("/api/urdf")
    assert status == 200 and body.decode() == xacrokit.expand_file(str(gurdy)).text
    assert headers["content-type"].startswith("application/xml")
    assert headers["cache-control"] == "no-store"


def test_long_poll_returns_the_next_version(client: Client, gurdy: Path) -> None:
    unchanged = client.json("/api/state?after=1&wait=0.2&model=1")
    assert unchanged["version"] == 1
    text = gurdy.read_text()
    gurdy.write_text(text.replace('name="m" value="0.01"', 'name="m" value="0.02"'))
    state = client.json("/api/state?after=1&wait=30&model=1")
    assert state["version"] == 2 and state["model"]["version"] == 2
    assert 'value="0.02"' in state["model"]["urdf"]


def test_error_state_keeps_the_last_good_model(client: Client, gurdy: Path) -> None:
    lines = gurdy.read_text().splitlines(keepends=True)
    line = next(i for i, text in enumerate(lines, 1) if 'name="m" value="0.01"' in text)
    lines[line - 1] = '  <xacro:property name="m" value="${no_such_thing * 2}"/>\n'
    gurdy.write_text("".join(lines))
    state = client.json("/api/state?after=1&wait=30&model=1")
    assert state["version"] == 2
    error = state["error"]
    assert error["file"].endswith("gurdy.urdf.xacro")
    assert isinstance(error["line"], int) and error["headline"].startswith(f"{error['file']}:{error['line']}:")
    assert "no_such_thing" in error["text"]
    assert state["model"]["version"] == 1 and "urdf" not in state["model"]   # the old model stays
    status, _, body = client.get("/api/urdf")
    assert status == 200 and b'value="0.01"' in body
    assert client.get(f"/pkg/gurdy_description/{MESH}")[0] == 200


def test_no_model_yet(tmp_path: Path, start_viewer) -> None:
    broken = tmp_path / "broken.urdf.xacro"
    broken.write_text('<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">\n  <link name="${oops}"/>\n</robot>\n')
    client = Client(start_viewer(Source(str(broken))))
    state = client.json("/api/state")
    assert state["model"] is None
    assert state["error"]["line"] == 2 and state["error"]["excerpt"]
    assert client.get("/api/urdf")[0] == 404
    assert client.get("/pkg/anything/x.stl")[0] == 404
    assert client.get(f"/file{broken}")[0] == 404


def test_mappings_and_root_dir_are_used(tmp_path: Path, start_viewer) -> None:
    (tmp_path / "r.urdf.xacro").write_text('<robot name="$(arg n)" xmlns:xacro="http://www.ros.org/wiki/xacro">'
                                           '<xacro:arg name="n" default="a"/></robot>\n')
    client = Client(start_viewer(Source("r.urdf.xacro", {"n": "zed"}, root_dir=str(tmp_path), cwd=os.getcwd())))
    assert client.json("/api/state")["model"]["name"] == "zed"


def test_a_stopping_viewer_answers_503_and_closes_the_connection(client: Client) -> None:
    """Open keep-alive connections (the page's long poll) must not go on being served."""
    client.viewer.preview.close()
    status, headers, body = client.get("/api/state?after=1&wait=30")
    assert status == 503 and headers["connection"] == "close"
    assert b"stopping" in body
