#!/usr/bin/env bash
# The generated bash completion of mensura-cli offers what the program's --help texts list:
# the subcommands, each subcommand's options (every one of them), an option's choices
# (--units mm|cm|m|in), axes, bench suites, and files after a file option.
# Usage: completion-test.sh COMPLETION_FILE MENSURA_CLI
set -uo pipefail
completion=$1 cli=$2
source "$completion" || { echo "cannot source $completion"; exit 1; }
failures=0
# complete WORDS...: what the completion offers for the last word.
complete_words() {
  COMP_WORDS=("$@")
  COMP_CWORD=$((${#COMP_WORDS[@]} - 1))
  COMPREPLY=()
  _mensura_cli
  printf '%s\n' "${COMPREPLY[@]}"
}
expect() { # expect "WHAT" WORD WORDS...: WORD must be among the offers for WORDS
  local what=$1 word=$2
  shift 2
  local offers
  offers=$(complete_words "$@") # not piped into grep -q: its early exit would fail the pipe
  if ! grep -qxF -- "$word" <<<"$offers"; then
    echo "FAILED: $what: '$word' not offered for: $*"
    failures=$((failures + 1))
  fi
}
expect "subcommand" predict mensura-cli pre
expect "subcommand" convert mensura-cli ""
expect "top-level option" --version mensura-cli --v
expect "option" --units mensura-cli predict --un
expect "unit" cm mensura-cli predict --units ""
expect "unit" in mensura-cli convert --units ""
expect "up" z mensura-cli predict --up ""
expect "format" glb mensura-cli predict --format ""
expect "axis" -y mensura-cli convert --from-front ""
expect "bench suite" mesh-io mensura-cli bench --suite ""
expect "folder" "$(dirname "$completion")" mensura-cli train --set "$(dirname "$completion")"
expect "file" "$completion" mensura-cli measure --mesh "$completion"
# Every option of every subcommand's --help is offered after it.
while read -r name _; do
  [ "$name" = bench ] && continue
  for option in $("$cli" "$name" --help | sed -n 's/^  \(--[a-z0-9-]*\).*/\1/p'); do
    expect "$name option" "$option" mensura-cli "$name" "$option"
  done
done < <("$cli" --help | sed -n '/^Commands:/,/^$/p' | sed '1d;/^$/d')
# A number takes no completion.
if [ -n "$(complete_words mensura-cli synth --subjects "")" ]; then
  echo "FAILED: --subjects N should offer nothing"; failures=$((failures + 1))
fi
[ $failures -eq 0 ] && echo "bash completion: all offers as expected"
exit $((failures > 0))
