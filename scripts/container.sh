#!/usr/bin/env bash
# Builds the testbed's container image (Containerfile: Debian 12 with the
# testbed installed from its package, build/package/testbed_*.deb, made by
# scripts/package.sh when it is not there) as localhost/testbed:<version>.
#
#   scripts/container.sh [--check] [--base IMAGE] [--deb FILE]
#
# FILE: the package to install (default: scripts/package.sh builds it).
# The base: IMAGE where a registry is reachable (e.g.
# docker.io/library/debian:bookworm-slim), else a Debian 12 minbase made
# here with debootstrap from Debian's mirror and `podman import`ed as
# localhost/testbed-base:bookworm (made once, then reused). --check then
# runs the UR5e's smoke tour and calibration inside, from an empty folder
# of the host bound to /work, and checks that both reports passed and that
# the files belong to the caller. Exit 77: podman cannot run a container on
# this machine (so a test can skip); 2: bad usage; 1: anything else.
set -euo pipefail
cd "$(dirname "$0")/.."
check=0
base=""
deb=""
while [ $# -gt 0 ]; do
  case "$1" in
    --check) check=1 ;;
    --base) base=${2:?--base needs an image}; shift ;;
    --deb) deb=$(realpath "${2:?--deb needs a file}"); shift ;;
    *) echo "usage: $0 [--check] [--base IMAGE] [--deb FILE]" >&2; exit 2 ;;
  esac
  shift
done
command -v podman >/dev/null || { echo "SKIP: podman is not installed (scripts/install_deps.sh container)"; exit 77; }
mirror=${DEBIAN_MIRROR:-http://deb.debian.org/debian}

# --- the base image
if [ -z "$base" ]; then
  base=localhost/testbed-base:bookworm
  if ! podman image exists "$base"; then
    command -v debootstrap >/dev/null || { echo "debootstrap is not installed (scripts/install_deps.sh container)" >&2; exit 1; }
    rootfs=$(mktemp -d /tmp/testbed_rootfs.XXXXXX)
    trap 'rm -rf "$rootfs"' EXIT
    echo "container: debootstrap bookworm (minbase) from $mirror"
    debootstrap --variant=minbase bookworm "$rootfs" "$mirror" >"$rootfs.log" 2>&1 ||
      { tail -n 20 "$rootfs.log" >&2; exit 1; }
    # The suites a Debian 12 image has: updates and security beside the release.
    cat >"$rootfs/etc/apt/sources.list" <<SOURCES
deb $mirror bookworm main
deb $mirror bookworm-updates main
deb ${DEBIAN_SECURITY_MIRROR:-http://deb.debian.org/debian-security} bookworm-security main
SOURCES
    rm -rf "$rootfs/var/cache/apt/archives/"*.deb "$rootfs/var/lib/apt/lists/"*
    tar -C "$rootfs" -c . | podman import - "$base" >"$rootfs.log" 2>&1 ||
      { tail -n 20 "$rootfs.log" >&2; exit 1; }
    rm -rf "$rootfs" "$rootfs.log"
    trap - EXIT
  fi
fi

# --- how this machine runs containers: as it is, or (in a VM that forbids
# raising resource limits, or with hybrid cgroups that crun refuses) with
# lowered limits and runc. podman_global go before `run`/`build`, podman_local after.
limits=(--ulimit nofile=4096:4096 --ulimit nproc=16384:16384)
ok=0
for way in plain limits runc; do
  podman_global=() podman_local=()
  case $way in
    limits) podman_local=("${limits[@]}") ;;
    runc) podman_global=(--runtime runc) podman_local=("${limits[@]}") ;;
  esac
  if podman "${podman_global[@]}" run --rm "${podman_local[@]}" "$base" true >/dev/null 2>&1; then
    ok=1
    break
  fi
done
if [ "$ok" = 0 ]; then
  echo "SKIP: podman cannot run a container on this machine:"
  podman run --rm "$base" true 2>&1 | tail -n 1
  exit 77
fi
echo "container: podman ${podman_global[*]} run ${podman_local[*]}"

# --- the image
[ -n "$deb" ] || { scripts/package.sh >/dev/null 2>&1; deb=$(ls build/package/testbed_*_amd64.deb); }
version=$(dpkg-deb -f "$deb" Version)
image=localhost/testbed:$version
start=$SECONDS
context=$(mktemp -d /tmp/testbed_context.XXXXXX)
cp "$deb" "$context/"
podman "${podman_global[@]}" build "${podman_local[@]}" --build-arg "BASE=$base" -f Containerfile \
  -t "$image" "$context" >"$context.log" 2>&1 || { tail -n 30 "$context.log" >&2; exit 1; }
rm -rf "$context" "$context.log"
echo "container: built $image from $(basename "$deb") in $((SECONDS - start)) s ($(podman image inspect -f '{{.Size}}' "$image" | awk '{printf "%.0f MB", $1 / 1e6}'))"
[ "$check" = 1 ] || exit 0

# --- the check: two bundled scenarios inside, outputs on the host
work=$(mktemp -d /tmp/testbed_container.XXXXXX)
trap 'rm -rf "$work"' EXIT
podman "${podman_global[@]}" run --rm "${podman_local[@]}" "$image" --version | grep -qF "data: /usr/share/testbed/models (installed)"
for scenario in smoke_ur5e ur5e_calibration; do
  podman "${podman_global[@]}" run --rm "${podman_local[@]}" --user "$(id -u):$(id -g)" -v "$work:/work" "$image" \
    run "/usr/share/testbed/scenarios/$scenario.yaml" --no-render --out "$scenario" >/dev/null
  grep -q '"passed": true' "$work/$scenario/report.json"
  [ "$(stat -c %u "$work/$scenario/report.json")" = "$(id -u)" ]
  echo "container: $scenario passed inside $image"
done
