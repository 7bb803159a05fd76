// VTU writer and ParaView collection: everything written is read back with VTK's own readers.
#ifdef OPENFVP_WITH_VTK

#include "libcore/error/Error.hpp"
#include "libcore/particles/ParticleSet.hpp"
#include "libcore/vtk/VtuWriter.hpp"

#include <gtest/gtest.h>

#include <vtkAOSDataArrayTemplate.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>
#include <vtkType.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using fvp::FieldFlags;
using fvp::ParticleSet;
using fvp::Vector;

namespace {

constexpr std::size_t nParticles = 9;

bool sameBits(double a, double b) {
    return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

/// Particles whose values exercise the bit-exact round trip (signed zero, subnormals, extremes).
ParticleSet makeParticles(int step) {
    ParticleSet p;
    p.resize(static_cast<fvp::Label>(nParticles));
    auto& x = p.add<Vector>(fvp::field::position, "m");
    auto& u = p.add<Vector>(fvp::field::velocity, "m/s");
    auto& pr = p.add<double>(fvp::field::pressure, "Pa");
    auto& type = p.add<std::int32_t>(fvp::field::type, "-");
    auto& body = p.add<std::int64_t>(fvp::field::bodyId, "-");
    auto& scratch = p.add<double>("scratch", "-", FieldFlags{.restart = false, .write = false});

    const double specials[] = {0.0,
                               -0.0,
                               0.1,
                               1.0 / 3.0,
                               -1.0e-300,
                               std::numeric_limits<double>::denorm_min(),
                               std::numeric_limits<double>::max(),
                               -std::numeric_limits<double>::min(),
                               3.141592653589793};
    const std::int32_t types[] = {0,
                                  1,
                                  2,
                                  -1,
                                  std::numeric_limits<std::int32_t>::max(),
                                  std::numeric_limits<std::int32_t>::min(),
                                  7,
                                  42,
                                  -42};
    const std::int64_t bodies[] = {-1,
                                   0,
                                   1,
                                   std::numeric_limits<std::int64_t>::max(),
                                   std::numeric_limits<std::int64_t>::min(),
                                   (std::int64_t{1} << 53) + 1,
                                   -(std::int64_t{1} << 40),
                                   123456789012345,
                                   5};
    std::mt19937_64 rng(static_cast<std::uint64_t>(step) + 17);
    std::uniform_real_distribution<double> uni(-1.0, 1.0);
    for (std::size_t i = 0; i < nParticles; ++i) {
        x[i] = Vector(uni(rng) + step, specials[(i + static_cast<std::size_t>(step)) % 9]);
        u[i] = Vector(specials[i], uni(rng));
        pr[i] = uni(rng) * 1.0e5 + specials[(i + 3) % 9];
        type[i] = types[(i + static_cast<std::size_t>(step)) % 9] ^ step; // no overflow
        body[i] = bodies[(i + static_cast<std::size_t>(step)) % 9];
        scratch[i] = 99.0;
    }
    return p;
}

vtkSmartPointer<vtkUnstructuredGrid> readVtu(const fs::path& file) {
    auto reader = vtkSmartPointer<vtkXMLUnstructuredGridReader>::New();
    reader->SetFileName(file.string().c_str());
    reader->Update();
    EXPECT_EQ(reader->GetErrorCode(), 0UL) << file;
    vtkSmartPointer<vtkUnstructuredGrid> grid = reader->GetOutput();
    return grid;
}

std::string slurp(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// The XML part of a .vtu, before the raw appended bytes.
std::string xmlHeader(const fs::path& file) {
    const std::string text = slurp(file);
    const auto pos = text.find("<AppendedData");
    return pos == std::string::npos ? text : text.substr(0, pos + 64);
}

template <class T> vtkAOSDataArrayTemplate<T>* arrayAs(vtkDataArray* a) {
    return vtkArrayDownCast<vtkAOSDataArrayTemplate<T>>(a);
}

void expectDoubleArray(vtkDataArray* a, const std::vector<double>& ref) {
    ASSERT_NE(a, nullptr);
    EXPECT_EQ(a->GetDataType(), VTK_DOUBLE);
    ASSERT_EQ(a->GetNumberOfComponents(), 1);
    ASSERT_EQ(a->GetNumberOfTuples(), static_cast<vtkIdType>(ref.size()));
    auto* d = arrayAs<double>(a);
    ASSERT_NE(d, nullptr);
    for (std::size_t i = 0; i < ref.size(); ++i)
        EXPECT_TRUE(sameBits(d->GetValue(static_cast<vtkIdType>(i)), ref[i])) << "particle " << i;
}

void expectVectorArray(vtkDataArray* a, const std::vector<Vector>& ref) {
    ASSERT_NE(a, nullptr);
    EXPECT_EQ(a->GetDataType(), VTK_DOUBLE);
    ASSERT_EQ(a->GetNumberOfComponents(), 3);
    ASSERT_EQ(a->GetNumberOfTuples(), static_cast<vtkIdType>(ref.size()));
    auto* d = arrayAs<double>(a);
    ASSERT_NE(d, nullptr);
    for (std::size_t i = 0; i < ref.size(); ++i) {
        const auto t = static_cast<vtkIdType>(i);
        EXPECT_TRUE(sameBits(d->GetTypedComponent(t, 0), ref[i].x())) << "particle " << i;
        EXPECT_TRUE(sameBits(d->GetTypedComponent(t, 1), ref[i].y())) << "particle " << i;
        EXPECT_TRUE(sameBits(d->GetTypedComponent(t, 2), 0.0)) << "particle " << i;
    }
}

void expectInt32Array(vtkDataArray* a, const std::vector<std::int32_t>& ref) {
    ASSERT_NE(a, nullptr);
    EXPECT_EQ(a->GetDataTypeSize(), 4);
    ASSERT_EQ(a->GetNumberOfComponents(), 1);
    ASSERT_EQ(a->GetNumberOfTuples(), static_cast<vtkIdType>(ref.size()));
    auto* d = arrayAs<int>(a);
    ASSERT_NE(d, nullptr);
    for (std::size_t i = 0; i < ref.size(); ++i)
        EXPECT_EQ(d->GetValue(static_cast<vtkIdType>(i)), ref[i]) << "particle " << i;
}

void expectInt64Array(vtkDataArray* a, const std::vector<std::int64_t>& ref) {
    ASSERT_NE(a, nullptr);
    EXPECT_EQ(a->GetDataType(), VTK_TYPE_INT64);
    ASSERT_EQ(a->GetNumberOfComponents(), 1);
    ASSERT_EQ(a->GetNumberOfTuples(), static_cast<vtkIdType>(ref.size()));
    auto* d = arrayAs<vtkTypeInt64>(a);
    ASSERT_NE(d, nullptr);
    for (std::size_t i = 0; i < ref.size(); ++i)
        EXPECT_EQ(d->GetValue(static_cast<vtkIdType>(i)), ref[i]) << "particle " << i;
}

void expectPoints(vtkUnstructuredGrid* grid, const std::vector<Vector>& x) {
    ASSERT_EQ(grid->GetNumberOfPoints(), static_cast<vtkIdType>(x.size()));
    ASSERT_EQ(grid->GetNumberOfCells(), static_cast<vtkIdType>(x.size()));
    for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
        EXPECT_EQ(grid->GetCellType(c), VTK_VERTEX);
    if (x.empty())
        return;
    vtkDataArray* pts = grid->GetPoints()->GetData();
    EXPECT_EQ(pts->GetDataType(), VTK_DOUBLE);
    ASSERT_EQ(pts->GetNumberOfComponents(), 3);
    auto* d = arrayAs<double>(pts);
    ASSERT_NE(d, nullptr);
    for (std::size_t i = 0; i < x.size(); ++i) {
        const auto t = static_cast<vtkIdType>(i);
        EXPECT_TRUE(sameBits(d->GetTypedComponent(t, 0), x[i].x())) << "particle " << i;
        EXPECT_TRUE(sameBits(d->GetTypedComponent(t, 1), x[i].y())) << "particle " << i;
        EXPECT_TRUE(sameBits(d->GetTypedComponent(t, 2), 0.0)) << "particle " << i;
    }
}

void expectTimeValue(vtkUnstructuredGrid* grid, double time) {
    vtkDataArray* a = grid->GetFieldData()->GetArray("TimeValue");
    ASSERT_NE(a, nullptr);
    ASSERT_EQ(a->GetNumberOfTuples(), 1);
    ASSERT_EQ(a->GetNumberOfComponents(), 1);
    EXPECT_TRUE(sameBits(a->GetTuple1(0), time));
}

void expectAppendedBinary(const fs::path& file) {
    const std::string header = xmlHeader(file);
    EXPECT_NE(header.find("type=\"UnstructuredGrid\""), std::string::npos);
    EXPECT_NE(header.find("format=\"appended\""), std::string::npos);
    EXPECT_NE(header.find("<AppendedData encoding=\"raw\">"), std::string::npos);
    EXPECT_EQ(header.find("format=\"ascii\""), std::string::npos);
    EXPECT_EQ(header.find("format=\"binary\""), std::string::npos);
    EXPECT_NE(header.find("header_type=\"UInt64\""), std::string::npos);
}

/// Files in `dir` (recursively), as paths relative to it.
std::vector<std::string> listFiles(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& e : fs::recursive_directory_iterator(dir))
        if (e.is_regular_file())
            names.push_back(fs::relative(e.path(), dir).generic_string());
    std::sort(names.begin(), names.end());
    return names;
}

class VtkWriterTest : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        std::random_device rd;
        dir_ = fs::temp_directory_path() /
               ("openfvp_vtk_" + std::string(info->name()) + "_" + std::to_string(rd()));
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override {
        std::error_code ec;
        fs::remove_all(dir_, ec);
    }
    fs::path dir_;
};

} // namespace

TEST_F(VtkWriterTest, TimeSeriesRoundTripIsBitExact) {
    const double times[] = {0.0, 0.1 + 0.2, 1.0e-5};
    const fs::path pvdFile = dir_ / "particles.pvd";
    fvp::PvdCollection pvd(pvdFile);
    std::vector<fs::path> vtus;
    for (int step = 0; step < 3; ++step) {
        const ParticleSet p = makeParticles(step);
        const fs::path vtu = dir_ / "particles" / ("particles_" + std::to_string(step) + ".vtu");
        fvp::writeVtu(vtu, p, times[step]);
        pvd.add(times[step], vtu);
        pvd.write();
        vtus.push_back(vtu);
    }

    for (int step = 0; step < 3; ++step) {
        SCOPED_TRACE("step " + std::to_string(step));
        const ParticleSet p = makeParticles(step);
        const fs::path& vtu = vtus[static_cast<std::size_t>(step)];
        expectAppendedBinary(vtu);
        auto grid = readVtu(vtu);
        ASSERT_NE(grid, nullptr);
        expectPoints(grid, p.get<Vector>(fvp::field::position));
        vtkPointData* pd = grid->GetPointData();
        EXPECT_EQ(pd->GetNumberOfArrays(), 4); // velocity, pressure, type, bodyId
        expectVectorArray(pd->GetArray(fvp::field::velocity), p.get<Vector>(fvp::field::velocity));
        expectDoubleArray(pd->GetArray(fvp::field::pressure), p.get<double>(fvp::field::pressure));
        expectInt32Array(pd->GetArray(fvp::field::type), p.get<std::int32_t>(fvp::field::type));
        expectInt64Array(pd->GetArray(fvp::field::bodyId), p.get<std::int64_t>(fvp::field::bodyId));
        EXPECT_EQ(pd->GetAbstractArray("scratch"), nullptr) << "write=false field was written";
        EXPECT_EQ(pd->GetAbstractArray(fvp::field::position), nullptr)
            << "position belongs to the points only";
        expectTimeValue(grid, times[step]);
    }

    // No temporary files are left behind.
    EXPECT_EQ(listFiles(dir_),
              (std::vector<std::string>{"particles.pvd", "particles/particles_0.vtu",
                                        "particles/particles_1.vtu", "particles/particles_2.vtu"}));

    // The collection, parsed by VTK's XML parser: sorted by time, paths relative to the .pvd.
    auto parser = vtkSmartPointer<vtkXMLDataParser>::New();
    parser->SetFileName(pvdFile.string().c_str());
    ASSERT_EQ(parser->Parse(), 1);
    vtkXMLDataElement* root = parser->GetRootElement();
    ASSERT_NE(root, nullptr);
    EXPECT_STREQ(root->GetName(), "VTKFile");
    EXPECT_STREQ(root->GetAttribute("type"), "Collection");
    vtkXMLDataElement* collection = root->FindNestedElementWithName("Collection");
    ASSERT_NE(collection, nullptr);
    ASSERT_EQ(collection->GetNumberOfNestedElements(), 3);
    const int order[] = {0, 2, 1}; // 0 < 1e-5 < 0.3
    for (int k = 0; k < 3; ++k) {
        vtkXMLDataElement* ds = collection->GetNestedElement(k);
        EXPECT_STREQ(ds->GetName(), "DataSet");
        double t = -1.0;
        ASSERT_EQ(ds->GetScalarAttribute("timestep", t), 1);
        EXPECT_TRUE(sameBits(t, times[order[k]])) << t;
        const std::string file = ds->GetAttribute("file");
        EXPECT_EQ(file, "particles/particles_" + std::to_string(order[k]) + ".vtu");
        EXPECT_TRUE(fs::exists(pvdFile.parent_path() / file));
    }

    // And by our own reader.
    const auto back = fvp::PvdCollection::read(pvdFile);
    ASSERT_EQ(back.size(), 3U);
    for (std::size_t k = 0; k < 3; ++k) {
        EXPECT_TRUE(sameBits(back.entries()[k].time, times[order[k]]));
        EXPECT_EQ(back.entries()[k].file.generic_string(),
                  "particles/particles_" + std::to_string(order[k]) + ".vtu");
    }
}

TEST_F(VtkWriterTest, SelectedFieldsOnly) {
    const ParticleSet p = makeParticles(1);
    const fs::path vtu = dir_ / "selected.vtu";
    // "scratch" has write=false but is selected explicitly; "position" and duplicates are
    // harmless.
    fvp::writeVtu(vtu, p, 2.5, {"pressure", "scratch", "position", "pressure"});
    expectAppendedBinary(vtu);
    auto grid = readVtu(vtu);
    expectPoints(grid, p.get<Vector>(fvp::field::position));
    vtkPointData* pd = grid->GetPointData();
    ASSERT_EQ(pd->GetNumberOfArrays(), 2);
    EXPECT_STREQ(pd->GetArrayName(0), "pressure");
    EXPECT_STREQ(pd->GetArrayName(1), "scratch");
    expectDoubleArray(pd->GetArray("pressure"), p.get<double>(fvp::field::pressure));
    expectDoubleArray(pd->GetArray("scratch"), p.get<double>("scratch"));
    EXPECT_EQ(pd->GetAbstractArray(fvp::field::velocity), nullptr);
    expectTimeValue(grid, 2.5);

    // Only position: a point cloud without point data.
    fvp::writeVtu(vtu, p, 3.0, {"position"});
    grid = readVtu(vtu);
    expectPoints(grid, p.get<Vector>(fvp::field::position));
    EXPECT_EQ(grid->GetPointData()->GetNumberOfArrays(), 0);
    expectTimeValue(grid, 3.0);
}

TEST_F(VtkWriterTest, UnknownSelectedFieldListsTheAvailableOnes) {
    const ParticleSet p = makeParticles(0);
    const fs::path vtu = dir_ / "bad.vtu";
    try {
        fvp::writeVtu(vtu, p, 0.0, {"pressure", "vorticity"});
        FAIL() << "no error for an unknown field";
    } catch (const fvp::Error& e) {
        const std::string text = e.paragraph();
        EXPECT_NE(text.find("'vorticity'"), std::string::npos) << text;
        for (const char* name : {"position", "velocity", "pressure", "type", "bodyId", "scratch"})
            EXPECT_NE(e.hint().find(name), std::string::npos) << text;
    }
    EXPECT_FALSE(fs::exists(vtu));
    EXPECT_TRUE(listFiles(dir_).empty());
}

TEST_F(VtkWriterTest, EmptySetGivesAValidFile) {
    ParticleSet p = makeParticles(0);
    p.resize(0);
    const fs::path vtu = dir_ / "empty.vtu";
    fvp::writeVtu(vtu, p, 4.0);
    expectAppendedBinary(vtu);
    auto grid = readVtu(vtu);
    ASSERT_NE(grid, nullptr);
    EXPECT_EQ(grid->GetNumberOfPoints(), 0);
    EXPECT_EQ(grid->GetNumberOfCells(), 0);
    expectTimeValue(grid, 4.0);

    // A set with nothing but positions, never resized.
    ParticleSet bare;
    bare.add<Vector>(fvp::field::position, "m");
    fvp::writeVtu(vtu, bare, 5.0);
    grid = readVtu(vtu);
    EXPECT_EQ(grid->GetNumberOfPoints(), 0);
    expectTimeValue(grid, 5.0);
}

TEST_F(VtkWriterTest, OverwriteReplacesTheFileAtomically) {
    const fs::path vtu = dir_ / "a.vtu";
    fvp::writeVtu(vtu, makeParticles(0), 1.0);
    const ParticleSet p = makeParticles(2);
    fvp::writeVtu(vtu, p, 2.0);
    auto grid = readVtu(vtu);
    expectPoints(grid, p.get<Vector>(fvp::field::position));
    expectTimeValue(grid, 2.0);
    EXPECT_EQ(listFiles(dir_), std::vector<std::string>{"a.vtu"});
}

TEST_F(VtkWriterTest, MissingPositionIsAnError) {
    ParticleSet p;
    p.add<double>(fvp::field::pressure, "Pa");
    EXPECT_THROW(fvp::writeVtu(dir_ / "x.vtu", p, 0.0), fvp::InternalError);
    EXPECT_TRUE(listFiles(dir_).empty());
}

TEST_F(VtkWriterTest, UnwritableDirectoryIsAnIoError) {
    const fs::path blocker = dir_ / "notADirectory";
    std::ofstream(blocker) << "x";
    EXPECT_THROW(fvp::writeVtu(blocker / "a.vtu", makeParticles(0), 0.0), fvp::IoError);
    fvp::PvdCollection pvd(blocker / "a.pvd");
    EXPECT_THROW(pvd.write(), fvp::IoError);
}

TEST_F(VtkWriterTest, PvdSortsReplacesAndTruncates) {
    const fs::path pvdFile = dir_ / "out" / "series.pvd";
    fvp::PvdCollection pvd(pvdFile);
    pvd.add(0.2, dir_ / "out" / "s_2.vtu");
    pvd.add(0.0, dir_ / "out" / "s_0.vtu");
    pvd.add(0.1, dir_ / "out" / "s_1.vtu");
    pvd.add(0.1, dir_ / "out" / "s_1b.vtu");  // same time: replaces
    pvd.add(0.3, dir_ / "out" / "./s_0.vtu"); // same file: the old entry is dropped
    ASSERT_EQ(pvd.size(), 3U);
    EXPECT_EQ(pvd.entries()[0].time, 0.1);
    EXPECT_EQ(pvd.entries()[0].file, fs::path("s_1b.vtu"));
    EXPECT_EQ(pvd.entries()[1].time, 0.2);
    EXPECT_EQ(pvd.entries()[2].time, 0.3);
    EXPECT_EQ(pvd.entries()[2].file, fs::path("s_0.vtu"));
    EXPECT_THROW(pvd.add(std::nan(""), dir_ / "x.vtu"), fvp::InternalError);

    pvd.write(); // creates dir_/out
    ASSERT_TRUE(fs::exists(pvdFile));

    // Restart at t = 0.2: the steps before survive, the series continues.
    auto restarted = fvp::PvdCollection::read(pvdFile);
    ASSERT_EQ(restarted.size(), 3U);
    restarted.truncateFrom(0.2);
    ASSERT_EQ(restarted.size(), 1U);
    EXPECT_EQ(restarted.entries()[0].file, fs::path("s_1b.vtu"));
    restarted.add(0.25, dir_ / "out" / "s_3.vtu");
    restarted.write();
    const auto again = fvp::PvdCollection::read(pvdFile);
    ASSERT_EQ(again.size(), 2U);
    EXPECT_EQ(again.entries()[0].time, 0.1);
    EXPECT_EQ(again.entries()[1].time, 0.25);
    EXPECT_EQ(again.entries()[1].file, fs::path("s_3.vtu"));
    EXPECT_EQ(listFiles(dir_), std::vector<std::string>{"out/series.pvd"});

    // Files outside the .pvd directory and names that need XML escaping.
    fvp::PvdCollection other(pvdFile);
    other.add(1.0, dir_ / "elsewhere" / "a&b \"c\".vtu");
    other.write();
    const auto escaped = fvp::PvdCollection::read(pvdFile);
    ASSERT_EQ(escaped.size(), 1U);
    EXPECT_EQ(escaped.entries()[0].file.generic_string(), "../elsewhere/a&b \"c\".vtu");

    EXPECT_THROW(fvp::PvdCollection::read(dir_ / "missing.pvd"), fvp::IoError);
}

TEST_F(VtkWriterTest, PvdReadIsTolerant) {
    const fs::path pvdFile = dir_ / "hand.pvd";
    std::ofstream(pvdFile)
        << "<?xml version=\"1.0\"?>\n"
           "<!-- written by hand <DataSet timestep=\"9\" file=\"commented.vtu\"/> -->\n"
           "<VTKFile type='Collection' version='0.1'>\n"
           "<Collection>\n"
           "  <DataSet part='0' file='b.vtu' timestep=' 2.5 '/>\n"
           "  <DataSet\n     timestep=\"+1e-3\"\n     file=\"a.vtu\">\n  </DataSet>\n"
           "  <DataSet timestep=\"nan\" file=\"nan.vtu\"/>\n"
           "  <DataSet timestep=\"3\"/>\n"
           "  <DataSetX timestep=\"4\" file=\"other.vtu\"/>\n"
           "  <DataSet timestep=\"2.5\" file=\"b2.vtu\"/>\n"
           "  <DataSet timestep=\"7\" file=\"trunc";
    const auto pvd = fvp::PvdCollection::read(pvdFile);
    ASSERT_EQ(pvd.size(), 2U);
    EXPECT_EQ(pvd.entries()[0].time, 1e-3);
    EXPECT_EQ(pvd.entries()[0].file, fs::path("a.vtu"));
    EXPECT_EQ(pvd.entries()[1].time, 2.5);
    EXPECT_EQ(pvd.entries()[1].file, fs::path("b2.vtu")); // the last of equal times wins
}

#endif // OPENFVP_WITH_VTK
