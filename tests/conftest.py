import os

import pytest

os.environ.setdefault("DRAKE_ALLOW_NETWORK", "meshcat")
os.environ.setdefault("MPLBACKEND", "Agg")


@pytest.fixture
def python_loop():
    """Loops built during the test run the Python (and symbolic) reference
    systems on every station (diagrams.implementations.python_references),
    so that a test can swap one compiled system in against them."""
    from diagrams.implementations import python_references
    with python_references():
        yield
