"""tools/device_site.sh: the device machine's packages as one xz archive, and the unpack
step that the script's header gives for a call's command."""
import base64
import hashlib
import os
import pathlib
import re
import subprocess
import sys
import zipfile

ROOT = pathlib.Path(__file__).resolve().parent.parent
SCRIPT = ROOT / "tools" / "device_site.sh"


def _wheel(folder: pathlib.Path, name: str, value: int) -> None:
    """A minimal pure-Python wheel: NAME/__init__.py holds VALUE = value."""
    files = {
        f"{name}/__init__.py": f"VALUE = {value}\n",
        f"{name}-1.0.dist-info/METADATA": f"Metadata-Version: 2.1\nName: {name}\nVersion: 1.0\n",
        f"{name}-1.0.dist-info/WHEEL": "Wheel-Version: 1.0\nRoot-Is-Purelib: true\n"
                                       "Tag: py3-none-any\n",
    }
    record = []
    for path, text in files.items():
        digest = base64.urlsafe_b64encode(hashlib.sha256(text.encode()).digest()).rstrip(b"=")
        record.append(f"{path},sha256={digest.decode()},{len(text.encode())}")
    record.append(f"{name}-1.0.dist-info/RECORD,,")
    files[f"{name}-1.0.dist-info/RECORD"] = "\n".join(record) + "\n"
    folder.mkdir(parents=True, exist_ok=True)
    with zipfile.ZipFile(folder / f"{name}-1.0-py3-none-any.whl", "w") as z:
        for path, text in files.items():
            z.writestr(path, text)


def _build(tmp_path, whl):
    env = dict(os.environ, WHL=str(whl), SITE=str(tmp_path / ".site"), PYTHON=sys.executable)
    return subprocess.run(["bash", str(SCRIPT)], cwd=tmp_path, env=env, capture_output=True,
                          text=True)


def _unpack_command() -> str:
    """The python3 -c step of the call prefix in the script's header."""
    header = SCRIPT.read_text()
    return re.search(r'test -d /tmp/site/flax \|\| python3 -c "([^"]+)"', header).group(1)


def test_the_archive_unpacks_with_the_documented_step_into_importable_packages(tmp_path):
    _wheel(tmp_path / "whl", "tinypkg_a", 7)
    _wheel(tmp_path / "whl", "tinypkg_b", 11)
    done = _build(tmp_path, tmp_path / "whl")
    assert done.returncode == 0, done.stderr
    archive = tmp_path / ".site" / "site.tar.xz"
    assert f"{archive}: {archive.stat().st_size} bytes, from 2 wheels" in done.stdout
    first = archive.read_bytes()
    # the header's unpack step, run where a call runs it (the repository root), into a
    # folder of the test's instead of /tmp/site
    site = tmp_path / "unpacked"
    step = _unpack_command().replace("/tmp/site", str(site))
    subprocess.run([sys.executable, "-c", step], cwd=tmp_path, check=True)
    product = "import tinypkg_a, tinypkg_b; print(tinypkg_a.VALUE * tinypkg_b.VALUE)"
    env = dict(os.environ, PYTHONPATH=str(site))
    out = subprocess.run([sys.executable, "-c", product], env=env, capture_output=True,
                         text=True, check=True)
    assert out.stdout.strip() == "77"
    assert (site / "tinypkg_a-1.0.dist-info" / "RECORD").is_file()  # as pip installs it
    # the same wheels give the same bytes
    assert _build(tmp_path, tmp_path / "whl").returncode == 0
    assert archive.read_bytes() == first


def test_without_wheels_it_names_device_prep_and_writes_nothing(tmp_path):
    (tmp_path / "whl").mkdir()
    done = _build(tmp_path, tmp_path / "whl")
    assert done.returncode == 2
    assert "no wheels in" in done.stderr and "device-prep.sh" in done.stderr
    assert not (tmp_path / ".site").exists()
