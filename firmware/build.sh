#!/usr/bin/env bash
# Builds the bare-metal firmware image for thumbv7em-none-eabihf (Cortex-M4F) that links the
# no_std controller, and prints its footprint. Where the target cannot be installed, says so
# LOUDLY and instead builds the controller with `--no-default-features` (no_std) on the host.
#
# Usage: firmware/build.sh   (from anywhere; CI calls it)
#        FIRMWARE_FORCE_HOST_FALLBACK=1 firmware/build.sh   (exercise the fallback path)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/.." && pwd)"
target=thumbv7em-none-eabihf

have_target() {
    rustup target list --installed 2>/dev/null | grep -qx "$target"
}

if [[ "${FIRMWARE_FORCE_HOST_FALLBACK:-}" != 1 ]] && ! have_target; then
    echo "firmware: installing the $target target (rustup target add $target)"
    rustup target add "$target" >/dev/null 2>&1 || true
fi

if [[ "${FIRMWARE_FORCE_HOST_FALLBACK:-}" == 1 ]] || ! have_target; then
    cat >&2 <<MSG
################################################################################
#  WARNING: the Rust target $target is NOT installed and could not be added
#  (or FIRMWARE_FORCE_HOST_FALLBACK=1 was set).
#  The firmware image was NOT built and no footprint is measured.
#  Falling back to proving that the controller compiles without std on the host:
#      cargo build -p semiactive-controller --no-default-features
################################################################################
MSG
    (cd "$root" && cargo build -p semiactive-controller --no-default-features)
    echo "firmware: host no_std build of semiactive-controller OK (target $target unavailable)" >&2
    exit 0
fi

# The controller crate on its own for the target, as the issue states it, then the image that links it
(cd "$root" && cargo build -p semiactive-controller --no-default-features --target "$target")
echo "firmware: cargo build -p semiactive-controller --no-default-features --target $target OK"
(cd "$here" && cargo build --release)
elf="$here/target/$target/release/semiactive-firmware"

size_tool=""
for tool in llvm-size rust-size size; do
    if command -v "$tool" >/dev/null 2>&1 && "$tool" -A "$elf" >/dev/null 2>&1; then
        size_tool="$tool"
        break
    fi
done

echo "firmware: built $elf"
if [[ -n "$size_tool" ]]; then
    "$size_tool" -A "$elf"
    # flash = .vector_table + .text + .rodata + .data (its load image); RAM = .data + .bss
    "$size_tool" -A "$elf" | awk '
        $1 == ".vector_table" || $1 == ".text" || $1 == ".rodata" { flash += $2 }
        $1 == ".data" { flash += $2; ram += $2 }
        $1 == ".bss" { ram += $2 }
        $1 == ".text" { text = $2 } $1 == ".rodata" { rodata = $2 }
        END {
            printf "firmware footprint: flash %d bytes (.text %d, .rodata %d), static RAM %d bytes (.data + .bss)\n", flash, text, rodata, ram
        }'
else
    echo "firmware: no size tool (llvm-size, size) can read the ELF; footprint not printed" >&2
fi

# The controller's configuration and state live on the stack of the reset handler: its frame
if command -v llvm-objdump >/dev/null 2>&1; then
    frame=$({ llvm-objdump -d --no-show-raw-insn "$elf" || true; } | awk '/<Reset>:/ { f = 1 } f && /sub(\.w)?[ \t]+sp, (sp, )?#/ { gsub("#", "", $NF); total += $NF; n++ } n >= 2 { print total; exit }')
    echo "firmware: reset handler stack frame ${frame:-?} bytes (Settings + Config + four corner States + locals)"
fi
# and the types' sizes:
(cd "$root" && cargo test -q -p semiactive-controller --test footprint -- --nocapture 2>/dev/null | grep '^size_of') || true
