#!/usr/bin/env bash
# The bash completion completes commands and each command's options from the program's --help.
# bash-completion's own helpers are replaced by stubs (the test needs no bash-completion).
#   completion_test.sh GYROPANEL COMPLETION_FILE
set -euo pipefail
exe=$1 file=$2
_init_completion() {
  words=("${COMP_WORDS[@]}")
  cword=$COMP_CWORD
  cur=${COMP_WORDS[COMP_CWORD]}
  prev=${COMP_WORDS[COMP_CWORD - 1]}
}
_filedir() { :; }
complete() { [[ $* == "-F _gyropanel gyropanel" ]] || { echo "completion_test: complete $*" >&2; exit 1; }; }
source "$file"
completes() {  # completes EXPECTED WORDS...: completing the last word gives EXPECTED
  local expected=$1
  shift
  COMP_WORDS=("$exe" "$@")
  COMP_CWORD=$#
  COMPREPLY=()
  _gyropanel
  if [[ "${COMPREPLY[*]}" != "$expected" ]]; then
    echo "completion_test: '${*}' completes to '${COMPREPLY[*]}', not '$expected'" >&2
    exit 1
  fi
}
completes "simulate" s
completes "converge check" c
# Every command the program's --help lists, whatever they are (read here with sed; the
# completion reads them with awk), and the ones this test was written with among them.
commands=$("$exe" --help | sed -n '/^Subcommands:/,/^$/s/^  \([a-z][a-z-]*\) .*/\1/p' | tr '\n' ' ')
commands=${commands% }
for known in simulate converge trace export check import lesson fly render; do
  [[ " $commands " == *" $known "* ]] || { echo "completion_test: --help does not list $known" >&2; exit 1; }
done
completes "$commands" ""
completes "--version" --v
completes "--instruments --integrator --isa-dev" simulate --i
completes "--answers" lesson --a
completes "--controls" fly --c
completes "--size --steps --steps-list" render --s
echo "completion_test: commands and options complete"
