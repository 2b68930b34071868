#!/usr/bin/env bash
# The dependency rule of the testbed (DESIGN.md, README "Conventions"): the
# estimators and controllers in calib/, planning/ and control/ see only
# models/ and the MuJoCo adapter in mujoco_adapter/ (to load a *nominal*
# MJCF), never the simulated world, its sensors or the injected truth in
# sim/ and runner/.
# So an estimator cannot ask for the truth: it would not compile. This test
# fails on any #include that breaks the rule, however it is spelled: "..."
# or <...>, with spaces after the #, through ../ segments or relative to
# the including file, in any C++ source or header extension; and on any
# #include that names no file (a macro) or an absolute path, since what it
# includes cannot be checked. The build refuses the rest too (ctest
# truth_wall); this check keeps the spellings a view cannot see.
# `tests/check_layering.sh [ROOT]` checks ROOT (default: the checkout);
# tests/check_layering_test.sh runs it on a tree of bypasses.
set -euo pipefail
root="$(cd "${1:-$(dirname "$0")/..}" && pwd)"
project='^(mujoco_adapter|calib|planning|control|models|sim|runner|bench|tests|scripts)/'
status=0
report() {  # file, line, message
  echo "layering: ${1#"$root"/}:$2: $3"
  status=1
}
check() {  # folder, allowed-include regex
  local folder=$1 allowed=$2
  [ -d "$root/$folder" ] || return 0
  local file
  while IFS= read -r file; do
    local hit
    while IFS= read -r hit; do
      local number=${hit%%:*} text=${hit#*:} header relative
      if [[ $text =~ ^[[:space:]]*#[[:space:]]*include[[:space:]]*[\"\<]([^\"\>]+)[\"\>] ]]; then
        header=${BASH_REMATCH[1]}
        if [[ $header == /* ]]; then
          report "$file" "$number" "an absolute #include cannot be checked: $text"
          continue
        fi
        # A file next to the includer wins, as the preprocessor has it.
        relative=$(realpath -m --relative-to="$root" "$(dirname "$file")/$header")
        if [[ $relative != ../* && -e "$root/$relative" ]]; then
          header=$relative
        else
          header=$(realpath -m --relative-to="$root" "$root/$header")
        fi
        if [[ $header =~ $project ]] && ! grep -Eq "$allowed" <<<"$header"; then
          report "$file" "$number" "includes \"$header\" (allowed here: $allowed)"
        fi
      else
        report "$file" "$number" "an #include of no file name (a macro?) cannot be checked: $text"
      fi
    done < <(grep -nE '^[[:space:]]*#[[:space:]]*include' "$file" || true)
  done < <(find "$root/$folder" -type f \( -name '*.h' -o -name '*.hh' -o -name '*.hpp' -o \
             -name '*.hxx' -o -name '*.cc' -o -name '*.cpp' -o -name '*.cxx' -o -name '*.c' -o \
             -name '*.inc' -o -name '*.ipp' -o -name '*.tcc' \) | sort)
}
check calib '^(calib|models)/'
check planning '^(planning|models)/|^mujoco_adapter/'
check control '^(control|models)/|^mujoco_adapter/'
check models '^models/'
check mujoco_adapter '^(mujoco_adapter|models)/'
exit $status
