# Forward-backward with HERest's engine, against HERest 3.4.1's first
# iteration (HERest -C config -I corpus/ref.mlf -t 250 150 1000 -m 1
# -s hmm3/stats -S train.scp -H hmm2/hmmdefs -M hmm3 models.lst): the
# per-utterance log likelihood of its trace and the state occupations of
# its -s statistics file.
import re

import numpy as np
import pytest

import grasphtk
from conftest import GOLDEN, HTK, data_file, scp


@pytest.fixture(scope="module")
def engine():
    hs = grasphtk.load_mmf(str(HTK / "hmm2" / "hmmdefs"), str(HTK / "models.lst"))
    return grasphtk.ForwardBackward(hs, pruning=(250, 150, 1000))


@pytest.fixture(scope="module")
def alignments(engine):
    ref = grasphtk.read_mlf(str(GOLDEN / "corpus" / "ref.mlf"))
    out = []
    for f in scp("train.scp"):
        name = f.split("/")[-1][:-len(".usr")]
        out.append(engine.run(grasphtk.read_parm(f), ref["*/%s.lab" % name]))
    return out


def test_log_likelihoods_equal_herest_trace(alignments):
    log = (HTK / "logs" / "HERest_hmm3.log").read_text()
    htk = [float(v) for v in re.findall(r"Utterance prob per frame = (\S+)", log)]
    ours = [a.log_likelihood / a.frames for a in alignments]
    assert ["%e" % v for v in ours] == ["%e" % v for v in htk]


def test_occupations_without_pruning_sum_to_frames():
    # Every frame is in exactly one state: the posteriors of a frame sum
    # to 1 once no model is left out (HFB's MINFORPROB, -c, set high).
    hs = grasphtk.load_mmf(str(HTK / "hmm2" / "hmmdefs"), str(HTK / "models.lst"))
    engine = grasphtk.ForwardBackward(hs, config={"HFWDBKWD: MINFORPROB": 1e10})
    ref = grasphtk.read_mlf(str(GOLDEN / "corpus" / "ref.mlf"))
    a = engine.run(grasphtk.read_parm(data_file("u1_train_002")), ref["*/u1_train_002.lab"])
    total = sum(occ.sum() for occ in a.occupation.values())
    assert total == pytest.approx(a.frames, rel=1e-9)


def test_occupations_equal_herest_statistics(alignments):
    totals = {}
    for a in alignments:
        for name, occ in a.occupation.items():
            totals[name] = totals.get(name, 0) + occ
    for line in (HTK / "hmm3" / "stats").read_text().splitlines():
        fields = line.split()
        name = fields[1].strip('"')
        np.testing.assert_allclose(totals[name], np.array(fields[3:], float), rtol=1e-5,
                                   atol=1e-4)


def test_labels_as_names_and_arrays(engine):
    p = grasphtk.read_parm(data_file("u1_train_001"))
    ref = grasphtk.read_mlf(str(GOLDEN / "corpus" / "ref.mlf"))["*/u1_train_001.lab"]
    a = engine.run(p.data, [l[2] for l in ref])
    assert a.log_likelihood == engine.run(p, ref).log_likelihood


def test_forward_backward_errors(engine):
    hs = grasphtk.load_mmf(str(HTK / "hmm2" / "hmmdefs"), str(HTK / "models.lst"))
    p = grasphtk.read_parm(data_file("u1_train_001"))
    with pytest.raises(grasphtk.HtkError) as e:
        engine.run(p, ["SIL", "NoSuchModel"])
    assert e.value.code == 7321 and "NoSuchModel" in e.value.message
    with pytest.raises(grasphtk.HtkError) as e:
        engine.run(np.zeros((50, 5), np.float32), ["SIL"])
    assert e.value.code == 7350
    with pytest.raises(grasphtk.HtkError) as e:
        engine.run(p.data[:3], ["SIL", "PoS", "SIL"])
    assert e.value.code == 7324
    with pytest.raises(ValueError):
        grasphtk.ForwardBackward(hs, pruning=(1, 2))
