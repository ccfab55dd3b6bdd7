"""The shipped schemas as editors and CI use them: check-jsonschema, ajv, yaml-language-server.

Every shipped YAML names its schema in its first line; each client must accept every file
with no error, and refuse a broken one, so a schema that drifts from the model fails here.
"""

from __future__ import annotations

import importlib.util
import os
import re
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

from ecssgyro.cli.app import main
from tests.clients.yaml_language_server import SERVER, YamlLanguageServer

ROOT = Path(__file__).resolve().parents[2]
CLIENTS = Path(__file__).resolve().parent
MODELINE = re.compile(r"^# yaml-language-server: \$schema=(\S+)$")
#: The aa-filter files have no schema of their own (the filter reader is not a pydantic model).
WITHOUT_SCHEMA = ("specs/filters/",)

NODE_HINT = "install nodejs and npm (Debian: apt-get install nodejs npm), then run `make test`"


def _shipped() -> list[Path]:
    return [
        path
        for path in sorted((ROOT / "specs").rglob("*.yaml"))
        if not any(str(path.relative_to(ROOT)).startswith(p) for p in WITHOUT_SCHEMA)
    ]


def _schema_of(path: Path) -> Path:
    first = path.read_text(encoding="utf-8").splitlines()[0]
    match = MODELINE.match(first)
    assert match, f"{path}: the first line does not name a schema"
    return (path.parent / match.group(1)).resolve()


def _by_schema(files: list[Path]) -> dict[Path, list[Path]]:
    groups: dict[Path, list[Path]] = {}
    for path in files:
        groups.setdefault(_schema_of(path), []).append(path)
    return groups


@pytest.fixture
def broken(tmp_path: Path) -> list[Path]:
    """A spec and a profile each with one error every client must see."""
    spec = tmp_path / "spec.yaml"
    spec.write_text(
        f"# yaml-language-server: $schema={ROOT / 'schemas' / 'spec.schema.json'}\n"
        "ecssgyro: 1\ndocument: {id: X, title: x, customer: y}\nrequirements:\n"
        "  - {id: B-1, metric: bias.compensated, limit: 0.1 deg/h, observation_time: 5 deg}\n",
        encoding="utf-8",
    )
    profile = tmp_path / "profile.yaml"
    text = (ROOT / "specs" / "fmm" / "static-1h.yaml").read_text(encoding="utf-8")
    profile.write_text(
        f"# yaml-language-server: $schema={ROOT / 'schemas' / 'fmm-profile.schema.json'}\n"
        + text.split("\n", 1)[1].replace("name: static-1h", "name: static-1h\nrol: static"),
        encoding="utf-8",
    )
    return [spec, profile]


def test_every_shipped_file_names_a_schema_that_exists() -> None:
    for path in _shipped():
        schema = _schema_of(path)
        assert schema.is_file(), f"{path}: {schema} does not exist"
        assert schema.parent == ROOT / "schemas"


def _check_jsonschema(schema: Path, files: list[Path]) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "check_jsonschema", "--schemafile", str(schema), *map(str, files)],
        capture_output=True,
        text=True,
        check=False,
    )


def _require_check_jsonschema() -> None:
    if importlib.util.find_spec("check_jsonschema") is None:
        pytest.skip("check-jsonschema is not installed: pip install check-jsonschema")


def test_check_jsonschema_accepts_every_shipped_file() -> None:
    _require_check_jsonschema()
    for schema, files in _by_schema(_shipped()).items():
        done = _check_jsonschema(schema, files)
        assert done.returncode == 0, done.stdout + done.stderr


def test_check_jsonschema_refuses_the_broken_files(broken: list[Path]) -> None:
    _require_check_jsonschema()
    for path in broken:
        done = _check_jsonschema(_schema_of(path), [path])
        assert done.returncode == 1, done.stdout + done.stderr


def _require_node(package: str) -> None:
    if shutil.which("node") is None:
        pytest.skip(f"node is not installed: {NODE_HINT}")
    if not (CLIENTS / "node_modules" / package).is_dir():
        pytest.skip(f"{package} is not installed in tests/clients: {NODE_HINT}")


def _ajv(schema: Path, files: list[Path]) -> subprocess.CompletedProcess[str]:
    script = CLIENTS / "ajv-validate.mjs"
    return subprocess.run(
        ["node", str(script), str(schema), *map(str, files)],
        capture_output=True,
        text=True,
        check=False,
    )


def test_ajv_strict_compiles_every_schema_and_accepts_every_shipped_file() -> None:
    _require_node("ajv")
    groups = _by_schema(_shipped())
    for schema in sorted((ROOT / "schemas").glob("*.schema.json")):
        done = _ajv(schema, groups.get(schema, []))
        assert done.returncode == 0, done.stdout + done.stderr


def test_ajv_refuses_the_broken_files(broken: list[Path]) -> None:
    _require_node("ajv")
    for path in broken:
        done = _ajv(_schema_of(path), [path])
        assert done.returncode == 1, done.stdout + done.stderr
        assert done.stdout.strip(), "ajv failed without saying why"


def test_yaml_language_server_shows_no_error_on_shipped_files_and_finds_the_broken_ones(
    broken: list[Path],
) -> None:
    _require_node("yaml-language-server")
    assert SERVER.is_file()
    shipped = _shipped()
    with YamlLanguageServer(ROOT) as server:
        found = server.diagnostics([*shipped, *broken])
    assert {path: found[path] for path in shipped if found[path]} == {}
    spec, profile = broken
    assert any(line.startswith("5: String does not match the pattern") for line in found[spec])
    assert any("rol" in line for line in found[profile]), found[profile]


def test_init_binds_the_new_spec_to_a_schema_that_resolves(tmp_path: Path) -> None:
    (tmp_path / "deep").mkdir()
    for preset in ("blank", "fog-geo"):
        target = tmp_path / "deep" / f"{preset}.yaml"
        assert main(["init", "-o", str(target), "--preset", preset]) == 0
        assert _schema_of(target) == (ROOT / "schemas" / "spec.schema.json").resolve()
        reference = target.read_text(encoding="utf-8").split("$schema=", 1)[1].split()[0]
        assert not os.path.isabs(reference)


def test_init_prefers_the_projects_own_schema_copy(tmp_path: Path) -> None:
    (tmp_path / "schemas").mkdir()
    shutil.copy(ROOT / "schemas" / "spec.schema.json", tmp_path / "schemas")
    (tmp_path / "specs").mkdir()
    target = tmp_path / "specs" / "new.yaml"
    assert main(["init", "-o", str(target)]) == 0
    assert target.read_text().splitlines()[0].endswith("$schema=../schemas/spec.schema.json")


def test_the_wheel_ships_schemas_beside_the_specs(tmp_path: Path) -> None:
    subprocess.run(
        [sys.executable, "-m", "pip", "wheel", "--no-deps", "-q", "-w", str(tmp_path), str(ROOT)],
        check=True,
        capture_output=True,
    )
    (wheel,) = tmp_path.glob("ecssgyro-*.whl")
    names = set(zipfile.ZipFile(wheel).namelist())
    for schema in (ROOT / "schemas").glob("*.schema.json"):
        assert f"ecssgyro/_files/schemas/{schema.name}" in names
    shipped_spec = "ecssgyro/_files/specs/fog-geo-3axis.yaml"
    assert shipped_spec in names
    line = zipfile.ZipFile(wheel).read(shipped_spec).decode().splitlines()[0]
    match = MODELINE.match(line)
    assert match and f"ecssgyro/_files/specs/{match[1]}".replace("specs/../", "") in names
