# fingergait::figures — what is drawn, over render (the scene and its renderer) and record (the
# run directory and trajectory.csv): the frames of a run (frame_scene, frames: built from
# trajectory rows, never from the integrator) and their contact sheet, the figures of a run
# directory (run_figures), the C-space figures, one file each (fig2_two_fingers.cpp …
# fig7_cspace.cpp) over what they share (figure_common.h), the compare plot, and view.html, a
# run's self-contained player page (view_page: its data, written by view_json; view_page_html:
# its script).
fingergait_add_library(figures
  SOURCES
    src/figure_common.cpp
    src/atlas_figure.cpp
    src/fig2_two_fingers.cpp
    src/fig4_slice.cpp
    src/fig6_volume.cpp
    src/fig7_cspace.cpp
    src/compare_plot.cpp
    src/frame_scene.cpp
    src/frame_encoders.cpp
    src/frames.cpp
    src/run_figures.cpp
    src/view_json.cpp
    src/view_page.cpp
    src/view_page_html.cpp
  DEPS
    fingergait::render
    fingergait::record
  PRIVATE_DEPS
    nlohmann_json::nlohmann_json)
