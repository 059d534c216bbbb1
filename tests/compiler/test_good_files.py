"""The good model: it checks clean, its tables have the documented shape, its module is
deterministic and safe, and the compile cache is rebuilt whenever it is stale."""
from __future__ import annotations

import ast
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

import ruletables
from compiler import build, codegen
from compiler import cache as cache_format
from compiler.build import compile_sources, load_model

GOOD = Path(__file__).resolve().parents[1] / "data" / "good" / "all_features.lisp"


@pytest.fixture(scope="module")
def compiled():
    return compile_sources([GOOD])


@pytest.fixture(scope="module")
def tables(compiled):
    return compiled.tables


def production(tables, name):
    [found] = [p for p in tables["PRODUCTIONS"] if p["name"] == name]
    return found


def command(tables, name):
    return [c for c in tables["COMMANDS"] if c[0] == name]


def test_checks_clean(compiled):
    assert compiled.warnings == []


def test_module_level_names(tables):
    assert tables["FORMAT"] == ruletables.FORMAT
    assert tables["MODEL_NAME"] == "ALL-FEATURES"
    assert tables["SOURCES"] == (str(GOOD),)
    assert tables["DOMAIN"] is None
    assert set(tables) == set(codegen.TABLE_NAMES)


def test_chunk_types_with_include_and_defaults(tables):
    assert tables["CHUNK_TYPES"] == {
        "COUNTER": {"slots": ("COUNT", "STEP"), "defaults": (), "parent": None, "loc": (0, 9)},
        "BIG-COUNTER": {"slots": ("LIMIT", "LABEL"), "defaults": (("LIMIT", 10),), "parent": "COUNTER",
                        "loc": (0, 10)},
        "PAIR": {"slots": ("WORD", "DIGIT"), "defaults": (), "parent": None, "loc": (0, 11)},
    }


def test_commands_in_source_order(tables):
    assert [c[0] for c in tables["COMMANDS"]] == [
        "sgp", "define-chunks", "add-dm", "set-base-levels", "set-all-base-levels", "set-similarities",
        "goal-focus", "spp", "spp"]
    assert command(tables, "sgp") == [("sgp", ((":ESC", True), (":LF", 0.05), (":RT", -1.5), (":V", None),
                                               (":TRACE-DETAIL", "HIGH")), (0, 7))]
    assert command(tables, "define-chunks") == [("define-chunks", (
        {"name": "START", "type": None, "slots": (), "loc": (0, 13)},
        {"name": "DONE", "type": None, "slots": (), "loc": (0, 13)}), (0, 13))]
    [add_dm] = command(tables, "add-dm")
    assert add_dm[1][0] == {"name": "ONE", "type": "PAIR", "slots": (("WORD", ("str", "one")), ("DIGIT", 1)),
                            "loc": (0, 15)}
    assert add_dm[1][2]["slots"] == (("COUNT", 0), ("STEP", "START"), ("LIMIT", 3), ("LABEL", "MixedCase"))
    assert command(tables, "set-base-levels") == [("set-base-levels", (("ONE", 5, -30), ("TWO", 1.5, None)), (0, 18))]
    assert command(tables, "set-all-base-levels") == [("set-all-base-levels", (0.5, -10), (0, 19))]
    assert command(tables, "set-similarities") == [("set-similarities", (("ONE", "TWO", -0.5),), (0, 20))]
    assert command(tables, "goal-focus") == [("goal-focus", "GOAL", (0, 21))]
    assert command(tables, "spp") == [("spp", (("COUNT-UP", ((":U", 10), (":REWARD", 2))),), (0, 50)),
                                      ("spp", (("FOUND", ((":U", 5),)),), (0, 51))]


def test_lhs_modifiers_queries_eval_bind(tables):
    p = production(tables, "COUNT-UP")
    assert p["doc"] == "Count while below the limit."
    assert p["loc"] == (0, 23)
    assert p["lhs"] == (
        {"kind": "match", "buffer": "GOAL", "isa": "BIG-COUNTER", "loc": (0, 24),
         "tests": (("=", "COUNT", ("var", "N")), ("-", "STEP", "DONE"), ("<", "COUNT", 3), (">", "LIMIT", 0),
                   ("<=", "COUNT", 2), (">=", "LIMIT", 1))},
        {"kind": "query", "buffer": "RETRIEVAL", "loc": (0, 25),
         "tests": (("=", "STATE", "FREE"), ("=", "BUFFER", "EMPTY"))},
        {"kind": "query", "buffer": "IMAGINAL", "loc": (0, 26), "tests": (("=", "STATE", "BUSY"),)},
        {"kind": "eval", "expr": ("list", ("<", ("var", "N"), 3)), "loc": (0, 27)},
        {"kind": "bind", "var": "NEXT", "expr": ("list", ("+", ("var", "N"), 1)), "loc": (0, 28)},
    )


def test_rhs_modify_request_with_output_eval_bind(tables):
    assert production(tables, "COUNT-UP")["rhs"] == (
        {"kind": "modify", "buffer": "GOAL", "slots": (("COUNT", ("var", "NEXT")), ("STEP", "COUNTING")),
         "loc": (0, 30)},
        # the !output! inside the request's slot list comes right before the request
        {"kind": "output", "args": (("str", "looking for"), ("var", "NEXT")), "loc": (0, 31)},
        {"kind": "request", "buffer": "RETRIEVAL", "isa": "PAIR", "loc": (0, 31),
         "tests": (("=", "DIGIT", ("var", "NEXT")), ("=", ":RECENTLY-RETRIEVED", None))},
        {"kind": "output", "args": ("COUNTED", ("var", "N")), "loc": (0, 32)},
        {"kind": "eval", "expr": ("list", ("SETQ", "*TOTAL*", ("list", ("+", ("var", "NEXT"), 10)))),
         "loc": (0, 33)},
        {"kind": "bind", "var": "LABEL", "loc": (0, 34),
         "expr": ("list", ("CONCATENATE", ("quote", "STRING"), ("str", "n="),
                           ("list", ("WRITE-TO-STRING", ("var", "NEXT")))))},
        {"kind": "output", "args": ("var", "LABEL"), "loc": (0, 35)},
    )


def test_buffer_variable_request_chunk_clear_overwrite_stop(tables):
    p = production(tables, "FOUND")
    assert p["doc"] is None
    assert [c["kind"] for c in p["lhs"]] == ["match", "match", "query", "query", "query"]
    assert p["lhs"][2]["tests"] == (("=", "STATE", "ERROR"), ("=", "BUFFER", "FULL"))
    assert p["lhs"][3]["tests"] == (("=", "BUFFER", "REQUESTED"),)
    assert p["lhs"][4]["tests"] == (("=", "BUFFER", "UNREQUESTED"),)
    assert p["rhs"] == (
        {"kind": "request-chunk", "buffer": "RETRIEVAL", "chunk": ("var", "RETRIEVAL"), "loc": (0, 44)},
        {"kind": "clear", "buffer": "IMAGINAL", "loc": (0, 45)},
        {"kind": "overwrite", "buffer": "GOAL", "slots": (("STEP", "DONE"), ("LABEL", ("var", "W"))),
         "loc": (0, 46)},
        {"kind": "output", "args": ("str", "found it"), "loc": (0, 47)},
        {"kind": "stop", "loc": (0, 48)},
    )


def test_every_item_carries_its_source_line(tables):
    by_name = {p["name"]: p["loc"] for p in tables["PRODUCTIONS"]}
    assert by_name["COUNT-UP"] == (0, 23)
    assert by_name["FOUND"] == (0, 37)
    chunks = {c["name"]: c["loc"] for cmd in command(tables, "add-dm") for c in cmd[1]}
    assert chunks["GOAL"] == (0, 17)
    assert tables["CHUNK_TYPES"]["BIG-COUNTER"]["loc"] == (0, 10)


def test_output_is_deterministic(compiled):
    again = compile_sources([GOOD])
    assert again.text == compiled.text
    assert again.text.encode() == compiled.text.encode()


def test_module_parses_and_reads_back_equal(compiled, tables):
    tree = ast.parse(compiled.text)
    assert [s.targets[0].id for s in tree.body] == list(codegen.TABLE_NAMES)
    assert codegen.load_text(compiled.text) == tables


@pytest.fixture
def cache(tmp_path, monkeypatch):
    monkeypatch.setenv("INNERSPEECH_CACHE", str(tmp_path / "cache"))
    source = tmp_path / "model.lisp"
    shutil.copy(GOOD, source)
    return source


def cached_files():
    return sorted((build.cache_dir()).glob("*" + cache_format.SUFFIX))


def test_cache_twice_equal(cache):
    first = load_model(cache)
    [entry] = cached_files()
    assert entry.parent == Path(build.cache_dir())
    second = load_model(cache)
    assert first == second
    assert cached_files() == [entry]
    assert first["MODEL_NAME"] == "ALL-FEATURES"


def test_cache_rebuilds_a_changed_source(cache):
    load_model(cache)
    cache.write_text(cache.read_text().replace("define-model All-Features", "define-model Changed"))
    assert load_model(cache)["MODEL_NAME"] == "CHANGED"
    assert len(cached_files()) == 2


def first_party_imports(package_dir: Path, first_party: set[str]) -> set[str]:
    found = set()
    for path in package_dir.rglob("*.py"):
        for node in ast.walk(ast.parse(path.read_text())):
            names = [alias.name for alias in node.names] if isinstance(node, ast.Import) else (
                [node.module] if isinstance(node, ast.ImportFrom) and node.module and not node.level else [])
            found |= {name.split(".")[0] for name in names} & first_party
    return found


def test_the_cache_key_covers_every_package_the_compiler_reads():
    root = Path(build.__file__).resolve().parents[1]
    first_party = {d.name for d in root.iterdir() if (d / "__init__.py").is_file()}
    hashed = {package.__name__ for package in build.LANGUAGE_PACKAGES}
    read = set().union(*(first_party_imports(Path(p.__file__).parent, first_party) for p in build.LANGUAGE_PACKAGES))
    assert read <= hashed, f"the compiler reads {sorted(read - hashed)}, which its cache key does not cover"


def test_cache_rebuilds_a_tampered_entry(cache):
    original = load_model(cache)
    [entry] = cached_files()
    data = entry.read_bytes()
    tampered = data.replace(b"ALL-FEATURES", b"ALL-FEATUREZ")
    assert tampered != data and len(tampered) == len(data)
    entry.write_bytes(tampered)
    assert cache_format.loads(tampered, entry.parent) is None  # the signature no longer holds
    assert load_model(cache) == original
    assert entry.read_bytes() == data


@pytest.mark.parametrize("damage", [lambda data: data[:len(data) // 2], lambda data: b"", lambda data: b"MODEL = ("])
def test_cache_rebuilds_a_truncated_or_foreign_entry(cache, damage):
    original = load_model(cache)
    [entry] = cached_files()
    data = entry.read_bytes()
    entry.write_bytes(damage(data))
    assert load_model(cache) == original
    assert entry.read_bytes() == data


def test_cache_refuses_an_entry_signed_with_another_key(cache, tmp_path):
    original = load_model(cache)
    [entry] = cached_files()
    other = tmp_path / "other-user"
    forged = cache_format.dumps({**original, "MODEL_NAME": "FORGED"}, other)
    entry.write_bytes(forged)
    assert load_model(cache) == original


def test_the_cache_key_is_private(cache):
    load_model(cache)
    key = build.cache_dir() / "key"
    assert key.stat().st_mode & 0o777 == 0o600


def test_cli_compile_writes_the_same_module(tmp_path, monkeypatch):
    monkeypatch.chdir(GOOD.parent)
    out = tmp_path / "tables.py"
    result = subprocess.run([str(Path(sys.executable).parent / "innerspeech"), "compile", GOOD.name, "-o", str(out)],
                            capture_output=True, text=True, env={"PATH": "/usr/bin:/bin"})
    assert (result.returncode, result.stdout, result.stderr) == (0, f"wrote {out}\n", "")
    assert out.read_text(encoding="utf-8") == compile_sources([Path(GOOD.name)]).text
