# Example programs (examples/*.c), built against the library and run by ctest;
# tests/../examples/check_examples.sh asserts what each one computes, and
# examples/check_install.sh installs the package to a temporary prefix and builds
# an example against it with find_package(diskimpact) and with pkg-config.
file(GLOB DI_EXAMPLES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
foreach(src ${DI_EXAMPLES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(example_${name} ${src})
  set_target_properties(example_${name} PROPERTIES OUTPUT_NAME ${name})
  target_link_libraries(example_${name} PRIVATE diskimpact::diskimpact)
endforeach()

add_test(NAME examples COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_examples.sh)
set_tests_properties(examples PROPERTIES TIMEOUT 600
  ENVIRONMENT "DI_BIN=$<TARGET_FILE:diskimpact_cli>;DI_EXAMPLES=$<TARGET_FILE_DIR:example_impact_modal>;OMP_NUM_THREADS=2")

# Not in the sanitizer build: an installed ASan library cannot be linked by a plain
# consumer, nor loaded into an uninstrumented python3.
if(NOT DI_SANITIZE)
add_test(NAME install_consumer COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_install.sh)
set_tests_properties(install_consumer PROPERTIES TIMEOUT 900 COST 5
  ENVIRONMENT "DI_PYTHON=${DI_PYTHON};DI_BUILD=${PROJECT_BINARY_DIR};DI_SRC=${PROJECT_SOURCE_DIR};DI_EXAMPLES=$<TARGET_FILE_DIR:example_impact_modal>;OMP_NUM_THREADS=2")
endif()

# The Python package's tests (python/tests, pytest) against the build's shared library and CLI.
if(DI_BUILD_SHARED AND DI_PYTHON AND NOT DI_SANITIZE)
  add_test(NAME python COMMAND ${DI_PYTHON} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/python/tests)
  set_tests_properties(python PROPERTIES TIMEOUT 600 COST 10
    ENVIRONMENT "PYTHONPATH=${PROJECT_SOURCE_DIR}/python;DISKIMPACT_LIB=$<TARGET_FILE:diskimpact_shared>;DI_BIN=$<TARGET_FILE:diskimpact_cli>;OMP_NUM_THREADS=2;PYTHONDONTWRITEBYTECODE=1")
endif()
