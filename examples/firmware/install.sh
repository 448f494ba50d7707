#!/usr/bin/env bash
# Installs what the firmware checks need, only what is missing (idempotent):
# the Rust targets thumbv6m-none-eabi and thumbv7em-none-eabihf, and
# qemu-system-arm (Debian package, machines microbit and mps2-an386).
#
#   bash examples/firmware/install.sh           install what is missing
#   bash examples/firmware/install.sh --check   report only
#
# Exit status: 0 ready; 2 something is missing and could not be installed
# (a loud banner says what; callers skip the embedded steps, they do not fail).
set -u
TARGETS="thumbv6m-none-eabi thumbv7em-none-eabihf"
MACHINES="microbit mps2-an386"
check_only=0; [ "${1:-}" = --check ] && check_only=1
missing=()
say()  { echo "install.sh: $*"; }
loud() { echo "install.sh: !!!!!!!! $* !!!!!!!!" >&2; missing+=("$*"); }

# Targets belong to the toolchain in force at the repository root.
cd "$(dirname "$0")/../.." || exit 2

if ! command -v rustup >/dev/null 2>&1; then
  loud "rustup not found: cannot add $TARGETS"
else
  have=$(rustup target list --installed 2>/dev/null)
  need=""; for t in $TARGETS; do grep -qx "$t" <<<"$have" || need="$need $t"; done
  if [ -z "$need" ]; then say "rust targets present:$(printf ' %s' $TARGETS)"
  elif [ $check_only = 1 ]; then loud "rust targets missing:$need"
  else
    say "rustup target add$need"
    # shellcheck disable=SC2086
    rustup target add $need || loud "rustup target add$need FAILED"
  fi
fi

qemu_ok() {
  command -v qemu-system-arm >/dev/null 2>&1 || return 1
  local list; list=$(qemu-system-arm -machine help 2>/dev/null) || return 1
  for m in $MACHINES; do grep -q "^$m " <<<"$list" || return 1; done
}
if qemu_ok; then say "qemu present: $(qemu-system-arm --version | head -1)"
elif [ $check_only = 1 ]; then loud "qemu-system-arm missing"
elif ! command -v apt-get >/dev/null 2>&1; then loud "no apt-get: install qemu-system-arm by hand"
else
  had_img=0; command -v qemu-img >/dev/null 2>&1 && had_img=1
  export DEBIAN_FRONTEND=noninteractive
  say "apt-get install -y --no-install-recommends qemu-system-arm"
  apt-get install -y --no-install-recommends qemu-system-arm >/dev/null ||
    { apt-get update >/dev/null; apt-get install -y --no-install-recommends qemu-system-arm >/dev/null; } ||
    loud "apt-get install qemu-system-arm FAILED"
  # On some images a newer qemu-utils conflicts with Debian 12's QEMU 7.2 and
  # apt removes it; put the matching one back.
  if [ $had_img = 1 ] && ! command -v qemu-img >/dev/null 2>&1; then
    say "qemu-utils was removed by that install; reinstalling the matching version"
    apt-get install -y --no-install-recommends qemu-utils >/dev/null || say "WARNING: could not reinstall qemu-utils (not needed here)"
  fi
  qemu_ok || loud "qemu-system-arm unusable after install"
fi

if [ ${#missing[@]} -gt 0 ]; then
  echo "install.sh: ======== EMBEDDED TOOLCHAIN INCOMPLETE: firmware checks will be SKIPPED ========" >&2
  for m in "${missing[@]}"; do echo "install.sh:   - $m" >&2; done
  exit 2
fi
say "ready"
