# Paths of the golden data (tests/golden/grasp: HTK 3.4.1's files, which
# name the corpus as "corpus/data/..."): the tests run from that directory.
import os
import pathlib

import pytest

GOLDEN = pathlib.Path(os.environ.get("GOLDEN_DIR",
                                     pathlib.Path(__file__).parents[1] / "golden" / "grasp"))
HTK = GOLDEN / "htk"
FORMATS = GOLDEN / "formats"


@pytest.fixture(autouse=True, scope="session")
def in_golden_dir():
    before = os.getcwd()
    os.chdir(GOLDEN)
    yield
    os.chdir(before)


def data_file(name):
    return "corpus/data/%s.usr" % name


def scp(name):
    return (HTK / name).read_text().split()
