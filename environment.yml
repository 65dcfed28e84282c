# The conda (conda-forge) route, also what Binder builds. The pip route is `make lab`.
# The same packages as pyproject.toml (library, course, test and dev); a test keeps them in step.
name: quatedu
channels:
  - conda-forge
dependencies:
  - python>=3.10
  # the library
  - numpy>=1.24
  - sympy>=1.12
  # the course
  - matplotlib>=3.10,<3.11  # 3.10: the oldest the tests ran on; <3.11: its slower text (see pyproject.toml)
  - ipywidgets>=8
  - ipympl>=0.9
  - scipy>=1.14
  - ipykernel>=6
  - jupyterlab>=4
  - voila>=0.5
  - jupyterlab-language-pack-zh-cn>=4  # make lab-zh
  - jupyterlab-language-pack-zh-tw>=4
  # the tests
  - pytest>=7
  - nbval>=0.11
  - hypothesis>=6
  - nbstripout>=0.6
  - pyyaml>=6
  - tomli>=2
  - playwright>=1.40
  - papermill>=2.5
  - jupyter-book>=1.0.4,<2  # the book (make site)
  - jieba>=0.42  # the Chinese books' search
  - polib>=1.2  # the translations
  - opencc>=1.1.6  # zh-TW from zh-CN
  # the habits
  - ruff>=0.6
  - pre-commit>=3
  - pytest-xdist>=3.6
  - pip
  - pip:
      - -e .
