"""The environment self-check of chapter 0: is everything the course needs here?"""

import importlib
import sys

#: What the chapters import, and why.
REQUIRED = {
    "numpy": "arrays of quaternions",
    "sympy": "the symbolic proofs",
    "matplotlib": "every figure",
    "ipywidgets": "the sliders and demos",
}
#: What the chapters use as an independent witness, and the notebook kernel.
RECOMMENDED = {
    "scipy": "SciPy's Rotation, the independent check in each chapter",
    "ipykernel": "running the notebooks",
    "jupyterlab_widgets": "showing the sliders inside JupyterLab",
}


def check_environment(report=True):
    """Return ``{package: version or None}`` and print what is there and what is missing.

    >>> versions = check_environment(report=False)
    >>> versions["numpy"] is not None
    True
    """
    versions = {"python": sys.version.split()[0]}
    for name in (*REQUIRED, *RECOMMENDED):
        try:
            versions[name] = importlib.import_module(name).__version__
        except ImportError:
            versions[name] = None
    if report:
        print(f"Python {versions['python']}")
        for name, why in {**REQUIRED, **RECOMMENDED}.items():
            version = versions[name]
            if version:
                print(f"  ✅ {name} {version} ({why})")
            else:
                need = "needed" if name in REQUIRED else "recommended"
                print(f"  ❌ {name} is missing ({need} for {why}): run `make lab`, or pip install {name}")
    return versions


def missing_required(versions):
    """The required packages that are not installed."""
    return [name for name in REQUIRED if versions.get(name) is None]
