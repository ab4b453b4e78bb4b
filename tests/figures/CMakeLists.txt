# The figures drawn through the renderer; GL's allocations under the sanitizers are suppressed
# as tests/render/lsan.supp says.
set(render_lsan "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/render/lsan.supp;LP_NUM_THREADS=0")
fingergait_add_test(atlas_figure_test.cpp LIBS fingergait::figures)
fingergait_add_test(cspace_figure_test.cpp LIBS fingergait::figures fingergait::sim)
fingergait_add_test(compare_plot_test.cpp LIBS fingergait::figures fingergait::sim)
fingergait_add_test(frame_scene_test.cpp LIBS fingergait::figures fingergait::sim)
fingergait_add_test(frames_test.cpp LIBS fingergait::figures fingergait::sim fingergait_test_example)
# The export's encoder pool (figures/src/frame_encoders.h), a private header.
target_include_directories(figures_frames_test PRIVATE ${PROJECT_SOURCE_DIR}/figures/src)
if(FINGERGAIT_SANITIZE)
  set_tests_properties(figures_atlas_figure_test figures_cspace_figure_test figures_frames_test
                       PROPERTIES ENVIRONMENT "${render_lsan}")
endif()
# Golden images (tests/figures/golden/, re-blessed with FINGERGAIT_BLESS_IMAGES=1, see
# tests/golden/README.md) and `--video` run through the built program.
fingergait_add_test(golden_image_test.cpp PROGRAM LIBS fingergait::figures fingergait::sim
                    fingergait_test_png)
# A slide's frames through the built program: the slider's colour in its frames only.
fingergait_add_test(slide_frames_test.cpp PROGRAM LIBS fingergait::figures fingergait::sim
                    fingergait_test_png fingergait_test_process)
# view.html's data, without a browser.
fingergait_add_test(view_page_test.cpp LIBS fingergait::figures fingergait::sim
                    fingergait_test_example nlohmann_json::nlohmann_json)
# view.html in headless Chromium (scripts/install_deps.sh installs it; without it the test
# fails): the page's scene against the frames, its console and its network requests.
fingergait_add_test(view_browser_test.cpp PROGRAM LIBS fingergait::figures fingergait::sim
                    fingergait::record fingergait_test_png fingergait_test_process
                    nlohmann_json::nlohmann_json)
set_tests_properties(figures_view_browser_test PROPERTIES TIMEOUT 120)
if(FINGERGAIT_SANITIZE)
  set_tests_properties(figures_view_browser_test PROPERTIES ENVIRONMENT "${render_lsan}")
endif()

# Unit tests of figures/src, one file per source, in one executable (figures_units): the
# private headers come from figures/src. run_figures_test draws through one GL context (a
# RendererThread), so the sanitizers get the GL tests' environment.
fingergait_add_test_suite(units
  SOURCES
    figure_common_test.cpp
    fig2_two_fingers_test.cpp
    fig4_slice_test.cpp
    fig6_volume_test.cpp
    fig7_cspace_test.cpp
    frame_encoders_test.cpp
    run_figures_test.cpp
    view_json_test.cpp
    view_page_html_test.cpp
  LIBS fingergait::figures fingergait::sim fingergait_test_png fingergait_test_example
       nlohmann_json::nlohmann_json)
target_include_directories(figures_units PRIVATE ${PROJECT_SOURCE_DIR}/figures/src)
if(FINGERGAIT_SANITIZE)
  set_tests_properties(figures_units PROPERTIES ENVIRONMENT "${render_lsan}")
endif()
