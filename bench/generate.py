"""Generators of the scaling families' xacro inputs (written under .cache/bench/gen/<family>/<n>/)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Callable

HEAD = '<?xml version="1.0"?>\n<robot name="bench" xmlns:xacro="http://www.ros.org/wiki/xacro">\n'
TAIL = "</robot>\n"
TOP = "robot.urdf.xacro"


def siblings(n: int, folder: Path) -> None:
    """N sibling calls of one macro at the top level, each producing a link."""
    calls = "".join(f'  <xacro:part i="{i}"/>\n' for i in range(n))
    macro = ('  <xacro:macro name="part" params="i">\n'
             '    <link name="link_${i}"><inertial><mass value="${i * 0.5}"/></inertial></link>\n'
             "  </xacro:macro>\n")
    write(folder / TOP, HEAD + macro + calls + TAIL)


def properties(n: int, folder: Path) -> None:
    """A chain p_k = ${p_(k-1) + 1}; each property is used by a link right after it is defined."""
    lines = ['  <xacro:property name="p0" value="0"/>\n']
    for i in range(1, n + 1):
        lines.append(f'  <xacro:property name="p{i}" value="${{p{i - 1} + 1}}"/>\n')
        lines.append(f'  <link name="l${{p{i}}}"/>\n')
    write(folder / TOP, HEAD + "".join(lines) + TAIL)


def properties_lazy(n: int, folder: Path) -> None:
    """The same chain, but only the last property is used: one lazy resolution n properties deep."""
    lines = ['  <xacro:property name="p0" value="0"/>\n']
    lines += [f'  <xacro:property name="p{i}" value="${{p{i - 1} + 1}}"/>\n' for i in range(1, n + 1)]
    lines.append(f'  <link name="l${{p{n}}}"/>\n')
    write(folder / TOP, HEAD + "".join(lines) + TAIL)


def loop(n: int, folder: Path) -> None:
    """The recursive loop idiom: pop the first item, emit it, call itself with the rest."""
    body = ('  <xacro:macro name="loop" params="items">\n'
            '    <xacro:if value="${items}">\n'
            '      <xacro:property name="item" value="${items.pop(0)}"/>\n'
            '      <link name="item_${item}"/>\n'
            '      <xacro:loop items="${items}"/>\n'
            "    </xacro:if>\n"
            "  </xacro:macro>\n"
            f'  <xacro:loop items="${{list(range({n}))}}"/>\n')
    write(folder / TOP, HEAD + body + TAIL)


def fanout(n: int, folder: Path) -> None:
    """Nested macros: n/500 rows x 10 cells x 10 links of 5 elements each = n output elements."""
    if n % 500:
        raise ValueError("fan-out sizes must be multiples of 500")
    link = ('    <link name="l_${{r}}_${{c}}_{k}"><visual><origin xyz="${{r}} ${{c}} {k}"/>'
            '<geometry><box size="1 1 ${{{k} + 1}}"/></geometry></visual></link>\n')
    body = ('  <xacro:macro name="cell" params="r c">\n'
            + "".join(link.format(k=k) for k in range(10))
            + "  </xacro:macro>\n"
            '  <xacro:macro name="row" params="r">\n'
            + "".join(f'    <xacro:cell r="${{r}}" c="{c}"/>\n' for c in range(10))
            + "  </xacro:macro>\n"
            + "".join(f'  <xacro:row r="{r}"/>\n' for r in range(n // 500)))
    write(folder / TOP, HEAD + body + TAIL)


def depth(n: int, folder: Path) -> None:
    """A macro that calls itself n levels deep (a counter; one link per level)."""
    body = ('  <xacro:macro name="down" params="n">\n'
            '    <xacro:if value="${n > 0}">\n'
            '      <link name="l${n}"/>\n'
            '      <xacro:down n="${n - 1}"/>\n'
            "    </xacro:if>\n"
            "  </xacro:macro>\n"
            f'  <xacro:down n="{n}"/>\n')
    write(folder / TOP, HEAD + body + TAIL)


def includes(n: int, folder: Path) -> None:
    """N included files, each defining a macro (a link and a joint) that the top file then calls."""
    for i in range(n):
        part = (f'  <xacro:macro name="part_{i}" params="parent">\n'
                f'    <link name="part_{i}"><visual><geometry>'
                f'<box size="1 ${{{i} * 0.1}} 1"/></geometry></visual></link>\n'
                f'    <joint name="j_{i}" type="fixed"><parent link="${{parent}}"/>'
                f'<child link="part_{i}"/></joint>\n'
                "  </xacro:macro>\n")
        write(folder / "parts" / f"part_{i}.xacro", HEAD + part + TAIL)
    top = ['  <link name="base"/>\n']
    top += [f'  <xacro:include filename="parts/part_{i}.xacro"/>\n' for i in range(n)]
    top += [f'  <xacro:part_{i} parent="base"/>\n' for i in range(n)]
    write(folder / TOP, HEAD + "".join(top) + TAIL)


def write(path: Path, text: str) -> None:
    """Write `text` unless the file already holds exactly it (keeps mtimes stable for caches)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    if not path.exists() or path.read_text(encoding="utf-8") != text:
        path.write_text(text, encoding="utf-8")


@dataclass(frozen=True)
class Family:
    """One scaling family: its generator, full-run sizes, quick-run sizes and what N counts."""
    name: str
    make: Callable[[int, Path], None]
    sizes: tuple[int, ...]
    quick: tuple[int, ...]
    unit: str


FAMILIES: tuple[Family, ...] = (
    Family("siblings", siblings, (500, 1000, 2000, 4000, 8000), (250, 500, 1000), "sibling macro calls"),
    Family("properties", properties, (1000, 2000, 4000, 8000, 16000), (500, 1000, 2000),
           "chained properties, each used"),
    Family("properties_lazy", properties_lazy, (1000, 2000, 4000, 8000, 16000), (500, 1000, 2000),
           "chained properties, last used (lazy)"),
    Family("loop", loop, (100, 200, 400, 800, 1600), (50, 100, 200), "items of the pop(0) loop"),
    Family("fanout", fanout, (1000, 2000, 4000, 8000, 16000, 32000, 100000), (1000, 2000, 4000),
           "output elements from nested macros"),
    Family("depth", depth, (100, 200, 400, 800, 1600, 3200, 5000), (100, 200, 400), "recursion depth"),
    Family("includes", includes, (100, 200, 400, 800, 1600), (50, 100, 200), "included files"),
)


def generate(family: Family, n: int, root: Path) -> Path:
    """Write the family's input for size n; return its folder (the top file is TOP in it)."""
    folder = root / family.name / str(n)
    family.make(n, folder)
    return folder
