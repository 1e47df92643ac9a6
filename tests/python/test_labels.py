# MLFs and label files: HVite's rec.mlf and the reference MLF as HTK wrote
# and read them.
import pytest

import grasphtk
from conftest import GOLDEN, HTK


def test_read_hvite_mlf_with_scores():
    rec = grasphtk.read_mlf(str(HTK / "rec.mlf"))
    assert len(rec) == 6
    first = rec["corpus/data/u1_test_001.rec"]
    assert first[0][:3] == (0, 6700000, "SIL")
    assert first[0][3] == pytest.approx(4693.169922, abs=1e-6)
    assert [l[2] for l in first] == "SIL Tip GARB REL GARB SIL Tip REL GARB SIL".split()


def test_write_mlf_equals_hvite_output(tmp_path):
    out = tmp_path / "rec.mlf"
    grasphtk.write_mlf(str(out), grasphtk.read_mlf(str(HTK / "rec.mlf")))
    assert out.read_text() == (HTK / "rec.mlf").read_text()


def test_reference_mlf_has_patterns_and_no_scores():
    ref = grasphtk.read_mlf(str(GOLDEN / "corpus" / "ref.mlf"))
    labels = ref["*/u1_train_001.lab"]
    assert labels[:2] == [(0, 2600000, "SIL"), (2600000, 9400000, "GARB")]


def test_label_file_round_trip(tmp_path):
    path = str(tmp_path / "a.lab")
    labels = [(0, 100000, "SIL", -1.5), (100000, 300000, "PoS", 2.0)]
    grasphtk.write_labels(path, labels)
    assert (tmp_path / "a.lab").read_text() == \
        "0 100000 SIL -1.500000\n100000 300000 PoS 2.000000\n"
    assert grasphtk.read_labels(path) == labels
    grasphtk.write_labels(path, [(None, None, "SIL")])
    assert grasphtk.read_labels(path) == [(None, None, "SIL")]


def test_label_errors(tmp_path):
    with pytest.raises(grasphtk.HtkError) as e:
        grasphtk.read_mlf("nosuch.mlf")
    assert e.value.code == 6510
    with pytest.raises(grasphtk.HtkError) as e:
        grasphtk.read_labels("nosuch.lab")
    assert e.value.code == 6510 and "nosuch.lab" in e.value.message
    with pytest.raises(grasphtk.HtkError) as e:
        grasphtk.write_labels(str(tmp_path / "b.lab"), [(0, 1)])
    assert e.value.code == 6550
    with pytest.raises(grasphtk.HtkError) as e:
        grasphtk.write_labels(str(tmp_path / "no" / "b.lab"), [(0, 1, "x")])
    assert e.value.code == 6511
    with pytest.raises(grasphtk.HtkError) as e:
        grasphtk.write_mlf(str(tmp_path / "no" / "b.mlf"), {"b.rec": [(0, 1, "x")]})
    assert e.value.code == 6511
