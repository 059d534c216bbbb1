# Set-up and the two everyday jobs. `.venv` is created on first use from the repo's own files.
PY ?= python3
VENV := .venv
BIN := $(VENV)/bin

.PHONY: demo test bench clean system-deps ros-deps

$(BIN)/innerspeech: pyproject.toml | system-deps
	test -x $(BIN)/python || $(PY) -m venv $(VENV)
	$(BIN)/pip install --quiet --upgrade pip
	$(BIN)/pip install --quiet -e '.[test]'
	touch $@

# The voice speaks with Debian's espeak-ng (pocketsphinx, for hearing, comes from PyPI).
# Debian's sphinxtrain, sphinxbase-utils and pocketsphinx re-estimate the recogniser's adapted
# means (python -m runtime.voice.adapt); hearing needs only the committed result.
SPHINX_DEBS := sphinxtrain sphinxbase-utils pocketsphinx
system-deps:
	command -v espeak-ng || (apt-get update && apt-get install -y espeak-ng)
	(test -x /usr/lib/sphinxtrain/bw && command -v sphinx_fe && command -v pocketsphinx_mdef_convert) \
	|| (apt-get update && DEBIAN_FRONTEND=noninteractive apt-get install -y $(SPHINX_DEBS))

# ROS 1 for `innerspeech ros` and tests/ros, from Debian's packages (roscore, rospy, rosbag, the
# message packages, tf2). They install into the system Python's dist-packages, which the node
# appends to its own search path (runtime/ros/transport_ros1.py). Where they cannot be
# installed, the ROS tests are skipped and say why.
ROS_DEBS := ros-core python3-rospy python3-rosbag python3-std-msgs python3-sensor-msgs \
	python3-trajectory-msgs python3-geometry-msgs python3-tf2-ros
ros-deps:
	@(command -v roscore >/dev/null && /usr/bin/python3 -c 'import rospy, rosbag, tf2_ros, std_msgs.msg, \
		sensor_msgs.msg, trajectory_msgs.msg, geometry_msgs.msg' 2>/dev/null) \
	|| (apt-get update && DEBIAN_FRONTEND=noninteractive apt-get install -y $(ROS_DEBS)) \
	|| echo "ros-deps: Debian's ROS 1 packages could not be installed; the tests in tests/ros will be skipped"

# The table-setting demo: the paper's trial 16, the partner agreeing to break the etiquette.
demo: $(BIN)/innerspeech
	mkdir -p out
	$(BIN)/innerspeech run domains/table_setting --context I1 --say "Place the napkin on the fork" \
		--reply "Yes, I do" --png out/trial16.png --gif out/trial16.gif

# The type check first: a type error fails the tests as surely as a failing test does.
test: $(BIN)/innerspeech ros-deps
	$(BIN)/mypy
	$(BIN)/python -m pytest -q

bench: $(BIN)/innerspeech
	$(BIN)/python bench/engine.py
	$(BIN)/python bench/manual.py
	$(BIN)/python bench/scale.py
	$(BIN)/python bench/body.py
	$(BIN)/python bench/experiment.py
	$(BIN)/python bench/serve.py
	$(BIN)/python bench/vision.py
	$(BIN)/python bench/camera.py
	$(BIN)/python bench/sweep.py

clean:
	rm -rf $(VENV) build .pytest_cache .hypothesis
