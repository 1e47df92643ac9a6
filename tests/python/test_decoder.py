# Recognition in memory gives what HVite 3.4.1 wrote to rec.mlf (HVite -C
# config -H hmm10/hmmdefs -S test.scp -i rec.mlf -w grasp.slf dict
# models.lst): the same words, times and scores, byte for byte.
import numpy as np
import pytest

import grasphtk
from conftest import GOLDEN, HTK, data_file, scp


@pytest.fixture(scope="module")
def recogniser():
    hs = grasphtk.load_mmf(str(HTK / "hmm10" / "hmmdefs"), str(HTK / "models.lst"))
    return grasphtk.Recogniser(hs, str(HTK / "grasp.slf"), str(HTK / "dict"))


def test_decoding_equals_hvite(recogniser, tmp_path):
    entries = {}
    for f in scp("test.scp"):
        entries[f[:-len(".usr")] + ".rec"] = recogniser.decode(grasphtk.read_parm(f))
    grasphtk.write_mlf(str(tmp_path / "rec.mlf"), entries)
    assert (tmp_path / "rec.mlf").read_text() == (HTK / "rec.mlf").read_text()


def test_arrays_decode_as_files(recogniser):
    p = grasphtk.read_parm(data_file("u2_test_001"))
    assert recogniser.decode(p.data, p.period) == recogniser.decode(p)


def test_decoder_errors(recogniser, tmp_path):
    hs = grasphtk.load_mmf(str(HTK / "hmm10" / "hmmdefs"), str(HTK / "models.lst"))
    with pytest.raises(grasphtk.HtkError) as e:
        grasphtk.Recogniser(hs, "nosuch.slf", str(HTK / "dict"))
    assert e.value.code == 8250 and "nosuch.slf" in e.value.message
    (tmp_path / "dict").write_text("SIL SIL\n")
    with pytest.raises(grasphtk.HtkError) as e:
        grasphtk.Recogniser(hs, str(HTK / "grasp.slf"), str(tmp_path / "dict"))
    assert e.value.code == 8251
    with pytest.raises(grasphtk.HtkError) as e:
        recogniser.decode(np.zeros((10, 5), np.float32), 100000)
    assert e.value.code == 8571
    with pytest.raises(grasphtk.HtkError) as e:
        recogniser.decode(grasphtk.read_parm(data_file("u2_test_001"), {"TARGETKIND": "USER_D"}))
    assert e.value.code == 3231
    with pytest.raises(grasphtk.HtkError) as e:
        recogniser.decode(np.zeros((1, 33), np.float32), 100000)
    assert e.value.code == 8570


# Cross-word triphones (tests/golden/cxnet): HVite -C config_xw -H hmmdefs
# -S test.scp -i rec_xw.mlf -w wdnet dict tiedlist, as HTK 3.4.1 wrote it.
def test_cross_word_triphones_equal_hvite(tmp_path):
    cx = GOLDEN.parent / "cxnet"
    inputs = cx / "in"
    hs = grasphtk.load_mmf(str(inputs / "hmmdefs"), str(inputs / "tiedlist"))
    r = grasphtk.Recogniser(hs, str(inputs / "wdnet"), str(inputs / "dict"),
                            config=str(inputs / "config_xw"))
    entries = {}
    for f in (inputs / "test.scp").read_text().split():
        entries[f[:-len(".mfc")] + ".rec"] = r.decode(grasphtk.read_parm(str(inputs / f)))
    grasphtk.write_mlf(str(tmp_path / "rec.mlf"), entries)
    assert (tmp_path / "rec.mlf").read_text() == (cx / "out" / "rec_xw.mlf").read_text()
