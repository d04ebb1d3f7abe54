# The two commands: `make demo` and `make test`. Both bootstrap everything first (idempotent, seconds when nothing
# changed). Every recipe runs in bash with scripts/env.sh sourced: the venv is the ROS 2 prefix here.
SHELL := /bin/bash
.SHELLFLAGS := -eo pipefail -c
ENV := source scripts/env.sh
# Each test run gets its own DDS domain and keeps discovery on this machine, so two runs never see each other.
export ROS_DOMAIN_ID ?= $(shell shuf -i 1-100 -n 1)
export ROS_AUTOMATIC_DISCOVERY_RANGE ?= LOCALHOST
COLCON_FLAGS := --symlink-install --event-handlers console_cohesion- summary+

.PHONY: setup build demo test lint unit integration clean real-footage

setup:  ## venv + Debian packages + wheel fix, then the colcon build
	scripts/bootstrap.sh
	$(MAKE) --no-print-directory build

build:  ## (colcon warns that the venv prefix has no local_setup files: it is a pip prefix, that is expected)
	$(ENV); cd ros2_ws && mkdir -p log && { colcon build $(COLCON_FLAGS) 2>&1; echo $$? > log/.build-status; } \
	  | { grep -v "doesn't contain any 'local_setup" || true; }
	@test "$$(cat ros2_ws/log/.build-status)" = 0 || { echo "colcon build failed: see ros2_ws/log/latest_build" >&2; exit 1; }

demo: setup
	$(ENV); scripts/demo.sh

test: setup lint unit integration

lint:
	$(ENV); ruff check src tests scripts
	$(ENV); mypy

unit:  ## each package's own tests, through colcon test as on a ROS install
	$(ENV); cd ros2_ws && colcon test --event-handlers console_direct+ --pytest-args -q -p no:cacheprovider
	$(ENV); cd ros2_ws && colcon test-result --verbose

integration:  ## several processes over real Fast DDS
	$(ENV); python -m pytest tests -q -p no:cacheprovider

real-footage:  ## real camera footage, had offline: vtest.avi from Debian's opencv-doc into data/real/ (DEB=path: a .deb at hand)
	scripts/get_real_footage.sh "$(DEB)" data/real

clean:
	rm -rf ros2_ws/build ros2_ws/install ros2_ws/log
