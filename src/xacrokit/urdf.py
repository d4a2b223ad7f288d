"""A typed, immutable URDF model read from an expanded document; each object knows its xacro source."""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from typing import Any, Callable, Iterator, Mapping

from .dom import CDATA, MARKER, TEXT, Element
from .errors import excerpt, render_stack
from .locate import attribute_value_span
from .source import Frame, Pos

Vector3 = tuple[float, float, float]
ZERO: Vector3 = (0.0, 0.0, 0.0)
JOINT_TYPES = ("revolute", "continuous", "prismatic", "fixed", "floating", "planar")
JOINT_DOF = {"revolute": 1, "continuous": 1, "prismatic": 1, "fixed": 0, "floating": 6, "planar": 3}
SHAPES = ("box", "cylinder", "sphere", "mesh")
# urdfdom reads numbers with a C++ stream: leading blanks are skipped, nothing may follow the number
_NUMBER = re.compile(r"[ \t\n\v\f\r]*[+-]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][+-]?[0-9]+)?\Z")


# -- provenance and findings -----------------------------------------------------------------

@dataclass(frozen=True)
class Source:
    """Where a URDF element came from: its path in the URDF and the xacro element that produced it."""

    path: str
    pos: Pos | None = field(default=None, compare=False)
    frame: Frame | None = field(default=None, compare=False)
    order: int = field(default=0, compare=False)   # the element's place in the document (pre-order)

    @property
    def location(self) -> str | None:
        """`file:line:col` of the xacro source element (None when unknown)."""
        return str(self.pos) if self.pos is not None else None

    def stack(self) -> list[str]:
        """The macro/include chain, innermost first: `in macro 'leg' (defined at …)`, `called from …`."""
        return [line.strip() for line in render_stack(self.frame, trim=False)]

    def attribute(self, name: str) -> Source:
        """The same element, located at the value of attribute `name` when the source spells it out."""
        pos = self.pos
        if pos is None or pos.file is None:
            return self
        span = attribute_value_span(pos.file, pos, name)
        if span is None:
            return self
        line, col = pos.file.position(span[0])
        return Source(self.path, Pos(pos.file, line, col), self.frame, self.order)


@dataclass(frozen=True)
class Finding:
    """One problem: severity ('error'/'warning'), the check that found it, a one-line message, where."""

    severity: str
    check: str
    message: str
    source: Source
    hint: str | None = None

    def __post_init__(self) -> None:
        object.__setattr__(self, "message", one_line(self.message))

    @property
    def location(self) -> str | None:
        return self.source.location

    @property
    def path(self) -> str:
        return self.source.path

    @property
    def stack(self) -> list[str]:
        return self.source.stack()

    def to_dict(self) -> dict[str, Any]:
        return {"severity": self.severity, "message": self.message, "location": self.location,
                "stack": self.stack, "path": self.path, "check": self.check, "hint": self.hint}

    def render(self) -> str:
        """gcc style: `file:line:col: error: message`, the source line, the stack, the URDF path."""
        where = f"{self.location}: " if self.location else ""
        lines = [f"{where}{self.severity}: {self.message}"]
        lines.extend(excerpt(self.source.pos))
        lines.extend(render_stack(self.source.frame))
        lines.append(f"  at {self.path}")
        if self.hint:
            lines.append(f"  hint: {self.hint}")
        return "\n".join(lines)


def one_line(text: str) -> str:
    """`text` with tabs and line breaks written as \\t, \\n, \\r (messages are one line)."""
    return text.replace("\t", "\\t").replace("\n", "\\n").replace("\r", "\\r")


# -- the model -------------------------------------------------------------------------------

@dataclass(frozen=True)
class Pose:
    xyz: Vector3 = ZERO
    rpy: Vector3 = ZERO
    source: Source | None = None


@dataclass(frozen=True)
class Inertia:
    ixx: float
    ixy: float
    ixz: float
    iyy: float
    iyz: float
    izz: float
    source: Source

    def matrix(self) -> tuple[Vector3, Vector3, Vector3]:
        """The symmetric tensor the six values stand for."""
        return ((self.ixx, self.ixy, self.ixz), (self.ixy, self.iyy, self.iyz),
                (self.ixz, self.iyz, self.izz))

    def is_diagonal(self) -> bool:
        return self.ixy == 0 and self.ixz == 0 and self.iyz == 0

    def principal_moments(self) -> Vector3:
        """The eigenvalues of the tensor, smallest first."""
        return symmetric_eigenvalues(self.matrix())


@dataclass(frozen=True)
class Inertial:
    origin: Pose
    mass: float | None
    inertia: Inertia | None
    source: Source
    mass_source: Source | None = None


@dataclass(frozen=True)
class Geometry:
    """A shape: box (size), cylinder (radius, length), sphere (radius) or mesh (filename, scale)."""

    kind: str
    source: Source
    size: Vector3 | None = None
    radius: float | None = None
    length: float | None = None
    filename: str | None = None
    scale: Vector3 | None = None


@dataclass(frozen=True)
class Material:
    """A material: robot-level, or inside a visual (then possibly only a name that refers to one)."""

    name: str | None
    source: Source
    color: tuple[float, float, float, float] | None = None
    texture: str | None = None
    rgba: str | None = None   # the rgba text as written (also when it could not be read)

    @property
    def defines(self) -> bool:
        """Whether it defines a colour or texture (not just refers to a material by name)."""
        return self.color is not None or self.texture is not None


@dataclass(frozen=True)
class Visual:
    origin: Pose
    geometry: Geometry | None
    source: Source
    name: str | None = None
    material: Material | None = None


@dataclass(frozen=True)
class Collision:
    origin: Pose
    geometry: Geometry | None
    source: Source
    name: str | None = None


@dataclass(frozen=True)
class Link:
    name: str | None
    source: Source
    inertial: Inertial | None = None
    visuals: tuple[Visual, ...] = ()
    collisions: tuple[Collision, ...] = ()


@dataclass(frozen=True)
class Limit:
    lower: float
    upper: float
    effort: float | None
    velocity: float | None
    source: Source
    has_lower: bool = True
    has_upper: bool = True
    readable: bool = True   # every number given could be read (else the defaults stand in)


@dataclass(frozen=True)
class Dynamics:
    damping: float
    friction: float
    source: Source


@dataclass(frozen=True)
class Mimic:
    joint: str | None
    multiplier: float
    offset: float
    source: Source


@dataclass(frozen=True)
class SafetyController:
    soft_lower_limit: float
    soft_upper_limit: float
    k_position: float
    k_velocity: float | None
    source: Source


@dataclass(frozen=True)
class Calibration:
    rising: float | None
    falling: float | None
    source: Source


@dataclass(frozen=True)
class Joint:
    name: str | None
    type: str | None
    source: Source
    parent: str | None = None
    child: str | None = None
    parent_source: Source | None = None
    child_source: Source | None = None
    origin: Pose = Pose()
    axis: Vector3 = (1.0, 0.0, 0.0)
    axis_source: Source | None = None
    limit: Limit | None = None
    dynamics: Dynamics | None = None
    mimic: Mimic | None = None
    safety_controller: SafetyController | None = None
    calibration: Calibration | None = None

    @property
    def dof(self) -> int:
        return JOINT_DOF.get(self.type or "", 0)


@dataclass(frozen=True)
class TransmissionJoint:
    name: str | None
    hardware_interfaces: tuple[str, ...]
    source: Source


@dataclass(frozen=True)
class Actuator:
    name: str | None
    hardware_interfaces: tuple[str, ...]
    mechanical_reduction: str | None
    source: Source


@dataclass(frozen=True)
class Transmission:
    name: str | None
    type: str | None
    source: Source
    joints: tuple[TransmissionJoint, ...] = ()
    actuators: tuple[Actuator, ...] = ()


@dataclass(frozen=True)
class Ros2ControlJoint:
    name: str | None
    command_interfaces: tuple[str, ...]
    state_interfaces: tuple[str, ...]
    source: Source


@dataclass(frozen=True)
class Ros2Control:
    """A `<ros2_control>` system: its hardware plugin and the joints it drives."""

    name: str | None
    type: str | None
    source: Source
    plugin: str | None = None
    joints: tuple[Ros2ControlJoint, ...] = ()


@dataclass(frozen=True)
class Gazebo:
    """A `<gazebo>` extension: for one link or joint (`reference`), or for the whole robot."""

    reference: str | None
    source: Source
    tags: tuple[str, ...] = ()
    settings: tuple[tuple[str, str], ...] = ()

    def setting(self, tag: str) -> str | None:
        return dict(self.settings).get(tag)


@dataclass(frozen=True)
class Robot:
    name: str | None
    source: Source
    links: tuple[Link, ...] = ()
    joints: tuple[Joint, ...] = ()
    materials: tuple[Material, ...] = ()
    transmissions: tuple[Transmission, ...] = ()
    gazebos: tuple[Gazebo, ...] = ()
    version: str | None = None
    ros2_controls: tuple[Ros2Control, ...] = ()

    def link(self, name: str) -> Link | None:
        """The first link called `name` (the one a parser keeps)."""
        return next((link for link in self.links if link.name == name), None)

    def joint(self, name: str) -> Joint | None:
        return next((joint for joint in self.joints if joint.name == name), None)

    def link_names(self) -> list[str]:
        """Link names in document order, without duplicates."""
        return list(dict.fromkeys(link.name for link in self.links if link.name))

    def joint_names(self) -> list[str]:
        return list(dict.fromkeys(joint.name for joint in self.joints if joint.name))

    def tree_joints(self) -> list[Joint]:
        """The joints that connect two existing links (the edges of the kinematic graph).

        Of joints with the same name only the first counts, as parsers keep only that one.
        """
        names = set(self.link_names())
        seen: set[str] = set()
        found = []
        for joint in self.joints:
            if joint.name in seen:
                continue
            if joint.name:
                seen.add(joint.name)
            if joint.parent in names and joint.child in names:
                found.append(joint)
        return found

    def children(self) -> dict[str, list[Joint]]:
        """Each link's child joints, in document order."""
        found: dict[str, list[Joint]] = {name: [] for name in self.link_names()}
        for joint in self.tree_joints():
            found[joint.parent].append(joint)   # type: ignore[index]
        return found

    def parent_joint(self) -> dict[str, Joint]:
        """Each link's parent joint (the first one, when a link wrongly has several)."""
        found: dict[str, Joint] = {}
        for joint in self.tree_joints():
            found.setdefault(joint.child, joint)   # type: ignore[arg-type]
        return found

    def root_links(self) -> list[str]:
        """Links that are nobody's child, in document order."""
        parents = self.parent_joint()
        return [name for name in self.link_names() if name not in parents]

    def leaf_links(self) -> list[str]:
        children = self.children()
        return [name for name in self.link_names() if not children[name]]


@dataclass(frozen=True)
class Parsed:
    """A robot and what was wrong while reading it (malformed numbers, missing elements …)."""

    robot: Robot | None
    findings: tuple[Finding, ...]


# -- reading --------------------------------------------------------------------------------

def parse_result(result: Any) -> Parsed:
    """The robot of an expansion result (`xacrokit.api.Result`)."""
    return parse_element(result.document.root)


def parse_element(root: Element) -> Parsed:
    """Read a `<robot>` element the way urdfdom does, collecting every problem instead of stopping."""
    reader = _Reader(root)
    robot = reader.robot(root)
    return Parsed(robot, tuple(reader.findings))


def parse_number(text: str | None) -> float | None:
    """A number as urdfdom accepts it (C locale, optional leading blanks, finite), else None."""
    if text is None or not _NUMBER.match(text):
        return None
    value = float(text)
    return value if math.isfinite(value) else None


def parse_vector(text: str, count: int = 3) -> tuple[tuple[float, ...] | None, str | None]:
    """`count` numbers split on spaces only, as urdfdom does: (values, None) or (None, why not)."""
    values: list[float] = []
    for piece in text.split(" "):
        if not piece:
            continue
        value = parse_number(piece)
        if value is None:
            return None, f"'{piece}' is not a number"
        values.append(value)
    if len(values) != count:
        return None, f"{len(values)} number{'s' if len(values) != 1 else ''} where {count} are needed"
    return tuple(values), None


def symmetric_eigenvalues(m: tuple[Vector3, Vector3, Vector3]) -> Vector3:
    """Eigenvalues of a symmetric 3x3 matrix, smallest first (cyclic Jacobi rotations, no numpy).

    Jacobi keeps the absolute error near machine precision times the norm, so tiny principal
    moments next to large ones (thin rods in any orientation) keep their sign.
    """
    a = [[float(m[i][j]) for j in range(3)] for i in range(3)]
    for _ in range(50):
        off = a[0][1] ** 2 + a[0][2] ** 2 + a[1][2] ** 2
        if off == 0 or off < 1e-36 * sum(a[i][i] ** 2 for i in range(3)):
            break
        for p, q in ((0, 1), (0, 2), (1, 2)):
            if a[p][q] == 0:
                continue
            theta = (a[q][q] - a[p][p]) / (2 * a[p][q])
            t = math.copysign(1.0, theta) / (abs(theta) + math.sqrt(theta * theta + 1))
            c = 1 / math.sqrt(t * t + 1)
            s = t * c
            for k in range(3):   # A <- A J (columns p, q)
                akp, akq = a[k][p], a[k][q]
                a[k][p], a[k][q] = c * akp - s * akq, s * akp + c * akq
            for k in range(3):   # A <- J^T A (rows p, q)
                apk, aqk = a[p][k], a[q][k]
                a[p][k], a[q][k] = c * apk - s * aqk, s * apk + c * aqk
    low, mid, high = sorted(a[i][i] for i in range(3))
    return low, mid, high


def _quote(value: str) -> str:
    """An XPath string literal (XPath 1.0 has no escapes: pick the quote the value lacks)."""
    if "'" not in value:
        return f"'{value}'"
    if '"' not in value:
        return f'"{value}"'
    return "concat('" + value.replace("'", "', \"'\", '") + "')"


class _Reader:
    """Builds the model; `findings` collects what urdfdom would reject or silently drop."""

    def __init__(self, root: Element) -> None:
        self.findings: list[Finding] = []
        self.order: dict[int, int] = {}
        todo = [root]
        while todo:
            element = todo.pop()
            self.order[id(element)] = len(self.order)
            todo.extend(reversed(element.elements()))

    def report(self, check: str, message: str, source: Source, severity: str = "error",
               hint: str | None = None) -> None:
        self.findings.append(Finding(severity, check, message, source, hint))

    # -- helpers ----------------------------------------------------------------------------

    def source(self, element: Element, path: str) -> Source:
        return Source(path, element.pos, element.frame, self.order.get(id(element), 0))

    def first(self, element: Element, tag: str, source: Source) -> Element | None:
        """The first child `<tag>` (the one urdfdom reads); a warning when there are more."""
        found = [c for c in element.elements() if c.tag == tag]
        if len(found) > 1:
            extra = self.source(found[1], f"{source.path}/{tag}[2]")
            self.report("duplicate-element", f"<{element.tag}> has {len(found)} <{tag}> elements; "
                        f"only the first is used", extra, "warning")
        return found[0] if found else None

    def number(self, element: Element, attr: str, source: Source, required: bool = False,
               default: float | None = 0.0) -> float | None:
        text = element.attrs.get(attr)
        if text is None:
            if required:
                self.report("missing-attribute", f"<{element.tag}> has no '{attr}' attribute", source)
            return None if required else default
        value = parse_number(text)
        if value is None:
            self.report("number", f"{attr}='{text}' is not a number", source.attribute(attr),
                        hint=_number_hint(text))
        return value

    def vector(self, element: Element, attr: str, source: Source,
               default: Vector3 | None = ZERO) -> Vector3 | None:
        text = element.attrs.get(attr)
        if text is None:
            return default
        values, why = parse_vector(text)
        if values is None:
            self.report("vector", f"{attr}='{text}' is not a vector of 3 numbers: {why}",
                        source.attribute(attr), hint=_vector_hint(text))
            return None
        return values   # type: ignore[return-value]

    def pose(self, parent: Element, source: Source) -> Pose:
        element = self.first(parent, "origin", source)
        if element is None:
            return Pose()
        where = self.source(element, f"{source.path}/origin")
        xyz = self.vector(element, "xyz", where) or ZERO
        rpy = self.vector(element, "rpy", where) or ZERO
        return Pose(xyz, rpy, where)

    def name(self, element: Element, what: str, source: Source) -> str | None:
        name = element.attrs.get("name")
        if name is None:
            self.report("name", f"{what} without a name", source)
        elif not name:
            self.report("name", f"{what} with an empty name", source.attribute("name"))
        return name or None

    # -- the robot --------------------------------------------------------------------------

    def robot(self, root: Element) -> Robot | None:
        source = self.source(root, "/" + root.tag)
        if root.tag != "robot":
            self.report("not-urdf", f"the root element is <{root.tag}>, not <robot>: this is not a URDF",
                        source)
            return None
        name = root.attrs.get("name")
        if name is None:
            self.report("robot-name", "<robot> has no 'name' attribute", source)
        version = root.attrs.get("version")
        if version is not None:
            self._version(version, source)
        paths = _child_paths(root, "/robot")
        links, joints, materials, transmissions, gazebos, controls = [], [], [], [], [], []
        for child, path in paths:
            if child.tag == "link":
                links.append(self.link(child, path))
            elif child.tag == "joint":
                joints.append(self.joint(child, path))
            elif child.tag == "material":
                materials.append(self.material(child, path, inline=False))
            elif child.tag == "transmission":
                transmissions.append(self.transmission(child, path))
            elif child.tag == "gazebo":
                gazebos.append(self.gazebo(child, path))
            elif child.tag == "ros2_control":
                controls.append(self.ros2_control(child, path))
        return Robot(name, source, tuple(links), tuple(joints), tuple(materials),
                     tuple(transmissions), tuple(gazebos), version, tuple(controls))

    def _version(self, version: str, source: Source) -> None:
        major, dot, minor = version.partition(".")
        if not (dot and major.isdigit() and minor.isdigit()):
            self.report("robot-version", f"version='{version}' is not of the form 'x.y'",
                        source.attribute("version"))
        elif (int(major), int(minor)) != (1, 0):
            self.report("robot-version", f"version='{version}': only URDF version 1.0 exists",
                        source.attribute("version"))

    # -- links ------------------------------------------------------------------------------

    def link(self, element: Element, path: str) -> Link:
        source = self.source(element, path)
        name = self.name(element, "<link>", source)
        inertial_element = self.first(element, "inertial", source)
        inertial = None
        if inertial_element is not None:
            inertial = self.inertial(inertial_element, f"{path}/inertial")
        visuals = tuple(self.visual(child, child_path)
                        for child, child_path in _child_paths(element, path, "visual"))
        collisions = tuple(self.collision(child, child_path)
                           for child, child_path in _child_paths(element, path, "collision"))
        return Link(name, source, inertial, visuals, collisions)

    def inertial(self, element: Element, path: str) -> Inertial:
        source = self.source(element, path)
        origin = self.pose(element, source)
        mass_element = self.first(element, "mass", source)
        mass = mass_source = None
        if mass_element is None:
            self.report("missing-element", "<inertial> has no <mass>", source)
        else:
            mass_source = self.source(mass_element, f"{path}/mass")
            mass = self.number(mass_element, "value", mass_source, required=True)
        inertia_element = self.first(element, "inertia", source)
        inertia = None
        if inertia_element is None:
            self.report("missing-element", "<inertial> has no <inertia>", source)
        else:
            where = self.source(inertia_element, f"{path}/inertia")
            values = [self.number(inertia_element, key, where, required=True)
                      for key in ("ixx", "ixy", "ixz", "iyy", "iyz", "izz")]
            if all(v is not None for v in values):
                inertia = Inertia(*values, source=where)   # type: ignore[arg-type, misc]
        if mass_source is not None and mass_element is not None:
            mass_source = mass_source.attribute("value")
        return Inertial(origin, mass, inertia, source, mass_source)

    def visual(self, element: Element, path: str) -> Visual:
        source = self.source(element, path)
        origin = self.pose(element, source)
        geometry = self.geometry(element, source)
        material_element = self.first(element, "material", source)
        material = None
        if material_element is not None:
            material = self.material(material_element, f"{path}/material", inline=True)
        return Visual(origin, geometry, source, element.attrs.get("name"), material)

    def collision(self, element: Element, path: str) -> Collision:
        source = self.source(element, path)
        return Collision(self.pose(element, source), self.geometry(element, source), source,
                         element.attrs.get("name"))

    def geometry(self, parent: Element, parent_source: Source) -> Geometry | None:
        element = self.first(parent, "geometry", parent_source)
        if element is None:
            self.report("missing-element", f"<{parent.tag}> has no <geometry>", parent_source)
            return None
        path = f"{parent_source.path}/geometry"
        shapes = element.elements()
        if not shapes:
            self.report("geometry", "<geometry> has no shape (box, cylinder, sphere or mesh)",
                        self.source(element, path))
            return None
        shape = shapes[0]
        source = self.source(shape, f"{path}/{shape.tag}")
        if len(shapes) > 1:
            self.report("duplicate-element", f"<geometry> has {len(shapes)} shapes; only the first, "
                        f"<{shape.tag}>, is used", self.source(shapes[1], f"{path}/{shapes[1].tag}"),
                        "warning")
        if shape.tag == "box":
            if "size" not in shape.attrs:
                self.report("missing-attribute", "<box> has no 'size' attribute", source)
                return None
            size = self.vector(shape, "size", source, None)
            return Geometry("box", source, size=size) if size is not None else None
        if shape.tag == "sphere":
            radius = self.number(shape, "radius", source, required=True)
            return Geometry("sphere", source, radius=radius) if radius is not None else None
        if shape.tag == "cylinder":
            missing = [a for a in ("radius", "length") if a not in shape.attrs]
            if missing:
                self.report("missing-attribute", f"<cylinder> has no '{missing[0]}' attribute "
                            "(it needs radius and length)", source)
                return None
            radius = self.number(shape, "radius", source, required=True)
            length = self.number(shape, "length", source, required=True)
            if radius is None or length is None:
                return None
            return Geometry("cylinder", source, radius=radius, length=length)
        if shape.tag == "mesh":
            filename = shape.attrs.get("filename")
            if filename is None:
                self.report("missing-attribute", "<mesh> has no 'filename' attribute", source)
                return None
            scale = self.vector(shape, "scale", source, (1.0, 1.0, 1.0))
            if scale is None:
                return None
            return Geometry("mesh", source, filename=filename, scale=scale)
        self.report("geometry", f"<{shape.tag}> is not a URDF shape (box, cylinder, sphere or mesh)",
                    source)
        return None

    def material(self, element: Element, path: str, inline: bool) -> Material:
        source = self.source(element, path)
        name = element.attrs.get("name")
        if name is None:
            where = "a visual's <material>" if inline else "<material>"
            self.report("name", f"{where} without a name", source)
        texture = color = None
        texture_element = self.first(element, "texture", source)
        if texture_element is not None:
            texture = texture_element.attrs.get("filename")
        color_element = self.first(element, "color", source)
        rgba_given = color_element is not None and "rgba" in color_element.attrs
        if rgba_given:
            color = self.color(color_element, self.source(color_element, f"{path}/color"))
        material = Material(name, source, color, texture,
                            color_element.attrs["rgba"] if rgba_given else None)
        if not inline and name is not None and not material.defines and not rgba_given:
            self.report("material", f"material '{name}' defines neither a colour nor a texture",
                        source, hint='add <color rgba="r g b a"/> (values 0 to 1) or '
                                     '<texture filename="…"/>')
        return material

    def color(self, element: Element, source: Source) -> tuple[float, float, float, float] | None:
        text = element.attrs["rgba"]
        values, why = parse_vector(text, 4)
        where = source.attribute("rgba")
        if values is None:
            self.report("color", f"rgba='{text}' is not 4 numbers: {why}", where)
            return None
        outside = [v for v in values if not 0 <= v <= 1]
        if outside:
            self.report("color", f"rgba='{text}': colour components go from 0 to 1 "
                        f"({outside[0]:g} is outside)", where)
            return None
        return values   # type: ignore[return-value]

    # -- joints -----------------------------------------------------------------------------

    def joint(self, element: Element, path: str) -> Joint:
        source = self.source(element, path)
        name = self.name(element, "<joint>", source)
        label = f"joint '{name}'" if name else "joint"
        kind = element.attrs.get("type")
        if kind is None:
            self.report("joint-type", f"{label} has no 'type' attribute", source,
                        hint="one of: " + ", ".join(JOINT_TYPES))
        elif kind not in JOINT_TYPES:
            self.report("joint-type", f"{label} has the unknown type '{kind}'",
                        source.attribute("type"), hint="one of: " + ", ".join(JOINT_TYPES))
        parent, parent_source = self.link_ref(element, "parent", source, label)
        child, child_source = self.link_ref(element, "child", source, label)
        origin = self.pose(element, source)
        axis, axis_source = (1.0, 0.0, 0.0), None
        if kind in ("revolute", "continuous", "prismatic", "planar"):
            axis, axis_source = self.axis(element, source)
        limit = self.limit(element, source, label, kind)
        return Joint(name, kind, source, parent, child, parent_source, child_source, origin,
                     axis, axis_source, limit, self.dynamics(element, source),
                     self.mimic(element, source), self.safety(element, source),
                     self.calibration(element, source))

    def link_ref(self, joint: Element, tag: str, source: Source,
                 label: str) -> tuple[str | None, Source | None]:
        element = self.first(joint, tag, source)
        if element is None:
            self.report("missing-element", f"{label} has no <{tag}>", source,
                        hint=f'add <{tag} link="…"/>')
            return None, None
        where = self.source(element, f"{source.path}/{tag}")
        link = element.attrs.get("link")
        if not link:
            self.report("missing-attribute", f"the <{tag}> of {label} has no 'link' attribute"
                        if link is None else f"the <{tag}> of {label} names an empty link", where)
            return None, where
        return link, where.attribute("link")

    def axis(self, joint: Element, source: Source) -> tuple[Vector3, Source | None]:
        element = self.first(joint, "axis", source)
        if element is None:
            return (1.0, 0.0, 0.0), None
        where = self.source(element, f"{source.path}/axis")
        if "xyz" not in element.attrs:
            return ZERO, where   # urdfdom leaves the axis at (0, 0, 0)
        axis = self.vector(element, "xyz", where, None)
        return (axis if axis is not None else (1.0, 0.0, 0.0)), where.attribute("xyz")

    def limit(self, joint: Element, source: Source, label: str, kind: str | None) -> Limit | None:
        element = self.first(joint, "limit", source)
        if element is None:
            if kind in ("revolute", "prismatic"):
                self.report("joint-limit", f"{kind} {label} has no <limit>", source,
                            hint='add <limit lower="…" upper="…" effort="…" velocity="…"/>'
                                 + ("; a revolute joint without limits is 'continuous'"
                                    if kind == "revolute" else ""))
            return None
        where = self.source(element, f"{source.path}/limit")
        lower = self.number(element, "lower", where)
        upper = self.number(element, "upper", where)
        effort = self.number(element, "effort", where, required=True)
        velocity = self.number(element, "velocity", where, required=True)
        readable = all(value is not None or key not in element.attrs for key, value in
                       (("lower", lower), ("upper", upper), ("effort", effort), ("velocity", velocity)))
        return Limit(lower if lower is not None else 0.0, upper if upper is not None else 0.0,
                     effort, velocity, where, "lower" in element.attrs, "upper" in element.attrs,
                     readable)

    def dynamics(self, joint: Element, source: Source) -> Dynamics | None:
        element = self.first(joint, "dynamics", source)
        if element is None:
            return None
        where = self.source(element, f"{source.path}/dynamics")
        if "damping" not in element.attrs and "friction" not in element.attrs:
            self.report("missing-attribute", "<dynamics> has neither 'damping' nor 'friction'", where)
        damping = self.number(element, "damping", where)
        friction = self.number(element, "friction", where)
        return Dynamics(damping or 0.0, friction or 0.0, where)

    def mimic(self, joint: Element, source: Source) -> Mimic | None:
        element = self.first(joint, "mimic", source)
        if element is None:
            return None
        where = self.source(element, f"{source.path}/mimic")
        target = element.attrs.get("joint")
        if not target:
            self.report("missing-attribute", "<mimic> names no joint to follow", where)
        multiplier = self.number(element, "multiplier", where, default=1.0)
        offset = self.number(element, "offset", where)
        return Mimic(target or None, 1.0 if multiplier is None else multiplier, offset or 0.0,
                     where.attribute("joint") if target else where)

    def safety(self, joint: Element, source: Source) -> SafetyController | None:
        element = self.first(joint, "safety_controller", source)
        if element is None:
            return None
        where = self.source(element, f"{source.path}/safety_controller")
        lower = self.number(element, "soft_lower_limit", where)
        upper = self.number(element, "soft_upper_limit", where)
        k_position = self.number(element, "k_position", where)
        k_velocity = self.number(element, "k_velocity", where, required=True)
        return SafetyController(lower or 0.0, upper or 0.0, k_position or 0.0, k_velocity, where)

    def calibration(self, joint: Element, source: Source) -> Calibration | None:
        element = self.first(joint, "calibration", source)
        if element is None:
            return None
        where = self.source(element, f"{source.path}/calibration")
        return Calibration(self.number(element, "rising", where, default=None),
                           self.number(element, "falling", where, default=None), where)

    # -- extensions -------------------------------------------------------------------------

    def transmission(self, element: Element, path: str) -> Transmission:
        source = self.source(element, path)
        name = self.name(element, "<transmission>", source)
        type_element = self.first(element, "type", source)
        kind = _text(type_element) if type_element is not None else element.attrs.get("type")
        joints = tuple(TransmissionJoint(child.attrs.get("name"), _interfaces(child),
                                         self.source(child, child_path))
                       for child, child_path in _child_paths(element, path, "joint"))
        actuators = tuple(Actuator(child.attrs.get("name"), _interfaces(child),
                                   _child_text(child, "mechanicalReduction"),
                                   self.source(child, child_path))
                          for child, child_path in _child_paths(element, path, "actuator"))
        return Transmission(name, kind, source, joints, actuators)

    def ros2_control(self, element: Element, path: str) -> Ros2Control:
        hardware = next((c for c in element.elements() if c.tag == "hardware"), None)
        plugin = _child_text(hardware, "plugin") if hardware is not None else None
        joints = tuple(Ros2ControlJoint(child.attrs.get("name"),
                                        _interface_names(child, "command_interface"),
                                        _interface_names(child, "state_interface"),
                                        self.source(child, child_path))
                       for child, child_path in _child_paths(element, path, "joint"))
        return Ros2Control(element.attrs.get("name"), element.attrs.get("type"),
                           self.source(element, path), plugin, joints)

    def gazebo(self, element: Element, path: str) -> Gazebo:
        source = self.source(element, path)
        children = element.elements()
        settings = tuple((c.tag, _text(c)) for c in children if not c.elements())
        return Gazebo(element.attrs.get("reference"), source, tuple(c.tag for c in children), settings)


# -- small helpers --------------------------------------------------------------------------

def _child_paths(element: Element, path: str, tag: str | None = None) -> Iterator[tuple[Element, str]]:
    """Child elements with their URDF paths: `tag[@name='x']` when named uniquely, else `tag[n]`."""
    children = [c for c in element.elements() if tag is None or c.tag == tag]
    counts: dict[str, int] = {}
    names: dict[tuple[str, str], int] = {}
    for child in children:
        counts[child.tag] = counts.get(child.tag, 0) + 1
        key = _key_attribute(child)
        if key is not None:
            names[(child.tag, key)] = names.get((child.tag, key), 0) + 1
    seen: dict[str, int] = {}
    for child in children:
        seen[child.tag] = seen.get(child.tag, 0) + 1
        key = _key_attribute(child)
        attr = "reference" if child.tag == "gazebo" else "name"
        if key is not None and names[(child.tag, key)] == 1:
            step = f"{child.tag}[@{attr}={_quote(key)}]"
        elif counts[child.tag] > 1:
            step = f"{child.tag}[{seen[child.tag]}]"
        else:
            step = child.tag
        yield child, f"{path}/{step}"


def _key_attribute(element: Element) -> str | None:
    value = element.attrs.get("reference" if element.tag == "gazebo" else "name")
    return value if value else None


def _text(element: Element) -> str:
    return "".join(getattr(c, "data", "") for c in element.children
                   if c.kind in (TEXT, CDATA, MARKER)).strip()


def _child_text(element: Element, tag: str) -> str | None:
    found = next((c for c in element.elements() if c.tag == tag), None)
    return _text(found) if found is not None else element.attrs.get(tag)


def _interfaces(element: Element) -> tuple[str, ...]:
    return tuple(_text(c) for c in element.elements() if c.tag == "hardwareInterface")


def _interface_names(element: Element, tag: str) -> tuple[str, ...]:
    return tuple(c.attrs.get("name", "") for c in element.elements() if c.tag == tag)


def _number_hint(text: str) -> str | None:
    stripped = text.strip()
    if stripped != text and parse_number(stripped) is not None:
        return "remove the blanks after the number: URDF parsers reject them"
    if "," in text:
        return "use a dot as the decimal separator"
    if stripped.lower() in ("inf", "-inf", "+inf", "nan", "infinity", "-infinity"):
        return "URDF parsers accept only finite numbers"
    if "${" in text or "$(" in text:
        return "an unexpanded xacro expression: was the file processed by xacro?"
    return None


def _vector_hint(text: str) -> str | None:
    if "," in text:
        return "separate the numbers with spaces, not commas"
    if any(c in text for c in "\t\n\r"):
        return "separate the numbers with spaces: URDF parsers do not split on tabs or newlines"
    return _number_hint(text)


def load_file(path: Any, mappings: Any = None, *, packages: Any = None, root_dir: Any = None,
              on_warning: Any = None, **settings: Any) -> tuple[Any, Parsed]:
    """Expand a xacro (or URDF) file and read its robot; raises XacroError when it cannot expand.

    `settings` are expand_file's (trusted=False, allow_dirs, limits)."""
    from .api import expand_file
    result = expand_file(path, mappings, packages=packages, root_dir=root_dir,
                         on_warning=on_warning or (lambda diagnostic: None), **settings)
    return result, parse_result(result)


def robot_for_tool(options: Any, mappings: Mapping[str, str], stderr: Any,
                   use: Callable[[Robot], Any]) -> Any:
    """For the graph and info commands: expand and parse the input, then `use(robot)`.

    Problems (the file cannot be expanded, it is not a URDF, a bug of ours) are reported on
    `stderr` and give None; the command then exits 2.
    """
    from .cli import diagnostic_printer, guarded, limit_settings
    ok, parsed = guarded(stderr, lambda: load_file(
        options.input, mappings, packages=dict(options.package), root_dir=options.root_dir,
        on_warning=diagnostic_printer(stderr), **limit_settings(options))[1])
    if not ok:
        return None
    if parsed.robot is None:
        stderr.write("\n".join(f.render() for f in parsed.findings) + "\n")
        return None
    ok, value = guarded(stderr, lambda: use(parsed.robot))
    return value if ok else None
