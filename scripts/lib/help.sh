# Sourced by the shell scripts first thing: --help or -h among the arguments
# prints the script's header comment (its manual) and exits 0 before anything
# else runs (no packages, no build, no files).
print_help_if_asked() {
  local arg
  for arg in "$@"; do
    if [[ $arg == --help || $arg == -h ]]; then
      sed -n '2,/^[^#]/{/^#/s/^# \{0,1\}//p}' "$0"
      exit 0
    fi
  done
}
