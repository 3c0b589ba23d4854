# run_pipeline.py: the stages chained through the Python wrapping (QUADLAYOUT_WRAP_PYTHON).
if (BUILD_TESTING)
  quadlayout_add_smoke_test(NAME Examples.run_pipeline_py
    EXPECT "vtkConstrainedMatching: .*Objective = .*run_pipeline: done"
    ENVIRONMENT "PYTHONPATH=${QUADLAYOUT_PYTHONPATH}"
    COMMAND "${QUADLAYOUT_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/run_pipeline.py")
endif ()
