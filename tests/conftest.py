import pytest

from rotorcue.heli.helicopter import helicopter


@pytest.fixture(scope="session")
def lynx():
    """The reference Lynx model (spring-less hinge)."""
    return helicopter()


@pytest.fixture(scope="session")
def lynx_hub():
    """The Lynx with the hingeless-hub moment."""
    return helicopter(hub_stiffness=True)
