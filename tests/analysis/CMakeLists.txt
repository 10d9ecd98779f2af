# Post-processing of the analyses (postprocessing/cfddem, SPEC section 6): Python unittest
# modules on synthetic runs with known answers.
set(ANALYSIS_TESTS ${CMAKE_CURRENT_SOURCE_DIR})
foreach(name run_input voidage_pdf solid_velocity bubbles frequency compare analyse_cli study wallmap dpmfoam decomposition weight_budget trends bed_height bed_surface timeline slugs)
  add_test(NAME analysis.${name}
           COMMAND /usr/bin/python3 -m unittest -v test_${name}
           WORKING_DIRECTORY ${ANALYSIS_TESTS})
  set_tests_properties(analysis.${name} PROPERTIES
                       ENVIRONMENT "PYTHONPATH=${ANALYSIS_TESTS}:${ANALYSIS_TESTS}/../../postprocessing;PYTHONDONTWRITEBYTECODE=1"
                       TIMEOUT 600)
endforeach()
