"""The shared corpus of real robots (../shared/corpus), run the way their users run them."""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

from .runs import CORPUS, ament_prefix, clean_env


@dataclass
class Robot:
    id: str
    folder: Path
    top: str
    args: dict[str, str]
    meta: dict

    @property
    def src(self) -> Path:
        return self.folder / "src"

    def packages(self) -> dict[str, Path]:
        return {p.name: p for p in sorted(self.src.iterdir()) if (p / "package.xml").exists()}

    def argv(self) -> list[str]:
        return [self.top, *(f"{k}:={v}" for k, v in self.args.items())]

    def env(self) -> dict[str, str]:
        prefix = ament_prefix(self.packages(), f"corpus-{self.id}")
        return clean_env({"AMENT_PREFIX_PATH": str(prefix)})


def robots() -> list[Robot]:
    if not CORPUS.is_dir():
        return []
    found = []
    for folder in sorted(CORPUS.iterdir()):
        meta_file = folder / "robot.json"
        if meta_file.exists():
            meta = json.loads(meta_file.read_text())
            found.append(Robot(meta["id"], folder, meta["top"], meta.get("args", {}), meta))
    return found
