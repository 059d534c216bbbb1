"""Whatever a domain's files hold and whatever the partner says, `innerspeech run DIR` (the CLI
entry point, in-process) ends with a status and a message, never a traceback: random bytes in a
domain file are diagnostics (status 1), random words are a trial that ends."""
from __future__ import annotations

import contextlib
import io
import shutil
import string
import tempfile
from pathlib import Path

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from runtime import cli
from runtime.scaffold import scaffold

_ROOT = Path(tempfile.mkdtemp(prefix="innerspeech-random-run-"))
_TEMPLATE = _ROOT / "template"
scaffold("kitchen", _TEMPLATE)

FILES = st.sampled_from(sorted(p.name for p in _TEMPLATE.iterdir()))
# Bytes appended to a good file, or replacing it: most are not UTF-8, some are forms.
BYTES = st.tuples(st.sampled_from([b"", b"\n(", b"\n(object ", b"\n(trial 9 :say ", b"\xff", b"\n;"]),
                  st.binary(max_size=200)).map(b"".join)
WORDS = st.lists(st.sampled_from(["give", "pick", "place", "put", "the", "lid", "bowl", "on", "left", "near",
                                  "yes", "no", "me", "and", "it", "banana", "", "??", "LID", "Ünïcode"]),
                 max_size=9).map(" ".join)
SAID = st.one_of(WORDS, st.text(alphabet=string.printable + "éß漢", max_size=60))


def _main(args: list[str]) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            status = cli.main(args)
        except SystemExit as exit_:
            status = exit_.code
    return status, out.getvalue(), err.getvalue()


@settings(max_examples=60, deadline=None, derandomize=True, suppress_health_check=[HealthCheck.too_slow])
@given(FILES, BYTES, st.booleans())
def test_random_bytes_in_a_domain_file(name, data, replace):
    domain = _ROOT / "bytes"
    shutil.rmtree(domain, ignore_errors=True)
    shutil.copytree(_TEMPLATE, domain)
    path = domain / name
    path.write_bytes(data if replace else path.read_bytes() + data)
    status, out, err = _main(["run", str(domain), "--say", "Give me the lid", "--mode", "kinematic"])
    assert "Traceback" not in err
    assert status in (0, 1), err
    if status == 1:
        assert err.strip(), "a failed run says why"
    else:
        assert ("success:" in out) or ("failure:" in out)


@settings(max_examples=25, deadline=None, derandomize=True, suppress_health_check=[HealthCheck.too_slow])
@given(SAID)
def test_random_words_from_the_partner(said):
    status, out, err = _main(["run", str(_TEMPLATE), "--context", "C1", "--say", said, "--mode", "kinematic"])
    assert "Traceback" not in err
    if not said.strip():
        assert status == 2 and err.startswith("innerspeech: --say: ")
    else:
        assert status == 0, err
        assert out.count("success:") + out.count("failure:") == 1
