# Packs the device machine's Python packages into one xz archive, .site/site.tar.xz, for
# when the tracked files and .whl/ together are over the 64 MiB that a device call carries.
# It installs every wheel in .whl/ (from ../shared/tools/device-prep.sh) for CPython 3.12,
# as the device machine's own `pip install --target /tmp/site .whl/*.whl` would, into a
# folder here, and archives that folder: the wheels' 54 MB became 33.5 MB (session 36). A
# call then carries [".site", ".assets"] and starts with
#   test -d /tmp/site/flax || python3 -c "import tarfile; tarfile.open('.site/site.tar.xz').extractall('/tmp/site', filter='fully_trusted')" && export PYTHONPATH=/tmp/site:$PWD || exit;
# (the unpack takes a few seconds). The archive is rebuilt from scratch every time, and
# only an archive that unpacks to the installed folder replaces the old one.
# usage: [WHL=.whl] [SITE=.site] [PYTHON=.venv/bin/python] bash tools/device_site.sh
set -eu
whl=${WHL:-.whl} site=${SITE:-.site}
py=${PYTHON:-python3}
[ -n "${PYTHON:-}" ] || [ ! -x .venv/bin/python ] || py=.venv/bin/python
ls "$whl"/*.whl >/dev/null 2>&1 || {
  echo "device_site: no wheels in $whl/: run bash ../shared/tools/device-prep.sh first" >&2
  exit 2; }
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
"$py" -m pip install -q --no-index --no-deps --no-compile --disable-pip-version-check \
  --target "$tmp/site" --python-version 3.12 --implementation cp --only-binary=:all: \
  --platform manylinux_2_28_x86_64 --platform manylinux_2_27_x86_64 \
  --platform manylinux_2_17_x86_64 --platform manylinux2014_x86_64 \
  --platform manylinux1_x86_64 "$whl"/*.whl
# the same bytes for the same wheels: sorted names, fixed owners and times
tar -C "$tmp/site" --sort=name --owner=0 --group=0 --numeric-owner \
  --mtime=2026-01-01T00:00:00Z -cf - . | xz -6 -T2 > "$tmp/site.tar.xz"
mkdir "$tmp/check"
"$py" -c "import sys, tarfile
tarfile.open(sys.argv[1]).extractall(sys.argv[2], filter='fully_trusted')" \
  "$tmp/site.tar.xz" "$tmp/check"
diff -r "$tmp/site" "$tmp/check" >/dev/null || {
  echo "device_site: the archive does not unpack to the installed packages" >&2; exit 1; }
mkdir -p "$site" && mv "$tmp/site.tar.xz" "$site/site.tar.xz"
n=$(ls "$whl"/*.whl | wc -l)
echo "$site/site.tar.xz: $(stat -c %s "$site/site.tar.xz") bytes, from $n wheels"
