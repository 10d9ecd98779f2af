/*---------------------------------------------------------------------------*\
    CFD-DEM van der Waals suite -- GPL-3.0-or-later

Class
    Foam::demCoupling::couplingFields

Description
    The per-cell sums of one coupling interval that the gas equations see,
    all per unit gas density (the solver's pressure is kinematic):
        Ksl            sum_i K_i / (rho V_c)                          [1/s]
        Us             sum_i K_i v_i / sum_i K_i                      [m/s]
        explicitDrag   sum_i K_i (u_c - v_i) / (rho V_c)              [m/s^2]
                       (written at write times as particleDrag)
        deliveredDrag  sum_i J_i / (rho V_c dt), J_i the drag impulse the
                       DEM gave particle i in the interval just run   [m/s^2]
        pendingDrag    the drag the gas took in its previous step and
                       the DEM delivers in the next interval          [m/s^2]

\*---------------------------------------------------------------------------*/

#ifndef demCoupling_couplingFields_H
#define demCoupling_couplingFields_H

#include "volFields.H"

namespace Foam
{
namespace demCoupling
{

struct couplingFields
{
    volScalarField Ksl;
    volVectorField Us;
    volVectorField explicitDrag;
    volVectorField deliveredDrag;
    volVectorField pendingDrag;

    explicit couplingFields(const fvMesh& mesh);
};

} // End namespace demCoupling
} // End namespace Foam

#endif
