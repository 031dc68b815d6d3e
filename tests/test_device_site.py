"""tools/device_site.sh: the device machine's packages as one xz archive, and the command
prefix it prints for a call."""
import base64
import hashlib
import os
import pathlib
import subprocess
import sys
import zipfile

ROOT = pathlib.Path(__file__).resolve().parent.parent
SCRIPT = ROOT / "tools" / "device_site.sh"


def _wheel(folder: pathlib.Path, name: str, value: int) -> None:
    """A minimal pure-Python wheel: NAME/__init__.py holds VALUE = value."""
    info = f"{name}-1.0.dist-info"
    files = {
        f"{name}/__init__.py": f"VALUE = {value}\n",
        f"{info}/METADATA": f"Metadata-Version: 2.1\nName: {name}\nVersion: 1.0\n",
        f"{info}/WHEEL": "Wheel-Version: 1.0\nRoot-Is-Purelib: true\nTag: py3-none-any\n",
    }
    record = []
    for path, text in files.items():
        digest = base64.urlsafe_b64encode(hashlib.sha256(text.encode()).digest()).rstrip(b"=")
        record.append(f"{path},sha256={digest.decode()},{len(text.encode())}")
    files[f"{info}/RECORD"] = "\n".join(record + [f"{info}/RECORD,,"]) + "\n"
    folder.mkdir(parents=True, exist_ok=True)
    with zipfile.ZipFile(folder / f"{name}-1.0-py3-none-any.whl", "w") as z:
        for path, text in files.items():
            z.writestr(path, text)


def _build(tmp_path, **env):
    env = dict(os.environ, WHL=str(tmp_path / "whl"), SITE=str(tmp_path / ".site"),
               PYTHON=sys.executable, **env)
    return subprocess.run(["bash", str(SCRIPT)], env=env, capture_output=True, text=True)


def _run_prefix(prefix: str, site: pathlib.Path, command: str):
    """The printed prefix, then COMMAND, in bash as a call runs them, with a folder of the
    test's instead of /tmp/site and this interpreter first in PATH as python3."""
    bin_dir = site.parent / "bin"
    bin_dir.mkdir(exist_ok=True)
    if not (bin_dir / "python3").exists():
        (bin_dir / "python3").symlink_to(sys.executable)
    env = dict(os.environ, PATH=f"{bin_dir}:{os.environ['PATH']}")
    env.pop("PYTHONPATH", None)
    line = prefix.replace("/tmp/site", str(site)) + " " + command
    return subprocess.run(["bash", "-c", line], env=env, capture_output=True, text=True)


def test_the_printed_prefix_unpacks_the_archive_into_importable_packages(tmp_path):
    _wheel(tmp_path / "whl", "tinypkg_a", 7)
    _wheel(tmp_path / "whl", "tinypkg_b", 11)
    _wheel(tmp_path / "whl", "tinypkg_skipped", 0)
    _wheel(tmp_path / "whl", "flax", 0)  # the folder that the prefix's guard tests
    done = _build(tmp_path, SKIP="tinypkg-skipped other")  # either spelling of a name
    assert done.returncode == 0, done.stderr
    archive = tmp_path / ".site" / "site.tar.xz"
    assert f"{archive}: {archive.stat().st_size} bytes, from 3 wheels" in done.stdout
    assert "leaving out tinypkg_skipped-1.0-py3-none-any.whl" in done.stdout
    first = archive.read_bytes()
    # the printed prefix's unpack step, into a folder of the test's instead of /tmp/site
    prefix = done.stdout.strip().splitlines()[-1]
    assert prefix.startswith("test -d /tmp/site/flax || python3 -c ")
    assert prefix.endswith("export PYTHONPATH=/tmp/site:$PWD PYTHONUNBUFFERED=1 || exit;")
    site = tmp_path / "unpacked"
    product = "import tinypkg_a, tinypkg_b; print(tinypkg_a.VALUE * tinypkg_b.VALUE)"
    out = _run_prefix(prefix, site, f"python3 -c '{product}'")
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "77"
    assert not (site / "tinypkg_skipped").exists()
    # a later call skips the unpack (the archive is not read again); where nothing is
    # unpacked yet, a corrupt archive stops the command before it runs
    archive.write_bytes(b"not an archive")
    assert _run_prefix(prefix, site, "echo ran").stdout.strip() == "ran"
    failed = _run_prefix(prefix, tmp_path / "unpacked-2", "echo ran")
    assert failed.returncode != 0 and "ran" not in failed.stdout
    archive.write_bytes(first)
    # installed by pip (which writes INSTALLER), not merely unzipped
    assert (site / "tinypkg_a-1.0.dist-info" / "INSTALLER").read_text().strip() == "pip"
    # the same wheels give the same bytes
    assert _build(tmp_path, SKIP="tinypkg_skipped").returncode == 0
    assert archive.read_bytes() == first


def test_a_failed_build_keeps_the_archive_it_would_have_replaced(tmp_path):
    _wheel(tmp_path / "whl", "tinypkg_a", 7)
    assert _build(tmp_path).returncode == 0
    archive = tmp_path / ".site" / "site.tar.xz"
    before = archive.read_bytes()
    _wheel(tmp_path / "whl", "tinypkg_b", 11)
    # an xz that writes junk and exits 0: only the unpack check can stop this build
    fake = tmp_path / "fakebin"
    fake.mkdir()
    (fake / "xz").write_text("#!/bin/sh\ncat > /dev/null\necho junk\n")
    (fake / "xz").chmod(0o755)
    done = _build(tmp_path, PATH=f"{fake}:{os.environ['PATH']}")
    assert done.returncode != 0
    assert archive.read_bytes() == before
    assert sorted(p.name for p in archive.parent.iterdir()) == ["site.tar.xz"]
    # a wheel pip cannot read fails too, and also keeps it
    (tmp_path / "whl" / "broken-1.0-py3-none-any.whl").write_bytes(b"not a zip file")
    assert _build(tmp_path).returncode != 0
    assert archive.read_bytes() == before


def test_without_wheels_it_names_device_prep_and_writes_nothing(tmp_path):
    (tmp_path / "whl").mkdir()
    _wheel(tmp_path / "whl", "treescope", 1)  # left out by the default SKIP
    done = _build(tmp_path)
    assert done.returncode == 2
    assert "no wheels in" in done.stderr and "device-prep.sh" in done.stderr
    assert not (tmp_path / ".site").exists()
