# Reads mensura-cli's own --help texts, for the generated man page and bash completion, so that
# both list exactly the subcommands and options of the code. Source it; needs bash.

# cli_commands CLI: one "NAME SUMMARY" line per subcommand of the top-level --help.
cli_commands() {
  "$1" --help | sed -n '/^Commands:/,/^$/p' | sed '1d;/^$/d' | sed 's/^ *//'
}

# cli_options: a CommandLine help text on stdin; one "--NAME<US>VALUE<US>HELP" line per option,
# with the ASCII unit separator (\x1f) between the fields (a tab would merge an empty VALUE
# away when read with IFS); VALUE is empty for a flag. Read it with IFS=$'\x1f'.
cli_options() {
  local line
  while IFS= read -r line; do
    if [[ $line =~ ^\ \ (--[a-z0-9-]+)(\ [][A-Za-z0-9_,.|/-]+)?\ {2,}(.*)$ ]]; then
      printf '%s\x1f%s\x1f%s\n' "${BASH_REMATCH[1]}" "${BASH_REMATCH[2]# }" "${BASH_REMATCH[3]}"
    fi
  done
}

# cli_bench_suites CLI: the names of `mensura-cli bench`'s suites.
cli_bench_suites() {
  "$1" bench --help | sed -n 's/^  \([a-z-]*\): .*/\1/p'
}
