#!/usr/bin/env bash
# The command line every subcommand shares (app/cli_args.h, docs/CLI.md), as a user meets it:
# -h on every subcommand and action, grouped help, short flags, "did you mean" for a mistyped
# option, an option given twice, negative numbers as values, and numbers that do not fit
# (#15 item 6: huge, infinite or overflowing values are one line, exit 2, quoted as typed).
# usage: test_options.sh EYETOOTH SOURCE_DIR
set -u
ET="$1"; SRC="$2"
source "$SRC/tests/cli/lib.sh"
T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
SPHERE="$SRC/presets/reference-sphere.json"

# -h and --help on every subcommand (the list is the one `eyetooth --help` prints) and on every
# action of the subcommands that have them: exit 0, the usage on stdout, the same text.
commands=$("$ET" --help | awk '/^commands:/ {on = 1; next} on && /^  [a-z]/ {print $1} on && /^$/ {on = 0}')
[[ $(wc -w <<<"$commands") -ge 10 ]] && ok || bad "eyetooth --help lists the commands: $commands"
for c in $commands "mesh convert" "mesh info" "mesh generate" "env export" "env info" "scene show" "preset validate"; do
  # shellcheck disable=SC2086 # "mesh convert" is two words
  short=$("$ET" $c -h 2>"$T/err"); rc=$?
  if [[ $c == edit && $rc -eq 1 ]] && grep -q "built without the editor" "$T/err"; then ok; continue; fi
  long=$("$ET" $c --help 2>/dev/null)
  if [[ $rc -eq 0 && $short == "usage: eyetooth ${c%% *}"* && $short == "$long" && -z $(cat "$T/err") ]]; then ok
  else bad "'$c -h' exited $rc or differs from --help: $(head -c 300 <<<"$short") $(cat "$T/err")"; fi
  grep -q -- "-h, --help" <<<"$short" && ok || bad "'$c -h' does not list -h, --help"
done

# Grouped help: render's groups in order, short names beside long ones, lines within 100 columns.
help=$("$ET" render --help)
order=$(grep -E '^[A-Z][a-z]+:$' <<<"$help" | tr '\n' ' ')
[[ $order == "Output: Quality: Engine: Look: Pipeline: Help: " ]] && ok || bad "render --help groups: $order"
grep -Eq '^  -o, --out FILE +Output image' <<<"$help" && grep -Eq '^  -s, --size WxH ' <<<"$help" &&
  grep -Eq '^      --supersample S ' <<<"$help" && grep -Eq '^  -p, --preset FILE ' <<<"$help" &&
  grep -Eq '^      --set NAME=VALUE +Override one' <<<"$help" && grep -q 'jawOpen=0.3 (repeatable)$' <<<"$help" &&
  ok || bad "render --help lines: $help"
awk 'length > 100 {exit 1}' <<<"$help" && ok || bad "render --help has lines over 100 columns"
tt=$("$ET" turntable --help | grep -E '^[A-Z][a-z]+:$' | tr '\n' ' ')
[[ $tt == "Output: Turn: Camera: Quality: Look: Pipeline: Help: " ]] && ok || bad "turntable --help groups: $tt"

# Short flags: -o, -s, -p, -q, -v (and bundled) mean what their long names mean.
"$ET" render -o "$T/s.png" -s 32x24 -p "$SPHERE" >/dev/null && [[ -s $T/s.png ]] &&
  python3 -c 'import struct,sys; d=open(sys.argv[1],"rb").read(); assert struct.unpack(">II", d[16:24]) == (32, 24)' "$T/s.png" &&
  ok || bad "render -o -s -p"
err=$("$ET" render -vo "$T/v.png" -s16x16 -p "$SPHERE" 2>&1 >/dev/null)
[[ -s $T/v.png ]] && grep -q "eyetooth: GL " <<<"$err" && ok || bad "render -vo FILE -sWxH: $err"
"$ET" mesh generate -h | grep -q -- "--triangles N" && ok || bad "mesh generate -h"

# Did you mean: the nearest long name of the subcommand's own table.
expect_fail 2 "render: unknown option '--sise' (did you mean '--size'?)" -- render --sise 32x32
expect_fail 2 "render: unknown option '--outt' (did you mean '--out'?)" -- render --outt=x.png
expect_fail 2 "turntable: unknown option '--frmes' (did you mean '--frames'?)" -- turntable --frmes 4 -o "$T/f_#.png"
expect_fail 2 "turntable: unknown option '--writer' (did you mean '--writers'?)" -- turntable --writer 2 -o "$T/f_#.png"
expect_fail 2 "render: unknown option '-size' (did you mean '--size'?)" -- render -size 32x32
expect_fail 2 "bake: unknown option '--sampels' (did you mean '--samples'?)" -- bake --sampels 4
expect_fail 2 "compare: unknown option '--mask-form' (did you mean '--mask-from'?)" -- compare a.exr b.exr --mask-form b
expect_fail 2 "unknown option '--frobnicate' (see --help)" -- render --frobnicate
expect_fail 2 "render: unknown option '-x' (see --help)" -- render -x
expect_fail 2 "unknown command 'rendr' (did you mean 'render'?)" -- rendr
expect_fail 2 "preset validate: unknown option '--strict'" -- preset validate --strict "$SPHERE"
# Given twice, a missing value, a flag with a value.
expect_fail 2 "render: option '--out' given twice ('$T/a.png', then '$T/b.png'); it takes one value" -- render -o "$T/a.png" --out "$T/b.png"
expect_fail 2 "turntable: option '--fps' given twice" -- turntable --fps 24 --fps 30 -o "$T/f_#.png"
expect_fail 2 "render: option '-s' needs a value WxH" -- render -s
expect_fail 2 "render: option '--verbose' takes no value" -- render --verbose=1
[[ -e $T/a.png || -e $T/b.png ]] && bad "a refused command wrote output" || ok

# Negative numbers are values: a turn of -30 degrees and an exposure of -1 render.
"$ET" turntable --frames 2 --range 2-2 --angle -30 --set post.exposure=-1 --set scene.model=eyes --set eye.texture_size=256 \
  --set env.enabled=false -s 16x16 -o "$T/n_#.png" -q >/dev/null 2>"$T/err" && [[ -s $T/n_2.png ]] && ok ||
  bad "turntable --angle -30 --set post.exposure=-1: $(cat "$T/err")"

# #15 item 6: every numeric option refuses what does not fit, quoting the value as typed.
TT=(-o "$T/f_####.png" --frames 2)
for v in 1e20 inf nan 2147483648 -1 0 17 2.5 0x10; do
  expect_fail 2 "turntable: --writers '$v': expected a whole number 1..16" -- turntable "${TT[@]}" --writers "$v"
done
for v in 1e20 1e400 inf -inf nan 0 -24 1000.1 0x1p3; do
  expect_fail 2 "turntable: --fps '$v': expected a number in (0, 1000]" -- turntable "${TT[@]}" --fps "$v"
done
expect_fail 2 "turntable: --angle '36000.5': expected a number in \[-36000, 36000]" -- turntable "${TT[@]}" --angle 36000.5
expect_fail 2 "turntable: --angle '1e20': expected a number in" -- turntable "${TT[@]}" --angle 1e20
expect_fail 2 "turntable: frame count '2147483648'" -- turntable -o "$T/f_####.png" --frames 2147483648
expect_fail 2 "turntable: frame range '1-99999999999'" -- turntable -o "$T/f_####.png" --range 1-99999999999
expect_fail 2 "turntable: --supersample '1e20' is not one of 1, 2, 3, 4" -- turntable "${TT[@]}" --supersample 1e20
expect_fail 2 "turntable: --blendshape 'jawOpen=0.2:1e20'" -- turntable "${TT[@]}" --blendshape jawOpen=0.2:1e20
expect_fail 2 "render: --spp '2147483648': expected a whole number 1..1048576" -- render --engine path --spp 2147483648 -o "$T/p.png"
expect_fail 2 "render: --spp '1e20'" -- render --engine path --spp 1e20 -o "$T/p.png"
expect_fail 2 "render: --seed '4294967296': expected a whole number 0..4294967295" -- render --engine path --seed 4294967296 -o "$T/p.png"
expect_fail 2 "render: --seed '-1'" -- render --engine path --seed -1 -o "$T/p.png"
expect_fail 2 "render: --threads 'inf': expected a whole number 1..256" -- render --engine path -j inf -o "$T/p.png"
expect_fail 2 "render: --supersample '9999999999' is not one of 1, 2, 3, 4" -- render --supersample 9999999999 -o "$T/p.png"
expect_fail 2 "render: size '99999999999x2'" -- render -s 99999999999x2 -o "$T/p.png"
expect_fail 2 "bake: --threads '1e20': expected a whole number 1..256" -- bake --threads 1e20 -o "$T/bk"
expect_fail 2 "bake: --size: .*1e20" -- bake --size 1e20 -o "$T/bk"
expect_fail 2 "bench: --frames '2147483648': expected a whole number 1..1000" -- bench --frames 2147483648
expect_fail 2 "env export: --width '2147483648': expected a whole number 16..8192" -- env export "$T/e.exr" --width 2147483648
expect_fail 2 "mesh generate: --triangles '18446744073709551617': expected a whole number 8..10000000" -- mesh generate "$T/g.obj" --triangles 18446744073709551617
expect_fail 2 "mesh generate: --triangles '-1'" -- mesh generate "$T/g.obj" --triangles -1
expect_fail 2 "compare: --exposure 'inf': expected a number in \[-32, 32]" -- compare "$T/a.exr" "$T/b.exr" --exposure inf
# Floats in messages as typed: 0.2 stays 0.2 (a float would print 0.200000003).
expect_fail 2 "compare: --exposure '32.2': expected a number in \[-32, 32]" -- compare "$T/a.exr" "$T/b.exr" --exposure 32.2
expect_fail 2 "'jawOpen=0.2:3'" -- turntable "${TT[@]}" --blendshape jawOpen=0.2:3
ls "$T" | grep -q '^f_\|^bk$\|^e\.exr$\|^g\.obj$\|^p\.png$' && bad "a refused command wrote output: $(ls "$T")" || ok

echo "cli options: $passes passed, $fails failed"
[[ $fails -eq 0 ]]
