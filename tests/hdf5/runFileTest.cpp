// cfddem::RunFile (coupling/hdf5): what every rank writes lands in the file in rank order,
// the series and snapshots read back exactly, and the XDMF points at them. Run with 1 and
// with 2 MPI ranks (tests/CMakeLists.txt).
#include "cfddem/runFile.h"

#include <gtest/gtest.h>
#include <hdf5.h>
#include <mpi.h>

#include <cstdio>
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
    ::testing::InitGoogleTest(&argc, argv);
    if (rank() != 0) ::testing::GTEST_FLAG(output) = "";
    const int result = RUN_ALL_TESTS();
    MPI_Finalize();
    return result;
}
