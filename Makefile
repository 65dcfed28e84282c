# The two commands of the README: `make lab` opens the course, `make test` passes it.
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
INSTALLED := $(VENV)/.installed
# jupyter refuses to run as root unless told; CI runs as root.
ROOT_FLAG := $(if $(filter 0,$(shell id -u)),--allow-root,)

.PHONY: lab test demo site benchmark strip clean

$(INSTALLED): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[course,test]'
	touch $(INSTALLED)

lab: $(INSTALLED)
	$(BIN)/jupyter lab --notebook-dir=notebooks --ServerApp.ip=127.0.0.1 $(ROOT_FLAG)

test: $(INSTALLED)
	$(BIN)/python -m pytest

# Static site: every chapter executed to HTML in site/, readable offline (npm fetches assets once).
site: $(INSTALLED)
	$(BIN)/python docs/build_site.py site

# Presenter mode: one page per chapter's demo, code hidden, large type (Voilà on 127.0.0.1).
demo: $(INSTALLED)
	$(BIN)/voila --Voila.ip=127.0.0.1 --port=8866 --KernelManager.client_class=quatedu._kernel_client.PatientKernelClient demos

benchmark: $(INSTALLED)
	$(BIN)/python benchmarks/core.py
	$(BIN)/python benchmarks/widgets.py

strip: $(INSTALLED)
	$(BIN)/nbstripout --keep-id notebooks/*.ipynb demos/*.ipynb

clean:
	rm -rf $(VENV) site .site-cache
