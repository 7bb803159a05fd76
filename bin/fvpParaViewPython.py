#!/usr/bin/python3
"""Where ParaView's Python modules are: the private copy of Debian's python3-paraview that
etc/install-paraview-python unpacks, and the sys.path fix that lets pvbatch use it.

Debian bookworm's python3-paraview (paraview.simple and ParaView's own vtkmodules, VTK 9.2)
Conflicts with python3-vtk9 (VTK 9.1; both ship /usr/lib/python3/dist-packages/vtkmodules),
which libvtk9-dev, needed to build OpenFVP's VTU writer, Depends on. So it is not installed but
unpacked (dpkg -x) into a prefix of its own:

    $OPENFVP_PARAVIEW_PYTHON                       if set, else the first that exists of
    /opt/openfvp/paraview-python                   (etc/install-paraview-python as root)
    ${XDG_DATA_HOME:-~/.local/share}/openfvp/paraview-python        (... --user)

its modules in <prefix>/usr/lib/python3/dist-packages, the package's version in
<prefix>/VERSION. Debian's /usr/bin/pvbatch (package paraview) with that directory first on
its path runs paraview.simple; without it, it finds Debian's VTK 9.1 vtkmodules, which crash
against ParaView's VTK 9.2 libraries (SIGSEGV on the first VTK call).

    fvpParaViewPython.py --site      the modules' directory (exit 1 if none: not installed)
    fvpParaViewPython.py --prefix    the prefix the installer should use
"""
import os
import sys

STAMP = "VERSION"
SITE = os.path.join("usr", "lib", "python3", "dist-packages")


def candidates():
    env = os.environ.get("OPENFVP_PARAVIEW_PYTHON")
    if env:
        return [env]
    data = os.environ.get("XDG_DATA_HOME") or os.path.join(os.path.expanduser("~"), ".local",
                                                           "share")
    return ["/opt/openfvp/paraview-python", os.path.join(data, "openfvp", "paraview-python")]


def site_dir():
    """The directory of paraview/ and vtkmodules/ in the first prefix that has them, or None."""
    for prefix in candidates():
        site = os.path.join(prefix, SITE)
        if os.path.isfile(os.path.join(site, "paraview", "simple.py")):
            return site
    return None


def paraview_library():
    """ParaView's libvtkCommonCore-pv<version> if this process has it loaded (pvbatch,
    pvpython), else None."""
    try:
        with open("/proc/self/maps") as maps:
            for line in maps:
                name = line.rsplit(None, 1)[-1]
                if "libvtkCommonCore-pv" in name:
                    return name
    except OSError:
        pass
    return None


def use_in_paraview():
    """In a ParaView interpreter whose path has no paraview package, put the private copy
    first, before anything imports vtkmodules; stop with the reason if there is none. Does
    nothing in any other Python."""
    if paraview_library() is None or "vtkmodules" in sys.modules:
        return
    import importlib.util
    if importlib.util.find_spec("paraview") is not None:
        return  # ParaView's modules are on the path already (PYTHONPATH, a full install)
    site = site_dir()
    if site is None:
        sys.exit("fvpRender: ParaView's Python modules (Debian python3-paraview, which bookworm "
                 "cannot install next to libvtk9-dev) are not unpacked in "
                 f"{' or '.join(candidates())}: run etc/install-paraview-python; without them "
                 "pvbatch finds Debian's VTK 9.1 vtkmodules and crashes")
    sys.path.insert(0, site)


if __name__ == "__main__":
    if sys.argv[1:] == ["--site"]:
        s = site_dir()
        if s is None:
            sys.exit(1)
        print(s)
    elif sys.argv[1:] == ["--prefix"]:
        print(candidates()[0])
    else:
        sys.exit(__doc__)
