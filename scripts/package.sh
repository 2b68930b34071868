#!/usr/bin/env bash
# Builds the Debian package (build/package/testbed_<version>_amd64.deb, CPack;
# Depends: from dpkg-shlibdeps). With --check it then installs it with
# apt-get, runs the installed /usr/bin/testbed from an empty folder on its
# own /usr/share/testbed data (the UR5e's smoke tour and calibration) and a
# study on a real single-node Slurm with the installed scripts
# (tests/slurm/), and removes it again, leaving nothing under /usr/share/testbed. CI runs the
# check (.ci/run).
set -euo pipefail
cd "$(dirname "$0")/.."
check=0
[ "${1:-}" = "--check" ] && check=1
scripts/build.sh >/dev/null
rm -rf build/package
(cd build && cpack --config CPackConfig.cmake >/dev/null)
deb=$(ls build/package/testbed_*_amd64.deb)
echo "package: $deb"
dpkg-deb -f "$deb" Depends
[ "$check" = 1 ] || exit 0

sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get install -y -qq "$PWD/$deb" >/dev/null
work=$(mktemp -d)
cleanup() {
  $sudo apt-get remove -y -qq testbed >/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
cd "$work"
/usr/bin/testbed --version | grep -qF "data: /usr/share/testbed/models (installed)"
for scenario in smoke_ur5e ur5e_calibration; do
  /usr/bin/testbed run "/usr/share/testbed/scenarios/$scenario.yaml" --no-render --out "$scenario" >/dev/null
  grep -q '"passed": true' "$scenario/report.json"
  echo "installed package: $scenario passed"
done
"$OLDPWD/tests/slurm/slurm_study_test.sh" --prefix /usr | grep -E "^(slurm|same bytes)"
cd /
cleanup
trap - EXIT
if [ -e /usr/share/testbed ] || [ -e /usr/bin/testbed ]; then
  echo "package check: the removal left files behind" >&2
  exit 1
fi
echo "package check: installed, ran, removed"
