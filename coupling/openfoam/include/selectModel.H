/*---------------------------------------------------------------------------*\
    CFD-DEM van der Waals suite -- GPL-3.0-or-later

Function
    Foam::demCoupling::selectModel

Description
    The body every run-time selectable model's New() shares: look the type
    up in the model's constructor table and construct it, or stop with
    OpenFOAM's FatalIOError that names the dictionary, the key and the valid
    types.

\*---------------------------------------------------------------------------*/

#ifndef demCoupling_selectModel_H
#define demCoupling_selectModel_H

#include "dictionary.H"
#include "autoPtr.H"
#include "error.H"

#include <utility>

namespace Foam
{
namespace demCoupling
{

template<class Model, class Table, class... Args>
autoPtr<Model> selectModel
(
    const dictionary& dict,
    const word& key,
    const word& type,
    const Table& table,
    Args&&... args
)
{
    Info<< "Selecting " << key << ' ' << type << endl;

    auto cstrIter = table.cfind(type);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup(dict, key, type, table) << exit(FatalIOError);
    }

    return autoPtr<Model>(cstrIter()(std::forward<Args>(args)...));
}

} // End namespace demCoupling
} // End namespace Foam

#endif
