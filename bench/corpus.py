"""The shared corpus of real robots, run the way their users run them (ament index prefix, clean env)."""

from __future__ import annotations

import json
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Mapping


def clean_env(extra: Mapping[str, str] | None = None) -> dict[str, str]:
    """PATH, HOME and LANG only (every $(optenv VAR default) takes its default), plus `extra`."""
    env = {"PATH": os.environ.get("PATH", "/usr/bin:/bin"), "HOME": os.environ.get("HOME", "/"),
           "LANG": "C.UTF-8"}
    env.update(extra or {})
    return env


@dataclass
class Robot:
    """One robot of the corpus: its folder, top file (relative to src/) and `name:=value` args."""
    id: str
    folder: Path
    top: str
    args: dict[str, str] = field(default_factory=dict)

    @property
    def src(self) -> Path:
        return self.folder / "src"

    def packages(self) -> dict[str, Path]:
        """The ROS packages of the robot: the folders of src/ that have a package.xml."""
        return {p.name: p for p in sorted(self.src.iterdir()) if (p / "package.xml").exists()}

    def argv(self) -> list[str]:
        return [self.top, *(f"{k}:={v}" for k, v in self.args.items())]

    def env(self, cache: Path) -> dict[str, str]:
        """The clean environment with AMENT_PREFIX_PATH pointing at this robot's prefix."""
        return clean_env({"AMENT_PREFIX_PATH": str(ament_prefix(self.packages(), cache / "ament" / self.id))})


def ament_prefix(packages: Mapping[str, Path], prefix: Path) -> Path:
    """An ament index prefix: a marker file and a share/<pkg> symlink for every package."""
    index = prefix / "share" / "ament_index" / "resource_index" / "packages"
    index.mkdir(parents=True, exist_ok=True)
    for name, folder in packages.items():
        (index / name).touch()
        link = prefix / "share" / name
        target = folder.resolve()
        if link.is_symlink() and Path(os.readlink(link)) == target:
            continue
        if link.is_symlink() or link.exists():
            link.unlink()
        link.symlink_to(target, target_is_directory=True)
    return prefix


def load_robots(corpus: Path) -> list[Robot]:
    """Every robot folder with a robot.json, sorted by id."""
    if not corpus.is_dir():
        return []
    robots = []
    for folder in sorted(corpus.iterdir()):
        meta_file = folder / "robot.json"
        if meta_file.exists():
            meta = json.loads(meta_file.read_text(encoding="utf-8"))
            robots.append(Robot(meta["id"], folder, meta["top"], dict(meta.get("args", {}))))
    return robots
