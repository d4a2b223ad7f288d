#!/usr/bin/env python3
"""Write the simple STL meshes used by the Gurdy example (standard library only).

The meshes are stand-ins for the original Gurdy COLLADA models: plain
cylinders and a sphere with the same dimensions (in metres) as the primitive
collision shapes in ``robot/gurdy.urdf.xacro``.

Frame conventions (they match the ``<visual>`` origins of the xacro, which are
all ``0 0 0``):

* the head and the two leg segments are cylinders along +z whose bottom face
  lies at z = 0 and whose top face lies at z = length, so the link frame sits
  at the joint at the bottom of the part;
* the foot is a sphere centred on the link frame.

Output is binary STL with a fixed header and no timestamps, so running the
script again gives byte-identical files.

Usage::

    python3 tools/make_meshes.py            # writes ../meshes/*.stl
    python3 tools/make_meshes.py --out DIR  # writes DIR/*.stl
"""

from __future__ import annotations

import argparse
import math
import struct
from pathlib import Path

# Dimensions: keep in sync with the properties in robot/gurdy.urdf.xacro.
HEAD_RADIUS = 0.05
HEAD_LENGTH = 0.04
UPPERLEG_RADIUS = 0.0025
UPPERLEG_LENGTH = 0.06
LOWERLEG_RADIUS = 0.0015
LOWERLEG_LENGTH = 0.06
FOOT_RADIUS = 0.008

Vec = tuple[float, float, float]
Triangle = tuple[Vec, Vec, Vec]


def _sub(a: Vec, b: Vec) -> Vec:
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def _cross(a: Vec, b: Vec) -> Vec:
    return (a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0])


def _normal(tri: Triangle) -> Vec:
    """Unit normal of a counter-clockwise triangle (right-hand rule)."""
    n = _cross(_sub(tri[1], tri[0]), _sub(tri[2], tri[0]))
    length = math.sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2])
    if length == 0.0:
        return (0.0, 0.0, 0.0)
    return (n[0] / length, n[1] / length, n[2] / length)


def cylinder(radius: float, length: float, segments: int) -> list[Triangle]:
    """Closed cylinder along +z from z=0 to z=length, outward-facing triangles."""
    ring = [(radius * math.cos(2.0 * math.pi * i / segments),
             radius * math.sin(2.0 * math.pi * i / segments))
            for i in range(segments)]
    bottom_centre: Vec = (0.0, 0.0, 0.0)
    top_centre: Vec = (0.0, 0.0, length)
    tris: list[Triangle] = []
    for i in range(segments):
        x0, y0 = ring[i]
        x1, y1 = ring[(i + 1) % segments]
        b0: Vec = (x0, y0, 0.0)
        b1: Vec = (x1, y1, 0.0)
        t0: Vec = (x0, y0, length)
        t1: Vec = (x1, y1, length)
        tris.append((bottom_centre, b1, b0))  # bottom cap, normal -z
        tris.append((top_centre, t0, t1))     # top cap, normal +z
        tris.append((b0, b1, t1))             # side
        tris.append((b0, t1, t0))
    return tris


def sphere(radius: float, stacks: int, slices: int) -> list[Triangle]:
    """UV sphere centred on the origin, outward-facing triangles."""
    def point(stack: int, slice_: int) -> Vec:
        # Poles and the seam are exact, so that neighbouring triangles share
        # bit-identical vertices and the mesh is watertight.
        if stack == 0:
            return (0.0, 0.0, radius)
        if stack == stacks:
            return (0.0, 0.0, -radius)
        theta = math.pi * stack / stacks          # 0 at +z pole, pi at -z pole
        phi = 2.0 * math.pi * (slice_ % slices) / slices
        return (radius * math.sin(theta) * math.cos(phi),
                radius * math.sin(theta) * math.sin(phi),
                radius * math.cos(theta))

    tris: list[Triangle] = []
    for st in range(stacks):
        for sl in range(slices):
            p00 = point(st, sl)
            p01 = point(st, sl + 1)
            p10 = point(st + 1, sl)
            p11 = point(st + 1, sl + 1)
            if st != 0:                # skip the degenerate triangle at the top pole
                tris.append((p00, p10, p01))
            if st != stacks - 1:       # ... and the one at the bottom pole
                tris.append((p01, p10, p11))
    return tris


def write_binary_stl(path: Path, name: str, tris: list[Triangle]) -> None:
    header = f"xacrokit gurdy example mesh: {name}".encode("ascii")[:80].ljust(80, b" ")
    chunks = [header, struct.pack("<I", len(tris))]
    for tri in tris:
        chunks.append(struct.pack("<3f", *_normal(tri)))
        for vertex in tri:
            chunks.append(struct.pack("<3f", *vertex))
        chunks.append(struct.pack("<H", 0))
    path.write_bytes(b"".join(chunks))


MESHES = {
    "gurdy_head": lambda: cylinder(HEAD_RADIUS, HEAD_LENGTH, segments=48),
    "gurdy_upperleg": lambda: cylinder(UPPERLEG_RADIUS, UPPERLEG_LENGTH, segments=16),
    "gurdy_lowerleg": lambda: cylinder(LOWERLEG_RADIUS, LOWERLEG_LENGTH, segments=16),
    "gurdy_foot": lambda: sphere(FOOT_RADIUS, stacks=12, slices=24),
}


def main() -> None:
    default_out = Path(__file__).resolve().parent.parent / "meshes"
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=default_out,
                        help=f"output directory (default: {default_out})")
    args = parser.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    for name, build in MESHES.items():
        tris = build()
        path = args.out / f"{name}.stl"
        write_binary_stl(path, name, tris)
        print(f"{path}: {len(tris)} triangles, {path.stat().st_size} bytes")


if __name__ == "__main__":
    main()
