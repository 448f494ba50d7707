#!/usr/bin/env bash
# Cross-target determinism: builds the firmware for the Cortex-M0 (micro:bit)
# and Cortex-M4F (mps2-an386), runs it under QEMU, and compares every frame
# it writes (rendered in bands) byte for byte with the frame the host renders
# in one piece from the same fixel code (cargo run --example bench_frames).
# Reports .text/.data/.bss, RAM used and instructions per frame per scene,
# and ends with "N passed, N failed" (", N skipped" when tools are missing).
#
#   bash examples/firmware/run.sh              # both machines
#   MACHINES=m4 bash examples/firmware/run.sh  # one
#
# Instructions come from SysTick under `qemu -icount shift=0`, where one tick
# is 40 instructions on mps2-an386 (25 MHz) and 62.5 on the micro:bit
# (16 MHz); the firmware reads SysTick around the rendering only (not the
# semihosting writes). If the Rust targets or QEMU are missing and cannot be
# installed (install.sh), the embedded steps are SKIPPED loudly and the
# script exits 0; any mismatch or crash exits 1.
set -u
HERE=$(cd "$(dirname "$0")" && pwd)
ROOT=$(cd "$HERE/../.." && pwd)
MACHINES="${MACHINES:-m0 m4}"
QEMU_TIMEOUT="${QEMU_TIMEOUT:-600}"
export CARGO_TARGET_DIR="${FW_TARGET_DIR:-$HERE/target}"
OUT="$CARGO_TARGET_DIR/frames"
W=160; H=120
pass=0; fail=0; skip=0
ok()   { pass=$((pass+1)); echo "PASS  $*"; }
ko()   { fail=$((fail+1)); echo "FAIL  $*"; }
sk()   { skip=$((skip+1)); echo "SKIP  $*"; }
loud() { echo "run.sh: !!!!!!!! $* !!!!!!!!" >&2; }

# machine tag -> rust target, qemu machine arguments, instructions per SysTick tick
cfg() {
  case "$1" in
    m0) echo "thumbv6m-none-eabi 62.5 -machine microbit" ;;
    m4) echo "thumbv7em-none-eabihf 40 -machine mps2-an386 -cpu cortex-m4" ;;
    *)  return 1 ;;
  esac
}

# 1. host reference frames (fixel's own code, full frame in one call)
rm -rf "$OUT"; mkdir -p "$OUT/host"
if (cd "$ROOT" && env -u CARGO_TARGET_DIR cargo run -q --example bench_frames -- "$OUT/host" "$W" "$H"); then
  ok "host frames rendered: $(cd "$OUT/host" && ls | tr '\n' ' ')"
else
  ko "host frames (cargo run --example bench_frames)"
fi

# 2. tools
tools=1
if ! bash "$HERE/install.sh"; then
  loud "embedded toolchain incomplete (see above): firmware build and QEMU checks SKIPPED"
  tools=0
fi
SIZE=$(command -v llvm-size || command -v arm-none-eabi-size || true)

summary=(); sizes=()
for m in $MACHINES; do
  read -r target factor qemu_args < <(cfg "$m") || { ko "unknown machine $m"; continue; }
  if [ $tools = 0 ]; then sk "$m (no embedded toolchain)"; continue; fi
  echo "=== $m: $target, qemu $qemu_args"
  if ! cargo build -q --release --manifest-path "$HERE/Cargo.toml" --target "$target"; then
    ko "$m firmware build"; continue
  fi
  elf="$CARGO_TARGET_DIR/$target/release/fixel-firmware"
  ok "$m firmware build"
  text=?; data=?; bss=?
  if [ -n "$SIZE" ]; then
    vt=$("$SIZE" -A "$elf" | awk '$1==".vector_table"{print $2}')
    if [ -n "$vt" ] && [ "$vt" -gt 0 ]; then ok "$m ELF has a vector table"; else ko "$m ELF has no .vector_table (-Tlink.x lost?)"; fi
    read -r text data bss < <("$SIZE" "$elf" | awk 'NR==2{print $1, $2, $3}')
  fi

  run=$(mktemp -d)
  # shellcheck disable=SC2086
  log=$(cd "$run" && timeout "$QEMU_TIMEOUT" qemu-system-arm $qemu_args -nographic -monitor none -serial none \
        -semihosting-config enable=on,target=native -icount shift=0 -kernel "$elf" 2>&1)
  rc=$?
  echo "$log" | sed 's/^/      /'
  case $rc in
    0)   ok "$m qemu exit 0" ;;
    124) ko "$m qemu timed out after ${QEMU_TIMEOUT}s" ;;
    134) ko "$m qemu lockup (rc 134: stack overflow or no vector table)" ;;
    *)   ko "$m qemu rc=$rc" ;;
  esac
  stack=$(sed -n 's/.*stack_bytes=\([0-9]*\).*/\1/p' <<<"$log")
  for ref in "$OUT"/host/*.bin; do
    [ -f "$ref" ] || continue
    scene=$(basename "$ref" .bin)
    frame="$run/$scene-$m.bin"
    if [ ! -f "$frame" ]; then ko "$m $scene: no frame written"; continue; fi
    if cmp -s "$frame" "$ref"; then ok "$m $scene frame == host frame ($(stat -c %s "$frame") bytes)"
    else ko "$m $scene frame differs from the host frame"; fi
    cp "$frame" "$OUT/"
    line=$(grep "^scene=$scene " <<<"$log")
    ticks=$(sed -n 's/.*systick_ticks=\([0-9]*\).*/\1/p' <<<"$line")
    frags=$(sed -n 's/.*fragments=\([0-9]*\).*/\1/p' <<<"$line")
    listed=$(sed -n 's/.*listed=\([0-9]\).*/\1/p' <<<"$line")
    bands=$(sed -n 's/.*bands=\([0-9]*\).*/\1/p' <<<"$line")
    if [ -n "$ticks" ]; then
      insns=$(awk -v t="$ticks" -v f="$factor" 'BEGIN{printf "%.0f", t*f}')
      per_px=$(awk -v i="$insns" -v n=$((W*H)) 'BEGIN{printf "%.1f", i/n}')
      per_frag=$(awk -v i="$insns" -v n="$frags" 'BEGIN{if(n>0) printf "%.1f", i/n; else print "-"}')
      how=$([ "$listed" = 1 ] && echo listed || echo redrawn)
      summary+=("$m $scene $insns $per_px $per_frag $frags $bands $how")
    fi
  done
  rm -rf "$run"
  ram=$(awk -v d="$data" -v b="$bss" -v s="${stack:-0}" 'BEGIN{if(d=="?") print "?"; else print d+b+s}')
  sizes+=("$m $target $text $data $bss ${stack:-?} $ram")
done

echo
echo "=== firmware footprint (bytes; RAM = .data + .bss + stack high-water, the band buffer and any display list live on the stack)"
printf '%-3s %-22s %8s %6s %6s %8s %8s\n' mach target .text .data .bss stack RAM
for s in "${sizes[@]+"${sizes[@]}"}"; do
  # shellcheck disable=SC2086
  printf '%-3s %-22s %8s %6s %6s %8s %8s\n' $s
done
echo
echo "=== instructions per ${W}x${H} frame (rendering only, -icount SysTick)"
printf '%-3s %-13s %14s %9s %10s %10s %6s %s\n' mach scene instructions insn/px insn/frag fragments bands how
for s in "${summary[@]+"${summary[@]}"}"; do
  # shellcheck disable=SC2086
  printf '%-3s %-13s %14s %9s %10s %10s %6s %s\n' $s
done
echo
if [ $skip -gt 0 ]; then echo "$pass passed, $fail failed, $skip skipped"; else echo "$pass passed, $fail failed"; fi
[ $fail = 0 ]
