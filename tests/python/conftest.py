"""Shared set-up of the Python tests (run by pytest from ctest: tests/CMakeLists.txt passes the
built kinviz binary and the source tree in KINVIZ_BINARY and KINVIZ_SOURCE_DIR, and the built
module's folder in PYTHONPATH)."""
import os
import subprocess

import pytest

KINVIZ = os.environ.get("KINVIZ_BINARY", "")
SOURCE = os.environ.get("KINVIZ_SOURCE_DIR", "")


@pytest.fixture(scope="session")
def kinviz_binary():
    assert os.path.isfile(KINVIZ), "KINVIZ_BINARY names no built kinviz: %r" % KINVIZ
    return KINVIZ


@pytest.fixture(scope="session")
def source_dir():
    assert os.path.isdir(SOURCE), "KINVIZ_SOURCE_DIR names no source tree: %r" % SOURCE
    return SOURCE


def run_cli(*args, check=True, cwd=None):
    """Runs the built kinviz with args; returns the CompletedProcess (bytes)."""
    r = subprocess.run([KINVIZ, *args], capture_output=True, cwd=cwd)
    if check and r.returncode != 0:
        raise AssertionError("kinviz %s exited %d: %s" % (" ".join(args), r.returncode,
                                                         r.stderr.decode()))
    return r
