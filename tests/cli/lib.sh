# Shared by the CLI tests (sourced): pass/fail counters and expect_fail.
# Needs ET (the eyetooth executable) set by the caller.
fails=0; passes=0
ok()   { passes=$((passes+1)); }
bad()  { echo "FAIL: $*"; fails=$((fails+1)); }

# expect_fail CODE PATTERN -- args...: eyetooth must exit CODE with one stderr line matching PATTERN.
expect_fail() {
  local code="$1" pat="$2"; shift 3
  local err; err=$("$ET" "$@" 2>&1 >/dev/null); local rc=$?
  if [[ $rc -ne $code ]]; then bad "'$*' exited $rc, expected $code ($err)"; return; fi
  if [[ $(printf '%s\n' "$err" | wc -l) -ne 1 ]]; then bad "'$*' printed more than one line: $err"; return; fi
  if ! grep -q -- "$pat" <<<"$err"; then bad "'$*' said '$err', expected /$pat/"; return; fi
  ok
}
