#!/usr/bin/env bash
# `make test-matrix`: `make test` and `make demo` inside Debian 13 (QGIS 3.40) and Debian sid (QGIS 3.44)
# chroots, as root: the README's two commands where most QGIS users are.
#
# Each chroot is built once with debootstrap from Debian's package registry and kept under
# $UAVCOVERAGE_CHROOTS (default /var/cache/uavcoverage: outside the clone, so CI's fresh clone reuses
# it; rebuilt when missing or broken). The working tree is copied in (its .venv and .build left out;
# the chroot's own .venv is kept between runs), the machine's resolver, pip settings and CA bundle
# are carried in so pip and apt reach the registries, /proc and /dev are bind-mounted and always
# unmounted on exit. Usage: scripts/test_matrix.sh [suite ...]   (default: trixie sid)
set -euo pipefail
cd "$(dirname "$0")/.."
REPO=$PWD
ROOT=${UAVCOVERAGE_CHROOTS:-/var/cache/uavcoverage}
SUITES=("${@:-trixie}")
[ $# -gt 0 ] || SUITES=(trixie sid)
PACKAGES=qgis,python3-qgis,qgis-providers,python3-venv,python3-pip,make,git,ca-certificates
MIRROR=${DEBIAN_MIRROR:-http://deb.debian.org/debian}
[ "$(id -u)" -eq 0 ] || { echo "test-matrix builds and enters chroots: run it as root." >&2; exit 1; }
command -v debootstrap >/dev/null || DEBIAN_FRONTEND=noninteractive apt-get install -y -qq debootstrap >/dev/null

mounted=()
unmount_all() {
    for ((i = ${#mounted[@]} - 1; i >= 0; i--)); do umount -l "${mounted[i]}" 2>/dev/null || true; done
    mounted=()
}
trap unmount_all EXIT

build_chroot() {  # suite dir
    if [ -x "$2/usr/bin/qgis_process.bin" ] && chroot "$2" /usr/bin/python3 -c "import qgis.core" 2>/dev/null; then
        return
    fi
    echo "== building the $1 chroot in $2 (debootstrap, a few minutes)"
    rm -rf "$2"
    mkdir -p "$(dirname "$2")"
    debootstrap --variant=minbase --include="$PACKAGES" "$1" "$2" "$MIRROR" > "$2.log" 2>&1 \
        || { tail -20 "$2.log" >&2; rm -rf "$2"; return 1; }
}

carry_settings_in() {  # dir
    cp -L /etc/resolv.conf "$1/etc/resolv.conf" 2>/dev/null || true
    [ -f /etc/pip.conf ] && cp /etc/pip.conf "$1/etc/pip.conf"
    if [ -d /etc/xdg/pip ]; then mkdir -p "$1/etc/xdg"; rm -rf "$1/etc/xdg/pip"; cp -r /etc/xdg/pip "$1/etc/xdg/pip"; fi
    [ -f /etc/ssl/certs/ca-certificates.crt ] && cp /etc/ssl/certs/ca-certificates.crt "$1/etc/ssl/certs/"
    # The registry may serve a suite whose Release file is past its Valid-Until date (sid's, seen here):
    # apt would then refuse every update inside the chroot, which is a test bed, not a machine to keep safe.
    echo 'Acquire::Check-Valid-Until "false";' > "$1/etc/apt/apt.conf.d/99uavcoverage-valid-until"
    for point in proc dev; do
        mount --bind "/$point" "$1/$point"
        mounted+=("$1/$point")
    done
}

copy_tree_in() {  # dir
    local target="$1/root/uavcoverage"
    mkdir -p "$target"
    find "$target" -mindepth 1 -maxdepth 1 ! -name .venv -exec rm -rf {} +
    tar -C "$REPO" --exclude=./.venv --exclude=./.build --exclude=./dist --exclude=./demo-output -cf - . \
        | tar -C "$target" -xf -
}

status=0
for suite in "${SUITES[@]}"; do
    dir="$ROOT/$suite"
    build_chroot "$suite" "$dir"
    carry_settings_in "$dir"
    copy_tree_in "$dir"
    qgis_version=$(chroot "$dir" dpkg-query -W -f='${Version}' qgis)
    echo "== make test and make demo on Debian $suite (QGIS $qgis_version)"
    # shellcheck disable=SC2046  # the PIP_* variables, one word each
    if chroot "$dir" /usr/bin/env -i HOME=/root PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
            LANG=C.UTF-8 $(env | grep -E '^PIP_[A-Z_]+=' || true) \
            bash -c 'cd /root/uavcoverage && make test && make demo'; then
        echo "== Debian $suite (QGIS $qgis_version): passed"
    else
        echo "== Debian $suite (QGIS $qgis_version): FAILED" >&2
        status=1
    fi
    unmount_all
done
exit "$status"
