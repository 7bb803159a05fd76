#include "libcore/vtk/VtuWriter.hpp"

#include "libcore/error/Error.hpp"
#include "libcore/particles/ParticleSet.hpp"

#include <fmt/format.h>

#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCellType.h>
#include <vtkCommand.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <algorithm>
#include <atomic>
#include <bit>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <random>
#include <string_view>
#include <system_error>
#include <type_traits>

namespace fvp {

namespace fs = std::filesystem;

namespace {

static_assert(dim >= 1 && dim <= 3, "VTU output stores at most three coordinates");
static_assert(sizeof(int) == sizeof(std::int32_t), "vtkIntArray must hold 32-bit integers");
static_assert(sizeof(vtkTypeInt64) == sizeof(std::int64_t));

// ------------------------------------------------------------------------------------------
// Atomic file replacement

/// A hidden temporary file next to `target`; removed on destruction unless committed.
class TempFile {
public:
    explicit TempFile(const fs::path& target) : target_(target), path_(makeName(target)) {}
    TempFile(const TempFile&) = delete;
    TempFile& operator=(const TempFile&) = delete;
    ~TempFile() {
        if (!committed_) {
            std::error_code ec;
            fs::remove(path_, ec);
        }
    }

    const fs::path& path() const { return path_; }

    /// Rename the temporary file over the target (atomic on POSIX file systems).
    void commit() {
        std::error_code ec;
        fs::rename(path_, target_, ec);
        if (ec)
            throw IoError(fmt::format("cannot rename '{}' to '{}': {}", path_.string(),
                                      target_.string(), ec.message()),
                          target_.string(),
                          "check that the target is not a directory and that the directory is "
                          "writable");
        committed_ = true;
    }

private:
    static fs::path makeName(const fs::path& target) {
        static std::atomic<std::uint64_t> counter{0};
        static const std::uint64_t salt = [] {
            std::random_device rd;
            return (static_cast<std::uint64_t>(rd()) << 32) ^ static_cast<std::uint64_t>(rd());
        }();
        const std::uint64_t k = counter.fetch_add(1, std::memory_order_relaxed);
        fs::path name = target.parent_path();
        name /= fmt::format(".{}.tmp{:016x}{}", target.filename().string(), salt, k);
        return name;
    }

    fs::path target_;
    fs::path path_;
    bool committed_ = false;
};

void ensureParentDirectory(const fs::path& file) {
    const fs::path parent = file.parent_path();
    if (parent.empty())
        return;
    std::error_code ec;
    if (fs::is_directory(parent, ec))
        return;
    fs::create_directories(parent, ec);
    if (ec)
        throw IoError(
            fmt::format("cannot create output directory '{}': {}", parent.string(), ec.message()),
            file.string(), "check the output path and the directory permissions");
}

// ------------------------------------------------------------------------------------------
// VTU

template <class Array>
vtkSmartPointer<Array> newArray(const std::string& name, int components, vtkIdType tuples) {
    auto a = vtkSmartPointer<Array>::New();
    a->SetName(name.c_str());
    a->SetNumberOfComponents(components);
    a->SetNumberOfTuples(tuples);
    return a;
}

vtkSmartPointer<vtkDataArray> toVtkArray(const ParticleSet::Field& f, vtkIdType n) {
    return std::visit(
        [&](const auto& vec) -> vtkSmartPointer<vtkDataArray> {
            using T = typename std::decay_t<decltype(vec)>::value_type;
            if constexpr (std::is_same_v<T, double>) {
                auto a = newArray<vtkDoubleArray>(f.info.name, 1, n);
                std::copy(vec.begin(), vec.end(), a->GetPointer(0));
                return a;
            } else if constexpr (std::is_same_v<T, Vector>) {
                auto a = newArray<vtkDoubleArray>(f.info.name, 3, n);
                double* out = a->GetPointer(0);
                for (const Vector& v : vec) {
                    for (int c = 0; c < 3; ++c)
                        *out++ = c < dim ? v[c] : 0.0;
                }
                return a;
            } else if constexpr (std::is_same_v<T, std::int32_t>) {
                auto a = newArray<vtkIntArray>(f.info.name, 1, n);
                std::copy(vec.begin(), vec.end(), a->GetPointer(0));
                return a;
            } else {
                static_assert(std::is_same_v<T, std::int64_t>);
                auto a = newArray<vtkTypeInt64Array>(f.info.name, 1, n);
                std::copy(vec.begin(), vec.end(), a->GetPointer(0));
                return a;
            }
        },
        f.data);
}

std::string fieldList(const ParticleSet& particles) {
    std::string names;
    for (const auto& f : particles.fields())
        names += fmt::format("{}{} ({})", names.empty() ? "" : ", ", f->info.name,
                             toString(f->info.type));
    return names.empty() ? std::string("none") : names;
}

std::vector<const ParticleSet::Field*> fieldsToWrite(const fs::path& file,
                                                     const ParticleSet& particles,
                                                     const std::vector<std::string>& selected) {
    std::vector<const ParticleSet::Field*> out;
    if (selected.empty()) {
        for (const auto& f : particles.fields())
            if (f->info.flags.write && f->info.name != field::position)
                out.push_back(f.get());
        return out;
    }
    for (const std::string& name : selected) {
        if (!particles.has(name))
            throw Error(fmt::format("unknown particle field '{}' selected for VTU output", name),
                        file.string(),
                        fmt::format("choose among the available fields: {}", fieldList(particles)));
        if (name == field::position)
            continue; // always written, as the points
        const ParticleSet::Field* f = &particles.field(name);
        if (std::find(out.begin(), out.end(), f) == out.end())
            out.push_back(f);
    }
    return out;
}

/// Text for vtkErrorCode::ErrorIds (the VTK function lives in VTK::CommonMisc, which we do not
/// link); 0 is "no error".
std::string vtkErrorText(unsigned long code) {
    switch (code) {
    case 0:
        return {};
    case 20001:
        return "file not found";
    case 20002:
        return "cannot open file";
    case 20003:
        return "unrecognised file type";
    case 20004:
        return "premature end of file";
    case 20005:
        return "file format error";
    case 20006:
        return "no file name";
    case 20007:
        return "out of disk space";
    default:
        return fmt::format("VTK error code {}", code);
    }
}

void captureVtkError(vtkObject*, unsigned long, void* clientData, void* callData) {
    auto* text = static_cast<std::string*>(clientData);
    if (callData) {
        if (!text->empty())
            *text += "; ";
        std::string msg = static_cast<const char*>(callData);
        while (!msg.empty() && (msg.back() == '\n' || msg.back() == ' '))
            msg.pop_back();
        *text += msg;
    }
}

// ------------------------------------------------------------------------------------------
// PVD

std::string xmlEscape(std::string_view s) {
    std::string out;
    out.reserve(s.size());
    for (char c : s) {
        switch (c) {
        case '&':
            out += "&amp;";
            break;
        case '<':
            out += "&lt;";
            break;
        case '>':
            out += "&gt;";
            break;
        case '"':
            out += "&quot;";
            break;
        case '\'':
            out += "&apos;";
            break;
        default:
            out += c;
        }
    }
    return out;
}

void appendUtf8(std::string& out, std::uint32_t cp) {
    if (cp < 0x80) {
        out += static_cast<char>(cp);
    } else if (cp < 0x800) {
        out += static_cast<char>(0xC0 | (cp >> 6));
        out += static_cast<char>(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
        out += static_cast<char>(0xE0 | (cp >> 12));
        out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (cp & 0x3F));
    } else if (cp < 0x110000) {
        out += static_cast<char>(0xF0 | (cp >> 18));
        out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
        out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (cp & 0x3F));
    }
}

/// Resolve the predefined and numeric character references; anything else is kept verbatim.
std::string xmlUnescape(std::string_view s) {
    std::string out;
    out.reserve(s.size());
    std::size_t i = 0;
    while (i < s.size()) {
        if (s[i] != '&') {
            out += s[i++];
            continue;
        }
        const std::size_t semi = s.find(';', i);
        if (semi == std::string_view::npos || semi - i > 10) {
            out += s[i++];
            continue;
        }
        const std::string_view ref = s.substr(i + 1, semi - i - 1);
        bool ok = true;
        if (ref == "amp")
            out += '&';
        else if (ref == "lt")
            out += '<';
        else if (ref == "gt")
            out += '>';
        else if (ref == "quot")
            out += '"';
        else if (ref == "apos")
            out += '\'';
        else if (ref.size() > 1 && ref[0] == '#') {
            const bool hex = ref[1] == 'x' || ref[1] == 'X';
            const std::string_view digits = ref.substr(hex ? 2 : 1);
            std::uint32_t cp = 0;
            const auto [end, ec] =
                std::from_chars(digits.data(), digits.data() + digits.size(), cp, hex ? 16 : 10);
            ok = ec == std::errc{} && end == digits.data() + digits.size() && !digits.empty();
            if (ok)
                appendUtf8(out, cp);
        } else {
            ok = false;
        }
        if (ok) {
            i = semi + 1;
        } else {
            out += s[i++];
        }
    }
    return out;
}

bool isSpace(char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

std::string_view trim(std::string_view s) {
    while (!s.empty() && isSpace(s.front()))
        s.remove_prefix(1);
    while (!s.empty() && isSpace(s.back()))
        s.remove_suffix(1);
    return s;
}

bool parseDouble(std::string_view s, double& value) {
    s = trim(s);
    if (!s.empty() && s.front() == '+')
        s.remove_prefix(1);
    if (s.empty())
        return false;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    return ec == std::errc{} && end == s.data() + s.size() && std::isfinite(value);
}

/// The attributes of one start tag (the text between the element name and '>').
std::vector<std::pair<std::string, std::string>> parseAttributes(std::string_view tag) {
    std::vector<std::pair<std::string, std::string>> attrs;
    std::size_t i = 0;
    const auto isNameChar = [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == ':' || c == '-' ||
               c == '.';
    };
    while (i < tag.size()) {
        while (i < tag.size() && !isNameChar(tag[i]))
            ++i;
        const std::size_t nameBegin = i;
        while (i < tag.size() && isNameChar(tag[i]))
            ++i;
        const std::string_view name = tag.substr(nameBegin, i - nameBegin);
        while (i < tag.size() && isSpace(tag[i]))
            ++i;
        if (i >= tag.size() || tag[i] != '=')
            continue;
        ++i;
        while (i < tag.size() && isSpace(tag[i]))
            ++i;
        if (i >= tag.size() || (tag[i] != '"' && tag[i] != '\''))
            continue;
        const char quote = tag[i++];
        const std::size_t close = tag.find(quote, i);
        if (close == std::string_view::npos)
            break;
        attrs.emplace_back(std::string(name), xmlUnescape(tag.substr(i, close - i)));
        i = close + 1;
    }
    return attrs;
}

/// Absolute, normalised, with symbolic links in the existing part resolved.
fs::path normalisedAbsolute(const fs::path& p) {
    std::error_code ec;
    fs::path abs = fs::absolute(p, ec);
    if (ec)
        abs = p;
    fs::path canon = fs::weakly_canonical(abs, ec);
    return ec ? abs.lexically_normal() : canon;
}

} // namespace

// ----------------------------------------------------------------------------------------------

void writeVtu(const fs::path& file, const ParticleSet& particles, double time,
              const std::vector<std::string>& selectedFields) {
    FVP_CHECK(particles.has(field::position) &&
                  particles.field(field::position).info.type == FieldType::Vec,
              InternalError("the particle set has no vector field 'position'", file.string(),
                            "register the position field before writing VTU output"));
    const std::vector<const ParticleSet::Field*> fields =
        fieldsToWrite(file, particles, selectedFields);

    const auto n = static_cast<vtkIdType>(particles.size());

    // Points.
    auto coords = vtkSmartPointer<vtkDoubleArray>::New();
    coords->SetNumberOfComponents(3);
    coords->SetNumberOfTuples(n);
    {
        double* out = coords->GetPointer(0);
        for (const Vector& x : particles.get<Vector>(field::position))
            for (int c = 0; c < 3; ++c)
                *out++ = c < dim ? x[c] : 0.0;
    }
    auto points = vtkSmartPointer<vtkPoints>::New();
    points->SetDataTypeToDouble();
    points->SetData(coords);

    // One vertex cell per particle.
    auto offsets = vtkSmartPointer<vtkIdTypeArray>::New();
    offsets->SetNumberOfValues(n + 1);
    auto connectivity = vtkSmartPointer<vtkIdTypeArray>::New();
    connectivity->SetNumberOfValues(n);
    for (vtkIdType i = 0; i < n; ++i) {
        offsets->SetValue(i, i);
        connectivity->SetValue(i, i);
    }
    offsets->SetValue(n, n);
    auto cells = vtkSmartPointer<vtkCellArray>::New();
    cells->SetData(offsets, connectivity);

    auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
    grid->SetPoints(points);
    grid->SetCells(VTK_VERTEX, cells);

    for (const ParticleSet::Field* f : fields)
        grid->GetPointData()->AddArray(toVtkArray(*f, n));

    auto timeValue = vtkSmartPointer<vtkDoubleArray>::New();
    timeValue->SetName("TimeValue");
    timeValue->SetNumberOfComponents(1);
    timeValue->SetNumberOfTuples(1);
    timeValue->SetValue(0, time);
    grid->GetFieldData()->AddArray(timeValue);

    ensureParentDirectory(file);
    TempFile tmp(file);

    std::string vtkErrors;
    auto onError = vtkSmartPointer<vtkCallbackCommand>::New();
    onError->SetCallback(&captureVtkError);
    onError->SetClientData(&vtkErrors);

    auto writer = vtkSmartPointer<vtkXMLUnstructuredGridWriter>::New();
    writer->AddObserver(vtkCommand::ErrorEvent, onError);
    writer->SetFileName(tmp.path().string().c_str());
    writer->SetInputData(grid);
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();
    writer->SetHeaderTypeToUInt64();
    writer->SetIdTypeToInt64();
    writer->SetCompressorTypeToZLib();
    const int ok = writer->Write();
    const unsigned long code = writer->GetErrorCode();
    if (!ok || code != 0 || !vtkErrors.empty()) {
        std::string detail = vtkErrorText(code);
        if (!vtkErrors.empty())
            detail += (detail.empty() ? "" : ": ") + vtkErrors;
        throw IoError(fmt::format("cannot write VTU file '{}'{}{}", file.string(),
                                  detail.empty() ? "" : ": ", detail),
                      fmt::format("time {:.9g} s, {} particles", time, particles.size()),
                      "check that the output directory is writable and the disk is not full");
    }
    tmp.commit();
}

// ----------------------------------------------------------------------------------------------

PvdCollection::PvdCollection(fs::path pvdFile) : pvdFile_(std::move(pvdFile)) {}

void PvdCollection::insert(double time, fs::path relativeFile) {
    std::erase_if(entries_, [&](const Entry& e) { return e.file == relativeFile; });
    auto it = std::lower_bound(entries_.begin(), entries_.end(), time,
                               [](const Entry& e, double t) { return e.time < t; });
    if (it != entries_.end() && it->time == time)
        it->file = std::move(relativeFile);
    else
        entries_.insert(it, Entry{time, std::move(relativeFile)});
}

void PvdCollection::add(double time, const fs::path& vtuFile) {
    FVP_CHECK(std::isfinite(time),
              InternalError(
                  fmt::format("non-finite time {} for the VTU file '{}'", time, vtuFile.string()),
                  pvdFile_.string()));
    const fs::path vtu = normalisedAbsolute(vtuFile);
    fs::path rel = vtu.lexically_relative(normalisedAbsolute(pvdFile_).parent_path());
    insert(time, rel.empty() ? vtu : rel);
}

void PvdCollection::truncateFrom(double t) {
    std::erase_if(entries_, [t](const Entry& e) { return e.time >= t; });
}

void PvdCollection::write() const {
    std::string text =
        fmt::format("<?xml version=\"1.0\"?>\n"
                    "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"{}\">\n"
                    "  <Collection>\n",
                    std::endian::native == std::endian::big ? "BigEndian" : "LittleEndian");
    for (const Entry& e : entries_)
        text += fmt::format("    <DataSet timestep=\"{}\" group=\"\" part=\"0\" file=\"{}\"/>\n",
                            e.time, xmlEscape(e.file.generic_string()));
    text += "  </Collection>\n</VTKFile>\n";

    ensureParentDirectory(pvdFile_);
    TempFile tmp(pvdFile_);
    {
        std::ofstream out(tmp.path(), std::ios::binary | std::ios::trunc);
        out.write(text.data(), static_cast<std::streamsize>(text.size()));
        out.close();
        if (!out)
            throw IoError(
                fmt::format("cannot write the ParaView collection file '{}'", pvdFile_.string()),
                tmp.path().string(),
                "check that the output directory is writable and the disk is not full");
    }
    tmp.commit();
}

PvdCollection PvdCollection::read(const fs::path& pvdFile) {
    std::ifstream in(pvdFile, std::ios::binary);
    if (!in)
        throw IoError(
            fmt::format("cannot open the ParaView collection file '{}'", pvdFile.string()),
            pvdFile.string(), "check that the file exists and is readable");
    std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    if (in.bad())
        throw IoError(
            fmt::format("cannot read the ParaView collection file '{}'", pvdFile.string()),
            pvdFile.string(), "check that the file is readable");

    // Blank out comments (an unterminated one runs to the end of the file).
    for (std::size_t pos = text.find("<!--"); pos != std::string::npos;
         pos = text.find("<!--", pos)) {
        const std::size_t end = text.find("-->", pos + 4);
        const std::size_t stop = end == std::string::npos ? text.size() : end + 3;
        std::fill(text.begin() + static_cast<std::ptrdiff_t>(pos),
                  text.begin() + static_cast<std::ptrdiff_t>(stop), ' ');
        pos = stop;
    }

    PvdCollection pvd(pvdFile);
    constexpr std::string_view open = "<DataSet";
    for (std::size_t pos = text.find(open); pos != std::string::npos; pos = text.find(open, pos)) {
        const std::size_t attrBegin = pos + open.size();
        if (attrBegin < text.size() && !isSpace(text[attrBegin]) && text[attrBegin] != '/' &&
            text[attrBegin] != '>') {
            pos = attrBegin; // another element whose name starts with "DataSet"
            continue;
        }
        const std::size_t close = text.find('>', attrBegin);
        if (close == std::string::npos)
            break; // truncated tag at the end of the file
        double time = 0.0;
        bool hasTime = false;
        std::string file;
        for (const auto& [name, value] :
             parseAttributes(std::string_view(text).substr(attrBegin, close - attrBegin))) {
            if (name == "timestep")
                hasTime = parseDouble(value, time);
            else if (name == "file")
                file = value;
        }
        if (hasTime && !trim(file).empty())
            pvd.insert(time, fs::path(std::string(trim(file))).lexically_normal());
        pos = close + 1;
    }
    return pvd;
}

} // namespace fvp
