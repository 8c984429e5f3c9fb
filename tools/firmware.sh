#!/usr/bin/env bash
# The controller core on its target (docs/firmware.md): builds ports/stm32f405 with the Cortex-M4F
# cross toolchain (cmake/toolchain-cortex-m4f.cmake) into build-fw/, prints the sizes of the
# firmware and of the core's objects, checks that the core links no heap, C++ runtime or
# exception support and keeps no globals, and flies the smoke firmware under qemu-system-arm
# (netduinoplus2: an STM32F405), which must print "smoke: ok" and exit 0, then flies the same
# flight on the host (g++), whose outputs must be the target's bit for bit. Installs what it needs
# (as root, or through sudo). Exits non-zero on any failure.
#   tools/firmware.sh
set -euo pipefail
cd "$(dirname "$0")/.."

# only the C++ headers: no libstdc++ is linked, so its builds (1.5 GB, merely recommended) stay out
PACKAGES=(cmake make g++ gcc-arm-none-eabi binutils-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-dev
          qemu-system-arm)
tools/install-packages.sh --no-install-recommends "${PACKAGES[@]}"

build=build-fw
cmake -S ports/stm32f405 -B "$build" -DCMAKE_TOOLCHAIN_FILE="$PWD/cmake/toolchain-cortex-m4f.cmake" >/dev/null
# the core first: its checks report what it calls before a link could fail on it
cmake --build "$build" -j "$(nproc)" --target triflock_core
core=$build/libtriflock_core.a
elf=$build/smoke.elf

fail=0
# no heap, no C++ runtime, no exceptions: nothing the core's objects call, nothing in the firmware
forbidden='^(malloc|calloc|realloc|free|_sbrk|_Zn[wa].*|_Zd[la].*|__cxa_throw|__cxa_allocate_exception|__cxa_begin_catch|__cxa_rethrow|__cxa_guard_acquire|__gxx_personality_v0|_Unwind_.*|__cxa_atexit|atexit)$'
core_calls=$(arm-none-eabi-nm -u "$core" | awk 'NF == 2 { print $2 }' | sort -u)
if bad=$(grep -E "$forbidden" <<<"$core_calls"); then
  echo "firmware: the core calls $(tr '\n' ' ' <<<"$bad")" >&2
  fail=1
fi
# no RTTI, and no globals: the core's objects hold no typeinfo and no .data or .bss
if arm-none-eabi-nm "$core" | awk '{ print $NF }' | grep -qE '^_ZT[IVS]'; then
  echo "firmware: the core holds typeinfo or vtables" >&2
  fail=1
fi
globals=$(arm-none-eabi-size -t "$core" | awk '/\(TOTALS\)/ { print $2 + $3 }')
if [ "$globals" != 0 ]; then
  echo "firmware: the core's objects hold $globals bytes of .data/.bss (globals)" >&2
  fail=1
fi
# no libm and no double on the decision path: only the set-up (the formation plan's slots, formation.cpp; the
# parameters derived from a scenario, rules.cpp) may call it (docs/onboard.md)
libm='^(sin|cos|tan|asin|acos|atan|atan2|sqrt|ceil|floor|round|lround|trunc|fmod|exp|log|pow|hypot)f?$'
for object in $(arm-none-eabi-ar t "$core"); do
  case $object in formation.cpp.obj | rules.cpp.obj) continue ;; esac
  calls=$(arm-none-eabi-nm -u "$core" | awk -v o="$object:" '/:$/ { cur = $1 } cur == o && NF == 2 { print $2 }')
  if bad=$(grep -E "$libm" <<<"$calls"); then
    echo "firmware: $object (the decision path) calls libm: $(tr '\n' ' ' <<<"$bad")" >&2
    fail=1
  fi
  # ... and no double precision: the core computes in float on the FPU (libgcc's software doubles
  # are __aeabi_d* and the conversions to and from double; its conversions between float and 64-bit
  # integers are software routines too, which compute in double and soft float)
  if bad=$(grep -E '^__aeabi_(d[a-z0-9]+|[a-z0-9]+2d|f2u?lz|u?l2f)$' <<<"$calls"); then
    echo "firmware: $object (the decision path) computes in double: $(tr '\n' ' ' <<<"$bad")" >&2
    fail=1
  fi
done
echo "firmware: the core calls outside itself: $(grep -v '^_ZN8triflock' <<<"$core_calls" | tr '\n' ' ')"
[ "$fail" -eq 0 ] || exit 1

cmake --build "$build" -j "$(nproc)"
echo "firmware: sizes (bytes)"
arm-none-eabi-size "$elf"
arm-none-eabi-size -t "$core"
if bad=$(arm-none-eabi-nm "$elf" | awk '{ print $NF }' | grep -E "$forbidden"); then
  echo "firmware: the firmware links $(tr '\n' ' ' <<<"$bad")" >&2
  exit 1
fi

# the smoke flight on the target; semihosting carries its output and exit status
log=$build/smoke.log
status=0
timeout 60 qemu-system-arm -M netduinoplus2 -nographic -semihosting-config enable=on,target=native \
  -kernel "$elf" </dev/null >"$log" 2>&1 || status=$?
cat "$log"
if [ "$status" -ne 0 ] || ! grep -qx "smoke: ok" "$log"; then
  echo "firmware: the smoke firmware failed under qemu (exit status $status)" >&2
  exit 1
fi
# the same flight on the host: the same outputs, bit for bit
host=$build/host-smoke
# (the core's flags of CMakeLists.txt: the decision path in single-precision constants, the set-up
# in formation.cpp and rules.cpp in double)
objects=()
for source in ports/stm32f405/host_smoke.cpp ports/stm32f405/smoke_checks.cpp src/core/*.cpp; do
  flags=()
  case $source in src/core/formation.cpp | src/core/rules.cpp) ;; src/core/*) flags=(-fsingle-precision-constant) ;; esac
  object=$build/host-$(basename "$source" .cpp).o
  g++ -std=c++20 -O2 -ffp-contract=off -fno-math-errno "${flags[@]}" -Iinclude -Iports/stm32f405 -c "$source" -o "$object"
  objects+=("$object")
done
g++ -o "$host" "${objects[@]}"
"$host" >"$build/host-smoke.log" || { cat "$build/host-smoke.log"; echo "firmware: the smoke flight failed on the host" >&2; exit 1; }
target_digest=$(grep "digest of the outputs" "$log")
host_digest=$(grep "digest of the outputs" "$build/host-smoke.log")
if [ "$target_digest" != "$host_digest" ]; then
  echo "firmware: the target's outputs differ from the host's:${target_digest#smoke:   digest of the outputs} on the target," \
    "${host_digest#smoke:   digest of the outputs} on the host" >&2
  exit 1
fi
echo "firmware: the host flies the same outputs (digest ${host_digest#smoke:   digest of the outputs })"

# every shipped scenario's trace (triflock run --trace, docs/onboard.md) replayed on the target: every
# tick's outputs and state after bit for bit the host's; TIM2 counts the instructions of each
# decision (-icount shift=0: one count a guest instruction). Three times: the MinSizeRel build above,
# with the core's assertions on, a Release build (-O3, assertions off; the decision path compiled as
# one unit: the fastest) and the size build below (the one a flight ships, within both the flash and
# the decision budgets of docs/onboard.md)
triflock=${TRIFLOCK:-build/triflock}
if [ ! -x "$triflock" ]; then
  echo "firmware: $triflock is not built (the README's first command builds it; or set TRIFLOCK)" >&2
  exit 1
fi
release=build-fw-release
cmake -S ports/stm32f405 -B "$release" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_TOOLCHAIN_FILE="$PWD/cmake/toolchain-cortex-m4f.cmake" >/dev/null
cmake --build "$release" -j "$(nproc)" --target replay >/dev/null
# ... and a third, the size a flight ships: -Os, no assertions, link-time optimisation
size=build-fw-size
cmake -S ports/stm32f405 -B "$size" -DCMAKE_BUILD_TYPE=MinSizeRel -DTRIFLOCK_PORT_ASSERTS=OFF -DTRIFLOCK_PORT_LTO=ON \
  -DCMAKE_TOOLCHAIN_FILE="$PWD/cmake/toolchain-cortex-m4f.cmake" >/dev/null
cmake --build "$size" -j "$(nproc)" --target replay >/dev/null
release_logs=()
size_logs=()
for scenario in scenarios/*.yaml; do
  name=$(basename "$scenario" .yaml)
  dir=$build/replay/$name
  mkdir -p "$dir"
  status=0
  "$triflock" run "$scenario" -o "$dir/run" -q --trace "$dir/trace.bin" || status=$?
  if [ "$status" -ge 2 ]; then
    echo "firmware: triflock run --trace failed on $name (exit status $status)" >&2
    exit 1
  fi
  for firmware in "$build" "$release" "$size"; do
    label="replay $name"
    [ "$firmware" = "$release" ] && label="replay $name (Release)"
    [ "$firmware" = "$size" ] && label="replay $name (MinSizeRel, LTO)"
    status=0
    (cd "$dir" && timeout 300 qemu-system-arm -M netduinoplus2 -nographic -icount shift=0 \
      -semihosting-config enable=on,target=native -kernel "$OLDPWD/$firmware/replay.elf" </dev/null >replay.log 2>&1) ||
      status=$?
    sed "s/^replay:/$label:/" "$dir/replay.log" | grep -v "^$label:   histogram"
    if [ "$firmware" = "$release" ]; then
      cp "$dir/replay.log" "$dir/replay-release.log"
      release_logs+=("$dir/replay-release.log")
    fi
    if [ "$firmware" = "$size" ]; then
      cp "$dir/replay.log" "$dir/replay-size.log"
      size_logs+=("$dir/replay-size.log")
    fi
    if [ "$status" -ne 0 ] || ! grep -qx "replay: identical" "$dir/replay.log"; then
      echo "firmware: the target's replay of $name ($firmware) differs from the host's (exit status $status)" >&2
      exit 1
    fi
  done
done
# the figures of the Release build and of the size build (the one a flight ships: docs/onboard.md)
# over every shipped scenario's decisions together (the replayer's histograms summed; a quantile is
# its bucket's middle, as the replayer reports it)
pooled() {
  awk -v build="$1" '/^replay:   histogram/ {
         for (i = 6; i <= NF; ++i) { split($i, kv, ":"); if (kv[1] == "over") over += kv[2]; else h[kv[1] + 0] += kv[2]; n += kv[2] }
         ++traces }
       /^replay:   instructions a decision, worst/ { if ($NF + 0 > worst) worst = $NF + 0 }
       /^replay:   instructions, all decisions/ { total += $NF }
       function quantile(per_mille,   want, seen, b) {
         want = int((n * per_mille + 999) / 1000); seen = 0
         for (b = 0; b < 32768; b += 8) { seen += h[b]; if (seen >= want && want > 0) return b + 4 }
         return worst }
       END { printf "firmware: %s, the %d decisions of the %d traces together: instructions a decision, median %d, p99 %d, worst %d, mean %d\n",
               build, n, traces, quantile(500), quantile(990), worst, n ? total / n : 0 }' "${@:2}"
}
pooled Release "${release_logs[@]}"
size_figures=$(pooled "MinSizeRel, LTO" "${size_logs[@]}")
echo "$size_figures"
# the budgets a flight build is held to (docs/onboard.md): a decision's median at most 1,000 and
# its worst at most 16,800 instructions (1 % of a 168 MHz core at 100 decisions a second), the
# flight path within 16 KiB of flash (below). (The median was held to 800 until dissolved
# followers boosted to their held slots: the flights end sooner, so fewer of their decisions are
# the cheap ones of UAVs waiting at their goals; no decision costs more.)
size_median=$(sed -n 's/.*median \([0-9]*\),.*/\1/p' <<<"$size_figures")
size_worst=$(sed -n 's/.*worst \([0-9]*\),.*/\1/p' <<<"$size_figures")
if [ -z "$size_median" ] || [ "$size_median" -gt 1000 ] || [ "$size_worst" -gt 16800 ]; then
  echo "firmware: the size build's decisions exceed their budget (median ${size_median:-?} of 1000, worst ${size_worst:-?} of 16800 instructions)" >&2
  exit 1
fi
arm-none-eabi-size "$build/replay.elf" "$release/replay.elf" "$size/replay.elf"
echo "firmware: the core's objects, Release"
arm-none-eabi-size -t "$release/libtriflock_core.a" | tail -1

# what the core's flight path adds to a firmware's flash (ports/stm32f405/core_probe.cpp): the same
# image with it and without, the library routines it pulls in included; at -Os without assertions (the
# size a flight ships, with link-time optimisation: build-fw-size), with them (build-fw) and at -O2
# (Release)
flash() { arm-none-eabi-size "$1" | awk 'NR == 2 { print $1 + $2 }'; }  # text + data: what flash holds
for firmware in "$size" "$build" "$release"; do
  cmake --build "$firmware" -j "$(nproc)" --target core_probe empty_probe >/dev/null
  added=$(($(flash "$firmware/core_probe.elf") - $(flash "$firmware/empty_probe.elf")))
  routines=$(arm-none-eabi-nm -S -t d "$firmware/core_probe.elf" |
    awk '$3 ~ /^[tTwW]$/ && $4 !~ /^_ZZ?NK?8triflock/ && $4 != "main" { s += $2 } END { print s + 0 }')
  routines=$((routines - $(arm-none-eabi-nm -S -t d "$firmware/empty_probe.elf" |
    awk '$3 ~ /^[tTwW]$/ && $4 !~ /^_ZZ?NK?8triflock/ && $4 != "main" { s += $2 } END { print s + 0 }')))
  echo "firmware: the core's flight path adds $added bytes of flash ($firmware; $routines of them library routines)"
  if [ "$firmware" = "$size" ] && [ "$added" -gt 16384 ]; then
    echo "firmware: the size build's flight path is over its 16 KiB of flash ($added bytes of 16384)" >&2
    exit 1
  fi
done
echo "firmware: ok"
