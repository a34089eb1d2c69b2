# bench/vtk_compare.py's own logic (its --images folder, its retries when the X server goes away),
# without VTK or an X server: Python's unittest, with Debian's python3 as the script runs with.
find_program(PSPLAT_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(PSPLAT_SYSTEM_PYTHON)
  add_test(NAME bench.VtkCompareRetriesAndImagesFolder
    COMMAND ${PSPLAT_SYSTEM_PYTHON} -m unittest -v vtk_compare_test
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(bench.VtkCompareRetriesAndImagesFolder PROPERTIES LABELS fast ENVIRONMENT PYTHONDONTWRITEBYTECODE=1)
endif()
