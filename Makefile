# floatenv — `make demo` and `make test` set everything up on a fresh machine.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed-stamp
OUT    ?= out

.PHONY: demo test test-all lint validate bench wheel-check clean

NATIVE := floatenv/native/CMakeLists.txt $(wildcard floatenv/native/src/*.cc floatenv/native/src/*.h)

# the editable install compiles the native plugin (scikit-build-core + CMake, a C++17 compiler);
# it is redone when pyproject.toml or the plugin's sources change
$(STAMP): pyproject.toml $(NATIVE)
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install -q --upgrade pip
	# the CPU build of torch (a plain range would pull a multi-GB CUDA build)
	$(BIN)/python -m pip install -q "torch==2.13.0"
	$(BIN)/python -m pip install -q -e ".[dev,video,bem]"
	touch $(STAMP)

## demo: the main job end to end in a few minutes: a decay test and an RAO sweep of the
## heave-plate spar (seed 000), a short irregular-sea run, one held-out episode of the trained
## PPO agent of floatenv/SparBallast-v0 against the best-fixed design, a video of the two
## side by side, and a time lapse of a 30-minute SemiBallast-v1 episode (the trained PPO
## agent against best-fixed; the full validation report: make validate)
demo: $(STAMP)
	mkdir -p $(OUT)
	$(BIN)/floatenv models
	@echo "--- heave free decay, plate ratio 1.56 (seed 000 Table 3: 2.44 s)"
	$(BIN)/floatenv decay spar_heaveplate --dof heave --param plate_ratio=1.56
	@echo "--- heave RAO, frequency domain (seed 000 Fig. 21: peak about 1.4-4.2 m/m near 2.4-2.7 s)"
	$(BIN)/floatenv rao spar_heaveplate --method frequency --height 0.08 \
	    --periods 0.75,1.0,1.25,1.5,1.75,2.0,2.25,2.5,2.75,3.0,3.25 --param plate_ratio=1.56
	$(BIN)/floatenv simulate spar_heaveplate --sea jonswap --hs 0.06 --tp 1.6 --seed 1 \
	    --duration 60 --out $(OUT)/spar_jonswap.csv
	@echo "--- one held-out episode (seed 1e9+3): trained PPO agent, then the best-fixed design"
	$(BIN)/floatenv evaluate floatenv/SparBallast-v0 --policy agents/SparBallast/policy.zip \
	    --episodes 1 --seed 3
	$(BIN)/floatenv baseline floatenv/SparBallast-v0 --kind best-fixed --episodes 1 --seed 3
	$(BIN)/floatenv render floatenv/SparBallast-v0 --policy agents/SparBallast/policy.zip \
	    --compare best-fixed --seed 3 --seconds 40 --fps 10 --width 480 --height 270 \
	    --out $(OUT)/spar_ballast_ppo_vs_best_fixed.mp4
	@echo "--- floatenv/SemiBallast-v1: a 30-minute episode of drifting wind, gusts, turbine start-ups and shut-downs, 60x time lapse: trained PPO agent (residual on the tuned feedback) | best-fixed"
	$(BIN)/floatenv render floatenv/SemiBallast-v1 --policy agents/SemiBallast-v1/policy.zip \
	    --compare best-fixed --seed 3 --seconds 1800 --speed 60 --fps 25 --width 480 --height 270 \
	    --out $(OUT)/semi_ballast_v1_ppo_vs_best_fixed.mp4
	@echo "demo outputs in $(OUT)/ (simulation: $(OUT)/spar_jonswap.csv, videos: $(OUT)/spar_ballast_ppo_vs_best_fixed.mp4, $(OUT)/semi_ballast_v1_ppo_vs_best_fixed.mp4; full validation report: make validate)"

## test: the fast test suite (slow tests: make test-all)
# the fast suite, then the installed-package check (the wheel in a fresh venv, a few minutes)
test: $(STAMP)
	$(BIN)/python -m pytest -q -m "not slow"
	$(MAKE) wheel-check

test-all: $(STAMP)
	$(BIN)/python -m pytest -q

lint: $(STAMP)
	$(BIN)/ruff check floatenv tests scripts

## validate: the full validation report (reports/validation/validation.md)
validate: $(STAMP)
	$(BIN)/floatenv validate --out reports/validation

## bench: every benchmark of the README (reports/bench/bench.json, agents/bench.json)
bench: $(STAMP)
	$(BIN)/python scripts/benchmarks.py

## wheel-check: build the wheel, install it into a fresh venv outside the repository and run a
## decay, an RAO and an episode of a shipped agent from there (tests/test_package.py, slow)
wheel-check: $(STAMP)
	$(BIN)/python -m pytest -q -m slow tests/test_package.py

clean:
	rm -rf $(VENV) $(OUT) .pytest_cache
