"""`cmake --install` puts the module where Debian's python3 finds it."""
import os
import pathlib
import subprocess
import sys

BUILD = pathlib.Path(os.environ["FSG_BUILD_DIR"])
REL = os.environ["FSG_PYTHON_INSTALL_DIR"]
CHILD_TIMEOUT_SECONDS = 300  # every child process is bounded


def test_install_dir_is_on_the_interpreters_path():
    # The default prefix /usr/local + the install dir is a site directory of this python.
    assert os.path.join("/usr/local", REL) in sys.path
    cache = (BUILD / "CMakeCache.txt").read_text()
    assert "CMAKE_INSTALL_PREFIX:PATH=/usr/local" in cache


def test_install_and_import(tmp_path):
    subprocess.run(["cmake", "--install", str(BUILD), "--prefix", str(tmp_path), "--component", "python"],
                   check=True, capture_output=True, timeout=CHILD_TIMEOUT_SECONDS)
    site = tmp_path / REL
    modules = list(site.glob("fsg*.so"))
    assert len(modules) == 1 and (site / "fsg.pyi").is_file()
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PYTHONPATH"] = str(site)
    p = subprocess.run(["/usr/bin/python3", "-c", "import fsg; print(fsg.__file__); print(fsg.__version__)"],
                       capture_output=True, text=True, env=env, check=True,
                       timeout=CHILD_TIMEOUT_SECONDS)
    assert p.stdout.splitlines()[0] == str(modules[0])
