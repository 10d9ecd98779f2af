// cfddem::RunFile (coupling/hdf5): what every rank writes lands in the file in rank order,
// the series and snapshots read back exactly, and the XDMF points at them. Run with 1 and
// with 2 MPI ranks (tests/CMakeLists.txt).
#include "cfddem/runFile.h"

#include <gtest/gtest.h>
#include <hdf5.h>
#include <mpi.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

int rank() { int r = 0; MPI_Comm_rank(MPI_COMM_WORLD, &r); return r; }
int size() { int s = 1; MPI_Comm_size(MPI_COMM_WORLD, &s); return s; }

std::string testFile(const std::string& name)
{
    return "runFileTest_" + name + "_np" + std::to_string(size()) + ".h5";
}

std::vector<double> readDoubles(hid_t file, const std::string& path, std::vector<hsize_t>* dims = nullptr)
{
    const hid_t set = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
    EXPECT_GE(set, 0) << path;
    const hid_t space = H5Dget_space(set);
    std::vector<hsize_t> d(H5Sget_simple_extent_ndims(space));
    H5Sget_simple_extent_dims(space, d.data(), nullptr);
    hsize_t n = 1;
    for (hsize_t x : d) n *= x;
    std::vector<double> v(n);
    if (n) H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
    H5Sclose(space);
    H5Dclose(set);
    if (dims) *dims = d;
    return v;
}

// rank r owns r + 1 cells and r + 2 particles, with values that encode (rank, row)
double cellValue(int r, int row) { return 100.0 * r + row; }

} // namespace

TEST(RunFile, RowsOfEveryRankInRankOrder)
{
    const int me = rank(), n = size();
    const std::string path = testFile("rows");
    {
        cfddem::RunFile file(MPI_COMM_WORLD, path, {"time", "pressureDrop"});
        file.setParameter("hamakerConstant", 3.6e-19);
        file.setParameter("dragModel", std::string("DiFelice"));
        file.setParameter("domainMax", std::array<double, 3>{0.0504, 0.0058, 0.4});

        const int cells = me + 1;
        std::vector<double> centres, volumes, points;
        std::vector<long long> hexahedra;
        for (int c = 0; c < cells; c++)
        {
            centres.insert(centres.end(), {cellValue(me, c), 0.0, 0.0});
            volumes.push_back(cellValue(me, c));
            for (int k = 0; k < 8; k++) hexahedra.push_back(k);  // local point indices
        }
        for (int p = 0; p < 8; p++) points.insert(points.end(), {double(me), double(p), 0.0});
        file.writeMesh(centres, volumes, points, hexahedra);

        for (int step = 1; step <= 5; step++) file.appendSeries({step * 1e-3, 10.0 * step});
        cfddem::ParticleRows particles;
        cfddem::GasRows gas;
        for (int i = 0; i < me + 2; i++)
        {
            particles.id.push_back(1000 * me + i);
            particles.position.insert(particles.position.end(), {double(me), double(i), 1.0});
            particles.velocity.insert(particles.velocity.end(), {0.0, 0.0, -1.0});
            particles.radius.push_back(2.9e-4);
            particles.force.insert(particles.force.end(), {0.0, 0.0, 1.5e-6});
        }
        for (int c = 0; c < cells; c++)
        {
            gas.voidage.push_back(cellValue(me, c));
            gas.U.insert(gas.U.end(), {0.0, 0.0, 0.6});
            gas.p.push_back(-cellValue(me, c));
        }
        file.writeSnapshot(0.005, particles, gas);
        for (int step = 6; step <= 7; step++) file.appendSeries({step * 1e-3, 10.0 * step});
        EXPECT_EQ(file.snapshots(), 1);
    }
    MPI_Barrier(MPI_COMM_WORLD);
    if (me != 0) return;

    const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    std::vector<hsize_t> dims;
    const auto volumes = readDoubles(f, "/mesh/cellVolumes", &dims);
    const int totalCells = n * (n + 1) / 2;
    ASSERT_EQ(volumes.size(), size_t(totalCells));
    int row = 0;
    for (int r = 0; r < n; r++)
        for (int c = 0; c <= r; c++) EXPECT_EQ(volumes[row++], cellValue(r, c));
    readDoubles(f, "/mesh/cellCentres", &dims);
    EXPECT_EQ(dims, (std::vector<hsize_t>{hsize_t(totalCells), 3}));

    // hexahedra are stored with global point indices: rank r's start at 8 r
    const auto hexahedra = readDoubles(f, "/mesh/hexahedra", &dims);
    EXPECT_EQ(dims, (std::vector<hsize_t>{hsize_t(totalCells), 8}));
    EXPECT_EQ(hexahedra.back(), 8.0 * (n - 1) + 7);

    const auto time = readDoubles(f, "/series/time");
    const auto dp = readDoubles(f, "/series/pressureDrop");
    ASSERT_EQ(time.size(), 7u);  // the last two rows were flushed by the destructor
    for (int i = 0; i < 7; i++)
    {
        EXPECT_DOUBLE_EQ(time[i], (i + 1) * 1e-3);
        EXPECT_DOUBLE_EQ(dp[i], 10.0 * (i + 1));
    }
    EXPECT_EQ(readDoubles(f, "/snapshots/time"), std::vector<double>{0.005});
    const auto ids = readDoubles(f, "/snapshots/000000/particles/id");
    ASSERT_EQ(ids.size(), size_t(n * (n + 3) / 2));
    EXPECT_EQ(ids.front(), 0.0);
    EXPECT_EQ(ids.back(), 1000.0 * (n - 1) + n);
    const auto p = readDoubles(f, "/snapshots/000000/gas/p");
    EXPECT_EQ(p.back(), -cellValue(n - 1, n - 1));

    double H = 0;
    const hid_t a = H5Aopen_by_name(f, "/parameters", "hamakerConstant", H5P_DEFAULT, H5P_DEFAULT);
    H5Aread(a, H5T_NATIVE_DOUBLE, &H);
    H5Aclose(a);
    EXPECT_EQ(H, 3.6e-19);
    H5Fclose(f);

    std::ifstream xmf(path.substr(0, path.size() - 3) + ".xmf");
    std::stringstream text;
    text << xmf.rdbuf();
    EXPECT_NE(text.str().find("NumberOfElements=\"" + std::to_string(totalCells) + "\""), std::string::npos);
    EXPECT_NE(text.str().find(path + ":/snapshots/000000/gas/voidage"), std::string::npos);
    EXPECT_NE(text.str().find("<Time Value=\"0.005\"/>"), std::string::npos);
}

namespace {

std::string readText(const std::string& path)
{
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

// A file of one rank's share of a snapshot: mesh of `cells` cells, then the snapshots the
// caller writes; particles have distinct, non-round values
cfddem::ParticleRows someParticles(int n)
{
    cfddem::ParticleRows q;
    for (int i = 0; i < n; i++)
    {
        q.id.push_back(1000 * rank() + i + 1);
        q.position.insert(q.position.end(), {0.0123456789 + 1e-4 * i, 0.0029, 0.05 + 1e-5 * i});
        q.velocity.insert(q.velocity.end(), {0.1 / (i + 1), 0.0, -0.3});
        q.radius.push_back(2.9e-4);
        q.force.insert(q.force.end(), {0.0, 0.0, 1.2345678e-6});
    }
    return q;
}

cfddem::GasRows someGas(int cells)
{
    cfddem::GasRows gas;
    for (int c = 0; c < cells; c++)
    {
        gas.voidage.push_back(0.4 + 0.001 * c);
        gas.U.insert(gas.U.end(), {0.0, 0.0, 0.6});
        gas.p.push_back(151.2 - c);
    }
    return gas;
}

void writeSomeMesh(cfddem::RunFile& file, int cells)
{
    std::vector<double> centres(3 * cells, 0.0), volumes(cells, 1e-9), points(24, 0.0);
    std::vector<long long> hexahedra(8 * cells, 0);
    file.writeMesh(centres, volumes, points, hexahedra);
}

// the dataset's stored type size (bytes) and its filters (HDF5 filter ids, in order)
std::pair<size_t, std::vector<int>> storage(hid_t file, const std::string& path)
{
    const hid_t set = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
    const hid_t type = H5Dget_type(set);
    const hid_t create = H5Dget_create_plist(set);
    std::vector<int> filters;
    for (int k = 0; k < H5Pget_nfilters(create); k++)
    {
        unsigned flags = 0;
        size_t nValues = 0;
        filters.push_back(H5Pget_filter2(create, k, &flags, &nValues, nullptr, 0, nullptr, nullptr));
    }
    const size_t bytes = H5Tget_size(type);
    H5Pclose(create);
    H5Tclose(type);
    H5Dclose(set);
    return {bytes, filters};
}

} // namespace

// Snapshots are chunked, shuffled, deflated and single precision by default: they read back
// to float32's 7 digits, take less than their float64 size, and say so
TEST(RunFile, SnapshotsAreCompressedSinglePrecision)
{
    const std::string path = testFile("compressed");
    const int n = 2000;
    double particleRatio = 0;
    {
        cfddem::RunFile file(MPI_COMM_WORLD, path, {"time"});
        writeSomeMesh(file, 10);
        file.writeSnapshot(0.0, someParticles(n), someGas(10));
        const cfddem::SnapshotSize& stored = file.lastSnapshotSize();
        EXPECT_EQ(stored.particlesRaw, 88LL * n * size());
        EXPECT_EQ(stored.gasRaw, 40LL * 10 * size());
        EXPECT_GT(stored.particles, 0);
        particleRatio = double(stored.particles) / stored.particlesRaw;
        EXPECT_LT(particleRatio, 0.5) << stored.particles << " of " << stored.particlesRaw << " bytes";
    }
    MPI_Barrier(MPI_COMM_WORLD);
    if (rank() != 0) return;
    const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    const std::vector<int> shuffleDeflate{H5Z_FILTER_SHUFFLE, H5Z_FILTER_DEFLATE};
    for (const char* name : {"particles/position", "particles/velocity", "particles/force", "gas/voidage", "gas/U"})
        EXPECT_EQ(storage(f, std::string("/snapshots/000000/") + name), std::make_pair(size_t(4), shuffleDeflate))
            << name;
    EXPECT_EQ(storage(f, "/snapshots/000000/particles/id"), std::make_pair(size_t(8), shuffleDeflate));
    EXPECT_EQ(storage(f, "/mesh/cellVolumes").second, std::vector<int>{});  // the mesh stays double, plain
    const auto x = readDoubles(f, "/snapshots/000000/particles/position");
    ASSERT_EQ(x.size(), size_t(3 * n * size()));
    for (int i = 0; i < n; i += 97) EXPECT_NEAR(x[3 * i], 0.0123456789 + 1e-4 * i, 1e-8) << i;
    EXPECT_EQ(x[3 * 5], double(float(0.0123456789 + 5e-4)));
    H5Fclose(f);
}

// SnapshotStorage{0, false}: contiguous float64, the values exactly as given
TEST(RunFile, SnapshotsCanBeDoublePlain)
{
    const std::string path = testFile("double");
    {
        cfddem::RunFile file(MPI_COMM_WORLD, path, {"time"}, cfddem::SnapshotStorage{0, false});
        writeSomeMesh(file, 4);
        file.writeSnapshot(0.0, someParticles(50), someGas(4));
        EXPECT_EQ(file.lastSnapshotSize().particles, file.lastSnapshotSize().particlesRaw);
    }
    MPI_Barrier(MPI_COMM_WORLD);
    if (rank() != 0) return;
    const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    EXPECT_EQ(storage(f, "/snapshots/000000/particles/velocity"), std::make_pair(size_t(8), std::vector<int>{}));
    EXPECT_EQ(readDoubles(f, "/snapshots/000000/particles/velocity")[3 * 6], 0.1 / 7);
    H5Fclose(f);
}

TEST(RunFile, ADeflateLevelOutOfRangeNamesIt)
{
    try
    {
        cfddem::RunFile file(MPI_COMM_WORLD, testFile("level"), {"time"}, cfddem::SnapshotStorage{12, true});
        FAIL() << "no error for level 12";
    }
    catch (const cfddem::RunFileError& e)
    {
        EXPECT_NE(std::string(e.what()).find("the deflate level is 12; it must be 0 (no compression) to 9"),
                  std::string::npos)
            << e.what();
    }
}

// A gas-only snapshot has no particles group; the XDMF's particle collection skips it, and
// every particle grid is a vertex topology over /mesh/particleVertices (0, 1, ...), which
// grows with the largest snapshot
TEST(RunFile, GasOnlySnapshotsAndVertexCells)
{
    const std::string path = testFile("gasOnly");
    {
        cfddem::RunFile file(MPI_COMM_WORLD, path, {"time"});
        writeSomeMesh(file, 3);
        file.writeSnapshot(0.0, someParticles(5), someGas(3));
        file.writeSnapshot(0.01, someGas(3));
        EXPECT_EQ(file.lastSnapshotSize().particles, 0);
        file.writeSnapshot(0.02, someParticles(7), someGas(3));
        EXPECT_EQ(file.snapshots(), 3);
    }
    MPI_Barrier(MPI_COMM_WORLD);
    if (rank() != 0) return;
    const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    EXPECT_EQ(H5Lexists(f, "/snapshots/000001/particles", H5P_DEFAULT), 0);
    EXPECT_GT(H5Lexists(f, "/snapshots/000001/gas", H5P_DEFAULT), 0);
    const auto vertices = readDoubles(f, "/mesh/particleVertices");
    ASSERT_EQ(vertices.size(), size_t(7 * size()));
    for (size_t i = 0; i < vertices.size(); i++) EXPECT_EQ(vertices[i], double(i));
    H5Fclose(f);

    const std::string xmf = readText(path.substr(0, path.size() - 3) + ".xmf");
    EXPECT_EQ(xmf.find("/snapshots/000001/particles"), std::string::npos);
    EXPECT_NE(xmf.find("/snapshots/000002/particles/position"), std::string::npos);
    const std::string n7 = std::to_string(7 * size());
    EXPECT_NE(xmf.find("<Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" + n7 + "\" NodesPerElement=\"1\">"),
              std::string::npos)
        << xmf;
    EXPECT_NE(xmf.find(">0 1 " + std::to_string(5 * size()) + "</DataItem><DataItem Dimensions=\"" + n7 + "\""),
              std::string::npos);
    EXPECT_NE(xmf.find("Precision=\"4\" Format=\"HDF\">" + path + ":/snapshots/000002/particles/velocity"),
              std::string::npos);
}

// A run that goes on from a checkpoint (V9): rows and snapshots after it are dropped, the
// rest kept, and what follows is appended: no missing or repeated rows
TEST(RunFile, GoesOnFromACheckpoint)
{
    const std::string path = testFile("resume");
    {
        cfddem::RunFile file(MPI_COMM_WORLD, path, {"time", "pressureDrop"});
        writeSomeMesh(file, 3);
        for (int step = 1; step <= 6; step++)
        {
            file.appendSeries({step * 1e-3, 10.0 * step});
            if (step % 2 == 0) file.writeSnapshot(step * 1e-3, someParticles(4), someGas(3));
        }
    }  // as if killed after t = 6 ms, with a checkpoint at 4 ms
    MPI_Barrier(MPI_COMM_WORLD);
    {
        cfddem::RunFile file(MPI_COMM_WORLD, path, {"time", "pressureDrop"}, {}, 0.004 + 1e-15);
        EXPECT_EQ(file.snapshots(), 2);
        EXPECT_EQ(file.allSnapshotsSize().count, 0);
        EXPECT_EQ(file.seriesRows(), 4);
        EXPECT_EQ(file.cells(), 3 * size());
        double n = 0;
        EXPECT_FALSE(file.parameter("nParticles", n));
        for (int step = 5; step <= 8; step++)
        {
            file.appendSeries({step * 1e-3, 100.0 * step});
            if (step % 2 == 0) file.writeSnapshot(step * 1e-3, someParticles(5), someGas(3));
        }
        EXPECT_EQ(file.allSnapshotsSize().count, 2);
        EXPECT_EQ(file.snapshots(), 4);
    }
    MPI_Barrier(MPI_COMM_WORLD);
    if (rank() != 0) return;
    const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    const auto time = readDoubles(f, "/series/time");
    const auto dp = readDoubles(f, "/series/pressureDrop");
    ASSERT_EQ(time.size(), 8u);
    for (int i = 0; i < 8; i++)
    {
        EXPECT_DOUBLE_EQ(time[i], (i + 1) * 1e-3);
        EXPECT_DOUBLE_EQ(dp[i], (i < 4 ? 10.0 : 100.0) * (i + 1)) << i;
    }
    EXPECT_EQ(readDoubles(f, "/snapshots/time"), (std::vector<double>{0.002, 0.004, 0.006, 0.008}));
    EXPECT_EQ(readDoubles(f, "/snapshots/000002/particles/id").size(), size_t(5 * size()));  // the new one
    H5Fclose(f);
    const std::string xmf = readText(path.substr(0, path.size() - 3) + ".xmf");
    EXPECT_NE(xmf.find("<Time Value=\"0.002\"/>"), std::string::npos);
    EXPECT_NE(xmf.find("/snapshots/000003/particles/position"), std::string::npos);
    size_t count = 0;
    for (size_t at = xmf.find("<Time Value="); at != std::string::npos; at = xmf.find("<Time Value=", at + 1)) count++;
    EXPECT_EQ(count, 8u);  // 4 gas + 4 particle grids
}

// A run going on on other ranks maps its cells to the file's rows by their centres
// (runOutput): every rank reads all the centres, in the order of the ranks that wrote them
TEST(RunFile, EveryRankReadsTheCellCentresInTheFilesOrder)
{
    const int me = rank(), n = size();
    const std::string path = testFile("centres");
    {
        cfddem::RunFile file(MPI_COMM_WORLD, path, {"time"});
        const int cells = me + 1;
        std::vector<double> centres, volumes(cells, 1e-9), points(24, 0.0);
        std::vector<long long> hexahedra(8 * cells, 0);
        for (int row = 0; row < cells; row++) centres.insert(centres.end(), {cellValue(me, row), 1.0, -2.0});
        file.writeMesh(centres, volumes, points, hexahedra);
    }
    MPI_Barrier(MPI_COMM_WORLD);
    cfddem::RunFile file(MPI_COMM_WORLD, path, {"time"}, {}, 0.0);
    const std::vector<double> centres = file.cellCentres();
    std::vector<double> expected;
    for (int r = 0; r < n; r++)
        for (int row = 0; row <= r; row++) expected.insert(expected.end(), {cellValue(r, row), 1.0, -2.0});
    EXPECT_EQ(centres, expected);
}

TEST(RunFile, GoingOnWithoutTheFileNamesIt)
{
    try
    {
        cfddem::RunFile file(MPI_COMM_WORLD, "no/such/run.h5", {"time"}, {}, 0.05);
        FAIL() << "no error";
    }
    catch (const cfddem::RunFileError& e)
    {
        EXPECT_NE(std::string(e.what()).find("no/such/run.h5: cannot open the run's HDF5 file to go on"),
                  std::string::npos)
            << e.what();
    }
}

TEST(RunFile, ASeriesRowOfTheWrongLengthIsRejected)
{
    cfddem::RunFile file(MPI_COMM_WORLD, testFile("row"), {"time", "pressureDrop"});
    EXPECT_THROW(file.appendSeries({1.0}), cfddem::RunFileError);
}

TEST(RunFile, AnUnwritablePathNamesTheFile)
{
    try
    {
        cfddem::RunFile file(MPI_COMM_WORLD, "no/such/folder/run.h5", {"time"});
        FAIL() << "no error";
    }
    catch (const cfddem::RunFileError& e)
    {
        EXPECT_NE(std::string(e.what()).find("no/such/folder/run.h5"), std::string::npos) << e.what();
    }
}

int main(int argc, char** argv)
{
    MPI_Init(&argc, &argv);
    // The ranks CTest asked for: two singleton copies (an mpiexec of another MPI) would each
    // pass the serial checks, so a parallel test must find the communicator it was given
    if (const char* expected = std::getenv("CFDDEM_EXPECTED_RANKS"))
    {
        if (std::atoi(expected) != size())
        {
            std::fprintf(stderr, "runFileTest: %d rank(s) in MPI_COMM_WORLD, %s expected\n", size(), expected);
            MPI_Finalize();
            return 1;
        }
    }
    ::testing::InitGoogleTest(&argc, argv);
    if (rank() != 0) ::testing::GTEST_FLAG(output) = "";
    const int result = RUN_ALL_TESTS();
    MPI_Finalize();
    return result;
}
