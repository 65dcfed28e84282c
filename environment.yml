# The conda (conda-forge) route, also what Binder builds. The pip route is `make lab`.
name: quatedu
channels:
  - conda-forge
dependencies:
  - python>=3.10
  - numpy>=1.24
  - sympy>=1.12
  - matplotlib>=3.7
  - ipywidgets>=8
  - ipympl>=0.9
  - jupyterlab>=4
  - voila>=0.5
  - pytest>=7
  - nbval>=0.11
  - hypothesis>=6
  - scipy>=1.14
  - nbstripout>=0.6
  - pyyaml>=6
  - ipykernel>=6
  - tomli>=2
  - playwright>=1.40
  - pip
  - pip:
      - -e .
