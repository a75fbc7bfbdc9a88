# One GoogleTest executable per test folder: tests/<layer>/<module or case>/*.cpp.
include(GoogleTest)
set(IBDEM_ALL_LIBS)
foreach(lib ibdem_core ibdem_geometry ibdem_dem ibdem_grid ibdem_fluid ibdem_coupling ibdem_analysis ibdem_io ibdem_app)
  if(TARGET ${lib})
    list(APPEND IBDEM_ALL_LIBS ${lib})
  endif()
endforeach()
file(GLOB layers LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(layer_dir ${layers})
  if(NOT IS_DIRECTORY ${layer_dir})
    continue()
  endif()
  get_filename_component(layer ${layer_dir} NAME)
  file(GLOB groups LIST_DIRECTORIES true ${layer_dir}/*)
  foreach(group_dir ${groups})
    if(NOT IS_DIRECTORY ${group_dir})
      continue()
    endif()
    get_filename_component(group ${group_dir} NAME)
    file(GLOB test_sources CONFIGURE_DEPENDS ${group_dir}/*.cpp)
    if(NOT test_sources)
      continue()
    endif()
    set(exe test_${layer}_${group})
    add_executable(${exe} ${test_sources})
    target_link_libraries(${exe} PRIVATE ${IBDEM_ALL_LIBS} GTest::gtest_main)
    target_compile_definitions(${exe} PRIVATE IBDEM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                              IBDEM_BINARY_DIR="${CMAKE_BINARY_DIR}")
    gtest_discover_tests(${exe} PROPERTIES LABELS ${layer} DISCOVERY_TIMEOUT 60)
  endforeach()
endforeach()

# Shell-driven regression tests of the whole program.
if(TARGET ibdem)
  add_test(NAME Restart.KilledRunRestartsBitIdentical
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/regression/restart/kill_and_restart.sh $<TARGET_FILE:ibdem>)
  set_tests_properties(Restart.KilledRunRestartsBitIdentical PROPERTIES LABELS regression TIMEOUT 300)
  add_test(NAME Outputs.RunFolderOpensInVtkReaders
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/regression/outputs/run_folder_opens.sh $<TARGET_FILE:ibdem> ${CMAKE_SOURCE_DIR})
  set_tests_properties(Outputs.RunFolderOpensInVtkReaders PROPERTIES LABELS regression TIMEOUT 300)
  add_test(NAME Cli.BadInputStopsCleanlyAndLosesNothing
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/regression/cli/cli_errors.sh $<TARGET_FILE:ibdem> ${CMAKE_SOURCE_DIR})
  set_tests_properties(Cli.BadInputStopsCleanlyAndLosesNothing PROPERTIES LABELS regression TIMEOUT 300)
  add_test(NAME Cli.HostileInputsAndFaultsAreSurvived
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/regression/cli/hardening.sh $<TARGET_FILE:ibdem> ${CMAKE_SOURCE_DIR})
  set_tests_properties(Cli.HostileInputsAndFaultsAreSurvived PROPERTIES LABELS regression TIMEOUT 300)
  add_test(NAME Pinned.ThreeShortCasesBitIdentical
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/regression/pinned/pinned_outputs.sh $<TARGET_FILE:ibdem> ${CMAKE_SOURCE_DIR})
  set_tests_properties(Pinned.ThreeShortCasesBitIdentical PROPERTIES LABELS regression TIMEOUT 600)
  add_test(NAME Outputs.ReportParaViewStateAndWallWear
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/regression/outputs/report_and_state.sh $<TARGET_FILE:ibdem> ${CMAKE_SOURCE_DIR})
  set_tests_properties(Outputs.ReportParaViewStateAndWallWear PROPERTIES LABELS regression TIMEOUT 300)
  add_test(NAME Cli.EveryShippedCasePassesCheck
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/regression/cli/check_all_cases.sh $<TARGET_FILE:ibdem> ${CMAKE_SOURCE_DIR})
  set_tests_properties(Cli.EveryShippedCasePassesCheck PROPERTIES LABELS regression TIMEOUT 300)
  add_test(NAME Restart.KilledFluidRunRestartsBitIdentical
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/regression/restart/fluid_kill_and_restart.sh $<TARGET_FILE:ibdem>)
  set_tests_properties(Restart.KilledFluidRunRestartsBitIdentical PROPERTIES LABELS regression TIMEOUT 300)
  add_test(NAME Restart.MayChangeOnlyTheEndAndTheLaterInflow
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/regression/restart/change_on_restart.sh $<TARGET_FILE:ibdem>)
  set_tests_properties(Restart.MayChangeOnlyTheEndAndTheLaterInflow PROPERTIES LABELS regression TIMEOUT 300)
  add_test(NAME Restart.StartsFromAnotherRunsCheckpoint
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/regression/restart/start_from.sh $<TARGET_FILE:ibdem>)
  set_tests_properties(Restart.StartsFromAnotherRunsCheckpoint PROPERTIES LABELS regression TIMEOUT 300)
endif()

# The analysis scripts (scripts/analysis/, docs/analysis.md) on short real runs.
if(TARGET ibdem)
  add_test(NAME Analysis.ScriptsReadRunFolders
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/regression/analysis/analysis_runs.sh $<TARGET_FILE:ibdem> ${CMAKE_SOURCE_DIR})
  set_tests_properties(Analysis.ScriptsReadRunFolders PROPERTIES LABELS regression TIMEOUT 300)
endif()

# The Python package (python/ibdem, docs/python.md) with Debian's python3: its unit tests
# (seconds; no program needed), the run report in headless Chromium and the ParaView state in
# pvpython (each skipped, exit 77, where chromium or pvpython is not installed).
set(IBDEM_PY_ENV "PYTHONPATH=${CMAKE_SOURCE_DIR}/python;MPLBACKEND=Agg;IBDEM_PROGRESS=0")
add_test(NAME Python.PackageUnitTests
         COMMAND /usr/bin/python3 -m unittest discover -s ${CMAKE_SOURCE_DIR}/python/ibdem/tests
                 -t ${CMAKE_SOURCE_DIR}/python)
add_test(NAME Python.ReportInBrowser COMMAND /usr/bin/python3 -m ibdem.tests.browser_test)
add_test(NAME Python.ParaViewState COMMAND /usr/bin/python3 -m ibdem.tests.paraview_test)
set_tests_properties(Python.PackageUnitTests Python.ReportInBrowser Python.ParaViewState PROPERTIES
                     LABELS unit TIMEOUT 300 SKIP_RETURN_CODE 77 ENVIRONMENT "${IBDEM_PY_ENV}"
                     WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}/python)
