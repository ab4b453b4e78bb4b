# The determinism contract's test (README.md, "Determinism contract"): runs the built
# fingergait on the 120° ellipse rotation and on small atlases and force-closure queries,
# hashes every output file and compares the hashes with the committed HASH_FILE, naming the
# first file that differs. The same HASH_FILE serves every build (-O0, -O2, the sanitizer
# build): byte-identical output does not depend on the optimisation level.
#
#   cmake -DFINGERGAIT_EXE=... -DSOURCE_DIR=... -DWORK_DIR=... -DHASH_FILE=... -P determinism.cmake
#
# With FINGERGAIT_BLESS_HASHES=1 in the environment it writes HASH_FILE from this build's
# outputs instead (tests/determinism/README.md says when that is right).
#
# summary.json's "wall_s" (measured wall time) is the one value that varies from run to run:
# it is hashed as "wall_s": 0.

cmake_minimum_required(VERSION 3.25)

foreach(var FINGERGAIT_EXE SOURCE_DIR WORK_DIR HASH_FILE)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "determinism.cmake: -D${var}=... is required")
  endif()
endforeach()

file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})

# fingergait_run(<stdout file or "">  <arguments>...): runs the program in WORK_DIR; any
# exit code but 0 fails the test with its output.
function(fingergait_run stdout_file)
  execute_process(COMMAND ${FINGERGAIT_EXE} ${ARGN}
    WORKING_DIRECTORY ${WORK_DIR}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "fingergait ${ARGN}: exit ${rc}\n${out}${err}")
  endif()
  if(stdout_file)
    file(WRITE ${WORK_DIR}/${stdout_file} "${out}")
  endif()
endfunction()

set(object ellipse:4,2.5)
fingergait_run("" run ${SOURCE_DIR}/scenarios/ellipse_rotate_120.yaml --out run)
fingergait_run("" atlas --object ${object} --mu 0.3 --fingers 2 --res 64 --out atlas2)
fingergait_run("" atlas --object ${object} --mu 0.3 --fingers 3 --res 16 --out atlas3)
fingergait_run("" atlas --object ${object} --mu 0.3 --fingers 3 --res 32 --slice 1.0
                  --out atlas3_slice)
fingergait_run(fc.json fc --object ${object} --mu 0.3 --contacts 0,3.14159,1.5 --json)
fingergait_run(fc_modes.json fc --object ${object} --mu 0.3
                  --contacts 0.3,1.9,3.1,4.4,5.6 --json)

# The hash of every output file, by path relative to WORK_DIR, in sorted order.
file(GLOB_RECURSE files RELATIVE ${WORK_DIR} ${WORK_DIR}/*)
list(SORT files)
set(actual "")
foreach(f IN LISTS files)
  if(f MATCHES "(^|/)summary\\.json$")
    file(READ ${WORK_DIR}/${f} text)
    string(REGEX REPLACE "\"wall_s\": [^,\n}]*" "\"wall_s\": 0" text "${text}")
    string(SHA256 hash "${text}")
  else()
    file(SHA256 ${WORK_DIR}/${f} hash)
  endif()
  set(got_${f} ${hash})
  string(APPEND actual "${hash}  ${f}\n")
endforeach()

if("$ENV{FINGERGAIT_BLESS_HASHES}" STREQUAL "1")
  file(WRITE ${HASH_FILE}
    "# sha256 of every output of tests/determinism/determinism.cmake (summary.json with\n"
    "# \"wall_s\": 0). Re-bless: tests/determinism/README.md.\n"
    "${actual}")
  list(LENGTH files count)
  message(STATUS "determinism: wrote ${count} hashes to ${HASH_FILE}")
  return()
endif()

# Expected hashes: "<sha256>  <path>" lines; # starts a comment.
file(STRINGS ${HASH_FILE} lines REGEX "^[0-9a-f]")
set(expected_files "")
foreach(line IN LISTS lines)
  string(REGEX MATCH "^([0-9a-f]+)  (.+)$" m "${line}")
  set(want_${CMAKE_MATCH_2} ${CMAKE_MATCH_1})
  list(APPEND expected_files ${CMAKE_MATCH_2})
endforeach()

set(first "")
set(report "")
set(differing 0)
foreach(f IN LISTS expected_files)
  if(NOT EXISTS ${WORK_DIR}/${f})
    set(why "${f}: not written")
  else()
    if(got_${f} STREQUAL want_${f})
      continue()
    endif()
    set(why "${f}: sha256 ${got_${f}}, expected ${want_${f}}")
  endif()
  math(EXPR differing "${differing} + 1")
  if(NOT first)
    set(first "${why}")
  endif()
  string(APPEND report "  ${why}\n")
endforeach()
foreach(f IN LISTS files)
  if(NOT f IN_LIST expected_files)
    math(EXPR differing "${differing} + 1")
    if(NOT first)
      set(first "${f}: written but not in the hash file")
    endif()
    string(APPEND report "  ${f}: written but not in the hash file\n")
  endif()
endforeach()

if(differing GREATER 0)
  message(FATAL_ERROR "determinism: first differing file: ${first}\n"
    "${differing} file(s) differ from ${HASH_FILE}:\n${report}"
    "outputs kept in ${WORK_DIR}")
endif()
list(LENGTH files count)
message(STATUS "determinism: ${count} files match ${HASH_FILE}")
