#!/usr/bin/env bash
# Dependency rules between modules (style-anchors.md §11), checked by grep:
#   schedulers and the Policy interface never see torch or MuJoCo;
#   sim/ never includes policy/, and policy/ never includes sim/ (they meet in bench/).
set -euo pipefail
cd "$(dirname "$0")/.."
fail=0
check() {  # check <description> <grep pattern> <paths...>
  local what="$1" pat="$2"; shift 2
  local hits
  hits=$(grep -rEn --include='*.h' --include='*.cc' "$pat" "$@" 2>/dev/null || true)
  if [ -n "$hits" ]; then echo "lint: $what:"; echo "$hits"; fail=1; fi
}
check "schedulers/fake policies must not include torch or MuJoCo" \
  '#include *[<"](torch|ATen|c10|mujoco)' policy/schedulers policy/fake policy/policy.h core
check "sim/ must not include policy/" '#include *"policy/' sim
check "policy/ must not include sim/" '#include *"sim/' policy
# The pip libtorch.so on the GPU machine exports a broken std::filesystem::remove_all that the
# binary binds to (it calls a null function pointer): use core/paths.h RemoveTree.
check "use RemoveTree (core/paths.h), not std::filesystem::remove_all" 'remove_all *\(' \
  app bench core policy sim
[ $fail -eq 0 ] && echo "lint: ok"
exit $fail
