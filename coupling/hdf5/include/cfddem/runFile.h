// One run's HDF5 file (layout `cfdDem-1`, docs/hdf5-output.md), written through HDF5's C
// API with MPI-IO: every rank passes its own rows (its particles, its cells) and the file
// holds them concatenated in rank order. Beside it an XDMF file (same name, .xmf) that
// ParaView opens. Plain C++ (no OpenFOAM, no LIGGGHTS), so it is tested on its own.
//
// Every method is collective: all ranks of the communicator call it, in the same order;
// attribute and series values must be the same on every rank.
#ifndef CFDDEM_RUN_FILE_H
#define CFDDEM_RUN_FILE_H

#include <mpi.h>

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>
#include <vector>

namespace cfddem {

// An HDF5 call that failed; what() names the file and the object.
struct RunFileError : std::runtime_error
{
    using std::runtime_error::runtime_error;
};

// One rank's particles at a snapshot (rows of 3 for the vectors).
struct ParticleRows
{
    std::vector<long long> id;
    std::vector<double> position, velocity, radius, force;
};

// One rank's cells at a snapshot, in the order of writeMesh.
struct GasRows
{
    std::vector<double> voidage, U, p;
};

// How the snapshots are stored (docs/hdf5-output.md, "Storage"): chunked, byte-shuffled and
// deflated at deflateLevel (0: neither, contiguous), their real numbers in single precision
// unless singlePrecision is false. The mesh and the series are always double.
struct SnapshotStorage
{
    int deflateLevel = 4;
    bool singlePrecision = true;
};

// Bytes snapshots take in the file (as stored) and would take as float64, uncompressed,
// and how many they are.
struct SnapshotSize
{
    long long particles = 0, gas = 0, particlesRaw = 0, gasRaw = 0, count = 0;
};

class RunFile
{
public:
    // Creates (or truncates) h5Path; the series get the given column names.
    RunFile(MPI_Comm comm, const std::string& h5Path, const std::vector<std::string>& seriesNames,
            const SnapshotStorage& storage = {});
    // Opens the file of a run that goes on from a checkpoint at resumeTime (V9): series rows
    // and snapshots after it are dropped, the rest kept; the mesh stays, writeMesh is not
    // called again. Throws RunFileError when the file is missing or not one of ours.
    RunFile(MPI_Comm comm, const std::string& h5Path, const std::vector<std::string>& seriesNames,
            const SnapshotStorage& storage, double resumeTime);
    // Flushes the series and closes the file; reports (never throws) a failure.
    ~RunFile();
    RunFile(const RunFile&) = delete;
    RunFile& operator=(const RunFile&) = delete;

    // Attributes of /parameters.
    void setParameter(const std::string& name, double value);
    void setParameter(const std::string& name, const std::string& value);
    void setParameter(const std::string& name, const std::array<double, 3>& value);

    // The static mesh: cell centres (rows of 3), cell volumes, the rank's points (rows of 3)
    // and its hexahedra as 8 indices into those points (the file stores global indices).
    void writeMesh(const std::vector<double>& cellCentres, const std::vector<double>& cellVolumes,
                   const std::vector<double>& points, const std::vector<long long>& hexahedra);

    // One row of the series (one value per series name), buffered until the next flush.
    void appendSeries(const std::vector<double>& row);

    // /snapshots/<k>: particles and gas at time t; flushes the series, rewrites the XDMF.
    void writeSnapshot(double time, const ParticleRows& particles, const GasRows& gas);
    // /snapshots/<k> of the gas alone (a particle snapshot interval longer than the gas one).
    void writeSnapshot(double time, const GasRows& gas);

    // What the last snapshot took, and all this object wrote, the same on every rank.
    const SnapshotSize& lastSnapshotSize() const { return lastSize_; }
    const SnapshotSize& allSnapshotsSize() const { return allSize_; }

    // Writes the buffered series rows and flushes the file.
    void flush();

    long long snapshots() const { return static_cast<long long>(snapshotTimes_.size()); }
    long long seriesRows() const { return seriesRows_ + static_cast<long long>(pendingRows_.size() / std::max<size_t>(seriesNames_.size(), 1)); }
    // The mesh as written: cells over all ranks
    long long cells() const { return nCells_; }
    // A scalar of /parameters; false where the file has none
    bool parameter(const std::string& name, double& value) const;
    // The mesh's cell centres as the file holds them (rows of 3, all ranks' cells in the
    // order of the split that wrote the file), read by every rank
    std::vector<double> cellCentres() const;

private:
    void check(long long status, const std::string& what) const;
    void writeRows(long long group, const std::string& name, const double* data, long long rows, int cols);
    void writeRows(long long group, const std::string& name, const long long* data, long long rows, int cols);
    // A snapshot's dataset, stored as storage_ says; returns its bytes in the file.
    long long writeSnapshotRows(long long group, const std::string& name, const double* data, long long rows,
                                int cols);
    long long writeSnapshotRows(long long group, const std::string& name, const long long* data, long long rows,
                                int cols);
    void writeSnapshot(double time, const ParticleRows* particles, const GasRows& gas);
    // /mesh/particleVertices holds 0, 1, ... for at least n particles: the XDMF's vertex cells
    void extendParticleVertices(long long n);
    void writeXdmf() const;

    MPI_Comm comm_;
    int rank_ = 0;
    std::string path_;
    long long file_ = -1;
    long long parameters_ = -1;
    std::vector<std::string> seriesNames_;
    std::vector<long long> seriesSets_;
    std::vector<double> pendingRows_;
    long long seriesRows_ = 0;
    long long nCells_ = 0, nPoints_ = 0;
    SnapshotStorage storage_;
    SnapshotSize lastSize_, allSize_;
    long long particleVertices_ = -1, nParticleVertices_ = 0;
    std::vector<double> snapshotTimes_;
    // the particles of each snapshot; -1: a snapshot of the gas alone
    std::vector<long long> snapshotParticles_;
};

} // namespace cfddem

#endif
