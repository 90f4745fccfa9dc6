#!/usr/bin/env bash
# Writes the bash completion of mensura-cli from the program's own --help texts (read by
# packaging/cli-help.sh, as the man page is), so it offers exactly the subcommands and options
# of the code: options after a subcommand, the choices of an option such as --units mm|cm|m|in,
# folders after a DIR option and files after a file option.
# Usage: mensura-cli-completion.sh MENSURA_CLI OUT
set -euo pipefail
cli=$1 out=$2
source "$(dirname "$0")/cli-help.sh"

commands=$(cli_commands "$cli" | cut -d' ' -f1 | tr '\n' ' ')
{
  cat <<'HEAD'
# bash completion for mensura-cli. Generated from mensura-cli's --help texts by
# packaging/mensura-cli-completion.sh: do not edit.
_mensura_cli() {
  local cur=${COMP_WORDS[COMP_CWORD]} prev=""
  [ "$COMP_CWORD" -gt 0 ] && prev=${COMP_WORDS[COMP_CWORD-1]}
  COMPREPLY=()
HEAD
  printf '  if [ "$COMP_CWORD" -le 1 ]; then\n'
  printf '    COMPREPLY=($(compgen -W "%s--help --version" -- "$cur"))\n    return\n  fi\n' "$commands"
  printf '  local options="" values=""\n  case ${COMP_WORDS[1]} in\n'
  for name in $commands; do
    options="" values=""
    if [ "$name" = bench ]; then
      options="--suite --help --version"
      values+="    --suite) values=\"$(cli_bench_suites "$cli" | tr '\n' ' ' | sed 's/ $//')\" ;;"$'\n'
    else
      while IFS=$'\x1f' read -r option value help; do
        options+="$option "
        [ -z "$value" ] && continue
        if [[ $value == *"|"* ]]; then
          values+="    $option) values=\"${value//|/ }\" ;;"$'\n'
        elif [ "$value" = AXIS ]; then
          values+="    $option) values=\"x y z -x -y -z\" ;;"$'\n'
        elif [ "$value" = DIR ]; then
          values+="    $option) values=@dirs ;;"$'\n'
        elif [[ $value =~ (FILE|MODEL|BODY|PNG|\.) ]]; then
          values+="    $option) values=@files ;;"$'\n'
        else
          values+="    $option) values=@none ;;"$'\n'
        fi
      done < <("$cli" "$name" --help | cli_options)
      options+="--help --version"
    fi
    printf '  %s)\n    options="%s"\n    case $prev in\n%s    esac ;;\n' "$name" "$options" "$values"
  done
  cat <<'TAIL'
  esac
  case $values in
  @dirs) COMPREPLY=($(compgen -d -- "$cur")); compopt -o filenames 2>/dev/null ;;
  @files) COMPREPLY=($(compgen -f -- "$cur")); compopt -o filenames 2>/dev/null ;;
  @none) ;;
  "") COMPREPLY=($(compgen -W "$options" -- "$cur")) ;;
  *) COMPREPLY=($(compgen -W "$values" -- "$cur")) ;;
  esac
}
complete -F _mensura_cli mensura-cli
TAIL
} > "$out"
