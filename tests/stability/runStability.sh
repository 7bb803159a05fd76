#!/bin/bash
# Run one stability case of cases.txt and judge it (checkStability.py):
#   runStability.sh <name> [<work directory>]
# The case is built from template/ with the case's KEY=VALUE entries in a fresh directory
# (default: a temporary one), particleGen and fvpDemFlow run, and the outcome is printed as one
# Markdown table row. Exit 0 when the case ran bounded or was refused up front with a message,
# 1 when it blew up, escaped, penetrated or failed silently.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
name=$1
line=$(awk -v n="$name" '$1 == n' "$here/cases.txt")
if [ -z "$line" ]; then
    echo "runStability.sh: no case '$name' in $here/cases.txt" >&2
    exit 2
fi
work=${2:-$(mktemp -d /tmp/openfvp-stability-XXXXXX)}
case=$work/$name
rm -rf "$case"
mkdir -p "$case"

declare -A v=([RHO]=2700 [MU]=1e-3 [COURANT]=0.2 [ALPHA]=300 [DL]=2e-3 [DT]=2e-4 [END]=0.15
              [D]=0.02 [XC]=0.04 [YC]=0.025 [TEMPLATE]=template)
settings=$(echo "$line" | awk '{ $1 = ""; $2 = ""; sub(/^ +/, ""); print }')
for kv in $settings; do
    v[${kv%%=*}]=${kv#*=}
done
# A case template other than template/ replaces only the files it has.
cp -r "$here/template/system" "$here/template/constant" "$case/"
if [ "${v[TEMPLATE]}" != template ]; then
    cp -r "$here/${v[TEMPLATE]}"/. "$case/"
fi
for k in "${!v[@]}"; do
    sed -i "s|@$k@|${v[$k]}|g" "$case"/system/*.yaml "$case"/constant/*.yaml
done

cd "$case"
status=0
particleGen > log.particleGen 2>&1 || status=$?
if [ $status -eq 0 ]; then
    fvpDemFlow > log.fvpDemFlow 2>&1 || status=$?
fi
exec /usr/bin/python3 "$here/checkStability.py" --name "$name" --case "$case" --status "$status" \
    --diameter "${v[D]}" \
    --settings "$settings"
