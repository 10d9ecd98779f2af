// RunFile: collective HDF5 writes with MPI-IO (docs/hdf5-output.md).
#include "cfddem/runFile.h"

#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace cfddem {

namespace {

std::string snapshotName(long long k)
{
    std::ostringstream s;
    s << std::setw(6) << std::setfill('0') << k;
    return s.str();
}

std::string baseName(const std::string& path)
{
    const auto slash = path.rfind('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string xdmfPath(const std::string& h5Path)
{
    const auto dot = h5Path.rfind('.');
    const auto slash = h5Path.rfind('/');
    const bool hasExtension = dot != std::string::npos && (slash == std::string::npos || dot > slash);
    return (hasExtension ? h5Path.substr(0, dot) : h5Path) + ".xmf";
}

// Closes an HDF5 identifier at the end of a scope.
struct Handle
{
    hid_t id;
    herr_t (*close)(hid_t);
    ~Handle()
    {
        if (id >= 0) close(id);
    }
};

// One attribute of an HDF5 object: n doubles (n = 1: a scalar), or a string
// An attribute written again (a parameter that changed during the run) replaces the old one.
hid_t createAttribute(hid_t object, const std::string& name, hid_t type, hid_t space)
{
    if (H5Aexists(object, name.c_str()) > 0 && H5Adelete(object, name.c_str()) < 0) return -1;
    return H5Acreate2(object, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
}

herr_t writeAttribute(hid_t object, const std::string& name, const double* values, hsize_t n)
{
    Handle space{n == 1 ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, nullptr), H5Sclose};
    Handle attribute{createAttribute(object, name, H5T_NATIVE_DOUBLE, space.id), H5Aclose};
    return attribute.id < 0 ? -1 : H5Awrite(attribute.id, H5T_NATIVE_DOUBLE, values);
}

herr_t writeAttribute(hid_t object, const std::string& name, const std::string& value)
{
    Handle space{H5Screate(H5S_SCALAR), H5Sclose};
    Handle text{H5Tcopy(H5T_C_S1), H5Tclose};
    H5Tset_size(text.id, value.empty() ? 1 : value.size());
    Handle attribute{createAttribute(object, name, text.id, space.id), H5Aclose};
    return attribute.id < 0 ? -1 : H5Awrite(attribute.id, text.id, value.c_str());
}

} // namespace

RunFile::RunFile(MPI_Comm comm, const std::string& h5Path, const std::vector<std::string>& seriesNames,
                 const SnapshotStorage& storage)
    : comm_(comm), path_(h5Path), seriesNames_(seriesNames), storage_(storage)
{
    MPI_Comm_rank(comm_, &rank_);
    if (storage_.deflateLevel < 0 || storage_.deflateLevel > 9)
        throw RunFileError(path_ + ": the deflate level is " + std::to_string(storage_.deflateLevel) +
                           "; it must be 0 (no compression) to 9");
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // failures are reported by check()
    Handle fapl{H5Pcreate(H5P_FILE_ACCESS), H5Pclose};
    check(H5Pset_fapl_mpio(fapl.id, comm_, MPI_INFO_NULL), "MPI-IO file access");
    file_ = H5Fcreate(path_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.id);
    check(file_, "create the file (does its folder exist and is it writable?)");

    check(writeAttribute(file_, "format", std::string("cfdDem-1")), "attribute /format");

    parameters_ = H5Gcreate2(file_, "parameters", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    check(parameters_, "group /parameters");
    Handle series{H5Gcreate2(file_, "series", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose};
    check(series.id, "group /series");
    Handle snapshots{H5Gcreate2(file_, "snapshots", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose};
    check(snapshots.id, "group /snapshots");
    Handle mesh{H5Gcreate2(file_, "mesh", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose};
    check(mesh.id, "group /mesh");

    // extendible 1-D series, chunked by 4096 rows; /snapshots/time the same way
    auto extendible = [&](hid_t group, const std::string& name, hid_t type)
    {
        const hsize_t zero = 0, unlimited = H5S_UNLIMITED, chunk = 4096;
        Handle space{H5Screate_simple(1, &zero, &unlimited), H5Sclose};
        Handle plist{H5Pcreate(H5P_DATASET_CREATE), H5Pclose};
        H5Pset_chunk(plist.id, 1, &chunk);
        const hid_t set = H5Dcreate2(group, name.c_str(), type, space.id, H5P_DEFAULT, plist.id, H5P_DEFAULT);
        check(set, "dataset " + name);
        return static_cast<long long>(set);
    };
    for (const auto& name : seriesNames_) seriesSets_.push_back(extendible(series.id, name, H5T_NATIVE_DOUBLE));
    seriesSets_.push_back(extendible(snapshots.id, "time", H5T_NATIVE_DOUBLE));
    particleVertices_ = extendible(mesh.id, "particleVertices", H5T_NATIVE_LLONG);
}

namespace {

// The whole of a dataset of doubles (rows of any width, row after row), read by every rank
std::vector<double> readAll(hid_t file, const std::string& name)
{
    Handle set{H5Dopen2(file, name.c_str(), H5P_DEFAULT), H5Dclose};
    if (set.id < 0) return {};
    Handle space{H5Dget_space(set.id), H5Sclose};
    hsize_t dims[2] = {0, 1};
    if (H5Sget_simple_extent_ndims(space.id) > 2) return {};
    H5Sget_simple_extent_dims(space.id, dims, nullptr);
    const hsize_t n = dims[0] * dims[1];
    std::vector<double> values(n);
    if (n > 0 && H5Dread(set.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0) return {};
    return values;
}

long long rowsOf(hid_t file, const std::string& name)
{
    Handle set{H5Dopen2(file, name.c_str(), H5P_DEFAULT), H5Dclose};
    if (set.id < 0) return -1;
    Handle space{H5Dget_space(set.id), H5Sclose};
    hsize_t dims[2] = {0, 0};
    H5Sget_simple_extent_dims(space.id, dims, nullptr);
    return static_cast<long long>(dims[0]);
}

} // namespace

RunFile::RunFile(MPI_Comm comm, const std::string& h5Path, const std::vector<std::string>& seriesNames,
                 const SnapshotStorage& storage, double resumeTime)
    : comm_(comm), path_(h5Path), seriesNames_(seriesNames), storage_(storage)
{
    MPI_Comm_rank(comm_, &rank_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    Handle fapl{H5Pcreate(H5P_FILE_ACCESS), H5Pclose};
    check(H5Pset_fapl_mpio(fapl.id, comm_, MPI_INFO_NULL), "MPI-IO file access");
    file_ = H5Fopen(path_.c_str(), H5F_ACC_RDWR, fapl.id);
    if (file_ < 0) throw RunFileError(path_ + ": cannot open the run's HDF5 file to go on with it (is it there?)");
    parameters_ = H5Gopen2(file_, "parameters", H5P_DEFAULT);
    check(parameters_, "group /parameters (not a cfdDem-1 file?)");

    // a time belongs to the run so far if it is not after resumeTime (but for round-off:
    // the restarted run's clock starts from the time folder's name)
    const double tolerance = 1e-9 * std::max(1.0, std::abs(resumeTime));
    auto kept = [&](const std::vector<double>& times)
    {
        long long n = 0;
        while (n < static_cast<long long>(times.size()) && times[n] <= resumeTime + tolerance) n++;
        return n;
    };
    auto truncate = [&](hid_t set, long long n, const std::string& what)
    {
        const hsize_t size = static_cast<hsize_t>(n);
        check(set >= 0 ? H5Dset_extent(set, &size) : -1, what);
    };

    seriesRows_ = kept(readAll(file_, "series/time"));
    for (const auto& name : seriesNames_)
    {
        const hid_t set = H5Dopen2(file_, ("series/" + name).c_str(), H5P_DEFAULT);
        truncate(set, seriesRows_, "series " + name);
        seriesSets_.push_back(set);
    }
    const std::vector<double> times = readAll(file_, "snapshots/time");
    const long long snapshotsKept = kept(times);
    const hid_t timeSet = H5Dopen2(file_, "snapshots/time", H5P_DEFAULT);
    truncate(timeSet, snapshotsKept, "/snapshots/time");
    seriesSets_.push_back(timeSet);
    for (long long k = snapshotsKept; k < static_cast<long long>(times.size()); k++)
    {
        const std::string name = "snapshots/" + snapshotName(k);
        if (H5Lexists(file_, name.c_str(), H5P_DEFAULT) > 0)
            check(H5Ldelete(file_, name.c_str(), H5P_DEFAULT), "drop /" + name);
    }
    for (long long k = 0; k < snapshotsKept; k++)
    {
        snapshotTimes_.push_back(times[k]);
        snapshotParticles_.push_back(rowsOf(file_, "snapshots/" + snapshotName(k) + "/particles/id"));
    }
    nCells_ = rowsOf(file_, "mesh/cellVolumes");
    nPoints_ = rowsOf(file_, "mesh/points");
    particleVertices_ = H5Dopen2(file_, "mesh/particleVertices", H5P_DEFAULT);
    check(particleVertices_, "/mesh/particleVertices (written before compressed snapshots? start the run again)");
    nParticleVertices_ = rowsOf(file_, "mesh/particleVertices");
    flush();
    if (rank_ == 0) writeXdmf();
}

bool RunFile::parameter(const std::string& name, double& value) const
{
    if (H5Aexists(parameters_, name.c_str()) <= 0) return false;
    Handle attribute{H5Aopen(parameters_, name.c_str(), H5P_DEFAULT), H5Aclose};
    return attribute.id >= 0 && H5Aread(attribute.id, H5T_NATIVE_DOUBLE, &value) >= 0;
}

std::vector<double> RunFile::cellCentres() const
{
    std::vector<double> centres = readAll(file_, "mesh/cellCentres");
    if (static_cast<long long>(centres.size()) != 3 * nCells_)
        throw RunFileError(path_ + ": cannot read /mesh/cellCentres (" + std::to_string(centres.size())
                           + " values for " + std::to_string(nCells_) + " cells)");
    return centres;
}

RunFile::~RunFile()
{
    try
    {
        flush();
    }
    catch (const std::exception& e)
    {
        std::fprintf(stderr, "RunFile: %s\n", e.what());
    }
    for (long long set : seriesSets_) H5Dclose(set);
    if (particleVertices_ >= 0) H5Dclose(particleVertices_);
    if (parameters_ >= 0) H5Gclose(parameters_);
    if (file_ >= 0) H5Fclose(file_);
}

void RunFile::check(long long status, const std::string& what) const
{
    if (status < 0) throw RunFileError(path_ + ": HDF5 failed to write " + what);
}

void RunFile::setParameter(const std::string& name, double value)
{
    check(writeAttribute(parameters_, name, &value, 1), "parameter " + name);
}

void RunFile::setParameter(const std::string& name, const std::string& value)
{
    check(writeAttribute(parameters_, name, value), "parameter " + name);
}

void RunFile::setParameter(const std::string& name, const std::array<double, 3>& value)
{
    check(writeAttribute(parameters_, name, value.data(), 3), "parameter " + name);
}

namespace {

// A dataset of rows x cols (cols 1: one dimension) filled collectively: each rank writes its
// rows after those of the lower ranks. memType describes data, fileType the stored values;
// storage (if given and its level > 0) chunks, shuffles and deflates. Returns the dataset's
// bytes in the file, or -1.
template<class T>
long long writeDistributed(MPI_Comm comm, hid_t group, const std::string& name, hid_t memType, hid_t fileType,
                           const T* data, long long rows, int cols, const SnapshotStorage* storage)
{
    long long offset = 0, total = 0;
    MPI_Exscan(&rows, &offset, 1, MPI_LONG_LONG, MPI_SUM, comm);
    int rank = 0;
    MPI_Comm_rank(comm, &rank);
    if (rank == 0) offset = 0;  // MPI_Exscan leaves rank 0's result undefined
    MPI_Allreduce(&rows, &total, 1, MPI_LONG_LONG, MPI_SUM, comm);

    const int rank1 = cols > 1 ? 2 : 1;
    const hsize_t dims[2] = {static_cast<hsize_t>(total), static_cast<hsize_t>(cols)};
    Handle fileSpace{H5Screate_simple(rank1, dims, nullptr), H5Sclose};
    Handle create{H5Pcreate(H5P_DATASET_CREATE), H5Pclose};
    if (storage && storage->deflateLevel > 0 && total > 0)
    {
        // chunks of up to 65 536 rows: a few hundred kB, and one per rank or fewer in a
        // snapshot of the paper's bed
        const hsize_t chunk[2] = {static_cast<hsize_t>(std::min<long long>(total, 65536)), dims[1]};
        if (H5Pset_chunk(create.id, rank1, chunk) < 0 || H5Pset_shuffle(create.id) < 0 ||
            H5Pset_deflate(create.id, static_cast<unsigned>(storage->deflateLevel)) < 0)
            return -1;
    }
    Handle set{H5Dcreate2(group, name.c_str(), fileType, fileSpace.id, H5P_DEFAULT, create.id, H5P_DEFAULT),
               H5Dclose};
    if (set.id < 0) return -1;

    const hsize_t start[2] = {static_cast<hsize_t>(offset), 0};
    const hsize_t count[2] = {static_cast<hsize_t>(rows), static_cast<hsize_t>(cols)};
    const hsize_t one[2] = {1, static_cast<hsize_t>(cols)};
    Handle memSpace{H5Screate_simple(rank1, rows > 0 ? count : one, nullptr), H5Sclose};
    if (rows > 0)
        H5Sselect_hyperslab(fileSpace.id, H5S_SELECT_SET, start, nullptr, count, nullptr);
    else
    {
        H5Sselect_none(fileSpace.id);
        H5Sselect_none(memSpace.id);
    }
    Handle transfer{H5Pcreate(H5P_DATASET_XFER), H5Pclose};
    H5Pset_dxpl_mpio(transfer.id, H5FD_MPIO_COLLECTIVE);  // compressed datasets need it
    static const T dummy[3]{};
    if (H5Dwrite(set.id, memType, memSpace.id, fileSpace.id, transfer.id, rows > 0 ? data : dummy) < 0) return -1;
    return static_cast<long long>(H5Dget_storage_size(set.id));
}

// Appends n values (the same on every rank) to an extendible 1-D dataset; rank 0 writes.
template<class T>
herr_t appendRows(hid_t set, hid_t type, long long oldSize, const T* values, long long n, int rank)
{
    const hsize_t newSize = static_cast<hsize_t>(oldSize + n);
    if (H5Dset_extent(set, &newSize) < 0) return -1;
    Handle fileSpace{H5Dget_space(set), H5Sclose};
    const hsize_t start = static_cast<hsize_t>(oldSize), count = static_cast<hsize_t>(n), one = 1;
    Handle memSpace{H5Screate_simple(1, rank == 0 ? &count : &one, nullptr), H5Sclose};
    if (rank == 0)
        H5Sselect_hyperslab(fileSpace.id, H5S_SELECT_SET, &start, nullptr, &count, nullptr);
    else
    {
        H5Sselect_none(fileSpace.id);
        H5Sselect_none(memSpace.id);
    }
    Handle transfer{H5Pcreate(H5P_DATASET_XFER), H5Pclose};
    H5Pset_dxpl_mpio(transfer.id, H5FD_MPIO_COLLECTIVE);
    return H5Dwrite(set, type, memSpace.id, fileSpace.id, transfer.id, values);
}

} // namespace

void RunFile::writeRows(long long group, const std::string& name, const double* data, long long rows, int cols)
{
    check(writeDistributed(comm_, group, name, H5T_NATIVE_DOUBLE, H5T_NATIVE_DOUBLE, data, rows, cols, nullptr),
          "dataset " + name);
}

void RunFile::writeRows(long long group, const std::string& name, const long long* data, long long rows, int cols)
{
    check(writeDistributed(comm_, group, name, H5T_NATIVE_LLONG, H5T_NATIVE_LLONG, data, rows, cols, nullptr),
          "dataset " + name);
}

long long RunFile::writeSnapshotRows(long long group, const std::string& name, const double* data, long long rows,
                                     int cols)
{
    long long bytes = -1;
    if (storage_.singlePrecision)
    {
        // float32 keeps 7 digits: positions to 2 nm in the paper's 0.4 m bed
        const std::vector<float> single(data, data + rows * cols);
        bytes = writeDistributed(comm_, group, name, H5T_NATIVE_FLOAT, H5T_IEEE_F32LE, single.data(), rows, cols,
                                 &storage_);
    }
    else
        bytes = writeDistributed(comm_, group, name, H5T_NATIVE_DOUBLE, H5T_NATIVE_DOUBLE, data, rows, cols,
                                 &storage_);
    check(bytes, "dataset " + name);
    return bytes;
}

long long RunFile::writeSnapshotRows(long long group, const std::string& name, const long long* data, long long rows,
                                     int cols)
{
    const long long bytes =
        writeDistributed(comm_, group, name, H5T_NATIVE_LLONG, H5T_NATIVE_LLONG, data, rows, cols, &storage_);
    check(bytes, "dataset " + name);
    return bytes;
}

void RunFile::writeMesh(const std::vector<double>& cellCentres, const std::vector<double>& cellVolumes,
                        const std::vector<double>& points, const std::vector<long long>& hexahedra)
{
    const long long cells = static_cast<long long>(cellVolumes.size());
    const long long localPoints = static_cast<long long>(points.size() / 3);
    if (cellCentres.size() != 3 * cellVolumes.size() || hexahedra.size() != 8 * cellVolumes.size())
        throw RunFileError(path_ + ": writeMesh needs 3 centre and 8 hexahedron entries per cell");

    long long pointOffset = 0;
    MPI_Exscan(&localPoints, &pointOffset, 1, MPI_LONG_LONG, MPI_SUM, comm_);
    if (rank_ == 0) pointOffset = 0;
    std::vector<long long> global(hexahedra);
    for (auto& index : global) index += pointOffset;

    Handle mesh{H5Gopen2(file_, "mesh", H5P_DEFAULT), H5Gclose};
    check(mesh.id, "group /mesh");
    writeRows(mesh.id, "cellCentres", cellCentres.data(), cells, 3);
    writeRows(mesh.id, "cellVolumes", cellVolumes.data(), cells, 1);
    writeRows(mesh.id, "points", points.data(), localPoints, 3);
    writeRows(mesh.id, "hexahedra", global.data(), cells, 8);
    MPI_Allreduce(&cells, &nCells_, 1, MPI_LONG_LONG, MPI_SUM, comm_);
    MPI_Allreduce(&localPoints, &nPoints_, 1, MPI_LONG_LONG, MPI_SUM, comm_);
}

void RunFile::appendSeries(const std::vector<double>& row)
{
    if (row.size() != seriesNames_.size())
        throw RunFileError(path_ + ": a series row needs " + std::to_string(seriesNames_.size()) + " values, got " +
                           std::to_string(row.size()));
    pendingRows_.insert(pendingRows_.end(), row.begin(), row.end());
}

void RunFile::flush()
{
    const size_t columns = seriesNames_.size();
    const long long n = columns ? static_cast<long long>(pendingRows_.size() / columns) : 0;
    if (n > 0)
    {
        std::vector<double> column(n);
        for (size_t c = 0; c < columns; c++)
        {
            for (long long r = 0; r < n; r++) column[r] = pendingRows_[r * columns + c];
            check(appendRows(seriesSets_[c], H5T_NATIVE_DOUBLE, seriesRows_, column.data(), n, rank_), "series " + seriesNames_[c]);
        }
        seriesRows_ += n;
        pendingRows_.clear();
    }
    check(H5Fflush(file_, H5F_SCOPE_GLOBAL), "flush");
}

void RunFile::writeSnapshot(double time, const ParticleRows& particles, const GasRows& gas)
{
    writeSnapshot(time, &particles, gas);
}

void RunFile::writeSnapshot(double time, const GasRows& gas)
{
    writeSnapshot(time, nullptr, gas);
}

void RunFile::writeSnapshot(double time, const ParticleRows* particles, const GasRows& gas)
{
    const long long cells = static_cast<long long>(gas.voidage.size());
    if (particles)
    {
        const size_t n = particles->id.size();
        if (particles->position.size() != 3 * n || particles->velocity.size() != 3 * n ||
            particles->force.size() != 3 * n || particles->radius.size() != n)
            throw RunFileError(path_ + ": a particle snapshot needs id, radius and 3-vectors of the same length");
    }
    if (gas.U.size() != 3 * gas.voidage.size() || gas.p.size() != gas.voidage.size())
        throw RunFileError(path_ + ": a gas snapshot needs voidage, U and p for the same cells");

    const std::string name = "snapshots/" + snapshotName(snapshots());
    Handle group{H5Gcreate2(file_, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose};
    check(group.id, "group /" + name);
    check(writeAttribute(group.id, "time", &time, 1), "/" + name + " time");
    SnapshotSize size;
    size.count = 1;
    long long total = -1;
    if (particles)
    {
        const ParticleRows& q = *particles;
        const long long n = static_cast<long long>(q.id.size());
        Handle p{H5Gcreate2(group.id, "particles", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose};
        check(p.id, "/" + name + "/particles");
        size.particles = writeSnapshotRows(p.id, "id", q.id.data(), n, 1) +
                         writeSnapshotRows(p.id, "position", q.position.data(), n, 3) +
                         writeSnapshotRows(p.id, "velocity", q.velocity.data(), n, 3) +
                         writeSnapshotRows(p.id, "radius", q.radius.data(), n, 1) +
                         writeSnapshotRows(p.id, "force", q.force.data(), n, 3);
        MPI_Allreduce(&n, &total, 1, MPI_LONG_LONG, MPI_SUM, comm_);
        size.particlesRaw = total * 8 * (1 + 3 + 3 + 1 + 3);
        extendParticleVertices(total);
    }
    Handle g{H5Gcreate2(group.id, "gas", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose};
    check(g.id, "/" + name + "/gas");
    size.gas = writeSnapshotRows(g.id, "voidage", gas.voidage.data(), cells, 1) +
               writeSnapshotRows(g.id, "U", gas.U.data(), cells, 3) + writeSnapshotRows(g.id, "p", gas.p.data(), cells, 1);
    long long allCells = 0;
    MPI_Allreduce(&cells, &allCells, 1, MPI_LONG_LONG, MPI_SUM, comm_);
    size.gasRaw = allCells * 8 * (1 + 3 + 1);
    lastSize_ = size;
    allSize_.particles += size.particles;
    allSize_.gas += size.gas;
    allSize_.particlesRaw += size.particlesRaw;
    allSize_.gasRaw += size.gasRaw;
    allSize_.count += 1;

    check(appendRows(seriesSets_.back(), H5T_NATIVE_DOUBLE, snapshots(), &time, 1, rank_), "/snapshots/time");
    snapshotTimes_.push_back(time);
    snapshotParticles_.push_back(total);
    flush();
    if (rank_ == 0) writeXdmf();
}

void RunFile::extendParticleVertices(long long n)
{
    if (n <= nParticleVertices_) return;
    std::vector<long long> indices;
    for (long long i = nParticleVertices_; i < n; i++) indices.push_back(i);
    check(appendRows(particleVertices_, H5T_NATIVE_LLONG, nParticleVertices_, indices.data(), n - nParticleVertices_,
                     rank_),
          "/mesh/particleVertices");
    nParticleVertices_ = n;
}

// XDMF 3: two temporal collections, the gas on the hexahedra and the particles as vertex
// cells (a Polyvertex topology of one node each, from /mesh/particleVertices, which ParaView
// needs to draw them), whose data items point into the HDF5 file.
void RunFile::writeXdmf() const
{
    const std::string h5 = baseName(path_);
    const int snapshotPrecision = storage_.singlePrecision ? 4 : 8;
    auto item = [&](const std::string& dataset, long long rows, int cols, bool integer, int precision)
    {
        std::ostringstream s;
        s << "<DataItem Dimensions=\"" << rows;
        if (cols > 1) s << ' ' << cols;
        s << "\" NumberType=\"" << (integer ? "Int" : "Float") << "\" Precision=\"" << (integer ? 8 : precision)
          << "\" Format=\"HDF\">" << h5 << ":" << dataset << "</DataItem>";
        return s.str();
    };
    auto attribute = [&](const std::string& name, const std::string& dataset, long long rows, int cols,
                         const char* centre)
    {
        return "      <Attribute Name=\"" + name + "\" AttributeType=\"" + (cols == 3 ? "Vector" : "Scalar") +
               "\" Center=\"" + centre + "\">" + item(dataset, rows, cols, name == "id", snapshotPrecision) +
               "</Attribute>\n";
    };

    std::ostringstream x;
    x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n";
    x << "  <Grid Name=\"gas\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (size_t k = 0; k < snapshotTimes_.size(); k++)
    {
        const std::string s = "/snapshots/" + snapshotName(static_cast<long long>(k)) + "/gas/";
        x << "   <Grid Name=\"gas\" GridType=\"Uniform\">\n"
          << "    <Time Value=\"" << std::setprecision(10) << snapshotTimes_[k] << "\"/>\n"
          << "    <Topology TopologyType=\"Hexahedron\" NumberOfElements=\"" << nCells_ << "\">"
          << item("/mesh/hexahedra", nCells_, 8, true, 8) << "</Topology>\n"
          << "    <Geometry GeometryType=\"XYZ\">" << item("/mesh/points", nPoints_, 3, false, 8) << "</Geometry>\n"
          << attribute("voidage", s + "voidage", nCells_, 1, "Cell") << attribute("U", s + "U", nCells_, 3, "Cell")
          << attribute("p", s + "p", nCells_, 1, "Cell") << "   </Grid>\n";
    }
    x << "  </Grid>\n  <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (size_t k = 0; k < snapshotTimes_.size(); k++)
    {
        const long long n = snapshotParticles_[k];
        if (n < 0) continue;  // the gas alone
        const std::string s = "/snapshots/" + snapshotName(static_cast<long long>(k)) + "/particles/";
        x << "   <Grid Name=\"particles\" GridType=\"Uniform\">\n"
          << "    <Time Value=\"" << std::setprecision(10) << snapshotTimes_[k] << "\"/>\n"
          << "    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\" NodesPerElement=\"1\">"
          << "<DataItem ItemType=\"HyperSlab\" Dimensions=\"" << n << "\"><DataItem Dimensions=\"3 1\" Format=\"XML\">0 1 "
          << n << "</DataItem>" << item("/mesh/particleVertices", nParticleVertices_, 1, true, 8)
          << "</DataItem></Topology>\n"
          << "    <Geometry GeometryType=\"XYZ\">" << item(s + "position", n, 3, false, snapshotPrecision)
          << "</Geometry>\n"
          << attribute("id", s + "id", n, 1, "Node") << attribute("velocity", s + "velocity", n, 3, "Node")
          << attribute("radius", s + "radius", n, 1, "Node") << attribute("force", s + "force", n, 3, "Node")
          << "   </Grid>\n";
    }
    x << "  </Grid>\n </Domain>\n</Xdmf>\n";

    // write beside, then rename: a reader never sees half a file
    const std::string target = xdmfPath(path_), partial = target + ".partial";
    {
        std::ofstream out(partial);
        out << x.str();
        if (!out) throw RunFileError(target + ": cannot write the XDMF file");
    }
    if (std::rename(partial.c_str(), target.c_str()) != 0)
        throw RunFileError(target + ": cannot write the XDMF file");
}

} // namespace cfddem
