# Packs the device machine's Python packages into one xz archive, .site/site.tar.xz, which a
# call carries instead of .whl/ when the files that travel would be over its 64 MiB. It
# installs the wheels in .whl/ (from ../shared/tools/device-prep.sh) for CPython 3.12, as
# the device machine's own `pip install --target /tmp/site .whl/*.whl` would, into a
# temporary folder, and archives that folder. It leaves out the wheels named in SKIP, which
# nothing the device runs imports: treescope (flax.nnx only), gast (tfp's auto_batching
# only) and aiofiles (orbax's tests only). A call then carries [".site", ".assets"] and
# starts with the prefix this script prints (a one-line unpack; a few seconds). The same
# wheels and checkout give the same bytes; the old archive is replaced only by one that
# unpacks to the installed folder.
# usage: [WHL=.whl] [SITE=.site] [SKIP="treescope gast aiofiles"] [PYTHON=...] \
#          bash tools/device_site.sh   (relative WHL and SITE: from the repository root)
set -euo pipefail
cd "$(dirname "$0")/.."
whl=${WHL:-.whl} site=${SITE:-.site} skip=${SKIP-treescope gast aiofiles}
skip=${skip//-/_}  # as wheel files spell the names
if [ -n "${PYTHON:-}" ]; then py=$PYTHON; elif [ -x .venv/bin/python ]; then py=.venv/bin/python
else py=python3; fi
wheels=()
for w in "$whl"/*.whl; do
  [ -e "$w" ] || continue
  name=$(basename "$w"); name=${name%%-*}
  case " $skip " in *" $name "*) echo "leaving out $(basename "$w")" ;; *) wheels+=("$w") ;; esac
done
[ ${#wheels[@]} -gt 0 ] || {
  echo "device_site: no wheels in $whl/: run bash ../shared/tools/device-prep.sh first" >&2
  exit 2; }
tmp=$(mktemp -d); trap 'rm -rf "$tmp" "$site/.site.tar.xz.new"' EXIT
"$py" -m pip install -q --no-index --no-deps --no-compile --disable-pip-version-check \
  --target "$tmp/site" --python-version 3.12 --implementation cp --only-binary=:all: \
  --platform manylinux_2_28_x86_64 --platform manylinux_2_27_x86_64 \
  --platform manylinux_2_17_x86_64 --platform manylinux2014_x86_64 \
  --platform manylinux1_x86_64 "${wheels[@]}"
# sorted names, fixed owners and times
tar -C "$tmp/site" --sort=name --owner=0 --group=0 --numeric-owner \
  --mtime=2026-01-01T00:00:00Z -cf - . | xz -6 -T2 > "$tmp/site.tar.xz"
# the unpack statement of the printed prefix, also the one that checks the archive here
unpack() { echo "import tarfile; tarfile.open('$1').extractall('$2', filter='fully_trusted')"; }
"$py" -c "$(unpack "$tmp/site.tar.xz" "$tmp/check")"
diff -r "$tmp/site" "$tmp/check" >/dev/null || {
  echo "device_site: the archive does not unpack to the installed packages" >&2; exit 1; }
mkdir -p "$site"
cp "$tmp/site.tar.xz" "$site/.site.tar.xz.new" && mv "$site/.site.tar.xz.new" "$site/site.tar.xz"
echo "$site/site.tar.xz: $(stat -c %s "$site/site.tar.xz") bytes, from ${#wheels[@]} wheels"
echo "carry [\"$site\", \".assets\"]; command prefix on the GPU machine:"
echo "test -d /tmp/site/flax || python3 -c \"$(unpack "$site/site.tar.xz" /tmp/site)\" &&" \
  "export PYTHONPATH=/tmp/site:\$PWD PYTHONUNBUFFERED=1 || exit;"
