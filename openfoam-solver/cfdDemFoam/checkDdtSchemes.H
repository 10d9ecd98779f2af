// The time derivatives of the gas equations must be Euler's: pEqn.H's face-flux ddt
// correction, (phi^o - flux(eps^o U^o))/dt, is the Euler scheme's (SPEC section 3); another
// scheme would leave it inconsistent with UEqn's ddt terms. Checked before the run starts.
#ifndef checkDdtSchemes_H
#define checkDdtSchemes_H

#include "fvMesh.H"

inline void checkDdtSchemes(const Foam::fvMesh& mesh)
{
    for (const char* term : {"ddt(voidfraction,U)", "ddt(voidfraction)"})
    {
        Foam::ITstream& stream = mesh.ddtScheme(term);
        const Foam::word scheme(stream);
        if (scheme != "Euler")
        {
            FatalIOErrorInFunction(mesh.schemesDict())
                << "ddtSchemes: " << term << " is " << scheme << "; cfdDemFoam's "
                << "ddt flux correction is the Euler scheme's: set ddtSchemes "
                << "{ default Euler; }" << Foam::exit(Foam::FatalIOError);
        }
    }
}

#endif
