"""`xacrokit view` end to end in headless Chromium: Gurdy is drawn, its sliders move its legs, edits
reload the page without losing the camera or the sliders, and errors show their file:line.

Also writes docs/images/view-gurdy.png, the screenshot the README shows."""

from __future__ import annotations

import math
import os
import xml.etree.ElementTree as ElementTree
from pathlib import Path
from typing import Any, Iterator

import pytest

import xacrokit
from browser_driver import Browser, find_browser, wait_until
from view_support import GURDY_TOP, ROOT
from png_pixels import Image, count, read_png, variance
from xacrokit.view_server import Viewer
from xacrokit.view_session import Preview, Source

SCREENSHOT = ROOT / "docs" / "images" / "view-gurdy.png"
WIDTH, HEIGHT = 1280, 800
LOAD_TIMEOUT = 60
HIP1, KNEE1, HIP2, KNEE2 = ("head_upperlegM1_joint", "upperlegM1_lowerlegM1_joint",
                            "head_upperlegM2_joint", "upperlegM2_lowerlegM2_joint")
LINKS = ["base_link", "head_link"] + [name for n in (1, 2, 3)
                                      for name in (f"upperleg_M{n}_link", f"lowerleg_M{n}_link", f"footM{n}_link")]


def red(r: int, g: int, b: int) -> bool:
    return r > 90 and r > 2 * g + 20 and r > 2 * b + 20


def green(r: int, g: int, b: int) -> bool:
    return g > 90 and g > 2 * r + 20 and g > 2 * b + 20


def blue(r: int, g: int, b: int) -> bool:
    return b > 90 and b > 2 * r + 20 and b > 2 * g + 20


def light(r: int, g: int, b: int) -> bool:
    return min(r, g, b) > 170


@pytest.fixture(scope="module")
def browser() -> Iterator[Browser]:
    found = find_browser()
    if found is None:
        pytest.skip("no chromium + chromedriver (apt-get install chromium chromium-driver)")
    from xacrokit.view import ASSETS, assets_ready
    if not assets_ready(ASSETS):
        pytest.skip("the viewer bundle is not built (make view-assets)")
    browser = Browser(*found, width=WIDTH, height=HEIGHT)
    yield browser
    browser.close()


class Page:
    """The viewer page in the browser, read through window.__xacrokit and the DOM."""

    def __init__(self, browser: Browser, viewer: Viewer) -> None:
        self.browser = browser
        self.viewer = viewer
        browser.get(viewer.url)
        wait_until(lambda: self.hook("drawnVersion") is not None, LOAD_TIMEOUT, "the page script")

    def hook(self, expression: str) -> Any:
        return self.browser.script(f"return window.__xacrokit ? window.__xacrokit.{expression} : null")

    def wait_drawn(self, version: int) -> None:
        wait_until(lambda: (self.hook("drawnVersion") or -1) >= version, LOAD_TIMEOUT,
                   f"model version {version} to be drawn")

    def joint(self, name: str) -> float:
        return next(j["value"] for j in self.hook("joints()") if j["name"] == name)

    def matrix(self, link: str) -> list[float]:
        return self.browser.script("return window.__xacrokit.linkMatrix(arguments[0])", link)

    def position(self, link: str) -> list[float]:
        return self.browser.script("return window.__xacrokit.linkPosition(arguments[0])", link)

    def slider(self, joint: str) -> str:
        return self.browser.find(f'#joint-list input[data-joint="{joint}"]')

    def slider_value(self, joint: str) -> float:
        return float(self.browser.script(
            "return document.querySelector(`#joint-list input[data-joint=\"${arguments[0]}\"]`).value", joint))

    def hidden(self, element_id: str) -> bool:
        return self.browser.script("return document.getElementById(arguments[0]).hidden", element_id)

    def text(self, element_id: str) -> str:
        return self.browser.script("return document.getElementById(arguments[0]).textContent", element_id)

    def screenshot(self) -> tuple[bytes, Image]:
        data = self.browser.screenshot()
        return data, read_png(data)

    def canvas_box(self) -> tuple[int, int, int, int]:
        rect = self.browser.rect(self.browser.find("#canvas"))
        return (int(rect["x"]), int(rect["y"]), int(rect["x"] + rect["width"]), int(rect["y"] + rect["height"]))

    def render_after(self, action) -> None:
        """Run `action` and wait until the page has drawn at least one frame after it."""
        before = self.hook("renders")
        action()
        wait_until(lambda: self.hook("renders") > before, 30, "a new frame")


Matrix = list[list[float]]


def multiply(a: Matrix, b: Matrix) -> Matrix:
    return [[sum(a[i][k] * b[k][j] for k in range(4)) for j in range(4)] for i in range(4)]


def pose(xyz: list[float], rotation: list[list[float]]) -> Matrix:
    return [[*rotation[i], xyz[i]] for i in range(3)] + [[0.0, 0.0, 0.0, 1.0]]


def rpy_rotation(roll: float, pitch: float, yaw: float) -> list[list[float]]:
    """URDF's fixed-axis roll, pitch, yaw: R = Rz(yaw) Ry(pitch) Rx(roll)."""
    cr, sr, cp, sp, cy, sy = (math.cos(roll), math.sin(roll), math.cos(pitch), math.sin(pitch),
                              math.cos(yaw), math.sin(yaw))
    return [[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr]]


def axis_rotation(axis: list[float], angle: float) -> list[list[float]]:
    x, y, z = (v / math.sqrt(sum(a * a for a in axis)) for v in axis)
    c, s, t = math.cos(angle), math.sin(angle), 1 - math.cos(angle)
    return [[t * x * x + c, t * x * y - s * z, t * x * z + s * y],
            [t * x * y + s * z, t * y * y + c, t * y * z - s * x],
            [t * x * z - s * y, t * y * z + s * x, t * z * z + c]]


def link_positions(urdf: str, values: dict[str, float]) -> dict[str, list[float]]:
    """Forward kinematics of the URDF, independent of three.js: each link's origin in the root frame."""
    def floats(text: str | None) -> list[float]:
        return [float(v) for v in (text or "0 0 0").split()]
    robot = ElementTree.fromstring(urdf.encode())
    joints = {j.find("child").get("link"): j for j in robot.findall("joint")}
    poses: dict[str, Matrix] = {}

    def world(link: str) -> Matrix:
        if link not in poses:
            joint = joints.get(link)
            if joint is None:
                poses[link] = pose([0.0, 0.0, 0.0], rpy_rotation(0, 0, 0))
            else:
                origin = joint.find("origin")
                xyz = floats(origin.get("xyz") if origin is not None else None)
                rpy = floats(origin.get("rpy") if origin is not None else None)
                local = pose(xyz, rpy_rotation(*rpy))
                axis = joint.find("axis")
                turn = axis_rotation(floats(axis.get("xyz") if axis is not None else "1 0 0"),
                                     values.get(joint.get("name"), 0.0))
                poses[link] = multiply(multiply(world(joint.find("parent").get("link")), local),
                                       pose([0.0, 0.0, 0.0], turn))
        return poses[link]

    return {link.get("name"): [row[3] for row in world(link.get("name"))[:3]] for link in robot.findall("link")}


def close(a: list[float], b: list[float], tolerance: float = 1e-9) -> bool:
    return len(a) == len(b) and all(math.isclose(x, y, abs_tol=tolerance) for x, y in zip(a, b))


def edit(path: Path, old: str, new: str) -> None:
    text = path.read_text()
    assert old in text, old
    path.write_text(text.replace(old, new, 1))
    st = path.stat()
    os.utime(path, ns=(st.st_atime_ns, st.st_mtime_ns + 2_000_000_000))


def find_line(path: Path, needle: str) -> int:
    return next(i for i, line in enumerate(path.read_text().splitlines(), 1) if needle in line)


@pytest.fixture
def example_page(browser: Browser, start_viewer, bundle: Path) -> Page:
    """The bundled example itself (read only), named as in the README: examples/gurdy/robot/..."""
    page = Page(browser, start_viewer(Source(GURDY_TOP, root_dir=str(ROOT)), assets=bundle))
    page.wait_drawn(1)
    return page


@pytest.fixture
def copy_page(browser: Browser, start_viewer, bundle: Path, gurdy: Path) -> Page:
    page = Page(browser, start_viewer(Source(str(gurdy)), assets=bundle))
    page.wait_drawn(1)
    return page


def test_gurdy_is_drawn_and_the_screenshot_is_saved(example_page: Page) -> None:
    page = example_page
    assert page.hook("robotName") == "gurdy"
    assert sorted(page.hook("links()")) == sorted(LINKS)
    joints = page.hook("joints()")
    assert [j["name"] for j in joints] == [HIP1, KNEE1, HIP2, KNEE2,
                                           "head_upperlegM3_joint", "upperlegM3_lowerlegM3_joint"]
    assert all(j["type"] == "revolute" for j in joints)
    hip = next(j for j in joints if j["name"] == HIP1)
    assert close(hip["range"], [-1.55, 0.0])
    sliders = page.browser.script(
        "return [...document.querySelectorAll('#joint-list input[type=range]')].map(s => [s.dataset.joint, +s.min, +s.max])")
    assert [s[0] for s in sliders] == [j["name"] for j in joints]
    assert close(sliders[0][1:], [-1.55, 0.0], 1e-12)
    assert page.hook("failures") == []   # every STL mesh loaded from the package folder
    assert page.hook("error") is None and page.hidden("error")
    assert "11 links, 10 joints" in page.text("status")
    data, image = page.screenshot()
    assert (image.width, image.height) == (WIDTH, HEIGHT)
    box = page.canvas_box()
    assert variance(image, box) > 200, "the 3D view is blank"
    # The three feet are red, green and blue; the head and legs are light grey.
    for colour in (red, green, blue):
        assert count(image, colour, box) > 100, colour.__name__
    assert count(image, light, box, step=2) > 2000
    SCREENSHOT.parent.mkdir(parents=True, exist_ok=True)
    SCREENSHOT.write_bytes(data)


def test_links_are_where_the_urdf_puts_them(copy_page: Page, gurdy: Path) -> None:
    """The page's link frames match forward kinematics done here, at rest and with a joint moved."""
    urdf = xacrokit.expand_file(str(gurdy)).text
    expected = link_positions(urdf, {})
    for link in LINKS:
        assert close(copy_page.position(link), expected[link], 1e-9), link
    copy_page.render_after(lambda: copy_page.browser.click(copy_page.slider(KNEE1)))
    moved = link_positions(urdf, {KNEE1: copy_page.joint(KNEE1)})
    assert not close(moved["footM1_link"], expected["footM1_link"], 1e-3)
    for link in LINKS:
        assert close(copy_page.position(link), moved[link], 1e-9), link


def test_the_findings_are_listed_beside_the_model(example_page: Page) -> None:
    checks = example_page.hook("checks")
    listed = example_page.browser.script("return document.querySelectorAll('#finding-list li').length")
    if checks["available"]:
        assert listed == len(checks["findings"])
        assert example_page.text("findings-count") == f"({listed})"
    else:
        assert listed == 0 and example_page.text("findings-note") == checks["reason"]


def test_a_slider_moves_its_leg_and_reset_puts_it_back(copy_page: Page) -> None:
    page = copy_page
    upper = page.matrix("upperleg_M1_link")
    foot1, foot2 = page.position("footM1_link"), page.position("footM2_link")
    label = page.browser.script(f"return document.querySelector('[data-joint=\"{HIP1}\"]').parentElement.textContent")
    page.render_after(lambda: page.browser.click(page.slider(HIP1)))   # a click in the middle of the track
    value = page.joint(HIP1)
    assert -1.55 < value < 0.0 and math.isclose(value, page.slider_value(HIP1), abs_tol=1e-9)
    assert not close(page.matrix("upperleg_M1_link"), upper, 1e-6), "the hip's child link did not turn"
    moved = page.position("footM1_link")
    assert math.dist(moved, foot1) > 0.01
    assert close(page.position("footM2_link"), foot2, 1e-12), "another leg moved"
    assert page.browser.script(
        f"return document.querySelector('[data-joint=\"{HIP1}\"]').parentElement.textContent") != label
    page.render_after(lambda: page.browser.click(page.browser.find("#reset")))
    assert page.joint(HIP1) == 0 and page.slider_value(HIP1) == 0
    assert close(page.matrix("upperleg_M1_link"), upper, 1e-9)


def test_link_frames_are_shown_on_request(copy_page: Page) -> None:
    page = copy_page
    _, plain = page.screenshot()
    assert page.hook("framesVisible") is False
    page.render_after(lambda: page.browser.click(page.browser.find("#frames")))
    assert page.hook("framesVisible") is True and page.hook("frames()") == len(LINKS)
    _, framed = page.screenshot()
    box = page.canvas_box()
    changed = sum(1 for a, b in zip(plain.pixels(box, 2), framed.pixels(box, 2)) if a != b)
    assert changed > 50, "the frames are not drawn"
    page.render_after(lambda: page.browser.click(page.browser.find("#frames")))
    assert page.hook("framesVisible") is False


def test_an_edit_reloads_without_losing_the_camera_or_the_sliders(copy_page: Page, gurdy: Path) -> None:
    page = copy_page
    page.render_after(lambda: page.browser.click(page.slider(KNEE2)))
    knee = page.joint(KNEE2)
    assert knee != 0
    start = page.hook("camera()")
    page.render_after(lambda: page.browser.drag(page.browser.find("#canvas"), 120, 40))
    camera = page.hook("camera()")
    assert not close(camera["position"], start["position"], 1e-6), "the drag did not orbit the camera"
    lower = page.position("lowerleg_M1_link")
    edit(gurdy, '<xacro:property name="upperleg_length" value="0.06"/>',
         '<xacro:property name="upperleg_length" value="0.09"/>')
    page.wait_drawn(2)
    assert page.hook("loads") == 2 and page.hook("modelVersion") == 2
    assert close(page.hook("camera()")["position"], camera["position"])
    assert close(page.hook("camera()")["target"], camera["target"])
    assert math.isclose(page.joint(KNEE2), knee, abs_tol=1e-12)
    assert math.isclose(page.slider_value(KNEE2), knee, abs_tol=1e-9)
    # The knee now sits 3 cm further from the hip: the longer upper leg is on screen.
    assert math.isclose(math.dist(page.position("lowerleg_M1_link"), lower), 0.03, abs_tol=1e-6)


def test_an_error_shows_file_and_line_and_keeps_the_model(copy_page: Page, gurdy: Path) -> None:
    page = copy_page
    materials = gurdy.parent / "gurdy_materials.xacro"
    line = find_line(materials, '<material name="red">')
    edit(materials, '<material name="red">', '<material name="${undefined_colour}">')
    wait_until(lambda: not page.hidden("error"), LOAD_TIMEOUT, "the error to show")
    headline = page.text("error-headline")
    assert f"gurdy_materials.xacro:{line}:" in headline
    details = page.text("error-text")
    assert "undefined_colour" in details and "included from" in details
    assert "last good model" in page.text("error-title")
    assert page.hook("modelVersion") == 1 and len(page.hook("links()")) == len(LINKS)
    _, image = page.screenshot()
    assert count(image, red, page.canvas_box()) > 100, "the last good model is gone"
    edit(materials, '<material name="${undefined_colour}">', '<material name="red">')
    wait_until(lambda: page.hidden("error"), LOAD_TIMEOUT, "the error to clear")
    page.wait_drawn(3)
    assert page.hook("error") is None


def test_a_file_broken_from_the_start_shows_its_error_then_the_model(browser: Browser, start_viewer,
                                                                    bundle: Path, gurdy: Path) -> None:
    line = find_line(gurdy, '<link name="base_link">')
    edit(gurdy, '<link name="base_link">', '<link name="${base_link_name}">')
    page = Page(browser, start_viewer(Source(str(gurdy)), assets=bundle))
    wait_until(lambda: not page.hidden("error"), LOAD_TIMEOUT, "the error to show")
    assert "nothing to show yet" in page.text("error-title")
    assert f"gurdy.urdf.xacro:{line}:" in page.text("error-headline")
    assert "base_link_name" in page.text("error-text")
    assert page.hook("links()") == []
    edit(gurdy, '<link name="${base_link_name}">', '<link name="base_link">')
    page.wait_drawn(2)
    assert page.hidden("error") and len(page.hook("links()")) == len(LINKS)


def test_a_stopped_server_is_shown_and_a_restarted_one_followed(browser: Browser, start_viewer, bundle: Path,
                                                                gurdy: Path) -> None:
    viewer = start_viewer(Source(str(gurdy)), assets=bundle)
    page = Page(browser, viewer)
    page.wait_drawn(1)
    assert page.hidden("connection")
    viewer.close()
    wait_until(lambda: not page.hidden("connection"), 60, "the page to notice the server stopped")
    # The file changes while no server runs; a new one on the same port starts again at version 1.
    edit(gurdy, '<xacro:property name="upperleg_length" value="0.06"/>',
         '<xacro:property name="upperleg_length" value="0.09"/>')
    lower = page.position("lowerleg_M1_link")
    preview = Preview(Source(str(gurdy)))
    preview.refresh()
    again = Viewer(preview, "127.0.0.1", viewer.server.port, str(bundle), 0.1).start()
    try:
        wait_until(lambda: page.hidden("connection") and page.hook("loads") == 2, LOAD_TIMEOUT,
                   "the page to follow the new server")
        assert math.isclose(math.dist(page.position("lowerleg_M1_link"), lower), 0.03, abs_tol=1e-6)
    finally:
        again.close()


def test_missing_meshes_are_listed_and_the_rest_is_drawn(browser: Browser, start_viewer, bundle: Path,
                                                         gurdy: Path) -> None:
    (gurdy.parents[1] / "meshes" / "gurdy_foot.stl").unlink()
    page = Page(browser, start_viewer(Source(str(gurdy)), assets=bundle))
    page.wait_drawn(1)
    failures = page.hook("failures")
    assert [f["file"] for f in failures] == ["package://gurdy_description/meshes/gurdy_foot.stl"] * 3
    assert all("not found" in f["message"] for f in failures)
    assert not page.hidden("problems") and "mesh not shown" in page.text("problem-list")
    _, image = page.screenshot()
    box = page.canvas_box()
    assert count(image, light, box, step=2) > 2000 and count(image, red, box) == 0


def test_check_findings_are_listed(browser: Browser, start_viewer, bundle: Path, gurdy: Path) -> None:
    pytest.importorskip("xacrokit.check")
    (gurdy.parents[1] / "meshes" / "gurdy_foot.stl").unlink()
    page = Page(browser, start_viewer(Source(str(gurdy)), assets=bundle))
    page.wait_drawn(1)
    items = page.browser.script("return [...document.querySelectorAll('#finding-list li')].map(li => li.textContent)")
    missing = [text for text in items if "gurdy_foot.stl" in text and "does not exist" in text]
    assert len(missing) == 3, items
    line = find_line(gurdy, '<mesh filename="${mesh_path}/${name}.stl"/>')
    assert all(f"gurdy.urdf.xacro:{line}:" in text and "in macro 'mesh_geometry'" in text for text in missing)
    assert page.text("findings-count") == f"({len(items)})"


TETRA_OBJ = "v 0 0 0\nv 0.1 0 0\nv 0 0.1 0\nv 0 0 0.1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n"
TETRA_DAE = """<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="meter" meter="1"/><up_axis>Z_UP</up_axis></asset>
  <library_geometries><geometry id="t" name="t"><mesh>
    <source id="t-pos"><float_array id="t-pos-a" count="12">0 0 0 0.1 0 0 0 0.1 0 0 0 0.1</float_array>
      <technique_common><accessor source="#t-pos-a" count="4" stride="3">
        <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
      </accessor></technique_common></source>
    <vertices id="t-vtx"><input semantic="POSITION" source="#t-pos"/></vertices>
    <triangles count="4"><input semantic="VERTEX" source="#t-vtx" offset="0"/><p>0 2 1 0 1 3 0 3 2 1 2 3</p></triangles>
  </mesh></geometry></library_geometries>
  <library_visual_scenes><visual_scene id="s"><node id="n"><instance_geometry url="#t"/></node></visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>
"""
SHAPES = """<?xml version="1.0"?>
<robot name="shapes" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <material name="red"><color rgba="0.8 0 0 1"/></material>
  <xacro:macro name="shape" params="name colour *geometry">
    <link name="${name}"><visual><xacro:insert_block name="geometry"/>
      <material name="${name}_colour"><color rgba="${colour}"/></material></visual></link>
  </xacro:macro>
  <link name="box_link"><visual><geometry><box size="0.2 0.2 0.2"/></geometry><material name="red"/></visual></link>
  <xacro:shape name="cylinder_link" colour="0 0.8 0 1"><geometry><cylinder radius="0.08" length="0.2"/></geometry></xacro:shape>
  <xacro:shape name="sphere_link" colour="0 0 0.8 1"><geometry><sphere radius="0.1"/></geometry></xacro:shape>
  <xacro:shape name="obj_link" colour="0.8 0.8 0 1"><geometry><mesh filename="package://shapes/meshes/tetra.obj" scale="2 2 2"/></geometry></xacro:shape>
  <xacro:shape name="dae_link" colour="0.8 0 0.8 1"><geometry><mesh filename="file://$(find shapes)/meshes/tetra.dae"/></geometry></xacro:shape>
  <joint name="spin" type="continuous"><parent link="box_link"/><child link="cylinder_link"/>
    <origin xyz="0.4 0 0"/><axis xyz="0 0 1"/></joint>
  <joint name="slide" type="prismatic"><parent link="box_link"/><child link="sphere_link"/>
    <origin xyz="0 0.4 0"/><axis xyz="0 0 1"/><limit lower="-0.1" upper="0.3" effort="1" velocity="1"/></joint>
  <joint name="obj_fixed" type="fixed"><parent link="box_link"/><child link="obj_link"/><origin xyz="-0.4 0 0"/></joint>
  <joint name="dae_fixed" type="fixed"><parent link="box_link"/><child link="dae_link"/><origin xyz="0 -0.4 0"/></joint>
</robot>
"""


def test_primitives_meshes_and_joint_kinds(browser: Browser, start_viewer, bundle: Path, tmp_path: Path) -> None:
    """Boxes, cylinders, spheres, OBJ and DAE meshes (package:// and file://) with their colours;
    continuous joints turn a full turn, prismatic ones slide within their limits."""
    package = tmp_path / "shapes"
    (package / "meshes").mkdir(parents=True)
    (package / "package.xml").write_text("<package><name>shapes</name></package>\n")
    (package / "meshes" / "tetra.obj").write_text(TETRA_OBJ)
    (package / "meshes" / "tetra.dae").write_text(TETRA_DAE)
    top = package / "shapes.urdf.xacro"
    top.write_text(SHAPES)
    page = Page(browser, start_viewer(Source(str(top)), assets=bundle))
    page.wait_drawn(1)
    assert page.hook("failures") == [] and page.hook("error") is None
    for link in ("box_link", "cylinder_link", "sphere_link", "obj_link", "dae_link"):
        assert page.hook(f"meshCount('{link}')") >= 1, link
    joints = {j["name"]: j for j in page.hook("joints()")}
    assert set(joints) == {"spin", "slide"}
    assert joints["spin"]["type"] == "continuous" and close(joints["spin"]["range"], [-math.pi, math.pi])
    assert joints["slide"]["type"] == "prismatic" and close(joints["slide"]["range"], [-0.1, 0.3])
    _, image = page.screenshot()
    box = page.canvas_box()
    yellow = lambda r, g, b: r > 90 and g > 90 and b < min(r, g) / 2   # noqa: E731
    for colour in (red, green, blue, yellow):
        assert count(image, colour, box, step=2) > 50, getattr(colour, "__name__", "yellow")
    sphere = page.position("sphere_link")
    page.render_after(lambda: page.browser.click(page.slider("slide")))   # the middle: 0.1 m up
    value = page.joint("slide")
    assert math.isclose(value, 0.1, abs_tol=0.01)
    assert close(page.position("sphere_link"), [sphere[0], sphere[1], sphere[2] + value], 1e-9)
