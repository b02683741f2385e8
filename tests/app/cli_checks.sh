# Shared by the CLI scripts (cli_contract.sh, cli_comfort.sh): a scratch folder removed on exit, pass/fail
# counters and the two checks of docs/cli.md's contract. Sourced, not run.
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
fail=0
pass=0

check_json() {  # name, jq filter that must be true, command...
  local name="$1" filter="$2"
  shift 2
  "$@" >"$tmp/out" 2>"$tmp/err"
  local rc=$?
  if [[ $rc != 0 ]]; then
    echo "FAIL $name: exit code $rc ($(tail -2 "$tmp/err"))"
    fail=$((fail + 1))
    return
  fi
  if jq -e "$filter" "$tmp/out" >/dev/null 2>&1 && [[ $(jq -s length "$tmp/out") == 1 ]]; then
    pass=$((pass + 1))
  else
    echo "FAIL $name: '$filter' is not true of: $(head -c 400 "$tmp/out")"
    fail=$((fail + 1))
  fi
}

check_error() {  # name, expected exit code, stderr substring, command...
  local name="$1" code="$2" text="$3"
  shift 3
  "$@" >"$tmp/out" 2>"$tmp/err"
  local rc=$?
  if [[ $rc == "$code" && ! -s "$tmp/out" ]] && grep -q -- "$text" "$tmp/err"; then
    pass=$((pass + 1))
  else
    echo "FAIL $name: rc=$rc (want $code), stdout $(wc -c <"$tmp/out") bytes, stderr: $(cat "$tmp/err")"
    fail=$((fail + 1))
  fi
}
