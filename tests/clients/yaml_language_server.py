"""Drive yaml-language-server (the YAML engine of VS Code and other editors) over stdio.

It opens each file as an editor would, with the file's own ``# yaml-language-server:
$schema=...`` line deciding the schema, and collects the diagnostics the editor would show.
"""

from __future__ import annotations

import json
import queue
import subprocess
import threading
import time
from pathlib import Path
from typing import Any

CLIENTS = Path(__file__).resolve().parent
SERVER = CLIENTS / "node_modules" / "yaml-language-server" / "bin" / "yaml-language-server"


class YamlLanguageServer:
    """One server process; `diagnostics` opens files and returns what it reports on each."""

    def __init__(self, root: Path) -> None:
        self._process = subprocess.Popen(
            ["node", str(SERVER), "--stdio"],
            stdin=subprocess.PIPE,
            stdout=subprocess.PIPE,
            stderr=subprocess.DEVNULL,
        )
        self._next_id = 0
        self._messages: queue.Queue[dict[str, Any]] = queue.Queue()
        threading.Thread(target=self._pump, daemon=True).start()
        start = {"processId": None, "rootUri": root.as_uri(), "capabilities": {}}
        self._request("initialize", start)
        self._notify("initialized", {})
        settings = {"yaml": {"validate": True, "schemaStore": {"enable": False}, "schemas": {}}}
        self._notify("workspace/didChangeConfiguration", {"settings": settings})

    def __enter__(self) -> YamlLanguageServer:
        return self

    def __exit__(self, *_: object) -> None:
        self._process.kill()
        self._process.wait()
        for stream in (self._process.stdin, self._process.stdout):
            if stream is not None:
                stream.close()

    def diagnostics(self, files: list[Path], timeout: float = 60.0) -> dict[Path, list[str]]:
        """File -> 'line: message' of every diagnostic the server publishes for it."""
        uris = {path.resolve().as_uri(): path for path in files}
        for uri, path in uris.items():
            document = {
                "uri": uri,
                "languageId": "yaml",
                "version": 1,
                "text": path.read_text(encoding="utf-8"),
            }
            self._notify("textDocument/didOpen", {"textDocument": document})
        found: dict[Path, list[str]] = {}
        deadline = time.monotonic() + timeout
        while len(found) < len(uris):
            if time.monotonic() > deadline:
                missing = sorted(str(p) for p in uris.values() if p not in found)
                raise TimeoutError(f"no diagnostics within {timeout} s for {missing}")
            message = self._read(deadline - time.monotonic())
            if message.get("method") == "textDocument/publishDiagnostics":
                params = message["params"]
                if params["uri"] in uris:
                    found[uris[params["uri"]]] = [
                        f"{d['range']['start']['line'] + 1}: {d['message']}"
                        for d in params["diagnostics"]
                    ]
            elif "id" in message and "method" in message:  # a request of the server
                self._answer(message)
        return found

    def _answer(self, request: dict[str, Any]) -> None:
        result: Any = None
        if request["method"] == "workspace/configuration":
            result = [
                {"validate": True, "schemaStore": {"enable": False}}
                for _ in request["params"]["items"]
            ]
        self._send({"jsonrpc": "2.0", "id": request["id"], "result": result})

    def _request(self, method: str, params: dict[str, Any]) -> Any:
        self._next_id += 1
        self._send({"jsonrpc": "2.0", "id": self._next_id, "method": method, "params": params})
        while True:
            message = self._read(60.0)
            if message.get("id") == self._next_id and "method" not in message:
                return message.get("result")
            if "id" in message and "method" in message:
                self._answer(message)

    def _notify(self, method: str, params: dict[str, Any]) -> None:
        self._send({"jsonrpc": "2.0", "method": method, "params": params})

    def _send(self, message: dict[str, Any]) -> None:
        body = json.dumps(message).encode("utf-8")
        assert self._process.stdin is not None
        self._process.stdin.write(f"Content-Length: {len(body)}\r\n\r\n".encode() + body)
        self._process.stdin.flush()

    def _read(self, timeout: float) -> dict[str, Any]:
        try:
            return self._messages.get(timeout=max(timeout, 0.01))
        except queue.Empty:
            raise TimeoutError("yaml-language-server did not answer") from None

    def _pump(self) -> None:
        """Read the server's messages into the queue (a thread: a read never blocks a test)."""
        stream = self._process.stdout
        assert stream is not None
        while True:
            length = 0
            while True:
                line = stream.readline()
                if not line:
                    return
                if line in (b"\r\n", b"\n"):
                    break
                name, _, value = line.decode("ascii").partition(":")
                if name.lower() == "content-length":
                    length = int(value)
            self._messages.put(json.loads(stream.read(length)))
