"""The project keeps its promises: one set of dependencies, stripped notebooks, CI = README."""

import json
import re
import subprocess
import sys
from pathlib import Path

import yaml

try:
    import tomllib
except ModuleNotFoundError:  # Python 3.10
    import tomli as tomllib

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb")) + sorted((ROOT / "demos").glob("*.ipynb"))
# conda-forge names that differ from PyPI's
CONDA_TO_PYPI: dict[str, str] = {}  # none differ today; add pairs here when one does


def requirement_name(spec):
    return re.split(r"[<>=!~ \[;]", spec, maxsplit=1)[0].strip().lower()


def test_environment_yml_names_the_same_dependencies_as_pyproject():
    pyproject = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    pypi = {requirement_name(s) for s in pyproject["dependencies"]}
    for extra in pyproject["optional-dependencies"].values():
        pypi |= {requirement_name(s) for s in extra}
    environment = yaml.safe_load((ROOT / "environment.yml").read_text())
    conda = set()
    for entry in environment["dependencies"]:
        if isinstance(entry, str):
            conda.add(CONDA_TO_PYPI.get(requirement_name(entry), requirement_name(entry)))
        else:
            assert entry["pip"] == ["-e ."], "environment.yml installs the package itself with pip"
    assert conda - {"python", "pip"} == pypi
    assert "conda-forge" in environment["channels"]


def test_environment_yml_pins_python_as_pyproject_does():
    pyproject = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    environment = yaml.safe_load((ROOT / "environment.yml").read_text())
    python = [e for e in environment["dependencies"] if isinstance(e, str) and e.startswith("python")]
    assert python == ["python" + pyproject["requires-python"]]


def test_notebooks_are_committed_stripped():
    result = subprocess.run(  # one nbstripout for all of them: it names each one it would strip
        [sys.executable, "-m", "nbstripout", "--verify", "--keep-id", *map(str, NOTEBOOKS)],
        capture_output=True,
        text=True,
        check=False,
    )
    assert result.returncode == 0, f"notebooks with outputs (run `make strip`):\n{result.stdout}"
    for path in NOTEBOOKS:
        notebook = json.loads(path.read_text())
        for cell in notebook["cells"]:
            if cell["cell_type"] == "code":
                assert cell["outputs"] == [] and cell["execution_count"] is None, path.name


def test_notebooks_seed_their_random_generators():
    for path in NOTEBOOKS:
        source = "\n".join("".join(c["source"]) for c in json.loads(path.read_text())["cells"])
        if "default_rng(" in source:
            assert re.search(r"default_rng\(\s*\d", source), f"{path.name}: seed default_rng"
        assert "np.random.rand" not in source and "random.random(" not in source, path.name


def test_ci_runs_the_readme_test_command():
    readme = (ROOT / "README.md").read_text()
    assert "make test" in readme and "make lab" in readme
    assert re.search(r"^make test$", (ROOT / ".ci" / "run").read_text(), re.MULTILINE)
