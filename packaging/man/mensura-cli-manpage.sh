#!/usr/bin/env bash
# Writes the mensura-cli(1) man page from the program's own --help texts, so that the page
# lists every subcommand and option with its default and can never drift from the code.
# Usage: mensura-cli-manpage.sh MENSURA_CLI VERSION DATE OUT.1
set -euo pipefail
cli=$1 version=$2 date=$3 out=$4

escape() { sed -e 's/\\/\\e/g' -e 's/^\./\\\&./' -e "s/^'/\\\\\\&'/" -e 's/-/\\-/g'; }

# One ".TP" entry per "  --name VALUE   help" line of a CommandLine help text.
options_to_troff() {
  while IFS= read -r line; do
    if [[ $line =~ ^\ \ (--[a-z0-9-]+)(\ [A-Za-z0-9_,.|/-]+)?\ {2,}(.*)$ ]]; then
      printf '.TP\n\\fB%s\\fR' "$(printf '%s' "${BASH_REMATCH[1]}" | escape)"
      [ -n "${BASH_REMATCH[2]}" ] && printf ' \\fI%s\\fR' "$(printf '%s' "${BASH_REMATCH[2]# }" | escape)"
      printf '\n%s\n' "$(printf '%s' "${BASH_REMATCH[3]}" | escape)"
    fi
  done
}

{
  cat <<HEAD
.TH MENSURA-CLI 1 "$date" "mensura $version" "User Commands"
.SH NAME
mensura-cli \\- measure, generate, train, predict and evaluate 3D human bodies
.SH SYNOPSIS
.B mensura-cli
.I command
.RI [ options ]
.br
.B mensura-cli
.RB [ \\-\\-version | \\-\\-help ]
.SH DESCRIPTION
.B mensura-cli
runs the core of Mensura without a display: it generates the built-in registered population,
imports MakeHuman bodies, trains a shape model, predicts bodies from anthropometric
measurements (Wuhrer and Shu's method), measures meshes and evaluates the predictions.
All lengths are in millimetres. On bad input it prints one line naming the file and the reason
and exits with a non-zero status.
.SH COMMANDS
HEAD
  "$cli" --help | sed -n '/^Commands:/,/^$/p' | sed '1d;/^$/d' | while read -r name summary; do
    printf '.SS %s\n%s\n' "$(printf '%s' "$name" | escape)" "$(printf '%s' "$summary" | escape)"
    "$cli" "$name" --help 2>/dev/null | options_to_troff || true
  done
  cat <<TAIL
.SH EXIT STATUS
0 on success, 1 on bad input or failure, 2 on wrong usage.
.SH SEE ALSO
.BR mensura (1)
TAIL
} > "$out"
