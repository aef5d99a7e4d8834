"""Runs the Python module's pytest file, or skips (exit 77) saying why it cannot.

usage: run_pytest.py MODULE_DIR TEST_FILE
"""
import glob
import os
import sys

SKIP = 77


def main() -> int:
    module_dir, test_file = sys.argv[1], sys.argv[2]
    if not glob.glob(os.path.join(module_dir, "wearlab*.so")):
        print(f"skipped: the Python module is not built in {module_dir} "
              "(needs pybind11-dev and python3-dev; see docs/python.md)")
        return SKIP
    try:
        import pytest
    except ImportError:
        print("skipped: pytest is not installed for /usr/bin/python3 (apt-get install python3-pytest)")
        return SKIP
    sys.path.insert(0, module_dir)
    os.environ["PYTHONPATH"] = module_dir + os.pathsep + os.environ.get("PYTHONPATH", "")
    return pytest.main(["-q", "-p", "no:cacheprovider", test_file])


if __name__ == "__main__":
    sys.exit(main())
