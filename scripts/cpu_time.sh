# Sourced by scripts/test.sh and scripts/check.sh: the CPU time of a stage, beside its wall time (on a shared machine
# the wall time says little; a parallel build on two cores takes about half its CPU time in wall time).

cpu_now() {  # sets CPU_NOW to the CPU time (user + system) of this shell's finished child processes, in seconds
  local file user system
  file=$(mktemp)
  times > "$file"  # in this shell, not in a command substitution, which would time its own subshell's children
  read -r user system < <(tail -n 1 "$file")
  rm -f "$file"
  CPU_NOW=$(awk -v u="$user" -v s="$system" 'function sec(t, m) { split(t, m, "m"); return m[1] * 60 + m[2] }
    BEGIN { printf "%.0f", sec(u) + sec(s) }')
}
