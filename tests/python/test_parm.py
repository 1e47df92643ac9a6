# Parameter files: read as HTK stores them, written as HTK's HCopy writes
# them (the golden formats/hcopy files are HCopy 3.4.1's output).
import numpy as np
import pytest

import grasphtk
from conftest import FORMATS, data_file

SOURCE = "u1_train_005"


def raw_frames(path, dim):
    """The frames of an uncompressed big-endian file, read with numpy."""
    return np.fromfile(path, dtype=">f4", offset=12).reshape(-1, dim)


def test_read_gives_the_stored_frames_kind_and_period():
    p = grasphtk.read_parm(data_file(SOURCE))
    assert (p.kind, p.base_kind, p.qualifiers, p.period) == ("USER", "USER", [], 100000)
    assert p.data.dtype == np.float32 and p.data.shape == (p.frames, 33)
    np.testing.assert_array_equal(p.data, raw_frames(data_file(SOURCE), 33))


@pytest.mark.parametrize("variant,options", [
    ("plain", {"crc": False}),
    ("crc", {"crc": True}),
    ("comp", {"compressed": True, "crc": False}),
    ("compcrc", {"compressed": True, "crc": True}),
    ("natural", {"natural_order": True, "crc": False}),
])
def test_write_equals_hcopy_byte_for_byte(tmp_path, variant, options):
    p = grasphtk.read_parm(data_file(SOURCE))
    out = tmp_path / "out.usr"
    grasphtk.write_parm(str(out), p.data, p.kind, p.period, **options)
    assert out.read_bytes() == (FORMATS / "hcopy" / ("%s.%s.usr" % (SOURCE, variant))).read_bytes()


def test_target_kind_adds_deltas_as_hcopy():
    p = grasphtk.read_parm(data_file(SOURCE), {"TARGETKIND": "USER_D_A"})
    assert (p.kind, p.qualifiers, p.dim) == ("USER_D_A", ["D", "A"], 99)
    htk = FORMATS / "hcopy" / (SOURCE + ".da.usr")
    np.testing.assert_array_equal(p.data, raw_frames(htk, 99))
    assert grasphtk.read_parm(str(htk)).kind == "USER_D_A"


def test_config_file_and_compressed_files_read_back():
    p = grasphtk.read_parm(str(FORMATS / "hcopy" / (SOURCE + ".natural.usr")),
                           str(FORMATS / "hlist" / "natural_read.cfg"))
    np.testing.assert_array_equal(p.data, grasphtk.read_parm(data_file(SOURCE)).data)
    c = grasphtk.read_parm(str(FORMATS / "hcopy" / (SOURCE + ".compcrc.usr")))
    assert c.kind == "USER"
    np.testing.assert_allclose(c.data, p.data, atol=0.01)


def test_missing_file_is_htk_error_6310():
    with pytest.raises(grasphtk.HtkError) as e:
        grasphtk.read_parm("nosuch.usr")
    assert e.value.code == 6310 and "nosuch.usr" in e.value.message
    assert e.value.frames[-1][0] == 6310 and str(e.value).startswith("[6310]")


def test_bad_kind_and_bad_arrays_are_htk_errors(tmp_path):
    out = str(tmp_path / "x.usr")
    with pytest.raises(grasphtk.HtkError) as e:
        grasphtk.write_parm(out, np.zeros((2, 3)), "NOSUCHKIND", 100000)
    assert e.value.code == 6370
    with pytest.raises(grasphtk.HtkError) as e:
        grasphtk.write_parm(out, np.zeros(3), "USER", 100000)
    assert e.value.code == 6352
    with pytest.raises(grasphtk.HtkError) as e:
        grasphtk.write_parm(out, np.zeros((0, 3)), "USER", 100000)
    assert e.value.code == 6352
    assert not (tmp_path / "x.usr").exists()
    with pytest.raises(grasphtk.HtkError) as e:
        grasphtk.write_parm(str(tmp_path / "no" / "x.usr"), np.ones((2, 3)), "USER", 100000)
    assert e.value.code == 6311
