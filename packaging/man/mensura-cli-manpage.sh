#!/usr/bin/env bash
# Writes the mensura-cli(1) man page from the program's own --help texts (read by
# packaging/cli-help.sh, as the bash completion is), so that the page lists every subcommand and
# option with its default and can never drift from the code.
# Usage: mensura-cli-manpage.sh MENSURA_CLI VERSION DATE OUT.1
set -euo pipefail
cli=$1 version=$2 date=$3 out=$4

source "$(dirname "$0")/../cli-help.sh"

escape() { sed -e 's/\\/\\e/g' -e 's/^\./\\\&./' -e "s/^'/\\\\\\&'/" -e 's/-/\\-/g'; }

# One ".TP" entry per option of a CommandLine help text.
options_to_troff() {
  cli_options | while IFS=$'\x1f' read -r name value help; do
    printf '.TP\n\\fB%s\\fR' "$(printf '%s' "$name" | escape)"
    [ -n "$value" ] && printf ' \\fI%s\\fR' "$(printf '%s' "$value" | escape)"
    printf '\n%s\n' "$(printf '%s' "$help" | escape)"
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
  cli_commands "$cli" | while read -r name summary; do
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
