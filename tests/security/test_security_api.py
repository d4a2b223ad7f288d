"""Untrusted mode through the API (expand_string / expand_file), and isolation between runs."""

from __future__ import annotations

import os
import secrets
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

from xacrokit.api import expand_file, expand_string
from xacrokit.errors import InternalError, XacroError

NS = 'xmlns:xacro="http://www.ros.org/wiki/xacro"'


def doc(body: str) -> str:
    return f'<robot {NS}>{body}</robot>'


@pytest.fixture
def tree(tmp_path: Path) -> dict[str, Path]:
    """inside/ (the input's folder), extra/ (an --allow-dir), outside/ (a secret)."""
    token = "APISECRET" + secrets.token_hex(8)
    folders = {name: tmp_path / name for name in ("inside", "extra", "outside", "pkg")}
    for folder in folders.values():
        folder.mkdir()
    for name in ("extra", "outside", "pkg"):
        (folders[name] / "part.xacro").write_text(doc(f"<{name}>{token}</{name}>"))
        (folders[name] / "data.yaml").write_text(f"v: {token}\n")
    folders["token"] = token   # type: ignore[assignment]
    return folders


def refused(text: str, filename: Path | None, **settings: object) -> str:
    with pytest.raises(XacroError) as caught:
        expand_string(text, filename, trusted=False, **settings).text
    assert not isinstance(caught.value, InternalError)
    return str(caught.value)


def test_include_outside_is_refused(tree: dict) -> None:
    message = refused(doc(f'<xacro:include filename="{tree["outside"]}/part.xacro"/>'), tree["inside"] / "r.xacro")
    assert "not allowed in untrusted mode" in message and tree["token"] not in message


def test_allow_dir_opens_only_that_folder(tree: dict) -> None:
    name = tree["inside"] / "r.xacro"
    text = expand_string(doc(f'<xacro:include filename="{tree["extra"]}/part.xacro"/>'), name,
                         trusted=False, allow_dirs=[tree["extra"]]).text
    assert "<extra>" in text
    refused(doc(f'<xacro:include filename="{tree["outside"]}/part.xacro"/>'), name, allow_dirs=[tree["extra"]])


def test_allow_dir_prefix_is_not_a_sibling(tree: dict, tmp_path: Path) -> None:
    """--allow-dir /x/extra must not open /x/extra2 (a prefix match without the separator)."""
    sibling = tmp_path / "extra2"
    sibling.mkdir()
    (sibling / "part.xacro").write_text(doc("<sibling/>"))
    refused(doc(f'<xacro:include filename="{sibling}/part.xacro"/>'), tree["inside"] / "r.xacro",
            allow_dirs=[tree["extra"]])


def test_package_folders_are_allowed_and_find_uses_only_them(tree: dict) -> None:
    name = tree["inside"] / "r.xacro"
    text = expand_string(doc('<xacro:include filename="$(find pkg)/part.xacro"/>'), name, trusted=False,
                         packages={"pkg": tree["pkg"]}).text
    assert "<pkg>" in text
    env = {"ROS_PACKAGE_PATH": str(tree["outside"].parent)}
    (tree["outside"] / "package.xml").write_text("<package><name>outside</name></package>")
    message = refused(doc('<xacro:include filename="$(find outside)/part.xacro"/>'), name, environ=env)
    assert "package 'outside' not found" in message


def test_string_without_a_filename_reads_nothing(tree: dict) -> None:
    refused(doc(f'<xacro:include filename="{tree["extra"]}/part.xacro"/>'), None)
    refused(doc(f'<a v="${{xacro.load_yaml(\'{tree["extra"]}/data.yaml\')}}"/>'), None)


def test_load_yaml_outside_is_refused(tree: dict) -> None:
    message = refused(doc(f'<a v="${{xacro.load_yaml(\'{tree["outside"]}/data.yaml\').v}}"/>'),
                      tree["inside"] / "r.xacro")
    assert tree["token"] not in message


def test_expand_file_untrusted_uses_the_files_folder(tree: dict) -> None:
    path = tree["inside"] / "r.xacro"
    path.write_text(doc('<xacro:include filename="../outside/part.xacro"/>'))
    with pytest.raises(XacroError, match="not allowed in untrusted mode"):
        expand_file(path, trusted=False).text


def test_environment_is_invisible(tree: dict) -> None:
    env = {"XK_API_SECRET": tree["token"]}
    text = expand_string(doc('<a v="$(optenv XK_API_SECRET fallback)"/>'), None, trusted=False, environ=env).text
    assert 'v="fallback"' in text and tree["token"] not in text
    assert "not available in untrusted mode" in refused(doc('<a v="$(env XK_API_SECRET)"/>'), None, environ=env)


def test_untrusted_limits_are_tighter_unless_given(tree: dict) -> None:
    text = doc('<a v="${python.len(\'a\' * 2000000)}"/>')
    assert 'v="2000000"' in expand_string(text, None).text          # default mode: 10,000,000
    assert "--max-string-length" in refused(text, None)              # untrusted: 1,000,000
    assert 'v="2000000"' in expand_string(text, None, trusted=False, max_string_length=3_000_000).text


WORKER = textwrap.dedent('''
    from xacrokit.api import expand_string
    H = '<robot xmlns:xacro="http://www.ros.org/wiki/xacro">'
    attack = (H + '<xacro:include filename="none.xacro" ns="s" optional="true"/>'
              '<a b="${python.dict.update(python.dict.get(s, \\'__builtins__\\'), pwned=\\'INJECTED\\')}"/></robot>')
    try:
        expand_string(attack, "/tmp/attacker.xacro").text
    except Exception as exc:
        print("attack refused:", type(exc).__name__)
    try:
        print(expand_string(H + '<a b="${pwned}"/></robot>', "/tmp/victim.xacro").text)
    except Exception as exc:
        print("victim:", type(exc).__name__, exc)
''')


def test_builtins_are_not_shared_between_runs() -> None:
    """A document wrote into the one module-level builtins dict every later run used (fixed in 6efc385)."""
    run = subprocess.run([sys.executable, "-c", WORKER], capture_output=True, text=True, timeout=60,
                         env={**os.environ, "PYTHONHASHSEED": "0"})
    assert "INJECTED" not in run.stdout, run.stdout + run.stderr
    assert "victim: XacroError" in run.stdout, run.stdout + run.stderr
