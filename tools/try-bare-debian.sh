#!/usr/bin/env bash
# Tries the README's two commands on a bare Debian 12 (bookworm, debootstrap's minbase: no
# compiler, no CMake, no Node), the way a newcomer meets them: a fresh clone of this repository
# inside a chroot, then `./workbook figures` and `./workbook test`, each timed. Needs root.
# It takes about 30 minutes on 2 cores; it is a tool for people, not part of `./workbook test`.
#
#   tools/try-bare-debian.sh [--root DIR] [--rev REV] [--keep]
#
#   --root DIR  where the chroot goes (default: /var/tmp/wb-bookworm); it is made anew each run
#   --rev REV   what to clone (default: HEAD of this checkout; commit first: uncommitted
#               changes are not in the clone, as they are not in CI's)
#   --keep      leave the chroot in place afterwards (to look at its build folders)
# The mirror is the one this machine's apt uses. Prints a summary and exits non-zero when either
# command failed; the full output is in DIR.log.
# The whole script is one block, read before it runs: editing this file during a run (it takes
# half an hour) cannot change what the run does.
{
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
root=/var/tmp/wb-bookworm
rev=HEAD
keep=0
while [[ $# -gt 0 ]]; do
  case "$1" in
    --root) root="$2"; shift ;;
    --rev) rev="$2"; shift ;;
    --keep) keep=1 ;;
    -h|--help) sed -n '2,15p' "$0"; exit 0 ;;
    *) echo "try-bare-debian: unknown argument '$1'" >&2; exit 2 ;;
  esac
  shift
done
[[ $(id -u) -eq 0 ]] || { echo "try-bare-debian: run it as root (debootstrap and chroot need it)" >&2; exit 1; }
commit="$(git -C "$here" rev-parse --verify "$rev^{commit}")"

# The first Debian mirror of this machine's apt sources (deb822 or one-line format).
mirror="$(sed -n 's/^URIs: *\([^ ]*\/debian\)\/*$/\1/p' /etc/apt/sources.list.d/*.sources 2>/dev/null | head -n 1)"
[[ -n $mirror ]] || mirror="$(sed -n 's/^deb \(\[[^]]*\] \)\{0,1\}\([^ ]*\/debian\)\/* .*/\2/p' /etc/apt/sources.list 2>/dev/null | head -n 1)"
[[ -n $mirror ]] || { echo "try-bare-debian: no Debian mirror found in /etc/apt/sources.list*" >&2; exit 1; }
command -v debootstrap >/dev/null || { apt-get update -qq && apt-get install -y -qq debootstrap >/dev/null; }

log="$root.log"
mounted=()
cleanup() {
  for ((i = ${#mounted[@]} - 1; i >= 0; i--)); do umount -l "${mounted[i]}" 2>/dev/null || true; done
  [[ $keep -eq 1 ]] || rm -rf "$root"
}
trap cleanup EXIT
mount_into() {  # mount_into ARGS... TARGET: mounts and remembers TARGET for the clean-up
  mkdir -p "${@: -1}"
  mount "$@"
  mounted+=("${@: -1}")
}

rm -rf "$root"
: >"$log"
echo "== debootstrap bookworm (minbase) into $root"
start=$SECONDS
debootstrap --variant=minbase bookworm "$root" "$mirror" >>"$log" 2>&1 \
  || { echo "try-bare-debian: debootstrap failed (see $log)" >&2; exit 1; }
cat >"$root/etc/apt/sources.list" <<EOF
deb $mirror bookworm main
deb $mirror bookworm-updates main
deb ${mirror}-security bookworm-security main
EOF
cp /etc/resolv.conf "$root/etc/resolv.conf"
# This machine's CA bundle, for Node in the chroot: where the registries are reached through a
# proxy with a CA of its own (npm then fails with SELF_SIGNED_CERT_IN_CHAIN), the chroot must
# trust what the host trusts. A real bare Debian needs nothing of the kind.
host_ca=""
if [[ -f /etc/ssl/certs/ca-certificates.crt ]]; then
  mkdir -p "$root/etc/ssl"
  cp /etc/ssl/certs/ca-certificates.crt "$root/etc/ssl/host-ca.crt"
  host_ca=NODE_EXTRA_CA_CERTS=/etc/ssl/host-ca.crt
fi
mount_into -t proc proc "$root/proc"
mount_into --rbind /sys "$root/sys"
mount_into --rbind /dev "$root/dev"
mount_into -t tmpfs tmpfs "$root/dev/shm"   # Chromium needs a writable /dev/shm
echo "   $((SECONDS - start)) s"

echo "== fresh clone of ${commit:0:12} into $root/work/workbook"
git clone -q --no-local "$here" "$root/work/workbook"
git -C "$root/work/workbook" checkout -q "$commit"

status=0
declare -A took result
for command in figures test; do
  echo "== CI=true ./workbook $command   (output in $log)"
  start=$SECONDS
  if chroot "$root" /usr/bin/env -i HOME=/root PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
       LANG=C.UTF-8 CI=true $host_ca /bin/bash -c "cd /work/workbook && ./workbook $command" >>"$log" 2>&1; then
    result[$command]=passed
  else
    result[$command]="FAILED (exit $?)"
    status=1
  fi
  took[$command]=$((SECONDS - start))
  echo "   ${result[$command]} in ${took[$command]} s"
  [[ $status -eq 0 ]] || break
done

echo
echo "== bare Debian 12 (bookworm minbase), clone of ${commit:0:12}, $(nproc) cores"
echo "   node in the chroot: $(chroot "$root" node --version 2>/dev/null || echo none)"
for command in figures test; do
  [[ -n ${result[$command]:-} ]] && echo "   ./workbook $command: ${result[$command]} in ${took[$command]} s"
done
echo "   the last lines of the run:"
grep -E 'tests passed|tests failed|Total Test time|passed, .* failed' "$log" | tail -n 4 | sed 's/^/     /'
exit $status
}
