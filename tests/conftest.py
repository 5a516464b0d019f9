import pytest

from rotorcue.heli.analysis import build_model


@pytest.fixture(scope="session")
def lynx():
    """The reference Lynx model (spring-less hinge)."""
    return build_model()


@pytest.fixture(scope="session")
def lynx_hub():
    """The Lynx with the hingeless-hub moment."""
    return build_model(hub_stiffness=True)
