# Two commands do all the set-up on a fresh machine with Python >= 3.11 and pip:
#   make all    build the environment and run the full pipeline (snakemake)
#   make test   build the environment and run the test suite
PYTHON ?= python3
VENV   ?= .venv
BIN    := $(VENV)/bin
CORES  ?= 2
STAMP  := $(VENV)/.installed

.PHONY: all test test-slow test-all test-slurm lint env tables layer-tables envelope-tables clean-results gmsh-system-libraries chromium yade

all: $(STAMP)
	OPENBLAS_NUM_THREADS=1 $(BIN)/snakemake --cores $(CORES) --workflow-profile workflow/profiles/default

test: $(STAMP)
	OPENBLAS_NUM_THREADS=1 $(BIN)/python -m pytest -q

test-slow: $(STAMP)
	OPENBLAS_NUM_THREADS=1 $(BIN)/python -m pytest -q -m "slow and not slurm"

test-all: $(STAMP)
	OPENBLAS_NUM_THREADS=1 $(BIN)/python -m pytest -q -m "not slurm"

# Needs root: brings up a single-node SLURM on localhost (tests/workflow/slurm/cluster.sh).
test-slurm: $(STAMP)
	OPENBLAS_NUM_THREADS=1 $(BIN)/python -m pytest -q -m slurm

lint: $(STAMP)
	$(BIN)/snakemake --lint
	$(BIN)/ruff check src workflow tests examples

env: $(STAMP)

# The fast laws' package data (src/bindercontact/data/tables) rebuilt from the solvers by
# the pipeline's target fastlaw_tables (not part of `all`: one job per table piece and per
# chunk of reference points), then installed; `git diff` shows what changed.
TABLES := results/fastlaw/tables
tables: $(STAMP)
	OPENBLAS_NUM_THREADS=1 $(BIN)/snakemake --cores $(CORES) --workflow-profile workflow/profiles/default fastlaw_tables
	cp $(TABLES)/normal_interpolated.npz $(TABLES)/tangential_interpolated.npz $(TABLES)/corrected.json \
	   src/bindercontact/data/tables/

# The layer model's tables (src/bindercontact/data/layer_table) rebuilt from the layer
# model by the pipeline's target layer_tables (not part of `all`: n_chunks jobs of node
# solves per problem), then installed; `git diff` shows what changed.
LAYER_TABLES := results/layer/table
layer-tables: $(STAMP)
	OPENBLAS_NUM_THREADS=1 $(BIN)/snakemake --cores $(CORES) --workflow-profile workflow/profiles/default layer_tables
	mkdir -p src/bindercontact/data/layer_table
	cp $(LAYER_TABLES)/normal.npz $(LAYER_TABLES)/tangential.npz src/bindercontact/data/layer_table/

# The modelling-error envelopes (src/bindercontact/data/envelope) rebuilt from the layer
# model by the pipeline's target envelope_tables, then installed; `git diff` shows what changed.
ENVELOPES := results/law/envelope
envelope-tables: $(STAMP)
	OPENBLAS_NUM_THREADS=1 $(BIN)/snakemake --cores $(CORES) --workflow-profile workflow/profiles/default envelope_tables
	cp $(ENVELOPES)/normal.npz $(ENVELOPES)/tangential.npz src/bindercontact/data/envelope/

$(STAMP): pyproject.toml requirements.lock
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -c requirements.lock -e ".[fem,workflow,test,rockphysics]"
	$(BIN)/python -c "import gmsh" 2>/dev/null || $(MAKE) gmsh-system-libraries
	command -v chromium >/dev/null || $(MAKE) chromium
	command -v yade >/dev/null || $(MAKE) yade
	touch $(STAMP)

# gmsh's wheel links X11/OpenGL libraries that a minimal Debian lacks.
GMSH_LIBS := libglu1-mesa libgl1 libxrender1 libxcursor1 libxft2 libxinerama1 libgomp1
gmsh-system-libraries:
	apt-get update -qq && apt-get install -y -qq $(GMSH_LIBS)
	$(BIN)/python -c "import gmsh"

# Everything the pipeline writes under results/ (results/README.md stays).
# Debian's Chromium, for the test that opens the replication report in a real browser.
chromium:
	apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends chromium
	chromium --version

# Debian's YADE (the DEM stage and its tests run it as a subprocess; about 1.4 GB).
yade:
	apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends yade
	yade --version

clean-results:
	rm -rf results/kernel results/hfunc results/bounds results/normal results/tangential \
	       results/adequacy results/layer results/law results/dem results/claims results/figures results/report results/logs \
	       results/archive
