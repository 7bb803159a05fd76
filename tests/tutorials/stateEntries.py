#!/usr/bin/python3
"""List the entries of a native state file (libcore/io/StateFile.hpp, format version 1).

  stateEntries.py <state.fvp> [prefix]

Prints one line per entry, "key kind count", in file order; with a prefix only the keys that
start with it. The checksum and the byte order are verified, so a file the solvers would refuse
is refused here too (exit 1). Only the standard library: any python3 will do.
"""
import struct
import sys

MAGIC = b"\x89FVP\r\n\x1a\n"
KINDS = {1: "Real", 2: "Int", 3: "String", 4: "Reals", 5: "Ints", 6: "Int32s", 7: "Bytes"}


def crc64_xz(data):
    """CRC-64/XZ (reflected ECMA-182, init and xorout all ones), as libcore's crc64."""
    table = []
    for i in range(256):
        c = i
        for _ in range(8):
            c = (c >> 1) ^ 0xC96C5795D7870F42 if c & 1 else c >> 1
        table.append(c)
    crc = 0xFFFFFFFFFFFFFFFF
    for b in data:
        crc = table[(crc ^ b) & 0xFF] ^ (crc >> 8)
    return crc ^ 0xFFFFFFFFFFFFFFFF


def entries(path):
    data = open(path, "rb").read()
    if len(data) < 32 or data[:8] != MAGIC:
        raise SystemExit(f"stateEntries: {path} is not a state file (magic or size)")
    version, marker = struct.unpack_from("<II", data, 8)
    if marker != 0x01020304:
        raise SystemExit(f"stateEntries: {path} has another byte order than little-endian")
    if version != 1:
        raise SystemExit(f"stateEntries: {path} has format version {version}, this reader knows 1")
    (stored,) = struct.unpack_from("<Q", data, len(data) - 8)
    if crc64_xz(data[:-8]) != stored:
        raise SystemExit(f"stateEntries: {path}: checksum mismatch")
    (n,) = struct.unpack_from("<Q", data, 16)
    pos = 24
    out = []
    for _ in range(n):
        (length,) = struct.unpack_from("<I", data, pos)
        key = data[pos + 4 : pos + 4 + length].decode("utf-8")
        pos += 4 + length
        kind, count = struct.unpack_from("<BQ", data, pos)
        pos += 9
        size = {1: 8, 2: 8, 3: count, 4: 8 * count, 5: 8 * count, 6: 4 * count, 7: count}.get(kind)
        if size is None:
            raise SystemExit(f"stateEntries: {path}: entry '{key}' has unknown kind {kind}")
        pos += size
        if pos > len(data) - 8:
            raise SystemExit(f"stateEntries: {path}: entry '{key}' runs past the end")
        out.append((key, KINDS[kind], count))
    return out


if __name__ == "__main__":
    if len(sys.argv) not in (2, 3):
        raise SystemExit(__doc__)
    prefix = sys.argv[2] if len(sys.argv) == 3 else ""
    for key, kind, count in entries(sys.argv[1]):
        if key.startswith(prefix):
            print(key, kind, count)
