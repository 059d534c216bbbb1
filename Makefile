# Set-up and the two everyday jobs. `.venv` is created on first use from the repo's own files.
PY ?= python3
VENV := .venv
BIN := $(VENV)/bin

.PHONY: demo test bench clean system-deps

$(BIN)/innerspeech: pyproject.toml | system-deps
	test -x $(BIN)/python || $(PY) -m venv $(VENV)
	$(BIN)/pip install --quiet --upgrade pip
	$(BIN)/pip install --quiet -e '.[test]'
	touch $@

# The voice speaks with Debian's espeak-ng (pocketsphinx, for hearing, comes from PyPI).
system-deps:
	command -v espeak-ng || (apt-get update && apt-get install -y espeak-ng)

# The table-setting demo: the paper's trial 16, the partner agreeing to break the etiquette.
demo: $(BIN)/innerspeech
	mkdir -p out
	$(BIN)/innerspeech run domains/table_setting --context I1 --say "Place the napkin on the fork" \
		--reply "Yes, I do" --png out/trial16.png --gif out/trial16.gif

# The type check first: a type error fails the tests as surely as a failing test does.
test: $(BIN)/innerspeech
	$(BIN)/mypy
	$(BIN)/python -m pytest -q

bench: $(BIN)/innerspeech
	$(BIN)/python bench/engine.py
	$(BIN)/python bench/body.py
	$(BIN)/python bench/experiment.py

clean:
	rm -rf $(VENV) build .pytest_cache .hypothesis
