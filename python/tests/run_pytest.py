"""ctest's entry to the Python package's tests: pytest on the given files, or, when a module the
tests need is missing, "skipped: needs ..." and exit code 77 (ctest's SKIP_RETURN_CODE)."""

import importlib
import sys

NEEDS = {"pytest": "python3-pytest", "numpy": "python3-numpy", "pandas": "python3-pandas",
         "matplotlib": "python3-matplotlib", "yaml": "python3-yaml"}

missing = []
for module, package in NEEDS.items():
    try:
        importlib.import_module(module)
    except ImportError:
        missing.append(package)
if missing:
    print(f"skipped: needs {', '.join(missing)} (scripts/setup.sh installs them)")
    sys.exit(77)

import pytest  # noqa: E402

sys.exit(pytest.main(["-q", "-p", "no:cacheprovider", *sys.argv[1:]]))
