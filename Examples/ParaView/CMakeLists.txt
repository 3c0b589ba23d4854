# pipeline_screenshot.py: the plugin's chain rendered by pvbatch under xvfb (TOOLCHAIN.md).
find_program(QUADLAYOUT_PVBATCH pvbatch DOC "ParaView's pvbatch, for the screenshot example")
find_program(QUADLAYOUT_XVFB_RUN xvfb-run DOC "xvfb-run, for offscreen rendering")
if (BUILD_TESTING AND QUADLAYOUT_PVBATCH AND QUADLAYOUT_XVFB_RUN)
  quadlayout_add_smoke_test(NAME Examples.ParaViewScreenshot
    EXPECT "pipeline_screenshot: wrote"
    COMMAND bash "${PROJECT_SOURCE_DIR}/cmake/run-under-xvfb.sh" "${QUADLAYOUT_XVFB_RUN}"
      "${QUADLAYOUT_PVBATCH}"
      "${CMAKE_CURRENT_SOURCE_DIR}/pipeline_screenshot.py" "$<TARGET_FILE:QuadLayout>" -
      "${CMAKE_CURRENT_BINARY_DIR}/quadlayout_pipeline.png")
endif ()
