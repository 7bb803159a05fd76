// VTU output of a particle set and the ParaView .pvd collection that ties the steps of a run
// into one time series.
//
// This header deliberately includes no VTK header: code that writes output only needs this file
// and links OpenFVP::core (VTK is a private dependency). It is only usable when the library was
// built with VTK (OPENFVP_WITH_VTK).
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace fvp {

class ParticleSet;

/// Write `particles` as a VTK XML unstructured grid (.vtu): one VTK_VERTEX cell per particle,
/// the points are the "position" field (z = 0 in 2D), the point data are the fields.
///
/// Fields written: if `selectedFields` is empty, every field whose `flags.write` is true; else
/// exactly the named fields (whatever their write flag), in the order given (duplicates are
/// ignored). "position" is always written, as the points, never duplicated as point data.
/// Real -> Float64 (1 component), Vector -> Float64 (3 components, z = 0 in 2D),
/// Int32 -> Int32, Int64 -> Int64; values are copied bit for bit. The time is stored as the
/// field-data array "TimeValue" (one Float64), which ParaView shows as the dataset time.
///
/// The file is raw binary appended data (zlib-compressed blocks, UInt64 headers, Int64
/// connectivity). It is written to a hidden temporary file in the same directory and renamed
/// over `file`, so a reader or a crash never sees a half-written file. The parent directory is
/// created if needed. An empty set gives a valid file with zero points.
///
/// Throws fvp::InputError if a selected field does not exist (the message lists the fields),
/// fvp::InternalError if the set has no Vector field "position", fvp::IoError if the file
/// cannot be written.
void writeVtu(const std::filesystem::path& file, const ParticleSet& particles, double time,
              const std::vector<std::string>& selectedFields = {});

/// A ParaView collection file (.pvd) listing (time, .vtu file) pairs of one time series.
///
/// Entries are kept sorted by time; a time appears at most once and a file at most once (adding
/// either again replaces the old entry). File names are stored relative to the directory of the
/// .pvd file, with forward slashes, so the output directory can be moved as a whole.
///
/// Restart: `auto pvd = PvdCollection::read(p); pvd.truncateFrom(restartTime);` keeps the steps
/// written before the restart time and drops the ones the restarted run will write again.
class PvdCollection {
public:
    struct Entry {
        double time = 0.0;
        std::filesystem::path file; ///< relative to the directory of the .pvd file
    };

    explicit PvdCollection(std::filesystem::path pvdFile);

    /// Add (or replace) the dataset for `time`. `vtuFile` is a path as it would be opened by
    /// this process (absolute, or relative to the working directory: the same path that was
    /// given to writeVtu); it is stored relative to the .pvd directory. Throws
    /// fvp::InternalError for a non-finite time.
    void add(double time, const std::filesystem::path& vtuFile);

    /// Drop every entry with time >= t.
    void truncateFrom(double t);

    /// Write the .pvd file atomically (temporary file + rename); creates the parent directory.
    /// Throws fvp::IoError on failure.
    void write() const;

    /// Read a .pvd file (normally one written by write()). The parser is tolerant: it takes
    /// every <DataSet .../> element with a parseable finite `timestep` and a non-empty `file`
    /// attribute, in either quote style, ignores comments and everything else, and accepts a
    /// truncated file (the complete entries are kept). Entries are sorted by time; for equal
    /// times the last one wins. Throws fvp::IoError if the file cannot be opened; a caller that
    /// may start a new series uses `exists(p) ? PvdCollection::read(p) : PvdCollection(p)`.
    static PvdCollection read(const std::filesystem::path& pvdFile);

    const std::filesystem::path& file() const { return pvdFile_; }
    const std::vector<Entry>& entries() const { return entries_; }
    std::size_t size() const { return entries_.size(); }
    bool empty() const { return entries_.empty(); }

private:
    void insert(double time, std::filesystem::path relativeFile);

    std::filesystem::path pvdFile_;
    std::vector<Entry> entries_; ///< sorted by time, unique times and files
};

} // namespace fvp
