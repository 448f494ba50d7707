#!/usr/bin/env bash
# Cross-target determinism: builds the firmware for the Cortex-M0 (micro:bit)
# and Cortex-M4F (mps2-an386), runs it under QEMU, and compares every frame
# it writes (rendered in bands) byte for byte with the frame the host renders
# in one piece from the same fixel code (cargo run --example bench_frames).
# Each machine runs every image in IMAGES (cargo bins: fixel-firmware draws
# fill, gouraud-mesh and many-small; fixel-textured the two textured scenes,
# a separate image because all five do not fit the micro:bit's 256 KiB;
# e3d-firmware is the peer embedded-3dgfx 0.7 drawing the scenes it can, its
# frames checked for size only and its counts listed beside fixel's).
# Reports .text/.rodata/.data/.bss, RAM used and instructions per frame per
# scene (and, as many-small-gen, many-small's triangle generator alone), and
# ends with "N passed, N failed" (", N skipped" when tools are missing).
#
#   bash examples/firmware/run.sh                          # every machine
#   MACHINES=m4 bash examples/firmware/run.sh              # one
#
# Machines: m0 (micro:bit, bands of 8 rows redrawn), m4 (mps2-an386, bands
# of 16 rows from a display list) and m4full (mps2-an386 with the firmware's
# `full-frame` feature: the frame in one band, drawn once, as tgx's counts
# in issue 8 are; its frames are compared with the host's like the others).
#   IMAGES=fixel-textured bash examples/firmware/run.sh    # some images
#   FEATURES=texture-fast-paths bash examples/firmware/run.sh  # fixel's opt-in loops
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
MACHINES="${MACHINES:-m0 m4 m4full}"
QEMU_TIMEOUT="${QEMU_TIMEOUT:-600}"
export CARGO_TARGET_DIR="${FW_TARGET_DIR:-$HERE/target}"
OUT="$CARGO_TARGET_DIR/frames"
W=160; H=120
# The firmware images (cargo bins); peers' images are named after them.
IMAGES="${IMAGES:-fixel-firmware fixel-textured e3d-firmware}"
renderer_of() { case "$1" in fixel-*) echo fixel ;; *) echo "${1%%-*}" ;; esac; }
pass=0; fail=0; skip=0
ok()   { pass=$((pass+1)); echo "PASS  $*"; }
ko()   { fail=$((fail+1)); echo "FAIL  $*"; }
sk()   { skip=$((skip+1)); echo "SKIP  $*"; }
loud() { echo "run.sh: !!!!!!!! $* !!!!!!!!" >&2; }

# machine tag -> rust target, qemu machine arguments, instructions per SysTick tick
cfg() {
  case "$1" in
    m0) echo "thumbv6m-none-eabi 62.5 -machine microbit" ;;
    m4|m4full) echo "thumbv7em-none-eabihf 40 -machine mps2-an386 -cpu cortex-m4" ;;
    *)  return 1 ;;
  esac
}
# machine tag -> the firmware's own tag (in its frame file names) and the
# firmware features it adds
fw_tag() { case "$1" in m4full) echo m4 ;; *) echo "$1" ;; esac; }
fw_features() { case "$1" in m4full) echo full-frame ;; *) echo "" ;; esac; }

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
  tag=$(fw_tag "$m")
  features=$(echo "${FEATURES:-} $(fw_features "$m")" | xargs | tr ' ' ',')
  if ! cargo build -q --release --manifest-path "$HERE/Cargo.toml" --target "$target" --features "$features"; then
    ko "$m firmware build"; continue
  fi
  ok "$m firmware build"
  for image in $IMAGES; do
    elf="$CARGO_TARGET_DIR/$target/release/$image"
    renderer=$(renderer_of "$image")
    text=?; rodata=?; data=?; bss=?
    if [ -n "$SIZE" ]; then
      vt=$("$SIZE" -A "$elf" | awk '$1==".vector_table"{print $2}')
      if [ -n "$vt" ] && [ "$vt" -gt 0 ]; then ok "$m $image ELF has a vector table"; else ko "$m $image ELF has no .vector_table (-Tlink.x lost?)"; fi
      read -r text rodata data bss < <("$SIZE" -A "$elf" | awk '{s[$1]=$2} END{print s[".text"]+s[".vector_table"]+0, s[".rodata"]+0, s[".data"]+0, s[".bss"]+0}')
    fi

    run=$(mktemp -d)
    t0=$(date +%s)
    # shellcheck disable=SC2086
    log=$(cd "$run" && timeout "$QEMU_TIMEOUT" qemu-system-arm $qemu_args -nographic -monitor none -serial none \
          -semihosting-config enable=on,target=native -icount shift=0 -kernel "$elf" 2>&1)
    rc=$?
    echo "$log" | sed 's/^/      /'
    echo "      ($image on $m: $(( $(date +%s) - t0 )) s of host time)"
    case $rc in
      0)   ok "$m $image qemu exit 0" ;;
      124) ko "$m $image qemu timed out after ${QEMU_TIMEOUT}s" ;;
      134) ko "$m $image qemu lockup (rc 134: stack overflow or no vector table)" ;;
      *)   ko "$m $image qemu rc=$rc" ;;
    esac
    stack=$(sed -n 's/.*stack_bytes=\([0-9]*\).*/\1/p' <<<"$log")
    while read -r line; do
      [ -n "$line" ] || continue
      scene=$(sed -n 's/^scene=\([^ ]*\) .*/\1/p' <<<"$line")
      grep -q FAILED <<<"$line" && { ko "$m $image $scene: $line"; continue; }
      # A scene the peer cannot draw: a table row saying so, nothing to check.
      grep -q ' unsupported' <<<"$line" && { summary+=("$m $scene $renderer - - - - - unsupported"); continue; }
      if [ "$renderer" = fixel ]; then
        ref="$OUT/host/$scene.bin"; frame="$run/$scene-$tag.bin"
        if [ ! -f "$frame" ]; then ko "$m $scene: no frame written"
        elif [ ! -f "$ref" ]; then ko "$m $scene: no host frame to compare with"
        elif cmp -s "$frame" "$ref"; then ok "$m $scene frame == host frame ($(stat -c %s "$frame") bytes)"; cp "$frame" "$OUT/$scene-$m.bin"
        else ko "$m $scene frame differs from the host frame"; cp "$frame" "$OUT/$scene-$m.bin"; fi
      else
        # A peer's frames differ from fixel's by design: checked for size only.
        frame="$run/$renderer-$scene-$tag.bin"
        if [ "$(stat -c %s "$frame" 2>/dev/null)" = $((2*W*H)) ]; then ok "$m $renderer $scene frame written (not compared)"; cp "$frame" "$OUT/$renderer-$scene-$m.bin"
        else ko "$m $renderer $scene: no full frame written"; fi
      fi
      ticks=$(sed -n 's/.*systick_ticks=\([0-9]*\).*/\1/p' <<<"$line")
      frags=$(sed -n 's/.*fragments=\([0-9]*\).*/\1/p' <<<"$line")
      listed=$(sed -n 's/.*listed=\([0-9]\).*/\1/p' <<<"$line")
      bands=$(sed -n 's/.*bands=\([0-9]*\).*/\1/p' <<<"$line")
      if [ -n "$ticks" ]; then
        insns=$(awk -v t="$ticks" -v f="$factor" 'BEGIN{printf "%.0f", t*f}')
        per_px=$(awk -v i="$insns" -v n=$((W*H)) 'BEGIN{printf "%.1f", i/n}')
        per_frag=$(awk -v i="$insns" -v n="$frags" 'BEGIN{if(n>0) printf "%.1f", i/n; else print "-"}')
        how=$([ "$listed" = 1 ] && echo listed || echo redrawn)
        summary+=("$m $scene $renderer $insns $per_px $per_frag $frags $bands $how")
      fi
    done < <(grep '^scene=' <<<"$log")
    # The many-small scene's generator alone (run once per band inside
    # both renderers' measured regions): its share of that scene's count.
    while read -r line; do
      [ -n "$line" ] || continue
      ticks=$(sed -n 's/.*systick_ticks=\([0-9]*\).*/\1/p' <<<"$line")
      bands=$(sed -n 's/.*bands=\([0-9]*\).*/\1/p' <<<"$line")
      insns=$(awk -v t="$ticks" -v f="$factor" 'BEGIN{printf "%.0f", t*f}')
      summary+=("$m many-small-gen $renderer $insns - - - $bands generator-only")
    done < <(grep '^generator=' <<<"$log")
    rm -rf "$run"
    ram=$(awk -v d="$data" -v b="$bss" -v s="${stack:-0}" 'BEGIN{if(d=="?") print "?"; else print d+b+s}')
    sizes+=("$m $image $text $rodata $data $bss ${stack:-?} $ram")
  done
done

echo
echo "=== firmware footprint (bytes; flash = .text (with the vector table) + .rodata; RAM = .data + .bss + stack high-water, the band buffer and any display list live on the stack)"
printf '%-6s %-15s %8s %8s %6s %6s %8s %8s\n' mach image .text .rodata .data .bss stack RAM
for s in "${sizes[@]+"${sizes[@]}"}"; do
  # shellcheck disable=SC2086
  printf '%-6s %-15s %8s %8s %6s %6s %8s %8s\n' $s
done
echo
echo "=== instructions per ${W}x${H} frame (rendering only, -icount SysTick)"
printf '%-6s %-17s %-5s %14s %9s %10s %10s %6s %s\n' mach scene with instructions insn/px insn/frag fragments bands how
for s in "${summary[@]+"${summary[@]}"}"; do
  # shellcheck disable=SC2086
  printf '%-6s %-17s %-5s %14s %9s %10s %10s %6s %s\n' $s
done | sort -s -k1,1 -k2,2
echo
if [ $skip -gt 0 ]; then echo "$pass passed, $fail failed, $skip skipped"; else echo "$pass passed, $fail failed"; fi
[ $fail = 0 ]
