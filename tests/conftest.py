"""Shared pytest fixtures: where the build trees and the protocol live."""
import os
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parent.parent


def pytest_configure(config):
    config.addinivalue_line("markers", "slow: long HIL scenario (still part of make test)")


@pytest.fixture(scope="session")
def root():
    return ROOT


@pytest.fixture(scope="session")
def native_build():
    return pathlib.Path(os.environ.get("SF_NATIVE", ROOT / "build" / "native"))


@pytest.fixture(scope="session")
def firmware_build():
    return pathlib.Path(os.environ.get("SF_CROSS", ROOT / "build" / "firmware"))
