#!/bin/bash
# Build the seed corpora of the fuzz targets from real inputs.
#   makeSeeds.sh <source dir> <output dir>      (OPENFVP_MAKE_STATE_SEEDS: makeStateSeeds binary)
# <output dir>/fuzzDictionary: every tutorial dictionary, prefixed with the byte that makes
#   fuzzDictionary read it as that file (its position in fuzzDictionary.cpp's target list), with
#   the templates' @PLACEHOLDERS@ replaced by 1; plus one input that uses an include.
# <output dir>/fuzzStateReader: the states written by makeStateSeeds.
set -euo pipefail
src=$1
out=$2
dict=$out/fuzzDictionary
rm -rf "$dict" "$out/fuzzStateReader"
mkdir -p "$dict"

# The position of each file in fuzzDictionary.cpp's target list.
selector() {
    case $1 in
    controlDict.yaml) echo 0 ;;
    fvpProperties.yaml) echo 1 ;;
    fvpSchemes.yaml) echo 2 ;;
    fvpSolution.yaml) echo 3 ;;
    demProperties.yaml) echo 4 ;;
    couplingProperties.yaml) echo 5 ;;
    *) return 1 ;;
    esac
}

n=0
while IFS= read -r -d '' file; do
    if index=$(selector "$(basename "$file")"); then
        n=$((n + 1))
        # shellcheck disable=SC2059
        { printf "\\x0$index"; sed 's/@[A-Za-z0-9_]*@/1/g' "$file"; } \
            > "$dict/$(printf '%03d' $n)-$(basename "$file")"
    fi
done < <(find "$src/tutorials" -name '*.yaml' -print0 | sort -z)
printf '\x00include: common.yaml\nsolver: fvpFlow\n' > "$dict/include-controlDict.yaml"
echo "makeSeeds: $((n + 1)) dictionaries in $dict"

"${OPENFVP_MAKE_STATE_SEEDS:?set OPENFVP_MAKE_STATE_SEEDS to the makeStateSeeds binary}" \
    "$out/fuzzStateReader"
echo "makeSeeds: $(ls "$out/fuzzStateReader" | wc -l) states in $out/fuzzStateReader"
