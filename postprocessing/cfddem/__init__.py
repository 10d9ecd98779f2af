"""Post-processing of cfdDemFoam runs: the analyses of SPEC section 6 (A1-A6), the comparison
with a reference solver (docs/reference-format.md) and the plots of a parameter study."""
