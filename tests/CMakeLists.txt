# Every tests/test_*.c is a C test executable linked to the library; every
# tests/cli_*.sh is a shell test run against the CLI (DI_BIN). Adding a test
# is adding a file. Tests whose name ends in _slow get the label "slow".
file(GLOB DI_C_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.c)
foreach(src ${DI_C_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(${name} PRIVATE diskimpact)
  if(name STREQUAL "test_fuzz_replay")
    target_sources(${name} PRIVATE ${PROJECT_SOURCE_DIR}/app/cli.c ${PROJECT_SOURCE_DIR}/app/cli_config.c ${PROJECT_SOURCE_DIR}/app/cli_gen.c ${PROJECT_SOURCE_DIR}/app/cli_model.c)
    target_compile_definitions(${name} PRIVATE DI_FUZZ_CORPUS="${CMAKE_CURRENT_SOURCE_DIR}/fuzz_corpus")
    target_include_directories(${name} PRIVATE ${PROJECT_BINARY_DIR}/generated)
  endif()
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES TIMEOUT 600 ENVIRONMENT "OMP_NUM_THREADS=2")
  if(name MATCHES "_slow$")
    set_tests_properties(${name} PROPERTIES LABELS slow)
  endif()
  # impacts on the lattice wall, up to 3620 points: not under ASan (the pair code's own tests,
  # test_pairs*, and test_oblique, cli_oblique on the lattice wall run there)
  if(name STREQUAL "test_pairs_impact")
    set_tests_properties(${name} PROPERTIES LABELS heavy)
  endif()
endforeach()

# A test model in its own directory (tests/<dir>/test_*.c): linked with the
# other .c files of that directory (the toy model: docs/architecture.md).
file(GLOB DI_DIR_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/test_*.c)
foreach(src ${DI_DIR_TESTS})
  get_filename_component(name ${src} NAME_WE)
  get_filename_component(dir ${src} DIRECTORY)
  file(GLOB extra CONFIGURE_DEPENDS ${dir}/*.c)
  list(REMOVE_ITEM extra ${src})
  add_executable(${name} ${src} ${extra})
  target_include_directories(${name} PRIVATE ${dir} ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE diskimpact)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES TIMEOUT 600 ENVIRONMENT "OMP_NUM_THREADS=2")
endforeach()

# PYTHON: the interpreter cmake/python.cmake chose (DI_PYTHON, /usr/bin/python3 first; empty: the
# scripts fall back to python3 on PATH). A pyenv shim first on PATH costs ~0.6 s of CPU per call
# (measured), and cli_collide.sh alone calls python ~35 times.
file(GLOB DI_SH_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli_*.sh)
foreach(src ${DI_SH_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_test(NAME ${name} COMMAND bash ${src})
  set_tests_properties(${name} PROPERTIES TIMEOUT 600
    SKIP_RETURN_CODE 77
    ENVIRONMENT "DI_BIN=$<TARGET_FILE:diskimpact_cli>;DI_LIB=$<TARGET_FILE:diskimpact>;DI_SRC=${PROJECT_SOURCE_DIR};OMP_NUM_THREADS=2;PYTHON=${DI_PYTHON}")
  # whole-figure runs: in the Release suite, not in the sanitizer job (3-5x slower there)
  if(name MATCHES "^cli_reproduce")
    set_tests_properties(${name} PROPERTIES LABELS heavy)
  endif()
endforeach()

# MPI tests exist only in the MPI build.
if(DI_ENABLE_MPI)
  file(GLOB DI_MPI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mpi_*.sh)
  foreach(src ${DI_MPI_TESTS})
    get_filename_component(name ${src} NAME_WE)
    add_test(NAME ${name} COMMAND bash ${src})
    set_tests_properties(${name} PROPERTIES TIMEOUT 600 LABELS mpi
      ENVIRONMENT "DI_BIN=$<TARGET_FILE:diskimpact_cli>;MPIRUN=${MPIEXEC_EXECUTABLE};OMP_NUM_THREADS=1")
  endforeach()
endif()

# The golden files are those of the default (portable) build. -DDI_NATIVE=ON lets the
# compiler contract a*b+c into FMA instructions, which changes results at round-off
# level (max |delta e| ~1e-13 measured), so the bitwise comparison does not apply there.
if(DI_NATIVE AND TEST cli_reproduce_golden)
  set_tests_properties(cli_reproduce_golden PROPERTIES DISABLED TRUE)
endif()
# The portable build runs model A ~3.4x slower than -march=native (bench/native.md): the
# golden test (a whole reproduce --quick) needs more than the default 600 s on a loaded
# 2-core machine.
if(TEST cli_reproduce_golden)
  set_tests_properties(cli_reproduce_golden PROPERTIES TIMEOUT 1800)
endif()

# The 3D lattice's portable force loops (sqrt and divide) on machines whose default is the AVX-512 kernel.
if(TEST test_lattice3d)
  add_test(NAME test_lattice3d_generic COMMAND test_lattice3d)
  set_tests_properties(test_lattice3d_generic PROPERTIES TIMEOUT 600 ENVIRONMENT "DI_KERNEL=generic;OMP_NUM_THREADS=2")
endif()

# Threads inside one 3D impact: libgomp's default spin-waiting burns the other helpers' CPU at
# every barrier on a loaded machine; passive waiting keeps the test's CPU time that of 1 thread.
if(TEST test_lattice3d_threads)
  set_tests_properties(test_lattice3d_threads PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=2;OMP_WAIT_POLICY=passive")
endif()

# ---- Not in the sanitizer job (label nosan): tests whose library and CLI code (src/, app/,
# include/) the other tests of the ASan/UBSan job execute as well, from per-test line coverage
# (gcc --coverage, session 7, docs/testing.md): the job still executes all 957 functions and
# 10170 of the 10172 lines that the whole job executed; the two lines it loses are error returns
# (modal3d.c:380, cmd_critical.c:123, both still run by the Release suite, which runs every test
# below). ASan CPU seconds saved in brackets (loaded machine), 130 of 489; main coverers after.
#   test_impact_lattice (37)     cli_journal, test_contact, cli_progress
#   cli_sphere (18)              cli_badinput, cli_sphere_cli, cli_outputs
#   test_thermal (16)            cli_journal, cli_collide, cli_tables
#   test_sphere_thermal (10)     cli_sphere_cli, cli_dump_sphere (loses modal3d.c:380)
#   test_contact_law (9)         cli_continuum, test_hysteresis
#   test_collide_modal_obl (8)   cli_collide, test_collide_modal
#   cli_softwall (8)             cli_tables, cli_oblique, cli_collide
#   cli_sphere_slow_v (8)        cli_sphere_cli
#   cli_thermal (7)              cli_journal, cli_tables (loses cmd_critical.c:123)
#   test_modal_spectrum (4)      cli_modal, cli_tables
#   cli_sweep (4)                cli_tables, cli_journal
set(DI_NOSAN_TESTS test_impact_lattice cli_sphere cli_sphere_slow_v test_thermal test_sphere_thermal test_contact_law
    test_collide_modal_obl cli_softwall cli_thermal test_modal_spectrum cli_sweep)
foreach(_di_name ${DI_NOSAN_TESTS})
  if(TEST ${_di_name})
    set_property(TEST ${_di_name} APPEND PROPERTY LABELS nosan)
  endif()
endforeach()

# ---- CI scheduling: ctest -j runs the tests in decreasing COST. A fresh clone has no
# Testing/Temporary/CTestCostData.txt, so without these the longest tests (defined late:
# cli_reproduce_golden is #65 of 81) started last and ran alone at the end of the run.
# Seconds of CPU measured in session 7 on the loaded 2-core machine (only the order matters);
# the sanitizer build has its own list (ASan/UBSan slows some tests 5x, others 1.5x).
# (python and install_consumer: examples/CMakeLists.txt.)
if(DI_SANITIZE)
  set(DI_TEST_COSTS test_impact_lattice 37 test_lattice3d_threads 27 cli_collide 27 cli_badinput 26
      test_modal_lwall 25 test_force_threads 24 test_critical_early 24 cli_sphere 18 cli_journal 17
      test_thermal 16 test_sphere_dynamics 15 test_lattice3d_hessian 14 test_impact_lattice3d 14
      test_modal_oblique 13 cli_continuum 13 cli_table 11 test_sphere_thermal 10 cli_sphere_cli 10
      cli_progress 10 test_contact_law 9 cli_oblique 9 test_collide_modal_obl 8 cli_sphere_slow_v 8
      cli_softwall 8 cli_figures 8 cli_thermal 7 cli_tables 7 cli_outputs 7 cli_theory 6)
else()
  set(DI_TEST_COSTS cli_reproduce_golden 250 test_modal_spectrum40_slow 60 test_pairs_impact 5
      cli_reproduce 26 cli_collide 25 test_force_threads 21 cli_reproduce_thermal 16 cli_reproduce_protocol 13 test_lattice3d_threads 13
      cli_badinput 13 test_lattice3d_hessian 10 test_modal_oblique 8 test_impact_lattice 8
      cli_journal 8 test_critical_early 7 cli_oblique 6 test_thermal 5 test_sphere_modes 5
      test_sphere_dynamics 5 test_impact_lattice3d 5 cli_sphere 5)
endif()
while(DI_TEST_COSTS)
  list(POP_FRONT DI_TEST_COSTS _di_name _di_cost)
  if(TEST ${_di_name})
    set_tests_properties(${_di_name} PROPERTIES COST ${_di_cost})
  endif()
endwhile()
