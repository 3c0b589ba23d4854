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

# gui_screenshot.sh: the GUI client under Xvfb, the whole window saved (the README's picture).
find_program(QUADLAYOUT_PARAVIEW_GUI paraview DOC "ParaView's GUI client, for the screenshot")
find_program(QUADLAYOUT_XVFB Xvfb DOC "Xvfb, for the GUI screenshot")
if (BUILD_TESTING AND QUADLAYOUT_PARAVIEW_GUI AND QUADLAYOUT_XVFB)
  quadlayout_add_smoke_test(NAME Examples.ParaViewGuiScreenshot EXPECT "grab_screen: wrote"
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/gui_screenshot.sh" "$<TARGET_FILE:QuadLayout>"
      "${QUADLAYOUT_SHARED_DIR}/data/real/qex_fandisk.obj"
      "${CMAKE_CURRENT_BINARY_DIR}/quadlayout_gui.png")
endif ()
