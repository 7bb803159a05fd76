# Sourced by the render tests: makeTankSeries DIR ROOT writes the VTU series of a tiny
# floating-cylinder tank (tutorials/fvpDem/floatingCylinder, 0.01 s) into DIR/VTK/tank.pvd
# with particleGen and fvpToVTK (on PATH).
makeTankSeries() {
    local case=$1 root=$2 kv
    mkdir -p "$case"
    cp -r "$root/tutorials/fvpDem/floatingCylinder/template/system" \
          "$root/tutorials/fvpDem/floatingCylinder/template/constant" "$case/"
    for kv in RHO=500 YC=0.08 END=0.01; do
        sed -i "s|@${kv%%=*}@|${kv#*=}|g" "$case"/system/*.yaml "$case"/constant/*.yaml
    done
    (cd "$case" && particleGen > log.particleGen 2>&1 && fvpToVTK > log.fvpToVTK 2>&1)
}
