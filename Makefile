# The two commands of the README: `make lab` opens the course, `make test` passes it.
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
INSTALLED := $(VENV)/.installed
# jupyter refuses to run as root unless told; CI runs as root.
ROOT_FLAG := $(if $(filter 0,$(shell id -u)),--allow-root,)

.PHONY: lab lab-zh translations test check lint demo site figures benchmark latency strip hooks clean

$(INSTALLED): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[course,test,dev]'
	touch $(INSTALLED)

# The course's Lab leaves out Lab's busy favicon. Every step of a demo's slider is a message to
# the kernel, so the tab's icon would flicker between hourglass and logo several times a second,
# and each swap costs the page time before the new picture shows (benchmarks/README.md).
LABCONFIG := $(VENV)/etc/jupyter/labconfig/page_config.json
$(LABCONFIG): $(INSTALLED)
	$(BIN)/jupyter labextension disable --level=sys_prefix @jupyterlab/application-extension:faviconbusy
	touch $(LABCONFIG)

lab: $(INSTALLED) $(LABCONFIG)
	$(BIN)/jupyter lab --notebook-dir=notebooks --ServerApp.ip=127.0.0.1 $(ROOT_FLAG)

# The course in Chinese: Lab on notebooks/zh-CN (or ZH=zh-TW), with Lab's own interface in that
# language (its settings kept apart from `make lab`'s, in .venv/share/lab-settings-zh-CN).
ZH ?= zh-CN
ZH_SETTINGS := $(VENV)/share/lab-settings-$(ZH)
lab-zh: $(INSTALLED) $(LABCONFIG)
	mkdir -p $(ZH_SETTINGS)/@jupyterlab/translation-extension
	echo '{"locale": "$(subst -,_,$(ZH))"}' > $(ZH_SETTINGS)/@jupyterlab/translation-extension/plugin.jupyterlab-settings
	JUPYTERLAB_SETTINGS_DIR=$(ZH_SETTINGS) $(BIN)/jupyter lab --notebook-dir=notebooks/$(ZH) --ServerApp.ip=127.0.0.1 $(ROOT_FLAG)

# The translated notebooks from the English ones and translations/ (msgmerge, from GNU gettext, if
# installed, keeps a changed paragraph's old translation as fuzzy).
translations: $(INSTALLED)
	$(BIN)/python translations/prose.py update zh_CN
	$(BIN)/python translations/prose.py build zh_CN
	$(BIN)/python translations/prose.py build zh_TW

# Everything: library, course, docstrings, every notebook (nbval), the browser and the site, on
# every core. --dist loadgroup keeps together what tests/conftest.py groups: each notebook's cells
# in one worker, in order (nbval), and the tests of the book, of Lab and of Voila each in one worker.
test: $(INSTALLED) $(LABCONFIG)
	$(BIN)/python -m pytest -n auto --dist loadgroup

# The edit loop: library and course tests and docstrings; no notebooks, browser, site or slow tests,
# on every core (pytest-xdist: about 50 s on two, where one took 90).
check: $(INSTALLED)
	$(BIN)/python -m pytest quatedu tests -m "not browser and not site and not slow" -q -n auto

lint: $(INSTALLED)
	$(BIN)/ruff check .

# The course as a book in site/ (Jupyter Book), every chapter executed, readable offline (npm fetches assets once).
site: $(INSTALLED)
	$(BIN)/python docs/build_site.py site

# A contact sheet of every figure, for review: figures/index.html (generated, not committed).
figures: $(INSTALLED)
	$(BIN)/python docs/contact_sheet.py figures

# Presenter mode: one page per chapter's demo, code hidden, large type (Voilà on 127.0.0.1).
demo: $(INSTALLED)
	$(BIN)/voila --Voila.ip=127.0.0.1 --port=8866 demos

benchmark: $(INSTALLED)
	$(BIN)/python benchmarks/core.py
	$(BIN)/python benchmarks/widgets.py

# What a learner waits for: one step of each demo's control to new pixels, in chromium (Lab and Voilà).
latency: $(INSTALLED) $(LABCONFIG)
	$(BIN)/python benchmarks/latency.py

strip: $(INSTALLED)
	$(BIN)/nbstripout --keep-id notebooks/*.ipynb demos/*.ipynb

# ruff and nbstripout before every commit (.pre-commit-config.yaml; local hooks, no download).
hooks: $(INSTALLED)
	$(BIN)/pre-commit install

clean:
	rm -rf $(VENV) site figures .site-cache .pytest_cache
