# Model sets: HTK's MMFs loaded, their numbers as arrays (checked against
# the text HTK wrote), saved as HTK saves them (formats/mmf holds HHEd's
# text -> binary -> text conversions), and frame scores.
import math
import re

import numpy as np
import pytest

import grasphtk
from conftest import FORMATS, HTK, data_file


def mmf_numbers(path, model, tag, state=None):
    """The numbers after <tag> in model's definition (in state, if given), from the text."""
    text = path.read_text()
    body = text[text.index('~h "%s"' % model):]
    body = body[:body.index("<ENDHMM>")]
    if state is not None:
        body = body[body.index("<STATE> %d" % state):]
    m = re.search(r"<%s> (\d+)" % tag, body)
    n = int(m.group(1)) ** (2 if tag == "TRANSP" else 1)
    return np.array(body[m.end():].split()[:n], dtype=np.float64)


@pytest.fixture(scope="module")
def hmm10():
    return grasphtk.load_mmf(str(HTK / "hmm10" / "hmmdefs"), str(HTK / "models.lst"))


def test_names_and_options(hmm10):
    assert hmm10.names == (HTK / "models.lst").read_text().split()
    assert sorted(hmm10.physical_names) == sorted(hmm10.names)
    assert (hmm10.vec_size, hmm10.parm_kind) == (33, "USER")
    assert hmm10.num_states("PoS") == 11 and hmm10.num_states("SIL") == 5


def test_parameters_are_those_of_the_file(hmm10):
    mmf = HTK / "hmm10" / "hmmdefs"
    np.testing.assert_allclose(hmm10.transitions("PoS").ravel(),
                               mmf_numbers(mmf, "PoS", "TRANSP"), rtol=1e-6)
    np.testing.assert_allclose(hmm10.mean("PoS", 3), mmf_numbers(mmf, "PoS", "MEAN", 3),
                               rtol=1e-6)
    np.testing.assert_allclose(hmm10.variance("PoS", 2),
                               mmf_numbers(mmf, "PoS", "VARIANCE", 2), rtol=1e-6)
    assert hmm10.num_mixtures("PoS", 2) == 1
    np.testing.assert_array_equal(hmm10.weights("PoS", 2), [1.0])


def test_text_binary_text_as_hhed(tmp_path):
    lst = str(FORMATS / "mmf" / "models.lst")
    hs = grasphtk.load_mmf(str(FORMATS / "mmf" / "text" / "hmmdefs"), lst)
    hs.save(str(tmp_path / "bin"), binary=True)
    assert (tmp_path / "bin").read_bytes() == (FORMATS / "mmf" / "bin" / "hmmdefs").read_bytes()
    back = grasphtk.load_mmf(str(FORMATS / "mmf" / "bin" / "hmmdefs"), lst)
    back.save(str(tmp_path / "text"))
    assert (tmp_path / "text").read_bytes() == \
        (FORMATS / "mmf" / "bin2text" / "hmmdefs").read_bytes()


def gaussian_log_likelihoods(x, mean, var):
    """log N(x; mean, diag(var)) in double precision."""
    d = x.astype(np.float64) - mean
    return -0.5 * (len(mean) * math.log(2 * math.pi) + np.log(var).sum() + (d * d / var).sum(1))


def test_state_log_likelihoods_are_gaussian_log_densities(hmm10):
    x = grasphtk.read_parm(data_file("u1_test_001")).data
    ll = hmm10.state_log_likelihoods(x, "PoS")
    assert ll.shape == (len(x), 9)
    for j in (2, 6, 10):
        expected = gaussian_log_likelihoods(x, hmm10.mean("PoS", j), hmm10.variance("PoS", j))
        np.testing.assert_allclose(ll[:, j - 2], expected, rtol=1e-5, atol=1e-2)


def test_edits_change_scores_and_are_saved(tmp_path):
    hs = grasphtk.load_mmf(str(HTK / "hmm10" / "hmmdefs"), str(HTK / "models.lst"))
    x = grasphtk.read_parm(data_file("u1_test_001")).data[:5]
    mean, var = hs.mean("SIL", 2) + 0.25, hs.variance("SIL", 2) * 2
    hs.set_mean("SIL", 2, 1, 1, mean)
    hs.set_variance("SIL", 2, 1, 1, var)
    np.testing.assert_allclose(hs.state_log_likelihoods(x, "SIL")[:, 0],
                               gaussian_log_likelihoods(x, mean, var), rtol=1e-5, atol=1e-2)
    trans = hs.transitions("SIL")
    trans[1, 1:3] = [0.5, 0.5]
    hs.set_transitions("SIL", trans)
    hs.save(str(tmp_path / "hmmdefs"))
    hs.save_list(str(tmp_path / "list"))
    back = grasphtk.load_mmf(str(tmp_path / "hmmdefs"), str(tmp_path / "list"))
    np.testing.assert_allclose(back.mean("SIL", 2), mean, rtol=1e-6)
    np.testing.assert_allclose(back.variance("SIL", 2), var, rtol=1e-6)
    np.testing.assert_allclose(back.transitions("SIL")[1, 1:3], [0.5, 0.5], rtol=1e-6)
    assert sorted(back.names) == sorted(hs.names)


FULL_COVARIANCE = """~o <VECSIZE> 2 <USER>
~h "m"
<BEGINHMM> <NUMSTATES> 3
<STATE> 2 <MEAN> 2 0 0 <INVCOVAR> 2 1 0 1
<TRANSP> 3
0 1 0
0 0.5 0.5
0 0 0
<ENDHMM>
"""


def test_model_errors(hmm10, tmp_path):
    with pytest.raises(grasphtk.HtkError) as e:
        grasphtk.load_mmf("nosuch.mmf", ["PoS"])
    assert e.value.code == 7010
    with pytest.raises(grasphtk.HtkError) as e:
        hmm10.mean("NoSuchModel", 2)
    assert e.value.code == 7020 and "NoSuchModel" in e.value.message
    with pytest.raises(IndexError):
        hmm10.mean("PoS", 11)
    with pytest.raises(IndexError):
        hmm10.mean("PoS", 2, mixture=2)
    with pytest.raises(IndexError):
        hmm10.weights("PoS", 2, stream=2)
    with pytest.raises(ValueError):
        hmm10.set_mean("PoS", 2, 1, 1, np.zeros(3))
    with pytest.raises(ValueError):
        hmm10.set_variance("PoS", 2, 1, 1, -np.ones(33))
    with pytest.raises(ValueError):
        hmm10.set_transitions("PoS", np.zeros((2, 2)))
    with pytest.raises(grasphtk.HtkError) as e:
        hmm10.state_log_likelihoods(np.zeros((4, 5)), "PoS")
    assert e.value.code == 8571
    fresh = grasphtk.load_mmf(str(HTK / "hmm10" / "hmmdefs"), str(HTK / "models.lst"))
    with pytest.raises(grasphtk.HtkError) as e:
        fresh.save(str(tmp_path / "no" / "hmmdefs"))
    assert e.value.code == 7011
    (tmp_path / "full").write_text(FULL_COVARIANCE)
    full = grasphtk.load_mmf(str(tmp_path / "full"), ["m"])
    with pytest.raises(grasphtk.HtkError) as e:
        full.variance("m", 2)
    assert e.value.code == 7020 and "FULLC" in e.value.message


def test_state_scores_add_up_to_hvite_alignment(hmm10):
    # HVite -a -f (align.mlf) scores each state segment as its frames' log
    # b_j(x) plus the transitions it takes: its self-loops and the one out
    # (to the next segment's state, or to the exit where the model ends; the
    # grammar never puts a model after itself).
    for entry, segments in grasphtk.read_mlf(str(HTK / "align.mlf")).items():
        x = grasphtk.read_parm(entry[:-len(".rec")] + ".usr").data
        check_alignment(hmm10, x, segments)


def check_alignment(hs, x, segments):
    states = [re.fullmatch(r"(.+)\[(\d+)\]", s[2]).groups() for s in segments]
    for k, (start, end, name, score) in enumerate(segments):
        model, j = states[k][0], int(states[k][1])
        following = states[k + 1] if k + 1 < len(states) else (None, 0)
        to = int(following[1]) if following[0] == model else hs.num_states(model)
        a, b = round(start / 100000), round(end / 100000)  # HTK writes 51800000 as 51799999
        with np.errstate(divide="ignore"):
            log_a = np.log(hs.transitions(model))
        ours = hs.state_log_likelihoods(x[a:b], model)[:, j - 2].astype(np.float64).sum()
        ours += log_a[j - 1, to - 1]
        if b - a > 1:
            ours += (b - a - 1) * log_a[j - 1, j - 1]
        assert ours == pytest.approx(score, rel=1e-6, abs=1e-3), name
