# The project's two commands: `make demo` and `make test`. All set-up lives here and in
# pyproject.toml; nothing is installed by hand.
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed-stamp

.PHONY: demo test test-slow lint typecheck schemas clean schema-clients

$(STAMP): pyproject.toml
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[test]'
	touch $(STAMP)

# The main job on the bundled example: check the spec, simulate the qualification campaign
# the GEO spec asks for (two units of the FMM of the procured FOG through every profile of
# specs/fmm/geo-qualification/, with the supplier's declared EOL allowances), verify it, and
# write the reports into out/.
DEMO_SPEC := specs/fog-geo-3axis.yaml
# The procurement loop on it: the supplier's statement of compliance (and the register of
# deviations and waivers it names) is checked beside the spec and rolled up over the verdicts;
# the results carry who prepared, checked and approved them and the baseline they approve.
DEMO_SOC := specs/procurement/fog-geo-3axis-soc.yaml
DEMO_SIGNOFF := --prepared-by "A. Engineer (Example Gyro Supplier), 2026-12-15" \
	--checked-by "B. Checker (Example Gyro Supplier), 2026-12-16" \
	--approved-by "P. Martin (Example Satellite Prime), 2026-12-17"
DEMO_MODEL := specs/fmm/geo-fog-qualification.yaml
DEMO_PROFILES := $(sort $(wildcard specs/fmm/geo-qualification/*.yaml))
# The spec agrees an ensemble of 4 sensors (5.1.2b): two units keep the demo to a few minutes
# and about 5 GB, and every verdict the values alone make compliant is then held at
# partially compliant; `make demo DEMO_UNITS=4` simulates the whole ensemble (about 11 GB).
DEMO_UNITS ?= 2
# The earlier issue of the spec for `ecssgyro diff`, the requirements of it the demo verifies
# (changed, unchanged, rewritten and tailored out in 2.0), and the candidates for `compare`.
DEMO_SPEC_EARLIER := specs/fog-geo-3axis-2.0.yaml
DEMO_EARLIER_ONLY := --only GYR-BIAS-010 --only GYR-BIAS-020 --only GYR-SF-010 --only GYR-STIM-010
DEMO_CANDIDATES := $(sort $(wildcard specs/candidates/*.yaml))

demo: $(STAMP)
	$(BIN)/ecssgyro check $(DEMO_SPEC)
	$(BIN)/ecssgyro check $(DEMO_SPEC) --soc $(DEMO_SOC)
	$(BIN)/ecssgyro check specs/mems-leo-smallsat.yaml
	$(BIN)/ecssgyro clauses --summary
	mkdir -p out
	rm -rf out/campaign
	$(BIN)/ecssgyro simulate $(DEMO_MODEL) $(foreach p,$(DEMO_PROFILES),-p $(p)) \
		--units $(DEMO_UNITS) --seed 1 --format npz -o out/campaign --jobs 2 \
		--eol-allowances specs/fmm/geo-fog-eol-allowances.yaml
	$(BIN)/ecssgyro verify $(DEMO_SPEC) out/campaign/campaign.yaml -o out/results.json \
		--soc $(DEMO_SOC) $(DEMO_SIGNOFF) --jobs 2 --force --quiet || test $$? -eq 1
	$(BIN)/ecssgyro datasheet $(DEMO_SPEC) --results out/results.json -o out/datasheet.html --force
	$(BIN)/ecssgyro datasheet $(DEMO_SPEC) --results out/results.json -o out/datasheet.pdf --force
	$(BIN)/ecssgyro report out/results.json -o out/compliance.html --force
	$(BIN)/ecssgyro report out/results.json -o out/compliance.pdf --force
	$(BIN)/ecssgyro report out/results.json -o out/compliance.xlsx --force
	$(BIN)/ecssgyro fmm-doc $(DEMO_MODEL) -o out/fmm-description.html --force
	$(BIN)/ecssgyro fmm-doc $(DEMO_MODEL) -o out/fmm-description.pdf --force
	@# Spec issues compared: what issue 2.1 changed from 2.0, and which verdicts of a verification
	@# of issue 2.0 (four of its requirements, on the same campaign) no longer hold.
	$(BIN)/ecssgyro verify $(DEMO_SPEC_EARLIER) out/campaign/campaign.yaml $(DEMO_EARLIER_ONLY) \
		-o out/results-2.0.json --jobs 2 --force --quiet > /dev/null || test $$? -eq 1
	$(BIN)/ecssgyro diff $(DEMO_SPEC_EARLIER) $(DEMO_SPEC) --results out/results-2.0.json
	$(BIN)/ecssgyro diff $(DEMO_SPEC_EARLIER) $(DEMO_SPEC) --results out/results-2.0.json \
		-o out/spec-diff.html --force
	@# Suppliers compared: the two candidates' data sheets against the spec.
	$(BIN)/ecssgyro compare $(DEMO_SPEC) $(DEMO_CANDIDATES) -o out/candidates.html --force
	$(BIN)/ecssgyro compare $(DEMO_SPEC) $(DEMO_CANDIDATES) -o out/candidates.xlsx --force
	@echo
	@echo "demo outputs in out/:"
	@ls -1 out | sed 's/^/  out\//'

lint: $(STAMP)
	$(BIN)/ruff check ecssgyro tests $(wildcard benchmarks)
	$(BIN)/lint-imports

typecheck: $(STAMP)
	$(BIN)/mypy --strict ecssgyro

# The editors' schema clients (ajv, yaml-language-server) from npm, for tests/clients; where
# npm is missing their tests skip and say what to install.
NODE_CLIENTS := tests/clients/node_modules/.package-lock.json
$(NODE_CLIENTS): tests/clients/package.json tests/clients/package-lock.json
	@if command -v npm >/dev/null 2>&1; then \
		npm ci --prefix tests/clients --no-audit --no-fund --silent; \
	else echo "npm not found: the ajv and yaml-language-server tests will skip"; fi

schema-clients: $(NODE_CLIENTS)

test: lint typecheck schema-clients
	$(BIN)/python -m pytest -q

test-slow: $(STAMP)
	$(BIN)/python -m pytest -q -m slow

schemas: $(STAMP)
	$(BIN)/ecssgyro schema --force

clean:
	rm -rf $(VENV) build dist .pytest_cache .mypy_cache .ruff_cache tests/clients/node_modules
