# cmake --install puts the module where Debian's layout has it
# (PREFIX/lib/python3/dist-packages), and it works from there.
import os
import subprocess
import sys

import pytest

from conftest import HTK


def test_installed_module_loads_models(tmp_path):
    build = os.environ.get("GHTK_BUILD_DIR")
    if not build:
        pytest.skip("GHTK_BUILD_DIR (set by CTest) names the build to install")
    prefix = tmp_path / "prefix"
    subprocess.run(["cmake", "--install", build, "--prefix", str(prefix)], check=True,
                   capture_output=True)
    site = prefix / "lib" / "python3" / "dist-packages"
    code = ("import grasphtk, sys; hs = grasphtk.load_mmf(sys.argv[1], sys.argv[2]); "
            "print(grasphtk.__file__.startswith(sys.argv[3]), len(hs.names))")
    r = subprocess.run([sys.executable, "-c", code, str(HTK / "hmm10" / "hmmdefs"),
                        str(HTK / "models.lst"), str(site)],
                       env=dict(os.environ, PYTHONPATH=str(site)), cwd=tmp_path,
                       capture_output=True, text=True, check=True)
    assert r.stdout == "True 17\n"
