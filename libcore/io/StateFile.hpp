// The native state file: binary, versioned, checksummed and lossless, so that a restart from it
// continues bit for bit as if the run had never stopped.
//
// Layout (format version 1; all integers in the byte order of the writing machine, which the
// endianness marker records; a reader on a machine of the other byte order refuses the file):
//
//   offset  size  content
//   0       8     magic 0x89 'F' 'V' 'P' '\r' '\n' 0x1A '\n'
//   8       4     u32 format version (= 1)
//   12      4     u32 endianness marker 0x01020304
//   16      8     u64 entry count N
//   24      ...   N entries, each:
//                   u32 key length L, L key bytes (UTF-8, not terminated),
//                   u8 kind (StateKind), u64 element count C, payload
//   end-8   8     u64 CRC-64/XZ of every byte before it
//
// Payloads: Real/Int: C = 1, 8 bytes (IEEE-754 binary64 bits / two's complement int64);
// String/Bytes: C bytes; Reals/Ints: 8*C bytes; Int32s: 4*C bytes. Doubles are copied as raw
// bytes, so NaN payloads, signed zeros and denormals survive.
//
// Particle sets (putParticles / getParticles) are stored as ordinary entries under a prefix P:
//   "P@count" Int, "P@dim" Int, "P@fields" String (restart field names, '\n'-separated), and for
//   every restart field F: "P/F" (Reals, Ints or Int32s; a Vector field is dim Reals per
//   particle, x y [z] interleaved), "P/F@type" String ("real", "vector", "int32", "int64"),
//   "P/F@unit" String.
#pragma once

#include "libcore/particles/ParticleSet.hpp"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace fvp {

/// What an entry of a state file holds. The values are part of the file format.
enum class StateKind : std::uint8_t {
    Real = 1,   ///< one double
    Int = 2,    ///< one int64
    String = 3, ///< bytes of a string
    Reals = 4,  ///< array of double
    Ints = 5,   ///< array of int64
    Int32s = 6, ///< array of int32
    Bytes = 7,  ///< opaque bytes
};

const char* toString(StateKind kind);

/// Current (and newest readable) state file format version.
inline constexpr std::uint32_t stateFormatVersion = 1;

/// CRC-64/XZ (ECMA-182 polynomial, reflected, init and xorout all ones). Chainable:
/// crc64(b, crc64(a)) == crc64(a followed by b). crc64("123456789") == 0x995DC9BBDF1939FA.
std::uint64_t crc64(std::span<const std::byte> data, std::uint64_t previous = 0);

/// Durability helpers (POSIX fsync). IoError on failure; syncDirectory tolerates file systems
/// that cannot fsync a directory.
void syncFile(const std::filesystem::path& file);
void syncDirectory(const std::filesystem::path& dir);

/// Collects named entries and writes them as one state file. The writer copies the data it is
/// given, so the sources may change or go away before write().
class StateWriter {
public:
    void put(const std::string& key, double value);
    void put(const std::string& key, std::int64_t value);
    void put(const std::string& key, int value) { put(key, static_cast<std::int64_t>(value)); }
    void put(const std::string& key, const std::string& value);
    void put(const std::string& key, const char* value) { put(key, std::string(value)); }
    void put(const std::string& key, std::span<const double> values);
    void put(const std::string& key, std::span<const std::int64_t> values);
    void put(const std::string& key, std::span<const std::int32_t> values);
    void putBytes(const std::string& key, std::span<const std::byte> bytes);

    /// Store the particle count and every field with flags.restart (name, type, unit, data).
    void putParticles(const std::string& prefix, const ParticleSet& particles);

    bool has(const std::string& key) const { return keySet_.count(key) != 0; }
    std::size_t size() const { return entries_.size(); }

    /// Write atomically: to "<file>.tmp" in the same directory, fsync, rename over <file>,
    /// fsync the directory. On failure the temporary is removed and <file> is untouched.
    void write(const std::filesystem::path& file) const;

private:
    struct Entry {
        std::string key;
        StateKind kind;
        std::uint64_t count;
        std::vector<std::byte> payload;
    };
    void add(const std::string& key, StateKind kind, std::uint64_t count, const void* data,
             std::size_t bytes);

    std::vector<Entry> entries_;
    std::unordered_set<std::string> keySet_;
};

/// A state file read and verified completely in memory.
class StateReader {
public:
    /// Read and verify magic, version, endianness, sizes and checksum. IoError when the file
    /// cannot be read, is not a state file, is newer than this build, or is truncated/corrupt.
    static StateReader read(const std::filesystem::path& file);
    /// The same checks on the bytes of a state file already in memory; `file` names it in
    /// errors. (read() is readWholeFile + parse; the fuzz target tests/fuzz/fuzzStateReader.cpp
    /// calls this directly.)
    static StateReader parse(std::vector<std::byte> data, const std::filesystem::path& file);

    const std::filesystem::path& file() const { return file_; }

    bool has(const std::string& key) const { return slots_.count(key) != 0; }
    /// Keys in file (= insertion) order.
    const std::vector<std::string>& keys() const { return keys_; }
    /// Kind and element count of an entry (IoError when missing).
    StateKind kind(const std::string& key) const;
    std::uint64_t count(const std::string& key) const;

    // A missing key or an entry of another kind is an IoError naming the key and the file.
    double getReal(const std::string& key) const;
    std::int64_t getInt(const std::string& key) const;
    std::string getString(const std::string& key) const;
    std::vector<double> getReals(const std::string& key) const;
    std::vector<std::int64_t> getInts(const std::string& key) const;
    std::vector<std::int32_t> getInt32s(const std::string& key) const;
    std::vector<std::byte> getBytes(const std::string& key) const;

    /// Resize `particles` to the stored count and fill every stored field. Stored fields the set
    /// has not registered are added with their stored type and unit (restart and write on).
    /// IoError when a registered restart field is missing from the file, a stored field has
    /// another type than the registered one, or the entries are inconsistent. The set is not
    /// modified when an error is thrown.
    void getParticles(const std::string& prefix, ParticleSet& particles) const;

private:
    struct Slot {
        StateKind kind;
        std::uint64_t count;
        std::size_t offset; ///< payload offset in data_
    };
    StateReader() = default;
    const Slot& slot(const std::string& key, StateKind expected) const;
    [[noreturn]] void fail(const std::string& what, const std::string& hint) const;

    std::filesystem::path file_;
    std::vector<std::byte> data_;
    std::unordered_map<std::string, Slot> slots_;
    std::vector<std::string> keys_;
};

} // namespace fvp
