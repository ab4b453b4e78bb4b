# The determinism contract (README.md): the built fingergait's outputs for the 120° ellipse
# rotation, small atlases and force-closure queries, hashed and compared with the committed
# ellipse_rotate_120.sha256. Every build runs it against the same hashes — the Release
# build (-O2), the sanitizer build and scripts/test.sh's -O0 build.
add_test(NAME determinism_hashes
  COMMAND ${CMAKE_COMMAND}
    -DFINGERGAIT_EXE=$<TARGET_FILE:fingergait>
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/out
    -DHASH_FILE=${CMAKE_CURRENT_SOURCE_DIR}/ellipse_rotate_120.sha256
    -P ${CMAKE_CURRENT_SOURCE_DIR}/determinism.cmake)
set_tests_properties(determinism_hashes PROPERTIES LABELS determinism TIMEOUT 600)
# The program draws through OSMesa, whose per-size framebuffer LeakSanitizer reports
# (tests/render/lsan.supp says why it is suppressed).
if(FINGERGAIT_SANITIZE)
  set_tests_properties(determinism_hashes PROPERTIES
    ENVIRONMENT "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/render/lsan.supp:print_suppressions=0;LP_NUM_THREADS=0")
endif()
