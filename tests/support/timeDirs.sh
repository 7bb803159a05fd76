# Sourced by the test scripts that compare runs: timeDirs CASE prints the time directories of a
# case (numeric names holding state.fvp), sorted by value.
timeDirs() {
    local d n
    for d in "$1"/*/; do
        n=$(basename "$d")
        if [[ $n =~ ^-?[0-9.]+(e[-+]?[0-9]+)?$ && -f $d/state.fvp ]]; then echo "$n"; fi
    done | sort -g
}
