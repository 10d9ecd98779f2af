/*---------------------------------------------------------------------------*\
    CFD-DEM van der Waals suite -- GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "demCloud.H"
#include "IFstream.H"
#include "mathematicalConstants.H"
#include "PstreamBuffers.H"
#include "OSspecific.H"

#include <chrono>
#include <cmath>

namespace
{

using steadyClock = std::chrono::steady_clock;

Foam::scalar secondsSince(const steadyClock::time_point& t0)
{
    return std::chrono::duration<double>(steadyClock::now() - t0).count();
}

// One visiting particle: x(3) v(3) r J(3) index(on its DEM rank) id
enum record { X = 0, V = 3, R = 6, J = 7, INDEX = 10, ID = 11, recordSize = 12 };

// One reply: index K uf(3) fExplicit(3) fStress(3)
enum reply { RINDEX = 0, RK = 1, RUF = 2, REXPL = 5, RSTRESS = 8, replySize = 11 };

Foam::vector vec(const Foam::scalar* p)
{
    return Foam::vector(p[0], p[1], p[2]);
}

bool readModelA(const Foam::dictionary& dict)
{
    const Foam::word type(dict.getOrDefault<Foam::word>("modelType", "A"));
    if (type != "A" && type != "B")
    {
        FatalIOErrorInFunction(dict)
            << "modelType is " << type << "; it must be A (the paper's Eq. 4)"
            << " or B (SPEC section 3)" << Foam::exit(Foam::FatalIOError);
    }
    return type == "A";
}

Foam::scalar readMinVoidage(const Foam::dictionary& dict)
{
    const Foam::scalar v(dict.getOrDefault<Foam::scalar>("minVoidage", 0.2));
    if (!(v > 0 && v < 1))
    {
        FatalIOErrorInFunction(dict)
            << "minVoidage is " << v << "; it must lie in (0, 1)"
            << Foam::exit(Foam::FatalIOError);
    }
    return v;
}

// Exchanges per-rank lists: send[proci] goes to rank proci; received gets
// what each rank sent here, this rank's block first, then the others' in rank
// order, with the sender of each record in from (where given); bytesSent
// grows by the payload sent to other ranks. This rank's block is swapped in,
// not copied: send[me] comes back holding the last interval's storage, to be
// cleared and refilled.
void exchange
(
    Foam::List<Foam::DynamicList<Foam::scalar>>& send,
    const Foam::label stride,
    Foam::DynamicList<Foam::scalar>& received,
    Foam::DynamicList<Foam::label>* from,
    Foam::scalar& bytesSent
)
{
    using namespace Foam;
    const label me = Pstream::myProcNo();
    auto addSender = [&](const label nRecords, const label proci)
    {
        if (from) for (label k = 0; k < nRecords; k++) from->append(proci);
    };
    received.swap(send[me]);
    if (from)
    {
        from->clear();
        from->reserve(received.size()/stride);
    }
    addSender(received.size()/stride, me);
    if (!Pstream::parRun())
    {
        return;
    }
    PstreamBuffers buffers(Pstream::commsTypes::nonBlocking);
    forAll(send, proci)
    {
        if (proci != me && send[proci].size())
        {
            bytesSent += send[proci].size()*sizeof(scalar);
            UOPstream os(proci, buffers);
            os << static_cast<const UList<scalar>&>(send[proci]);
        }
    }
    labelList recvSizes;
    buffers.finishedSends(recvSizes);
    forAll(send, proci)
    {
        if (proci != me && recvSizes[proci])
        {
            UIPstream is(proci, buffers);
            const scalarList block(is);
            received.append(block);
            addSender(block.size()/stride, proci);
        }
    }
}

// Empties every rank's send list, keeping its storage, and reserves room
// for n records of the given stride in this rank's own.
void clearForRefill
(
    Foam::List<Foam::DynamicList<Foam::scalar>>& send,
    const Foam::label n,
    const Foam::label stride
)
{
    for (auto& s : send) s.clear();
    send[Foam::Pstream::myProcNo()].reserve(n*stride);
}

}

Foam::demCoupling::demCloud::demCloud
(
    const volVectorField& U,
    const volScalarField& p,
    const dimensionedScalar& rho,
    const dimensionedScalar& nu
)
:
    mesh_(U.mesh()),
    dict_
    (
        IOobject
        (
            "couplingProperties",
            mesh_.time().constant(),
            mesh_,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    ),
    rho_(rho),
    nu_(nu),
    modelA_(readModelA(dict_)),
    minVoidage_(readMinVoidage(dict_)),
    ownsMpi_(false),
    dem_(),
    demStepsPerCfdStep_(0),
    drag_(dragModel::New(dict_, cfddem::drag::Fluid{rho.value(), rho.value()*nu.value()})),
    voidage_(voidageModel::New(dict_, mesh_)),
    coupling_(momentumCoupling::New(dict_)),
    forces_(),
    search_(mesh_, polyMesh::FACE_PLANES),
    procBounds_(Pstream::nProcs()),
    cellOfId_(),
    locatedAt_(),
    locates_(0),
    voidfraction_
    (
        IOobject
        (
            "voidfraction",
            mesh_.time().timeName(),
            mesh_,
            IOobject::MUST_READ,
            IOobject::AUTO_WRITE
        ),
        mesh_
    ),
    fields_(mesh_),
    toCells_(Pstream::nProcs()),
    toParticles_(Pstream::nProcs()),
    gasTaken_(Zero),
    gasPending_(Zero),
    particlesGiven_(Zero),
    nParticles_(0),
    particleMass_(0),
    demCommands_(),
    demCommandsDone_(0),
    resumed_(mesh_.time().value() > 0.5*mesh_.time().deltaTValue()),
    checkpointInterval_(dict_.getOrDefault<scalar>("checkpointInterval", 0)),
    checkpointsKept_(dict_.getOrDefault<label>("checkpointsKept", 0))
{
    if (checkpointInterval_ < 0 || checkpointsKept_ < 0)
    {
        FatalIOErrorInFunction(dict_)
            << "checkpointInterval is " << checkpointInterval_ << " s and"
            << " checkpointsKept " << checkpointsKept_ << "; neither may be"
            << " negative (0: every write time, all kept)" << exit(FatalIOError);
    }
    Info<< "modelType " << (modelA_
        ? "A: the gas feels eps grad p, the particles -V_p grad p (the paper's Eq. 4)"
        : "B: the gas feels grad p, the particles the drag over eps (SPEC section 3)")
        << endl;
    const wordList forceNames(dict_.get<wordList>("forceModels"));
    forces_.setSize(forceNames.size());
    forAll(forceNames, i)
    {
        if (!modelA_ && forceNames[i] == "pressureGradient")
        {
            FatalIOErrorInFunction(dict_)
                << "forceModels has pressureGradient with modelType B: in model"
                << " B the gas pressure gradient is in the drag (SPEC section 3)"
                << exit(FatalIOError);
        }
        forces_.set(i, forceModel::New(dict_, forceNames[i]));
    }

    int initialised = 0;
    MPI_Initialized(&initialised);
    if (!initialised)
    {
        // A serial OpenFOAM run does not start MPI; LIGGGHTS needs it.
        MPI_Init(nullptr, nullptr);
        ownsMpi_ = true;
    }

    const Time& runTime = mesh_.time();
    const fileName caseDir(runTime.rootPath()/runTime.globalCaseName());
    const fileName demInput(dict_.get<fileName>("demInput"));
    const fileName demPath(demInput.isAbsolute() ? demInput : caseDir/demInput);
    if (!isFile(demPath))
    {
        FatalIOErrorInFunction(dict_)
            << "demInput is " << demInput << "; there is no file " << demPath
            << exit(FatalIOError);
    }
    // a run that starts later than 0 goes on from the checkpoint of its start
    const fileName checkpoint(checkpointDir(runTime.timeName()));
    if (resumed_ && !isFile(checkpoint/"dem.restart"))
    {
        const fileNameList written
        (
            readDir(caseDir/"checkpoints", fileName::DIRECTORY)
        );
        FatalErrorInFunction
            << "the run starts at t = " << runTime.timeName() << " s and there"
            << " is no DEM checkpoint for it (" << checkpoint/"dem.restart"
            << "); a coupled run goes on from a write time of an earlier run"
            << " (checkpoints written: " << written << ") or starts at 0"
            << exit(FatalError);
    }
    Info<< "Running the DEM input " << demPath << " (LIGGGHTS log: "
        << caseDir/"log.liggghts" << ")";
    if (resumed_)
    {
        Info<< ", going on from " << checkpoint;
    }
    Info<< endl;
    try
    {
        dem_.reset
        (
            new cfddem::DemEngine
            (
                MPI_COMM_WORLD,
                demPath,
                caseDir/"log.liggghts",
                dict_.getOrDefault<bool>("demScreen", false),
                resumed_ ? checkpoint/"dem.restart" : fileName()
            )
        );
    }
    catch (const std::exception& e)
    {
        FatalErrorInFunction << e.what() << exit(FatalError);
    }

    checkTimeSteps();
    readDemCommands();

    // Each rank's mesh bounds, slightly grown so that a sphere touching a
    // processor face reaches both sides.
    boundBox local(mesh_.points(), false);
    local.inflate(1e-9);
    procBounds_[Pstream::myProcNo()] = local;
    Pstream::gatherList(procBounds_);
    Pstream::scatterList(procBounds_);

    sendParticlesToCells();
    locate();
    computeVoidage();
    // Forces from the initial gas field; not given to the DEM, whose first
    // interval the gas has not yet taken part in (or, going on from a
    // checkpoint, gets the forces its restart holds).
    computeForces(U, p, false);
    if (resumed_)
    {
        readCheckpoint(checkpoint);
    }
    voidfraction_.oldTime();
    checkCellSize();

    Info<< "DEM: " << nParticles_ << " particles, " << particleMass_
        << " kg, DEM timestep " << dem_->timestep() << " s, "
        << demStepsPerCfdStep_ << " DEM steps per CFD step" << nl << endl;
    if (Pstream::parRun())
    {
        Info<< "Decomposition: " << Pstream::nProcs() << " ranks, at most "
            << balance_.lastMax << " particles a rank (max/mean "
            << balance_.meanRatio() << "); " << balance_.lastOffRank << " of "
            << nParticles_ << " particle centres outside their rank's cells"
            << " (coupled through another rank)" << nl << endl;
    }

    if (Pstream::master())
    {
        // a run that goes on starts a coupling.dat of its own, in the folder
        // of its start time
        const fileName dir(caseDir/"postProcessing"/"demCoupling"/runTime.timeName());
        mkDir(dir);
        log_.reset(new OFstream(dir/"coupling.dat"));
        log_()
            << "# time nParticles particleMass[kg] gasVolume[m3]"
            << " gasTaken[Ns](x y z) gasPending[Ns](x y z)"
            << " particlesGiven[Ns](x y z) momentumImbalance" << nl;
        log_().precision(16);

        // the walls' force on the beads, by wall (DEM/material.in: store_force yes): the
        // share of the beads' weight the walls carry, beside the gas's pressure drop
        const std::vector<cfddem::DemEngine::WallForce> walls(dem_->wallForces());
        if (!walls.empty())
        {
            const fileName wallDir
            (
                caseDir/"postProcessing"/"demWallForces"/runTime.timeName()
            );
            mkDir(wallDir);
            wallLog_.reset(new OFstream(wallDir/"wallForces.dat"));
            wallLog_() << "# time";
            for (const auto& w : walls)
            {
                wallLog_() << ' ' << word(w.wall) << "(x y z)";
            }
            wallLog_()
                << "  [N]: each wall's force on the beads at the CFD step's last"
                << " DEM step" << nl;
            wallLog_().precision(10);
        }
    }
}

Foam::demCoupling::demCloud::~demCloud()
{
    dem_.reset();
    if (ownsMpi_)
    {
        MPI_Finalize();
    }
}

void Foam::demCoupling::demCloud::checkTimeSteps()
{
    const Time& runTime = mesh_.time();
    const scalar cfdDt = runTime.deltaTValue();
    const scalar demDt = dem_->timestep();
    const fileName& input = dem_->inputScript();
    if (runTime.controlDict().getOrDefault<bool>("adjustTimeStep", false))
    {
        FatalIOErrorInFunction(runTime.controlDict())
            << "adjustTimeStep is yes; the coupling needs a fixed deltaT, an"
            << " integer multiple of the DEM timestep " << demDt << " s of "
            << input << exit(FatalIOError);
    }
    const scalar ratio = cfdDt/demDt;
    const label n = label(std::round(ratio));
    if (n < 1 || mag(ratio - n) > 1e-6*ratio)
    {
        FatalIOErrorInFunction(runTime.controlDict())
            << "deltaT is " << cfdDt << " s; it must be an integer multiple of"
            << " the DEM timestep " << demDt << " s of " << input
            << " (the ratio is " << ratio << ")" << exit(FatalIOError);
    }
    demStepsPerCfdStep_ = n;

    scalar contactTime = 0;
    try
    {
        contactTime = dem_->contactTime();
    }
    catch (const std::exception& e)
    {
        FatalErrorInFunction << e.what() << exit(FatalError);
    }
    if (demDt > 0.2*contactTime)
    {
        FatalErrorInFunction
            << input << ": timestep is " << demDt << " s; it must be at most a"
            << " fifth of the contact time pi sqrt(m_eff/k_n) = " << contactTime
            << " s, i.e. <= " << 0.2*contactTime << " s" << exit(FatalError);
    }
}

void Foam::demCoupling::demCloud::readDemCommands()
{
    dict_.readIfPresent("demCommands", demCommands_);
    for (label i = 1; i < demCommands_.size(); i++)
    {
        if (demCommands_[i].first() < demCommands_[i - 1].first())
        {
            FatalIOErrorInFunction(dict_)
                << "demCommands: the times must not decrease; "
                << demCommands_[i].first() << " s follows "
                << demCommands_[i - 1].first() << " s" << exit(FatalIOError);
        }
    }
    // A run that goes on from a checkpoint has set its DEM up anew from the DEM input: the
    // restart holds the particles, not what the commands before the start time changed (a
    // fix's properties: -start fluidized's cohesion). Those commands run again now, in order.
    demCommandsDone_ = 0;
    const scalar start = mesh_.time().value();
    for
    (
        const label n = demCommandsUntil(start - mesh_.time().deltaTValue());
        demCommandsDone_ < n;
        demCommandsDone_++
    )
    {
        const Tuple2<scalar, string>& command = demCommands_[demCommandsDone_];
        Info<< "DEM command of t = " << command.first() << " s, again on going on from t = "
            << start << " s: " << command.second() << endl;
        runDemCommand(command.second());
    }
}

Foam::label Foam::demCoupling::demCloud::demCommandsUntil(const scalar t) const
{
    // the commands whose time lies before t + half a step (times do not decrease)
    label n = 0;
    while
    (
        n < demCommands_.size()
     && demCommands_[n].first() < t + 0.5*mesh_.time().deltaTValue()
    )
    {
        n++;
    }
    return n;
}

void Foam::demCoupling::demCloud::runDemCommands()
{
    // evolve() runs the DEM interval that ends at the current time
    const scalar intervalStart = mesh_.time().value() - mesh_.time().deltaTValue();
    for (const label n = demCommandsUntil(intervalStart); demCommandsDone_ < n; demCommandsDone_++)
    {
        const string& line = demCommands_[demCommandsDone_].second();
        Info<< "DEM command at t = " << intervalStart << " s: " << line << endl;
        runDemCommand(line);
    }
}

void Foam::demCoupling::demCloud::runDemCommand(const string& line)
{
    try
    {
        dem_->command(line);
    }
    catch (const std::exception& e)
    {
        FatalErrorInFunction << e.what() << exit(FatalError);
    }
}

void Foam::demCoupling::demCloud::checkCellSize() const
{
    scalar dMax = 0;
    for (label k = 0; k < visitors_.size()/recordSize; k++)
    {
        dMax = max(dMax, 2*visitors_[k*recordSize + R]);
    }
    reduce(dMax, maxOp<scalar>());
    label nSmall = 0;
    scalar smallest = GREAT;
    forAll(mesh_.cells(), celli)
    {
        const boundBox bb(mesh_.points(), mesh_.cellPoints()[celli], false);
        const scalar extent = cmptMin(bb.span());
        smallest = min(smallest, extent);
        if (extent < 3*dMax) nSmall++;
    }
    reduce(nSmall, sumOp<label>());
    reduce(smallest, minOp<scalar>());
    if (nSmall)
    {
        WarningInFunction
            << nSmall << " cells are smaller than 3 particle diameters (smallest"
            << " cell extent " << smallest << " m, largest particle diameter "
            << dMax << " m): their voidage is noisy and may reach minVoidage "
            << minVoidage_ << endl;
    }
}

void Foam::demCoupling::demCloud::sendParticlesToCells()
{
    const auto t0 = steadyClock::now();
    const cfddem::DemEngine& dem = *dem_;
    List<DynamicList<scalar>>& send = toCells_;
    clearForRefill(send, dem.nLocal(), recordSize);
    vector given(Zero);
    scalar mass = 0;
    const boundBox& own = procBounds_[Pstream::myProcNo()];
    label offRank = 0;
    for (label i = 0; i < dem.nLocal(); i++)
    {
        const point c(vec(dem.position(i)));
        if (!own.contains(c)) offRank++;
        const scalar r = dem.radius(i);
        const vector v(vec(dem.velocity(i)));
        const vector J(vec(dem.fluidImpulse(i)));
        given += J;
        mass += dem.mass(i);
        forAll(procBounds_, proci)
        {
            if (procBounds_[proci].overlaps(c, r*r))
            {
                DynamicList<scalar>& s = send[proci];
                s.append(c.x()); s.append(c.y()); s.append(c.z());
                s.append(v.x()); s.append(v.y()); s.append(v.z());
                s.append(r);
                s.append(J.x()); s.append(J.y()); s.append(J.z());
                s.append(scalar(i));
                s.append(scalar(dem.id(i)));
            }
        }
    }
    dem_->resetFluidImpulse();
    particlesGiven_ += returnReduce(given, sumOp<vector>());
    particleMass_ = returnReduce(mass, sumOp<scalar>());
    nParticles_ = dem.nGlobal();
    if (Pstream::parRun())
    {
        balance_.lastMax = returnReduce(label(dem.nLocal()), maxOp<label>());
        balance_.lastOffRank = returnReduce(offRank, sumOp<label>());
        const scalar ratio =
            balance_.lastMax*Pstream::nProcs()/max(scalar(nParticles_), scalar(1));
        balance_.steps++;
        balance_.sumRatio += ratio;
        balance_.worstRatio = max(balance_.worstRatio, ratio);
        balance_.particleSteps += nParticles_;
        balance_.offRankSteps += balance_.lastOffRank;
    }

    exchange(send, recordSize, visitors_, &visitorOrigin_, balance_.bytesSent);
    time_.exchange += secondsSince(t0);
}

void Foam::demCoupling::demCloud::locate()
{
    const auto t0 = steadyClock::now();
    const label n = visitors_.size()/recordSize;
    visitorCell_.setSize(n);
    const label last = locates_++;
    for (label k = 0; k < n; k++)
    {
        const scalar* rec = &visitors_[k*recordSize];
        const point c(vec(rec + X));
        const label id = label(rec[ID]);
        if (id >= cellOfId_.size())
        {
            const label size = max(id + 1, 2*cellOfId_.size());
            cellOfId_.setSize(size, -1);
            locatedAt_.setSize(size, -1);
        }
        // Walk from the cell of the last locate; the octree where there is
        // none (a particle new to this rank) or the walk fails.
        const label seed = locatedAt_[id] == last ? cellOfId_[id] : -1;
        label celli = seed >= 0 ? search_.findCell(c, seed, false) : -1;
        if (celli < 0)
        {
            celli = search_.findCell(c, -1, true);
        }
        visitorCell_[k] = celli;
        if (celli >= 0)
        {
            cellOfId_[id] = celli;
            locatedAt_[id] = locates_;
        }
    }
    time_.locate += secondsSince(t0);
}

void Foam::demCoupling::demCloud::computeVoidage()
{
    const auto t0 = steadyClock::now();
    scalarField solid(mesh_.nCells(), Zero);
    forAll(visitorCell_, k)
    {
        const scalar* rec = &visitors_[k*recordSize];
        voidage_->addParticle(vec(rec + X), rec[R], visitorCell_[k], solid);
    }
    const scalarField eps(1 - solid/mesh_.V());
    label clipped = 0;
    scalar dropped = 0;
    forAll(eps, c)
    {
        if (eps[c] < minVoidage_)
        {
            clipped++;
            dropped += (minVoidage_ - eps[c])*mesh_.V()[c];
        }
    }
    voidfraction_.primitiveFieldRef() = max(eps, minVoidage_);
    voidfraction_.correctBoundaryConditions();
    reduce(clipped, sumOp<label>());
    if (clipped)
    {
        // the floor keeps the gas equations solvable, but the solid it drops
        // is drag and weight the gas no longer carries: say so once, count it
        reduce(dropped, sumOp<scalar>());
        const scalar total = returnReduce(sum(solid), sumOp<scalar>());
        const scalar fraction = total > 0 ? dropped/total : 0;
        if (floor_.steps == 0)
        {
            WarningInFunction
                << "at t = " << mesh_.time().timeName() << " s the voidage of "
                << clipped << " cell(s) fell below minVoidage " << minVoidage_
                << " and was clipped to it: " << dropped << " m3 of solid ("
                << 100*fraction << " % of the particles' volume) is not seen "
                << "by the gas; the progress lines count the steps that clip"
                << endl;
        }
        floor_.steps++;
        floor_.cellSteps += clipped;
        if (dropped > floor_.worstDropped)
        {
            floor_.worstDropped = dropped;
            floor_.worstFraction = fraction;
        }
    }
    time_.voidage += secondsSince(t0);
}

void Foam::demCoupling::demCloud::computeForces
(
    const volVectorField& U,
    const volScalarField& p,
    const bool giveToDem
)
{
    auto t0 = steadyClock::now();
    for (forceModel& f : forces_)
    {
        f.update(U, p, rho_, nu_);
    }
    const label nCells = mesh_.nCells();
    scalarField Ksum(nCells, Zero);
    vectorField KvSum(nCells, Zero), dragSum(nCells, Zero), Jsum(nCells, Zero);
    List<DynamicList<scalar>>& replies = toParticles_;
    clearForRefill(replies, visitorCell_.size(), replySize);
    forAll(visitorCell_, k)
    {
        const label c = visitorCell_[k];
        if (c < 0) continue;
        const scalar* rec = &visitors_[k*recordSize];
        const vector v(vec(rec + V));
        const scalar r = rec[R];
        const scalar Vp = 4.0/3.0*constant::mathematical::pi*pow3(r);
        const scalar eps = voidfraction_[c];
        const vector& u = U[c];
        scalar K = drag_->coefficient(2*r, eps, mag(u - v));
        if (!modelA_)
        {
            K /= eps;  // model B: f_B = f_d / eps (Zhou et al. 2010, set I)
        }
        vector fStress(Zero);
        for (const forceModel& f : forces_)
        {
            fStress += f.force(c, Vp);
        }
        scalar demK;
        vector demUf, demExplicit;
        coupling_->particleDrag(K, u, v, demK, demUf, demExplicit);

        Ksum[c] += K;
        KvSum[c] += K*v;
        dragSum[c] += K*(u - v);
        Jsum[c] += vec(rec + J);

        DynamicList<scalar>& s = replies[visitorOrigin_[k]];
        s.append(rec[INDEX]);
        s.append(demK);
        for (const vector& w : {demUf, demExplicit, fStress})
        {
            s.append(w.x()); s.append(w.y()); s.append(w.z());
        }
    }

    const scalarField rhoV(rho_.value()*mesh_.V().field());
    const scalar interval = demStepsPerCfdStep_*dem_->timestep();
    fields_.Ksl.primitiveFieldRef() = Ksum/rhoV;
    vectorField& Us = fields_.Us.primitiveFieldRef();
    forAll(Us, c)
    {
        Us[c] = Ksum[c] > 0 ? KvSum[c]/Ksum[c] : vector::zero;
    }
    fields_.explicitDrag.primitiveFieldRef() = dragSum/rhoV;
    fields_.deliveredDrag.primitiveFieldRef() = Jsum/(rhoV*interval);
    fields_.Ksl.correctBoundaryConditions();
    fields_.Us.correctBoundaryConditions();
    fields_.explicitDrag.correctBoundaryConditions();
    fields_.deliveredDrag.correctBoundaryConditions();
    time_.forces += secondsSince(t0);

    t0 = steadyClock::now();
    exchange(replies, replySize, replies_, nullptr, balance_.bytesSent);
    const DynamicList<scalar>& back = replies_;
    cfddem::DemEngine& dem = *dem_;
    boolList answered(dem.nLocal(), false);
    for (label k = 0; k < back.size()/replySize; k++)
    {
        const scalar* rep = &back[k*replySize];
        const label i = label(rep[RINDEX]);
        answered[i] = true;
        if (giveToDem)
        {
            dem.setFluidForce(i, rep[RK], rep + RUF, rep + REXPL, rep + RSTRESS);
        }
    }
    time_.exchange += secondsSince(t0);

    label nOutside = 0;
    boundBox outside;
    long long firstId = -1;
    forAll(answered, i)
    {
        if (!answered[i])
        {
            if (!nOutside) firstId = dem.id(i);
            nOutside++;
            outside.add(point(vec(dem.position(i))));
        }
    }
    if (returnReduce(nOutside, sumOp<label>()))
    {
        reduce(nOutside, sumOp<label>());
        outside.reduce();
        FatalErrorInFunction
            << nOutside << " of " << nParticles_ << " DEM particles have their"
            << " centre outside the CFD mesh (rank " << Pstream::myProcNo()
            << ": first id " << label(firstId) << "); their centres span "
            << outside << ", the mesh spans " << mesh_.bounds()
            << ". The DEM region and walls must lie inside the mesh."
            << exit(FatalError);
    }
}

void Foam::demCoupling::demCloud::evolve
(
    const volVectorField& U,
    const volScalarField& p
)
{
    runDemCommands();
    const auto t0 = steadyClock::now();
    dem_->run(demStepsPerCfdStep_);
    time_.dem += secondsSince(t0);

    sendParticlesToCells();
    locate();
    computeVoidage();
    computeForces(U, p, true);
}

Foam::tmp<Foam::volScalarField> Foam::demCoupling::demCloud::implicitDrag() const
{
    return coupling_->implicitCoefficient(fields_);
}

Foam::tmp<Foam::volVectorField> Foam::demCoupling::demCloud::explicitForce() const
{
    return coupling_->explicitForce(fields_);
}

Foam::tmp<Foam::volScalarField> Foam::demCoupling::demCloud::pressureFraction() const
{
    if (modelA_)
    {
        return tmp<volScalarField>::New("pressureFraction", voidfraction_);
    }
    return tmp<volScalarField>::New
    (
        IOobject("pressureFraction", mesh_.time().timeName(), mesh_),
        mesh_,
        dimensionedScalar("one", dimless, 1.0),
        voidfraction_.boundaryField().types()
    );
}

void Foam::demCoupling::demCloud::gasSolved(const volVectorField& U)
{
    const scalar interval = demStepsPerCfdStep_*dem_->timestep();
    const scalarField rhoVdt(rho_.value()*mesh_.V().field()*interval);
    const tmp<volVectorField> taken(coupling_->gasTaken(fields_, U));
    const tmp<volVectorField> pending(coupling_->pending(fields_, U));
    gasTaken_ += gSum(rhoVdt*taken().primitiveField());
    gasPending_ = gSum(rhoVdt*pending().primitiveField());
    fields_.pendingDrag = pending();
    writeLog();
}

Foam::fileName Foam::demCoupling::demCloud::checkpointDir
(
    const word& timeName
) const
{
    const Time& runTime = mesh_.time();
    return runTime.rootPath()/runTime.globalCaseName()/"checkpoints"/timeName;
}


void Foam::demCoupling::demCloud::writeCheckpoint()
{
    const Time& runTime = mesh_.time();
    if (checkpointInterval_ > 0)
    {
        const scalar n = runTime.value()/checkpointInterval_;
        if (mag(n - std::round(n))*checkpointInterval_ > 0.5*runTime.deltaTValue())
        {
            return;
        }
    }
    const fileName dir(checkpointDir(runTime.timeName()));
    if (Pstream::master())
    {
        mkDir(dir);
    }
    returnReduce(label(0), sumOp<label>());  // the folder before LIGGGHTS writes
    try
    {
        dem_->writeRestart(dir/"dem.restart");
    }
    catch (const std::exception& e)
    {
        FatalErrorInFunction << e.what() << exit(FatalError);
    }
    const label nCells = returnReduce(mesh_.nCells(), sumOp<label>());
    if (Pstream::master())
    {
        // the coupling's state; the pending drag is the time folder's pendingDrag
        OFstream os(dir/"coupling");
        os.precision(17);
        os  << "// cfdDemFoam checkpoint: the coupling's state at t = "
            << mesh_.time().timeName() << " s (SPEC V9)" << nl;
        dictionary state;
        state.add("demStep", label(dem_->step()));
        state.add("nParticles", nParticles_);
        state.add("particleMass", particleMass_);
        state.add("nCells", nCells);
        state.add("nProcs", Pstream::nProcs());
        state.add("gasTaken", gasTaken_);
        state.add("gasPending", gasPending_);
        state.add("particlesGiven", particlesGiven_);
        state.write(os, false);

        if (checkpointsKept_ > 0)
        {
            // the oldest complete ones beyond the number kept
            fileNameList written(readDir(dir.path(), fileName::DIRECTORY));
            scalarList times(written.size());
            forAll(written, i)
            {
                times[i] = readScalar(written[i]);
            }
            const labelList order(sortedOrder(times));
            for (label i = 0; i + checkpointsKept_ < order.size(); i++)
            {
                rmDir(dir.path()/written[order[i]]);
            }
        }
    }
}


void Foam::demCoupling::demCloud::readCheckpoint(const fileName& dir)
{
    const fileName file(dir/"coupling");
    if (!isFile(file))
    {
        FatalErrorInFunction
            << "the checkpoint " << dir << " has a DEM restart but no "
            << "coupling state (" << file << "): it was cut off while written;"
            << " go on from an earlier one" << exit(FatalError);
    }
    IFstream is(file);
    const dictionary state(is);
    const label demStep(state.get<label>("demStep"));
    if (dem_->step() != demStep)
    {
        FatalIOErrorInFunction(state)
            << "the DEM is at step " << label(dem_->step()) << " and the"
            << " checkpoint at step " << demStep << ": the DEM input did not read"
            << " the checkpoint (it must read_restart ${restartFile})"
            << exit(FatalIOError);
    }
    const scalar mass(state.get<scalar>("particleMass"));
    if
    (
        state.get<label>("nParticles") != nParticles_
     || mag(mass - particleMass_) > 1e-9*mass
    )
    {
        FatalIOErrorInFunction(state)
            << "the DEM has " << nParticles_ << " particles of " << particleMass_
            << " kg, the checkpoint " << state.get<label>("nParticles") << " of "
            << mass << " kg: other beads than the run's (the DEM input changed?)"
            << exit(FatalIOError);
    }
    const label nCells(returnReduce(mesh_.nCells(), sumOp<label>()));
    if (state.get<label>("nCells") != nCells)
    {
        FatalIOErrorInFunction(state)
            << "the mesh has " << nCells << " cells, the checkpoint's run "
            << state.get<label>("nCells") << ": not the mesh of the run"
            << exit(FatalIOError);
    }
    // the drag the gas took in the step before the checkpoint, which the DEM
    // delivers in the next interval
    fields_.pendingDrag = volVectorField
    (
        IOobject
        (
            "pendingDrag",
            mesh_.time().timeName(),
            mesh_,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        ),
        mesh_
    );
    gasTaken_ = state.get<vector>("gasTaken");
    gasPending_ = state.get<vector>("gasPending");
    particlesGiven_ = state.get<vector>("particlesGiven");
    // the wall times stay this invocation's, as its progress line
    Info<< "Going on from the checkpoint of t = " << mesh_.time().timeName()
        << " s (DEM step " << demStep << ")" << endl;
}


void Foam::demCoupling::demCloud::trafficPerStep
(
    scalar& meanBytes,
    scalar& maxBytes
) const
{
    const scalar mine = balance_.steps ? balance_.bytesSent/balance_.steps : 0;
    meanBytes = returnReduce(mine, sumOp<scalar>())/Pstream::nProcs();
    maxBytes = returnReduce(mine, maxOp<scalar>());
}


Foam::scalar Foam::demCoupling::demCloud::momentumImbalance() const
{
    return
        mag(gasTaken_ - gasPending_ - particlesGiven_)
       /max(mag(particlesGiven_), VSMALL);
}

void Foam::demCoupling::demCloud::writeLog() const
{
    const scalar gasVolume = gSum(voidfraction_.primitiveField()*mesh_.V().field());
    writeWallForces();  // a gather: every rank, before the master alone writes
    if (!log_.valid()) return;
    OFstream& os = log_.ref();
    os  << mesh_.time().timeName() << ' ' << nParticles_ << ' ' << particleMass_
        << ' ' << gasVolume;
    for (const vector& w : {gasTaken_, gasPending_, particlesGiven_})
    {
        os << ' ' << w.x() << ' ' << w.y() << ' ' << w.z();
    }
    os << ' ' << momentumImbalance() << nl;
    os.flush();
}

void Foam::demCoupling::demCloud::writeWallForces() const
{
    const std::vector<cfddem::DemEngine::WallForce> walls(dem_->wallForces());
    List<vector> forces(walls.size());
    forAll(forces, w)
    {
        forces[w] = vector(walls[w].force[0], walls[w].force[1], walls[w].force[2]);
    }
    Pstream::listCombineGather(forces, plusEqOp<vector>());
    if (!wallLog_.valid()) return;
    OFstream& os = wallLog_.ref();
    os  << mesh_.time().timeName();
    for (const vector& f : forces)
    {
        os << ' ' << f.x() << ' ' << f.y() << ' ' << f.z();
    }
    os << nl;
}
