"""ctest entry point of the Python module's tests: exit 77 (ctest's skip) when pytest is absent."""
import sys

try:
    import pytest
except ImportError:
    print("pytest is not installed (Debian: python3-pytest): Python tests skipped")
    sys.exit(77)

sys.exit(pytest.main([sys.argv[1], "-q", "-p", "no:cacheprovider"] + sys.argv[2:]))
