"""A long-lived helper process answering each JSON request line with one JSON line; after a hang
or a crash it is stopped, and the next request starts a new one."""

from __future__ import annotations

import json
import os
import select
import subprocess
import time
from typing import Any, Mapping, Sequence


class LineWorker:
    """The client side: `ask` sends a request and waits at most `timeout` seconds for the answer."""

    def __init__(self, argv: Sequence[str], name: str, timeout: float, cwd: Any = None,
                 env: Mapping[str, str] | None = None) -> None:
        self.argv, self.name, self.timeout = list(argv), name, timeout
        self.cwd, self.env = cwd, dict(env) if env is not None else None
        self.process: subprocess.Popen | None = None
        self.buffer = b""

    def start(self) -> None:
        self.process = subprocess.Popen(self.argv, stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                        stderr=subprocess.DEVNULL, cwd=self.cwd, env=self.env)
        self.buffer = b""

    def stop(self) -> None:
        if self.process is not None:
            self.process.kill()
            self.process.wait()
            self.process = None

    def ask(self, request: Mapping[str, Any]) -> dict[str, Any]:
        """The answer; when there is none, {"failed": "hang" or "crash", "message": why}."""
        if self.process is None or self.process.poll() is not None:
            self.start()
        process = self.process
        assert process is not None and process.stdin is not None and process.stdout is not None
        try:
            process.stdin.write((json.dumps(request) + "\n").encode())
            process.stdin.flush()
        except BrokenPipeError:
            self.stop()
            return {"failed": "crash", "message": f"the {self.name} died before reading the request"}
        deadline = time.monotonic() + self.timeout
        fd = process.stdout.fileno()
        while b"\n" not in self.buffer:
            left = deadline - time.monotonic()
            if left <= 0:
                self.stop()
                return {"failed": "hang", "message": f"no answer within {self.timeout}s"}
            ready, _, _ = select.select([fd], [], [], left)
            if ready:
                chunk = os.read(fd, 1 << 16)
                if not chunk:
                    code = process.wait()
                    self.process = None
                    return {"failed": "crash", "message": f"the {self.name} exited with {code}"}
                self.buffer += chunk
        line, _, self.buffer = self.buffer.partition(b"\n")
        return json.loads(line)
