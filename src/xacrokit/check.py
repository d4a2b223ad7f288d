"""`xacrokit check`: what check_urdf rejects plus physics mistakes, each located in the xacro source."""

from __future__ import annotations

import collections
import os
from typing import Any, Callable, Iterator, Mapping, Sequence, TextIO

from .errors import did_you_mean
from .urdf import Finding, Inertia, Joint, Link, Material, Robot, Source, Visual, parse_result

__all__ = ["Finding", "check_result", "check_file", "check_robot", "main", "CHECKS"]

RELATIVE_TOLERANCE = 1e-6   # for the triangle inequality, relative to the largest principal moment
SINGULAR = 1e-12            # a principal moment this small relative to the largest counts as zero
LUMPING_OFF = ("disableFixedJointLumping", "preserveFixedJoint")
TRUE = ("true", "1")

# check id -> (severity, what it reports); docs/check.md lists the same
CHECKS: dict[str, tuple[str, str]] = {
    "not-urdf": ("error", "the document's root element is not <robot>"),
    "robot-name": ("error", "<robot> has no name"),
    "robot-version": ("error", "<robot version> is not 1.0"),
    "no-links": ("error", "the robot has no <link>"),
    "name": ("error", "a link, joint, material or transmission without a name, or with an empty one"),
    "duplicate-name": ("error", "two links, two joints or two robot-level materials with the same name"),
    "missing-element": ("error", "a required element is missing (<mass>, <inertia>, <geometry>, "
                                 "<parent>, <child>)"),
    "missing-attribute": ("error", "a required attribute is missing (limit effort and velocity, "
                                   "ixx…izz, box size …)"),
    "number": ("error", "a value is not a number as URDF parsers read it"),
    "vector": ("error", "a vector (xyz, rpy, size, scale) is not 3 numbers separated by spaces"),
    "color": ("error", "rgba is not 4 numbers from 0 to 1"),
    "material": ("error", "a robot-level material with neither colour nor texture"),
    "joint-type": ("error", "a joint without a type or with an unknown one"),
    "joint-limit": ("error", "a revolute or prismatic joint without <limit>"),
    "geometry": ("error", "<geometry> without a shape, or with an unknown shape"),
    "unknown-link": ("error", "a joint's parent or child is not a link of the robot"),
    "multiple-parents": ("error", "a link is the child of more than one joint"),
    "cycle": ("error", "joints that form a cycle"),
    "root": ("error", "more than one root link (links not connected to the tree)"),
    "axis-zero": ("error", "a joint axis of length zero"),
    "limit-order": ("error", "a joint limit with lower > upper"),
    "limit-negative": ("error", "a negative effort or velocity limit"),
    "limit-range": ("warning", "a revolute or prismatic joint whose limit has neither lower nor "
                               "upper: its range is [0, 0]"),
    "mimic": ("error", "a mimic joint following a joint that does not exist, or itself"),
    "mass": ("error", "a mass that is not > 0"),
    "inertia": ("error", "an inertia tensor that is not positive definite"),
    "inertia-triangle": ("warning", "principal moments that break the triangle inequality"),
    "geometry-size": ("error", "a box, cylinder or sphere with a size that is not > 0"),
    "material-undefined": ("error", "a visual refers to a material that is not defined before it"),
    "material-redefined": ("warning", "a material defined again with another colour (the first wins)"),
    "transmission": ("error", "a transmission naming a joint that does not exist"),
    "gazebo-reference": ("warning", "a <gazebo reference> naming no link or joint"),
    "ros2-control-joint": ("warning", "a <ros2_control> joint that is not a joint of the robot"),
    "mesh": ("error", "a mesh or texture file that does not exist (skipped with --skip-meshes)"),
    "no-inertial": ("warning", "a link a simulator drops: no mass, nor any link fixed to it"),
    "duplicate-element": ("warning", "a repeated element of which only the first is read"),
}


# -- the API ---------------------------------------------------------------------------------

def check_file(path: Any, mappings: Mapping[str, Any] | None = None, *,
               packages: Mapping[str, Any] | None = None, root_dir: Any = None,
               skip_meshes: bool = False) -> list[Finding]:
    """Expand `path` and check the robot; raises XacroError when it cannot be expanded."""
    from .api import expand_file
    result = expand_file(path, mappings, packages=packages, root_dir=root_dir,
                         on_warning=lambda diagnostic: None)
    return check_result(result, skip_meshes=skip_meshes)


def check_result(result: Any, *, skip_meshes: bool = False, resolver: Any = None) -> list[Finding]:
    """The findings for an expansion result (`xacrokit.api.Result`), in a stable order."""
    parsed = parse_result(result)
    findings = list(parsed.findings)
    if parsed.robot is None:
        return findings
    locate = None
    if not skip_meshes:
        resolver = resolver if resolver is not None else result.context.resolver
        locate = file_locator(resolver, _input_folder(result))
        guard = getattr(result.context, "guard", None)
        if guard is not None:
            locate = _confined(locate, guard)
    findings.extend(check_robot(parsed.robot, locate))
    return sorted(findings, key=lambda finding: finding.source.order)


def check_robot(robot: Robot, locate: Callable[[str], tuple[str | None, str | None]] | None = None
                ) -> list[Finding]:
    """The model checks (names, tree, joints, physics, references, files) for a parsed robot."""
    found: list[Finding] = []
    for check in (_names, _tree, _joints, _inertials, _geometries, _materials, _transmissions,
                  _ros2_control_joints, _gazebo_references, _dropped_links):
        found.extend(check(robot))
    if locate is not None:
        found.extend(_files(robot, locate))
    return found


def _error(check: str, message: str, source: Source, hint: str | None = None) -> Finding:
    return Finding("error", check, message, source, hint)


def _warning(check: str, message: str, source: Source, hint: str | None = None) -> Finding:
    return Finding("warning", check, message, source, hint)


# -- names -----------------------------------------------------------------------------------

def _names(robot: Robot) -> Iterator[Finding]:
    if not robot.links:
        yield _error("no-links", "the robot has no links", robot.source,
                     "a file with only macros is a library: include it from a robot file")
    for kind, items in (("link", robot.links), ("joint", robot.joints),
                        ("material", robot.materials)):
        first: dict[str, Source] = {}
        for item in items:
            if item.name is None:
                continue
            if item.name in first:
                yield _error("duplicate-name", f"{kind} '{item.name}' is defined twice "
                             f"(first at {first[item.name].location})", item.source)
            else:
                first[item.name] = item.source


# -- the kinematic tree ----------------------------------------------------------------------

def _tree(robot: Robot) -> Iterator[Finding]:
    names = robot.link_names()
    if not names:
        return   # "the robot has no links" says it all
    known = set(names)
    broken = any(j.parent not in known or j.child not in known for j in robot.joints)
    for joint in robot.joints:
        for role, link, source in (("parent", joint.parent, joint.parent_source),
                                   ("child", joint.child, joint.child_source)):
            if link is not None and link not in known:
                guess = did_you_mean(link, names)
                yield _error("unknown-link", f"{role} link '{link}' of joint '{joint.name}' "
                             "is not a link of the robot", source or joint.source,
                             guess or f'add <link name="{link}"/> or fix the name')
    by_child: dict[str, list[Joint]] = {}
    for joint in robot.tree_joints():
        if joint.parent != joint.child:   # a joint to itself is reported as a cycle
            by_child.setdefault(joint.child, []).append(joint)   # type: ignore[arg-type]
    for child, joints in by_child.items():
        if len(joints) > 1:
            others = ", ".join(f"'{j.name}'" for j in joints[1:])
            yield _error("multiple-parents", f"link '{child}' is the child of {len(joints)} joints: "
                         f"'{joints[0].name}' and {others} (a link has one parent)",
                         joints[1].child_source or joints[1].source)
    cycles = list(_cycles(robot))
    for cycle in cycles:
        path = " -> ".join([j.parent for j in cycle] + [cycle[0].parent])   # type: ignore[list-item]
        joints = ", ".join(f"'{j.name}'" for j in cycle)
        yield _error("cycle", f"the joints {joints} form a cycle: {path}" if len(cycle) > 1 else
                     f"joint '{cycle[0].name}' connects link '{cycle[0].parent}' to itself",
                     cycle[-1].source, "a URDF describes a tree; close loops in the simulator instead")
    roots = robot.root_links()
    if len(roots) > 1 and not cycles and not broken:   # a broken joint explains extra roots
        children = robot.children()
        main_root = max(roots, key=lambda name: _subtree_size(children, name))
        for root in roots:
            if root != main_root:
                link = robot.link(root)
                yield _error("root", f"link '{root}' is not connected to the tree of root link "
                             f"'{main_root}' (a robot has exactly one root link)",
                             link.source if link else robot.source,
                             f"connect it with a joint, e.g. a fixed joint from '{main_root}'")


def _cycles(robot: Robot) -> Iterator[list[Joint]]:
    """Each cycle of joints once, in the order the joints are connected."""
    outgoing: dict[str, list[Joint]] = {}
    for joint in robot.tree_joints():
        outgoing.setdefault(joint.parent, []).append(joint)   # type: ignore[arg-type]
    state: dict[str, int] = {}   # 1 on the current path, 2 done
    for start in robot.link_names():
        if state.get(start):
            continue
        path: list[Joint] = []
        stack: list[tuple[str, Iterator[Joint]]] = [(start, iter(outgoing.get(start, [])))]
        state[start] = 1
        while stack:
            link, edges = stack[-1]
            joint = next(edges, None)
            if joint is None:
                state[link] = 2
                stack.pop()
                if path:
                    path.pop()
                continue
            child = joint.child
            if state.get(child) == 1:   # back to a link on the current path: a cycle
                begin = next(i for i, j in enumerate(path + [joint]) if j.parent == child)
                yield (path + [joint])[begin:]
            elif not state.get(child):
                state[child] = 1
                path.append(joint)
                stack.append((child, iter(outgoing.get(child, []))))   # type: ignore[arg-type]


def _subtree_size(children: dict[str, list[Joint]], root: str) -> int:
    seen, todo = {root}, [root]
    while todo:
        for joint in children.get(todo.pop(), []):
            if joint.child not in seen:
                seen.add(joint.child)   # type: ignore[arg-type]
                todo.append(joint.child)   # type: ignore[arg-type]
    return len(seen)


# -- joints ----------------------------------------------------------------------------------

def _joints(robot: Robot) -> Iterator[Finding]:
    names = robot.joint_names()
    for joint in robot.joints:
        label = f"joint '{joint.name}'"
        if joint.type in ("revolute", "continuous", "prismatic", "planar") and \
                all(v == 0 for v in joint.axis):
            yield _error("axis-zero", f"the axis of {label} is (0, 0, 0)",
                         joint.axis_source or joint.source,
                         'give a direction, e.g. <axis xyz="0 0 1"/>')
        limit = joint.limit
        if limit is not None:
            where = limit.source
            if joint.type in ("revolute", "prismatic") and limit.readable and limit.lower > limit.upper:
                yield _error("limit-order", f"the limit of {label} has lower {limit.lower:g} > "
                             f"upper {limit.upper:g}", where.attribute("lower"),
                             "swap them")
            if joint.type in ("revolute", "prismatic") and not (limit.has_lower or limit.has_upper):
                yield _warning("limit-range", f"the limit of {label} gives no lower or upper: "
                               "its range is [0, 0] and it cannot move", where,
                               "set lower and upper, or make it a fixed (or continuous) joint")
            for key in ("effort", "velocity"):
                value = getattr(limit, key)
                if value is not None and value < 0:
                    yield _error("limit-negative", f"the {key} limit of {label} is negative "
                                 f"({value:g})", where.attribute(key), f"{key} limits are >= 0")
        mimic = joint.mimic
        if mimic is not None and mimic.joint is not None:
            if mimic.joint == joint.name:
                yield _error("mimic", f"{label} mimics itself", mimic.source)
            elif mimic.joint not in names:
                yield _error("mimic", f"{label} mimics joint '{mimic.joint}', which does not exist",
                             mimic.source, did_you_mean(mimic.joint, names))


# -- physics ---------------------------------------------------------------------------------

def _inertials(robot: Robot) -> Iterator[Finding]:
    for link in robot.links:
        inertial = link.inertial
        if inertial is None:
            continue
        if inertial.mass is not None and inertial.mass <= 0:
            yield _error("mass", f"the mass of link '{link.name}' is {inertial.mass:g}: "
                         "it must be > 0", inertial.mass_source or inertial.source,
                         "a massless link has no <inertial> at all" if inertial.mass == 0 else None)
        if inertial.inertia is not None:
            yield from _inertia(link, inertial.inertia)


def _inertia(link: Link, inertia: Inertia) -> Iterator[Finding]:
    where = inertia.source
    low, mid, high = inertia.principal_moments()
    diagonal = inertia.is_diagonal()
    scale = max(abs(low), abs(high))
    if scale == 0:
        yield _error("inertia", f"the inertia of link '{link.name}' is zero: "
                     "it is not positive definite", where,
                     "a body with mass has moments of inertia > 0")
        return
    if low <= SINGULAR * scale:
        if diagonal:
            bad = [f"{key} = {getattr(inertia, key):g}" for key in ("ixx", "iyy", "izz")
                   if getattr(inertia, key) <= SINGULAR * scale]
            condition = ", ".join(bad) + " (the diagonal must be > 0)"
        else:
            condition = f"its smallest principal moment is {low:.6g} (all must be > 0)"
        yield _error("inertia", f"the inertia of link '{link.name}' is not positive definite: "
                     f"{condition}", where)
        return
    if low + mid < high * (1 - RELATIVE_TOLERANCE):
        if diagonal:
            names = sorted(("ixx", "iyy", "izz"), key=lambda key: getattr(inertia, key))
            values = [getattr(inertia, key) for key in names]
            condition = (f"{names[0]} + {names[1]} >= {names[2]} fails "
                         f"({values[0]:g} + {values[1]:g} < {values[2]:g})")
        else:
            condition = (f"principal moments {low:.6g} + {mid:.6g} < {high:.6g}")
        yield _warning("inertia-triangle", f"the inertia of link '{link.name}' breaks the triangle "
                       f"inequality: {condition}", where,
                       "no rigid body has these moments; MuJoCo and Drake refuse them")


def _geometries(robot: Robot) -> Iterator[Finding]:
    for link in robot.links:
        for element in (*link.visuals, *link.collisions):
            geometry = element.geometry
            if geometry is None or geometry.kind == "mesh":
                continue
            sizes = {"box": [("size", v) for v in geometry.size or ()],
                     "sphere": [("radius", geometry.radius)],
                     "cylinder": [("radius", geometry.radius), ("length", geometry.length)]}
            for key, value in sizes[geometry.kind]:
                if value is not None and value <= 0:
                    yield _error("geometry-size", f"the {geometry.kind} of link '{link.name}' has "
                                 f"{key} {value:g}: sizes must be > 0",
                                 geometry.source.attribute(key))
                    break


# -- materials -------------------------------------------------------------------------------

def _materials(robot: Robot) -> Iterator[Finding]:
    """Robot-level materials count from the start (parsers read them first), inline ones from there on."""
    defined: dict[str, Material] = {}
    for material in robot.materials:
        if material.name:
            defined.setdefault(material.name, material)
    inline: dict[str, Material] = {}
    for link in robot.links:
        for visual in link.visuals:
            if visual.material and visual.material.name and visual.material.defines:
                inline.setdefault(visual.material.name, visual.material)
    for link in robot.links:
        for visual in link.visuals:
            yield from _visual_material(link, visual, defined, inline)


def _visual_material(link: Link, visual: Visual, defined: dict[str, Material],
                     inline: dict[str, Material]) -> Iterator[Finding]:
    material = visual.material
    if material is None or not material.name:
        return
    known = defined.get(material.name)
    if known is None and (material.defines or material.rgba is not None):
        defined[material.name] = material   # (an unreadable rgba is reported as such)
    elif known is None:
        later = inline.get(material.name)
        if later is not None:
            message, hint = "which is defined only later", (
                f"it is defined at {later.source.location}, after this use (which then gets no "
                "colour, and neither does that one); define it at robot level")
        else:
            message = "which is not defined"
            hint = did_you_mean(material.name, defined) or (
                f'define it at robot level: <material name="{material.name}">'
                '<color rgba="…"/></material>')
        yield _error("material-undefined", f"link '{link.name}' uses material '{material.name}', "
                     + message, material.source.attribute("name"), hint)
    elif material.defines and (material.color, material.texture) != (known.color, known.texture):
        yield _warning("material-redefined", f"material '{material.name}' of link '{link.name}' "
                       f"differs from its definition at {known.source.location}, "
                       "which is the one used", material.source,
                       "give the new colour its own material name")


# -- references ------------------------------------------------------------------------------

def _transmissions(robot: Robot) -> Iterator[Finding]:
    names = robot.joint_names()
    for transmission in robot.transmissions:
        for joint in transmission.joints:
            if joint.name is not None and joint.name not in names:
                yield _error("transmission", f"transmission '{transmission.name}' drives joint "
                             f"'{joint.name}', which does not exist",
                             joint.source.attribute("name"), did_you_mean(joint.name, names))


def _ros2_control_joints(robot: Robot) -> Iterator[Finding]:
    names = robot.joint_names()
    for control in robot.ros2_controls:
        for joint in control.joints:
            if joint.name is not None and joint.name not in names:
                yield _warning("ros2-control-joint", f"<ros2_control name='{control.name}'> has joint "
                               f"'{joint.name}', which is not a joint of the robot",
                               joint.source.attribute("name"), did_you_mean(joint.name, names))


def _gazebo_references(robot: Robot) -> Iterator[Finding]:
    names = robot.link_names() + robot.joint_names()
    for gazebo in robot.gazebos:
        if gazebo.reference is not None and gazebo.reference not in names:
            yield _warning("gazebo-reference", f"<gazebo reference='{gazebo.reference}'> names no "
                           "link or joint of the robot: Gazebo ignores the block",
                           gazebo.source.attribute("reference"), did_you_mean(gazebo.reference, names))


# -- links a simulator drops -----------------------------------------------------------------

def _dropped_links(robot: Robot) -> Iterator[Finding]:
    """Gazebo merges links joined by fixed joints, then drops every massless one and its subtree."""
    roots = robot.root_links()
    if len(roots) != 1 or len(robot.parent_joint()) != len(robot.tree_joints()) or \
            any(True for _ in _cycles(robot)):
        return   # not a tree: the tree checks already report it
    children = robot.children()
    links: dict[str, Link] = {}
    for item in robot.links:
        if item.name:
            links.setdefault(item.name, item)
    lumped = _lumping_kept(robot)
    start = [j.child for j in children[roots[0]]] if roots[0] == "world" else roots
    todo = collections.deque(start)
    while todo:
        top = todo.popleft()
        group = _fixed_group(top, children, lumped)
        if any(links[name].inertial is not None for name in group):
            todo.extend(j.child for name in group for j in children[name]
                        if j.child not in group)   # type: ignore[misc]
            continue
        below = _subtree_size(children, top) - len(group)
        link = links[top]
        lost = f" and the {below} link{'s' if below != 1 else ''} below it" if below else ""
        fixed = " (nor do the links fixed to it)" if len(group) > 1 else ""
        yield _warning("no-inertial", f"link '{top}' has no <inertial>{fixed}: Gazebo drops it"
                       f"{lost}", link.source,
                       "give it an <inertial> with a small mass, or attach it by a fixed joint "
                       "to a link that has one")


def _lumping_kept(robot: Robot) -> set[str]:
    """Fixed joints Gazebo keeps separate (`disableFixedJointLumping` / `preserveFixedJoint`)."""
    kept = set()
    for gazebo in robot.gazebos:
        if gazebo.reference and any((gazebo.setting(tag) or "").lower() in TRUE for tag in LUMPING_OFF):
            kept.add(gazebo.reference)
    return kept


def _fixed_group(top: str, children: dict[str, list[Joint]], kept: set[str]) -> set[str]:
    """`top` and the links fixed below it, which Gazebo merges into one body."""
    group, todo = {top}, [top]
    while todo:
        for joint in children[todo.pop()]:
            if joint.type == "fixed" and joint.name not in kept and joint.child not in group:
                group.add(joint.child)   # type: ignore[arg-type]
                todo.append(joint.child)   # type: ignore[arg-type]
    return group


# -- files -----------------------------------------------------------------------------------

def _files(robot: Robot, locate: Callable[[str], tuple[str | None, str | None]]) -> Iterator[Finding]:
    for link in robot.links:
        for element in (*link.visuals, *link.collisions):
            geometry = element.geometry
            if geometry is not None and geometry.kind == "mesh" and geometry.filename is not None:
                yield from _file(f"of link '{link.name}'", "mesh", geometry.filename,
                                 geometry.source.attribute("filename"), locate)
    materials = [m for m in robot.materials] + [v.material for link in robot.links
                                                 for v in link.visuals if v.material]
    for material in materials:
        if material.texture:
            yield from _file(f"of material '{material.name}'", "texture", material.texture,
                             material.source, locate)


def _file(owner: str, kind: str, uri: str, source: Source,
          locate: Callable[[str], tuple[str | None, str | None]]) -> Iterator[Finding]:
    path, problem = locate(uri)
    if problem is not None:
        yield _error("mesh", f"the {kind} '{uri}' {owner} cannot be found: {problem}", source,
                     "check the name, pass --package NAME=DIR, or --skip-meshes")
    elif path is not None and not os.path.isfile(path):
        yield _error("mesh", f"the {kind} '{uri}' {owner} does not exist (looked for {path})",
                     source, "check the file name, or pass --skip-meshes")


def _confined(locate: Callable[[str], tuple[str | None, str | None]],
              guard: Any) -> Callable[[str], tuple[str | None, str | None]]:
    """In untrusted mode, files outside the allowed folders are not looked at (not even whether
    they exist): the finding says so instead."""
    def confined(uri: str) -> tuple[str | None, str | None]:
        path, problem = locate(uri)
        if path is not None and not guard.allows(path):
            return None, "it is outside the folders an untrusted file may read (add --allow-dir DIR)"
        return path, problem
    return confined


def file_locator(resolver: Any, folder: str) -> Callable[[str], tuple[str | None, str | None]]:
    """`uri -> (path, problem)`: package:// through `resolver`, file://, plain paths from `folder`.

    Other schemes (http://, model:// …) give (None, None): they are not checked.
    """
    def locate(uri: str) -> tuple[str | None, str | None]:
        if not uri:
            return None, "the file name is empty"
        scheme, sep, rest = uri.partition("://")
        if not sep:
            return os.path.join(folder, uri), None
        if scheme == "file":
            return os.path.join(folder, rest), None
        if scheme != "package":
            return None, None
        package, _, inner = rest.partition("/")
        try:
            base = resolver.find(package)
        except (LookupError, ValueError) as exc:
            return None, str(exc)
        return os.path.join(base, inner), None
    return locate


def _input_folder(result: Any) -> str:
    root = getattr(result.context, "root_dir", None) or os.curdir
    name = result.input_name
    if not name or name == "<string>":
        return os.path.abspath(root)
    return os.path.dirname(os.path.abspath(os.path.join(root, name)))


# -- the command -----------------------------------------------------------------------------

def summary(findings: Sequence[Finding]) -> tuple[int, int]:
    errors = sum(1 for f in findings if f.severity == "error")
    return errors, len(findings) - errors


def main(argv: Sequence[str], stdout: TextIO, stderr: TextIO) -> int:
    """`xacrokit check FILE [name:=value ...]`: 0 clean, 1 errors (--strict: or warnings), 2 unreadable."""
    from .cli import (EXIT_ERROR, EXIT_FINDINGS, EXIT_OK, diagnostic_printer, guarded,
                      input_parser, limit_settings, parse_input_args)
    parser = input_parser("xacrokit check", "Check the robot a xacro (or URDF) file describes: what "
                          "check_urdf rejects, plus physics mistakes, located in the xacro source.")
    parser.add_argument("--format", choices=["text", "json"], default="text",
                        help="text (default) or json")
    parser.add_argument("--strict", action="store_true", help="treat warnings as errors")
    parser.add_argument("--skip-meshes", action="store_true",
                        help="do not check that mesh and texture files exist")
    options, mappings, code = parse_input_args(parser, argv, stdout, stderr)
    if options is None:
        return code
    from .api import expand_file

    def work() -> tuple[Any, list[Finding]]:
        result = expand_file(options.input, mappings, packages=dict(options.package),
                             root_dir=options.root_dir, on_warning=diagnostic_printer(stderr),
                             **limit_settings(options))
        return result, check_result(result, skip_meshes=options.skip_meshes)
    ok, outcome = guarded(stderr, work)
    if not ok:
        return EXIT_ERROR
    result, findings = outcome
    if options.strict:
        findings = [Finding("error", f.check, f.message, f.source, f.hint) for f in findings]
    errors, warnings = summary(findings)
    robot = result.document.root.attrs.get("name")
    if options.format == "json":
        import json
        stdout.write(json.dumps({"file": options.input, "robot": robot, "errors": errors,
                                 "warnings": warnings,
                                 "findings": [f.to_dict() for f in findings]}, indent=2) + "\n")
    else:
        for finding in findings:
            stdout.write(finding.render() + "\n")
        stdout.write(f"{options.input}: {_count(errors, 'error')}, {_count(warnings, 'warning')}\n")
    return EXIT_FINDINGS if errors else EXIT_OK


def _count(number: int, word: str) -> str:
    return f"{number} {word}{'s' if number != 1 else ''}"
